// FAS multigrid cycles of the steady solver (fluid_node/core/multigrid.hpp): the uniform stream
// stays uniform, the fixed point is the single-grid one, and the convergence per work unit.
#include <gtest/gtest.h>

#include <ctime>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/multigrid.hpp"
#include "tests/fluid/delta_case.hpp"

namespace aero::fluid {
namespace {

/// The coarse delta wing of configs/delta_wing_coarse.toml (delta_case.hpp), with or without the wing.
DeltaWingGridSpec coarse_wing_spec(bool with_wing) {
  DeltaWingGridSpec spec = testing::coarse_delta_spec();
  spec.with_wing = with_wing;
  return spec;
}

double max_change(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t q = 0; q < a.size(); ++q) m = std::max(m, std::abs(a[q] - b[q]));
  return m;
}

// Free-stream preservation (Thomas & Lombard metrics on every level): the uniform stream has
// R = 0 to round-off on every level, so P = I_r R_f - R_c(I U) and the corrections stay at
// round-off. Requirement as FreeStream.*: largest change < 1e-12 after the cycles.
TEST(Multigrid, UniformStreamStaysUniformOnTheDeltaWingGridWithoutWing) {
  EulerSolver s(make_delta_wing_grid(coarse_wing_spec(false)), SchemeParameters{}, FreeStream{0.87, 2.0 * std::numbers::pi / 180.0});
  s.apply_boundary_conditions();
  const std::vector<double> u0 = s.state();
  MultigridParameters mp;
  mp.levels = 3;
  mp.post_smoothing = 1;
  FasMultigrid mg(s, mp);
  ASSERT_EQ(mg.levels(), 3);
  for (int c = 0; c < 10; ++c) mg.steady_cycle(10.0);
  EXPECT_LT(max_change(s.state(), u0), 1e-12);
}

TEST(Multigrid, UniformStreamStaysUniformOnAPerturbedPeriodicGrid) {
  // 16x14x12 periodic, cell volumes varying by more than 2 (as FreeStream.PreservedOnStrongly...):
  // levels 8x7x6 and 4x7x3 (eta stops at 7 nodes, odd).
  EulerSolver s(make_periodic_box({16, 14, 12}, {1.0, 1.0, 1.0}, 0.06), SchemeParameters{}, FreeStream{0.8, 0.3});
  const std::vector<double> u0 = s.state();
  FasMultigrid mg(s, MultigridParameters{});
  ASSERT_EQ(mg.levels(), 3);
  EXPECT_EQ(mg.level(2).grid().n, (std::array<int, 3>{4, 7, 3}));
  for (int c = 0; c < 30; ++c) mg.steady_cycle(5.0);
  EXPECT_LT(max_change(s.state(), u0), 1e-12);
}

TEST(Multigrid, RefusesMoreLevelsThanTheGridAllows) {
  EulerSolver s(make_delta_wing_grid(coarse_wing_spec(true)), SchemeParameters{}, FreeStream{0.5, 0.0});
  MultigridParameters mp;
  mp.levels = 9;
  try {
    FasMultigrid mg(s, mp);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allows 5 level(s), asked for 9"), std::string::npos) << e.what();
  }
}

struct Convergence {
  std::vector<double> drop;  ///< residual drop [orders] after each entry of `at` work units
  double seconds = 0.0;
  double cl = 0.0;
};

/// Steady coarse wing at M 0.5, alpha 1 deg, CFL 10 (docs/fluid.md, "Cropped delta wing, steady"),
/// single grid (mg == nullptr parameters) or FAS cycles; the residual drop at the given work.
Convergence converge(const MultigridParameters* mp, const std::vector<double>& at, EulerSolver* keep = nullptr) {
  EulerSolver own(make_delta_wing_grid(coarse_wing_spec(true)), SchemeParameters{}, FreeStream{0.5, std::numbers::pi / 180.0});
  EulerSolver& s = keep ? *keep : own;
  s.apply_boundary_conditions();
  std::unique_ptr<FasMultigrid> mg;
  if (mp) mg = std::make_unique<FasMultigrid>(s, *mp);
  const double wu = mg ? mg->work_units_per_cycle() : 1.0;
  Convergence c;
  const std::clock_t t0 = std::clock();  // process CPU time: the machine is shared
  double r0 = 0.0, w = 0.0, r = 0.0;
  for (std::size_t a = 0; a < at.size(); ++a) {
    while (w < at[a]) {
      r = mg ? mg->steady_cycle(10.0) : s.steady_iteration(10.0);
      if (r0 == 0.0) r0 = r;
      w += wu;
    }
    c.drop.push_back(std::log10(r0 / r));
  }
  c.seconds = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  ForceReference ref;
  ref.area = slot_planform_area(s.grid());
  c.cl = integrate_forces(s, ref).cl;
  return c;
}

// The fixed point is unchanged: FAS only adds P_{l+1} = I_r R_l - R_{l+1}(I U_l) on the coarse
// levels, which vanishes with the fine residual. A small wing (33x25x34, 17x13 wing points; even
// normal count, so every_other coarsens zeta too: levels 33x25x34, 17x13x18, 9x7x10), M 0.5,
// alpha 1 deg, CFL 10, V(1,1): single grid and multigrid both converged 12 orders from the same
// start. Reference: the single-grid solution. Measured: max |U_mg - U_sg| = 7.2e-9 at 10 orders,
// 2.6e-11 at 12 (it falls with the convergence level: the same fixed point); requirement: below
// 1e-9 anywhere (non-dimensional conserved variables, O(1)), C_L to 1e-10.
TEST(Multigrid, SteadySolutionEqualsTheSingleGridOne) {
  DeltaWingGridSpec spec;
  spec.n = {33, 25, 34};
  spec.surface.n_chord = 17;
  spec.surface.n_span = 13;
  spec.wall_spacing = 2e-3;
  const StructuredGrid g = make_delta_wing_grid(spec);
  const FreeStream fs{0.5, std::numbers::pi / 180.0};
  auto run = [&](bool multigrid, int& count) {
    auto s = std::make_unique<EulerSolver>(g, SchemeParameters{}, fs);
    s->apply_boundary_conditions();
    MultigridParameters mp;
    mp.rule = CoarseningRule::every_other;
    mp.levels = 3;
    mp.post_smoothing = 1;
    std::unique_ptr<FasMultigrid> mg;
    if (multigrid) {
      mg = std::make_unique<FasMultigrid>(*s, mp);
      EXPECT_EQ(mg->level(2).grid().n, (std::array<int, 3>{9, 7, 10}));
    }
    double r0 = 0.0;
    for (count = 1; count <= 3000; ++count) {
      const double r = mg ? mg->steady_cycle(10.0) : s->steady_iteration(10.0);
      if (count == 1) r0 = r;
      if (r < 1e-12 * r0) break;
    }
    return s;
  };
  int n_sg = 0, n_mg = 0;
  const auto sg = run(false, n_sg);
  const auto mg = run(true, n_mg);
  ASSERT_LE(n_sg, 3000);
  ASSERT_LE(n_mg, 3000);
  const double d = max_change(sg->state(), mg->state());
  ForceReference ref;
  ref.area = slot_planform_area(g);
  const double cl_sg = integrate_forces(*sg, ref).cl, cl_mg = integrate_forces(*mg, ref).cl;
  std::printf("12 orders: single grid %d iterations, multigrid %d cycles; max |U_mg - U_sg| = %.3e; C_L %.10f vs %.10f\n", n_sg,
              n_mg, d, cl_sg, cl_mg);
  EXPECT_LT(d, 1e-9);
  EXPECT_NEAR(cl_mg, cl_sg, 1e-10);
}

// Convergence per work unit (a fine smoothing step = 1, a level's = its node fraction) on the
// coarse wing, M 0.5, alpha 1 deg, CFL 10, V(1,1) cycles on 3 levels (41x31x45, 21x16x24,
// 12x9x14: 2.33 work units a cycle). Measured (docs/fluid.md, "Multigrid"): after 200 work units
// single grid 4.35 orders, multigrid 5.54; requirement: multigrid at least 0.6 orders ahead
// (half the measured lead). Both are deterministic on one thread; the times are printed only.
TEST(Multigrid, ConvergesFasterPerWorkUnitThanSingleGridOnTheCoarseWing) {
  MultigridParameters mp;
  mp.levels = 3;
  mp.post_smoothing = 1;
  const std::vector<double> at{100.0, 200.0};
  const Convergence sg = converge(nullptr, at), mg = converge(&mp, at);
  std::printf("work units 100 / 200: single grid %.2f / %.2f orders (%.1f s CPU), multigrid %.2f / %.2f orders (%.1f s CPU)\n", sg.drop[0],
              sg.drop[1], sg.seconds, mg.drop[0], mg.drop[1], mg.seconds);
  EXPECT_GE(mg.drop[1], sg.drop[1] + 0.6);
  EXPECT_NEAR(sg.cl, 0.04141, 5e-5);  // docs/fluid.md, coarse C_L at M 0.5, alpha 1
}

}  // namespace
}  // namespace aero::fluid
