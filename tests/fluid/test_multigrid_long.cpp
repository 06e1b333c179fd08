// FAS multigrid on the coarse delta wing of configs/ (label long): the brief's steady case,
// M 0.5, alpha 1 deg, CFL 10 (docs/fluid.md, "Cropped delta wing, steady": C_L 0.04141, 8
// orders in 650 iterations), single grid against V(1,1) cycles on 3 levels to a 12-order drop.
//   ctest -L long -R MultigridLong
#include <gtest/gtest.h>

#include <ctime>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/multigrid.hpp"
#include "tests/fluid/delta_case.hpp"

namespace aero::fluid {
namespace {

struct SteadyRun {
  std::unique_ptr<EulerSolver> solver;
  double work = 0.0, seconds = 0.0, work_8 = 0.0;
  int count = 0;
};

SteadyRun converge(const StructuredGrid& g, const MultigridParameters* mp, double orders, int limit) {
  SteadyRun r;
  r.solver = std::make_unique<EulerSolver>(g, SchemeParameters{}, FreeStream{0.5, std::numbers::pi / 180.0});
  r.solver->apply_boundary_conditions();
  std::unique_ptr<FasMultigrid> mg;
  if (mp) mg = std::make_unique<FasMultigrid>(*r.solver, *mp);
  const double wu = mg ? mg->work_units_per_cycle() : 1.0;
  const std::clock_t t0 = std::clock();  // process CPU time: the machine is shared
  double r0 = 0.0;
  for (r.count = 1; r.count <= limit; ++r.count) {
    const double res = mg ? mg->steady_cycle(10.0) : r.solver->steady_iteration(10.0);
    if (r.count == 1) r0 = res;
    r.work += wu;
    if (r.work_8 == 0.0 && res < 1e-8 * r0) r.work_8 = r.work;
    if (res < std::pow(10.0, -orders) * r0) break;
  }
  r.seconds = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  return r;
}

// Reference: the single-grid solution of the same grid. Requirements: the same fixed point (max
// |U_mg - U_sg| < 1e-9 at a 12-order drop, as Multigrid.SteadySolutionEqualsTheSingleGridOne on
// the small wing) and fewer work units to 8 and to 12 orders than single grid (measured in
// docs/fluid.md, "Multigrid"; asserted: at most 0.8 times single grid's work to 12 orders).
TEST(MultigridLong, CoarseWingSameSolutionInFewerWorkUnits) {
  const StructuredGrid g = make_delta_wing_grid(testing::coarse_delta_spec());
  MultigridParameters mp;
  mp.levels = 3;
  mp.post_smoothing = 1;
  const SteadyRun sg = converge(g, nullptr, 12.0, 4000), mg = converge(g, &mp, 12.0, 4000);
  ASSERT_LE(sg.count, 4000);
  ASSERT_LE(mg.count, 4000);
  double d = 0.0;
  for (std::size_t q = 0; q < sg.solver->state().size(); ++q) d = std::max(d, std::abs(sg.solver->state()[q] - mg.solver->state()[q]));
  ForceReference ref;
  ref.area = slot_planform_area(g);
  const double cl_sg = integrate_forces(*sg.solver, ref).cl, cl_mg = integrate_forces(*mg.solver, ref).cl;
  std::printf("coarse wing M 0.5 alpha 1, 12 orders: single grid %d iterations (8 orders at %.0f) %.1f s CPU; multigrid %d cycles, "
              "%.1f work units (8 orders at %.1f) %.1f s CPU; max |dU| %.3e; C_L %.8f / %.8f\n",
              sg.count, sg.work_8, sg.seconds, mg.count, mg.work, mg.work_8, mg.seconds, d, cl_sg, cl_mg);
  EXPECT_LT(d, 1e-9);
  EXPECT_NEAR(cl_mg, cl_sg, 1e-10);
  EXPECT_LT(mg.work, 0.8 * sg.work);
}

}  // namespace
}  // namespace aero::fluid
