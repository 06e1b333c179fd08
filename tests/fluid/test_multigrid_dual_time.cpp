// FAS multigrid cycles on the dual-time subiteration of Eq. 3 (multigrid.hpp: begin_step,
// move_grids, subiteration_cycle): the uniform stream stays uniform on a deforming grid, and a
// step converged by the cycles is the step converged by the factored subiterations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/multigrid.hpp"
#include "tests/fluid/bending_motion.hpp"
#include "tests/fluid/delta_case.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t q = 0; q < a.size(); ++q) m = std::max(m, std::abs(a[q] - b[q]));
  return m;
}

// The coarse levels carry the injected deformed coordinates and grid velocities, their own time
// metrics and GCL term (metrics.cpp), so the uniform stream is an exact solution of Eq. 3 on every
// level and the cycles keep it: requirement as DeformingGrid.UniformStream* (< 1e-12), 20 steps
// of a bending that reaches 0.04 c_r, two V(1,1) cycles a step on 3 levels.
TEST(MultigridDualTime, UniformStreamStaysUniformOnADeformingGrid) {
  DeltaWingGridSpec sp = testing::coarse_delta_spec();
  sp.with_wing = false;
  const StructuredGrid g = make_delta_wing_grid(sp);
  const WingPlane w = testing::wing_plane(sp);
  SchemeParameters par;
  par.pseudo_cfl = 20.0;
  const double dt = 0.05;
  DeformingGridFlow flow(EulerSolver(g, par, FreeStream{0.87, 2.0 * std::numbers::pi / 180.0}),
                         AlgebraicGridMotion(g, w, kRootChordM), dt);
  const std::vector<double> u0 = flow.solver().state();
  FasMultigrid mg(flow.solver(), MultigridParameters{});
  double speed = 0.0;
  for (int n = 1; n <= 20; ++n) {
    flow.begin_step();
    mg.begin_step();
    flow.move_grid(testing::bending(g, w, 0.04 * kRootChordM * std::sin(0.3 * n)));
    mg.move_grids(flow.grid_velocity());
    for (double v : flow.grid_velocity()) speed = std::max(speed, std::abs(v));
    for (int c = 0; c < 2; ++c) mg.subiteration_cycle(dt, dt);
    flow.commit();
  }
  const double change = max_difference(flow.solver().state(), u0);
  std::printf("deforming grid, multigrid: largest grid speed %.3f U_inf, max change %.2e\n", speed, change);
  EXPECT_GT(speed, 0.05) << "the grid hardly moves";
  EXPECT_LT(change, 1e-12);
}

// The fixed point of the cycles is Eq. 3's discrete step: the small wing of NewtonKrylov.*
// (27x19x21, M 0.6, alpha 2 deg, bending 0.01 m sin(0.4 n), dt 0.1, dtau = dt/4), step 4 (phi =
// 1/2) converged from the same state by factored subiterations and by V(1,1) cycles on 3 levels
// (27x19x21, 14x10x12, 14x6x8). Reference: the factored step; requirement as
// NewtonKrylov.ConvergesToTheFactoredSchemesSolutionOnADeformingGrid: both residuals < 1e-12
// and the iterates equal to 1e-9, while the step itself changes U by more than 1e-4.
TEST(MultigridDualTime, ConvergesToTheFactoredStepOnADeformingGrid) {
  DeltaWingGridSpec sp;
  sp.n = {27, 19, 21};
  sp.surface.n_chord = 11;
  sp.surface.n_span = 9;
  sp.wall_spacing = 0.03;
  sp.upstream = sp.downstream = sp.normal = 1.5;
  const StructuredGrid g = make_delta_wing_grid(sp);
  const WingPlane w = testing::wing_plane(sp);
  EulerSolver solver(g, SchemeParameters{}, FreeStream{0.6, 2.0 * std::numbers::pi / 180.0});
  solver.apply_boundary_conditions();
  solver.set_time_levels_from_state();
  const double dt = 0.1;
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, w, kRootChordM), dt);
  testing::begin_fourth_bending_step(flow, g, w, dt);
  DeformingGridFlow fac = flow, cyc = flow;
  double r_f = 1.0;
  int p_f = 0;
  for (; p_f < 600 && r_f > 1e-13; ++p_f) r_f = fac.subiteration(0.25 * dt);
  FasMultigrid mg(cyc.solver(), MultigridParameters{});
  EXPECT_EQ(mg.level(2).grid().n, (std::array<int, 3>{14, 6, 8}));
  mg.begin_step();
  mg.move_grids(cyc.grid_velocity());
  double r_c = 1.0;
  int p_c = 0;
  for (; p_c < 600 && r_c > 1e-13; ++p_c) r_c = mg.subiteration_cycle(dt, 0.25 * dt);
  const double diff = max_difference(fac.solver().state(), cyc.solver().state());
  const double change = max_difference(fac.solver().state(), fac.solver().level_n());
  std::printf("factored %d subiterations (residual %.2e), multigrid %d cycles (%.2f work units each, residual %.2e): largest "
              "|U_f - U_mg| %.2e, largest change of the step %.2e\n",
              p_f, r_f, p_c, mg.work_units_per_cycle(), r_c, diff, change);
  EXPECT_LT(r_f, 1e-12);
  EXPECT_LT(r_c, 1e-12);
  EXPECT_GT(change, 1e-4) << "the step changes nothing: the comparison would be empty";
  EXPECT_LT(diff, 1e-9) << "the cycles converge to another solution of Eq. 3";
}

}  // namespace
}  // namespace aero::fluid
