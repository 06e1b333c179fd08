// libFuzzer target: the fluid checkpoint reader (fluid_node/io/checkpoint.hpp), which also reads
// steady_flow.bin (the steady-start file), for a 3 x 3 x 3 grid (the size the reader checks the
// header against). Bad input must end in std::runtime_error naming the file.
#include <stdexcept>

#include "checkpoint.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = aero::fuzz::input_file(data, size, ".bin");
  try {
    aero::fluid::io::CheckpointInfo info;
    (void)aero::fluid::io::read_checkpoint(path, {3, 3, 3}, &info);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
