// Writes the seeds of the checkpoint libFuzzer target (fuzz_targets/fuzz_checkpoint.cpp) that
// only the project's writer can make: a valid state of a 3 x 3 x 3 grid (the size the target
// reads against) as a checkpoint (ckpt_3x3x3.bin) and as a steady-start file
// (steady_3x3x3.bin), each read back before it counts as written, and the same two without
// their 20-byte trailer (u64 length, u32 CRC-32, "AERO.END": *_body.bin), the form in which the
// target seals an input itself, so that mutations of the records behind the checksum are read
// as whole record files.
// Usage: make_fuzz_seeds OUTDIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fluid_node/io/checkpoint.hpp"

using namespace aero;

namespace {
constexpr std::size_t kTrailerBytes = 8 + 4 + 8;  // io/record_file.hpp: u64 length, u32 CRC-32, "AERO.END"
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds OUTDIR\n");
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out);
    const std::array<int, 3> n{3, 3, 3};
    const std::size_t nodes = 27;
    fluid::CommittedState s;
    // A uniform flow (any finite values do) on a cube of spacing 0.5.
    for (std::size_t q = 0; q < nodes; ++q) {
      for (const double v : {1.0, 0.5, 0.0, 0.0, 2.5}) s.un.push_back(v);
      for (int d = 0; d < 3; ++d) s.xn.push_back(0.5 * static_cast<double>(d == 0 ? q % 3 : d == 1 ? q / 3 % 3
                                                                                                   : q / 9));
    }
    s.unm1 = s.un;
    s.xnm1 = s.xn;
    s.have_previous = true;
    s.step = 4;
    s.time = 0.2;
    s.dt = 0.05;
    fluid::io::CheckpointInfo info;
    info.mach = 0.87;
    info.config_hash = "0123456789abcdef";
    info.steady_flow_hash = "fedcba9876543210";
    for (const auto kind : {fluid::io::StateFile::checkpoint, fluid::io::StateFile::steady_flow}) {
      const bool ckpt = kind == fluid::io::StateFile::checkpoint;
      fluid::CommittedState k = s;
      if (!ckpt) {  // a steady start is step 0 at time 0
        k.step = 0;
        k.time = 0.0;
        k.have_previous = false;
      }
      const std::string name = ckpt ? "ckpt_3x3x3" : "steady_3x3x3", path = (out / (name + ".bin")).string();
      fluid::io::write_checkpoint(path, n, k, info, kind);
      (void)fluid::io::read_checkpoint(path, n, nullptr, kind);
      std::ifstream in(path, std::ios::binary);
      const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::ofstream(out / (name + "_body.bin"), std::ios::binary) << whole.substr(0, whole.size() - kTrailerBytes);
    }
    std::printf("make_fuzz_seeds: {ckpt,steady}_3x3x3{,_body}.bin in %s\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_fuzz_seeds: %s\n", e.what());
    return 1;
  }
}
