// libFuzzer target: the PLOT3D grid reader (fluid_node/io/plot3d.hpp), both forms. Bad input
// must end in std::runtime_error naming the file; std::bad_alloc, std::length_error or a crash is
// a finding.
#include <stdexcept>

#include "tests/fuzz/fuzz_targets/fuzz_input.hpp"
#include "fluid_node/io/plot3d.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = aero::fuzz::input_file(data, size, ".xyz");
  try {
    (void)aero::fluid::io::read_plot3d(path);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
