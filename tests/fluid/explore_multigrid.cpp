// Development driver: steady coarse delta wing, single grid against FAS multigrid cycles.
//   fluid_explore_multigrid MACH ALPHA_DEG CFL WORK_UNITS LEVELS PRE POST COARSEST CYCLE_INDEX [RULE]
// prints the density residual against fine-equivalent work and wall time for both.
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/multigrid.hpp"
using namespace aero::fluid;
int main(int argc, char** argv) {
  if (argc < 10) {
    std::fprintf(stderr, "usage: %s MACH ALPHA_DEG CFL WORK_UNITS LEVELS PRE POST COARSEST CYCLE_INDEX [every_other|face]\n", argv[0]);
    return 2;
  }
  const double mach = std::atof(argv[1]), alpha = std::atof(argv[2]) * std::numbers::pi / 180.0, cfl = std::atof(argv[3]);
  const double work = std::atof(argv[4]);
  MultigridParameters mp;
  mp.levels = std::atoi(argv[5]);
  mp.pre_smoothing = std::atoi(argv[6]);
  mp.post_smoothing = std::atoi(argv[7]);
  mp.coarsest_smoothing = std::atoi(argv[8]);
  mp.cycle_index = std::atoi(argv[9]);
  if (argc > 10 && std::string(argv[10]) == "every_other") mp.rule = CoarseningRule::every_other;
  DeltaWingGridSpec spec;
  spec.n = {41, 31, 45};
  spec.surface.n_chord = 21;
  spec.surface.n_span = 17;
  spec.wall_spacing = 2e-3;
  const auto g = make_delta_wing_grid(spec);
  for (int mg = 0; mg < 2; ++mg) {
    EulerSolver s(g, SchemeParameters{}, FreeStream{mach, alpha});
    s.apply_boundary_conditions();
    std::unique_ptr<FasMultigrid> m;
    if (mg) {
      m = std::make_unique<FasMultigrid>(s, mp);
      std::printf("multigrid: %d levels, %.4f work units a cycle\n", m->levels(), m->work_units_per_cycle());
      for (int l = 0; l < m->levels(); ++l)
        std::printf("  level %d: %dx%dx%d\n", l, m->level(l).grid().n[0], m->level(l).grid().n[1], m->level(l).grid().n[2]);
    }
    const double wu = mg ? m->work_units_per_cycle() : 1.0;
    double r0 = 0.0, w = 0.0, next = 0.0;
    const std::clock_t t0 = std::clock();  // process CPU time
    for (int it = 0; w < work; ++it) {
      const double r = mg ? m->steady_cycle(cfl) : s.steady_iteration(cfl);
      if (it == 0) r0 = r;
      if (w >= next || !std::isfinite(r)) {
        std::printf("%s it %d work %.1f res %.3e drop %.2f CPU %.2f s\n", mg ? "mg" : "sg", it, w, r, std::log10(r0 / r),
                    static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
        std::fflush(stdout);
        next += work / 20;
      }
      if (!std::isfinite(r)) break;
      w += wu;
    }
    ForceReference ref;
    ref.area = slot_planform_area(s.grid());
    std::printf("%s CL %.6f after %.1f work units, %.2f s CPU\n", mg ? "mg" : "sg", integrate_forces(s, ref).cl, w,
                static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
  }
}
