#include <cstdio>
#include <algorithm>
#include <vector>
#include <cstdlib>
#include <cmath>
#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"
using namespace aero::fluid;
int main(int argc, char** argv) {
  double mach = atof(argv[1]), alpha = atof(argv[2]), cfl = atof(argv[3]);
  int iters = atoi(argv[4]);
  int lvl = argc > 5 ? atoi(argv[5]) : 0;
  double ws = argc > 6 ? atof(argv[6]) : 5e-5;
  DeltaWingGridSpec spec;
  if (lvl == 0) {
    spec.n = {41, 31, 45};
    spec.surface.n_chord = 21;
    spec.surface.n_span = 17;
  } else {
    spec.n = {71, 55, 81};
    spec.surface.n_chord = 31;
    spec.surface.n_span = 29;
  }
  spec.wall_spacing = ws;
  auto g = make_delta_wing_grid(spec);
  EulerSolver s(g, SchemeParameters{}, FreeStream{mach, alpha * M_PI / 180});
  ForceReference ref;
  ref.area = slot_planform_area(s.grid());
  double r0 = 0;
  for (int it = 0; it < iters; ++it) {
    double r = s.steady_iteration(cfl);
    if (it == 0) r0 = r;
    if (it % 50 == 0 || it == iters - 1) {
      auto c = integrate_forces(s, ref);
      std::printf("%d res %.3e drop %.2f CL %.5f CD %.5f CM %.5f\n", it, r, std::log10(r0 / r), c.cl, c.cd, c.cm);
      std::fflush(stdout);
    }
  }
  s.compute_residual(0.0, 0.0);
  std::vector<std::pair<double, size_t>> v;
  for (size_t p = 0; p < s.grid().points(); ++p)
    if (!s.bc_mask()[p]) v.push_back({std::abs(s.residual()[5 * p] / s.metrics().at(p)[kJinv]), p});
  std::sort(v.rbegin(), v.rend());
  auto& gg = s.grid();
  for (int q = 0; q < 12; ++q) {
    size_t p = v[q].second;
    int i = p % gg.n[0], j = (p / gg.n[0]) % gg.n[1], k = p / (gg.n[0] * gg.n[1]);
    std::printf("res %.3e at (%d,%d,%d) x=(%.4f %.4f %.6f) slot i %d-%d j %d-%d kl %d\n", v[q].first, i, j, k, gg.xyz[3 * p], gg.xyz[3 * p + 1], gg.xyz[3 * p + 2], gg.slot->i0, gg.slot->i1, gg.slot->j0, gg.slot->j1, gg.slot->k_lower);
  }
}
