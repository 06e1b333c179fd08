// libFuzzer target: the record-file reader (common/io/record_file.hpp) through the fluid's state
// file reader (fluid_node/io/checkpoint.hpp), as a checkpoint and as a steady-start file
// (steady_flow.bin), for a 3 x 3 x 3 grid (the size the reader checks the records against).
// Every input is read twice: as it is (all but never past the checksum), and sealed: taken as the
// bytes a writer puts before the trailer and given the length, CRC-32 and end mark that a writer
// adds, so that the record structure behind the checksum (names, types, sizes, the state's
// values) is fuzzed too. Bad input must end in io::FileError naming the file; any other exception
// escapes and is a finding.
#include <cstring>
#include <string>

#include "fluid_node/io/checkpoint.hpp"
#include "tests/fuzz/fuzz_targets/fuzz_input.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/crc32.hpp"

namespace {

void read_both_kinds(const std::string& path) {
  using aero::fluid::io::StateFile;
  for (const StateFile kind : {StateFile::checkpoint, StateFile::steady_flow}) {
    try {
      aero::fluid::io::CheckpointInfo info;
      (void)aero::fluid::io::read_checkpoint(path, {3, 3, 3}, &info, kind);
    } catch (const aero::io::FileError& e) {
      if (std::string(e.what()).find(path) == std::string::npos) throw;  // must name the file
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  read_both_kinds(aero::fuzz::input_file(data, size, ".bin"));
  // Sealed: u64 length of the bytes before it, u32 CRC-32 of everything before it, "AERO.END".
  std::string sealed(reinterpret_cast<const char*>(data), size);
  const std::uint64_t length = size;
  sealed.append(reinterpret_cast<const char*>(&length), 8);
  const std::uint32_t crc = aero::io::crc32(sealed.data(), sealed.size());
  sealed.append(reinterpret_cast<const char*>(&crc), 4);
  sealed.append("AERO.END", 8);
  read_both_kinds(aero::fuzz::input_file(reinterpret_cast<const std::uint8_t*>(sealed.data()), sealed.size(), ".bin"));
  return 0;
}
