// Development driver: FAS multigrid on the dual-time subiteration of the coarse wing's coupled
// step (the setup of NewtonKrylov.ConvergesFaster...: M 0.87, alpha 0, 41x31x45, bending 4 mm at
// 19.1 Hz, dt = 0.30 c_r/U, dtau = dt, CFL_tau 20, 20 warm steps of 10 factored subiterations).
//   fluid_explore_multigrid_step CYCLES LEVELS PRE POST COARSEST CYCLE_INDEX [COARSE_CFL_TAU [every_other]]
// prints the error RMS(U - U*) (U*: the step converged by gmres) of factored subiterations and of
// multigrid cycles against fine-equivalent work and CPU time.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <string>

#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/multigrid.hpp"
#include "tests/fluid/bending_motion.hpp"
using namespace aero::fluid;
using testing::bending;
using testing::wing_plane;

namespace {
double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}
double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: %s CYCLES LEVELS PRE POST COARSEST CYCLE_INDEX [COARSE_CFL_TAU [every_other]]\n", argv[0]);
    return 2;
  }
  const int cycles = std::atoi(argv[1]);
  MultigridParameters mp;
  mp.levels = std::atoi(argv[2]);
  mp.pre_smoothing = std::atoi(argv[3]);
  mp.post_smoothing = std::atoi(argv[4]);
  mp.coarsest_smoothing = std::atoi(argv[5]);
  mp.cycle_index = std::atoi(argv[6]);
  if (argc > 7) mp.coarse_pseudo_cfl = std::atof(argv[7]);
  if (argc > 8 && std::string(argv[8]) == "every_other") mp.rule = CoarseningRule::every_other;
  DeltaWingGridSpec spec;
  spec.n = {41, 31, 45};
  spec.surface.n_chord = 21;
  spec.surface.n_span = 17;
  spec.wall_spacing = 2e-3;
  const StructuredGrid grid = make_delta_wing_grid(spec);
  const WingPlane plane = wing_plane(spec);
  const double dt = 0.30, omega = 2.0 * std::numbers::pi / (131.0 * dt);
  SchemeParameters par;
  par.pseudo_cfl = 20.0;
  EulerSolver solver(grid, par, FreeStream{0.87, 0.0});
  solver.apply_boundary_conditions();
  DeformingGridFlow warm(std::move(solver), AlgebraicGridMotion(grid, plane, 0.381), dt);
  for (int n = 1; n <= 20; ++n) {
    warm.begin_step();
    warm.move_grid(bending(grid, plane, 0.004 * std::sin(omega * n * dt)));
    for (int p = 0; p < 10; ++p) warm.subiteration(dt);
    warm.commit();
  }
  warm.begin_step();
  warm.move_grid(bending(grid, plane, 0.004 * std::sin(omega * 21 * dt)));
  DeformingGridFlow ref = warm;
  {
    SchemeParameters& p = ref.solver().mutable_parameters();
    p.subiteration_method = SubiterationMethod::gmres;
    p.krylov_dimension = 10;
    p.krylov_forcing = 1e-10;
    p.krylov_cycles = 4;
    for (int q = 0; q < 10; ++q) ref.subiteration(dt);
  }
  const std::vector<double> converged = ref.solver().state();
  {
    DeformingGridFlow f = warm;
    double t = 0.0;
    for (int p = 1; p <= 30; ++p) {
      const double t0 = cpu();
      f.subiteration(dt);
      t += cpu() - t0;
      if (p <= 10 || p % 5 == 0)
        std::printf("factored subit %2d error %.3e CPU %.3f s\n", p, rms_difference(f.solver().state(), converged), t);
    }
  }
  DeformingGridFlow f = warm;
  FasMultigrid mg(f.solver(), mp);
  std::printf("multigrid: %d levels, %.4f work units a cycle:", mg.levels(), mg.work_units_per_cycle());
  for (int l = 0; l < mg.levels(); ++l)
    std::printf(" %dx%dx%d", mg.level(l).grid().n[0], mg.level(l).grid().n[1], mg.level(l).grid().n[2]);
  std::printf("\n");
  double t = 0.0;
  const double t0 = cpu();
  mg.begin_step();
  mg.move_grids(f.grid_velocity());
  t += cpu() - t0;
  for (int c = 1; c <= cycles; ++c) {
    const double t1 = cpu();
    mg.subiteration_cycle(dt, dt);
    t += cpu() - t1;
    std::printf("multigrid cycle %2d work %.2f error %.3e CPU %.3f s\n", c, c * mg.work_units_per_cycle(),
                rms_difference(f.solver().state(), converged), t);
  }
}
