// Writes the PLOT3D grids of the bad-input corpus (tests/fuzz/README.md) for a case: the case's
// own grid (formatted and unformatted) and wrong ones made from it: scaled by 2, moved, with two
// k-planes swapped, with a NaN, cut short. Usage: make_fuzz_grids CASE.toml OUTDIR [--set K=V ...]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "fluid_node/case_setup.hpp"
#include "common/config/case_config.hpp"
#include "fluid_node/io/plot3d.hpp"

using namespace aero;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_fuzz_grids CASE.toml OUTDIR [--set SEC.KEY=VALUE ...]\n");
    return 2;
  }
  std::vector<std::string> overrides;
  for (int a = 3; a + 1 < argc; a += 2) overrides.emplace_back(argv[a + 1]);
  const config::CaseConfig cfg = config::load_case_config(argv[1], overrides);
  const fluid::StructuredGrid g = fluid::make_case_grid(cfg);
  const std::filesystem::path out = argv[2];
  std::filesystem::create_directories(out);
  const fluid::io::Plot3dGrid good{g.n, g.xyz};
  const auto write = [&](const std::string& name, std::vector<double> xyz, fluid::io::Plot3dForm form) {
    fluid::io::write_plot3d((out / name).string(), {g.n, std::move(xyz)}, form);
  };
  write("good.xyz", g.xyz, fluid::io::Plot3dForm::formatted);
  write("good.bin", g.xyz, fluid::io::Plot3dForm::unformatted);
  std::vector<double> x = g.xyz;
  for (double& v : x) v *= 2.0;
  write("scaled2.xyz", x, fluid::io::Plot3dForm::formatted);
  x = g.xyz;
  for (std::size_t p = 0; p < g.points(); ++p) x[3 * p] += 5.0 / cfg.case_.planform.root_chord_m;  // 5 m downstream
  write("moved5m.bin", x, fluid::io::Plot3dForm::unformatted);
  x = g.xyz;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i)
      for (int c = 0; c < 3; ++c) std::swap(x[3 * g.index(i, j, 2) + c], x[3 * g.index(i, j, 3) + c]);
  write("swapped_k.xyz", x, fluid::io::Plot3dForm::formatted);
  x = g.xyz;
  x[3 * g.index(g.n[0] / 2, g.n[1] / 2, g.n[2] / 2) + 1] = std::nan("");
  write("nan.bin", x, fluid::io::Plot3dForm::unformatted);
  // The formatted grid cut in the middle of its coordinates.
  std::ifstream in(out / "good.xyz");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(out / "truncated.xyz") << text.substr(0, text.size() / 2);
  std::printf("grids of %d x %d x %d nodes written to %s\n", g.n[0], g.n[1], g.n[2], out.c_str());
  return 0;
}
