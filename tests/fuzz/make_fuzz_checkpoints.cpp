// Writes the checkpoints of the bad-input corpus (tests/fuzz/README.md) that a checksum cannot
// catch: files that are whole record files (io/record_file.hpp, checksum correct) but hold what
// the case cannot restart from. From the checkpoint CKPT of a run of CASE.toml:
//   ckpt_other_grid.bin      a state of a grid one i-line larger than the case's
//   ckpt_huge_step.bin       step 2^63 - 1
//   ckpt_negative_step.bin   step -3
//   ckpt_steady_kind.bin     the state as a steady-start file (kind fluid_steady_flow)
// Usage: make_fuzz_checkpoints CASE.toml CKPT OUTDIR
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include "fluid_node/case_setup.hpp"
#include "fluid_node/io/checkpoint.hpp"
#include "common/config/case_config.hpp"

using namespace aero;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: make_fuzz_checkpoints CASE.toml CKPT OUTDIR\n");
    return 2;
  }
  try {
    const config::CaseConfig cfg = config::load_case_config(argv[1], {});
    const std::array<int, 3> n = fluid::make_case_grid(cfg).n;
    const std::filesystem::path out = argv[3];
    std::filesystem::create_directories(out);
    fluid::io::CheckpointInfo info;
    const fluid::CommittedState good = fluid::io::read_checkpoint(argv[2], n, &info);
    const auto write = [&](const std::string& name, const std::array<int, 3>& m, const fluid::CommittedState& s,
                           fluid::io::StateFile kind = fluid::io::StateFile::checkpoint) {
      fluid::io::write_checkpoint((out / name).string(), m, s, info, kind);
    };
    const std::array<int, 3> other{n[0] + 1, n[1], n[2]};
    const std::size_t np = static_cast<std::size_t>(other[0]) * other[1] * other[2];
    fluid::CommittedState s = good;
    s.un.resize(5 * np, 1.0);
    s.unm1.resize(5 * np, 1.0);
    s.xn.resize(3 * np, 0.0);
    s.xnm1.resize(3 * np, 0.0);
    write("ckpt_other_grid.bin", other, s);
    s = good;
    s.step = std::numeric_limits<std::int64_t>::max();
    write("ckpt_huge_step.bin", n, s);
    s.step = -3;
    write("ckpt_negative_step.bin", n, s);
    write("ckpt_steady_kind.bin", n, good, fluid::io::StateFile::steady_flow);
    std::printf("checkpoints of step %lld written to %s\n", static_cast<long long>(good.step), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_fuzz_checkpoints: %s\n", e.what());
    return 1;
  }
}
