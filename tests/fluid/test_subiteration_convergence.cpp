// Within-step convergence of the Newton-like subiterations (paper Eq. 3) at the coupled time step
// on the coarse delta wing, with dtau = dt: the paper's uniform subiteration step against the
// dual-time bound of pseudo_time_step() (Jameson, AIAA 91-1596). docs/fluid.md, "Subiterations at
// the coupled time step", gives the von Neumann analysis behind it: at this step the directional
// Courant numbers reach about 100 (xi), 17 (eta) and 350 (zeta), the factorization error of the
// three-factor scheme is not removed by the subiterations and the amplification factor of the
// paper's scheme exceeds 1 (1.027 for r = dtau/dt = 1 at the worst node; test_von_neumann.cpp);
// the bound brings it below 1 (0.94-0.99 for CFL_tau 5-20).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "tests/fluid/bending_motion.hpp"
#include "tests/fluid/delta_case.hpp"
#include "fluid_node/core/deforming_flow.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;
constexpr double kPi = std::numbers::pi;

using testing::bending;
using testing::coarse_delta_spec;
using testing::wing_plane;

struct StepConvergence {
  std::vector<double> update_rms;  ///< per subiteration of the measured step
  bool positive = true;            ///< no negative density or pressure during the run
};

/// The coupled default case's step on the coarse wing: M 0.87, alpha 0 (the uniform stream is the
/// exact steady flow), dt = 0.4 ms = 0.30 c_r/U_inf, bending at 19.1 Hz (131 steps a period) with
/// a 4 mm tip amplitude; `warm_steps` steps of `warm_subits` subiterations, then one step of
/// `subits` subiterations whose update norms are returned. dtau = dt.
StepConvergence run(double pseudo_cfl, bool extrapolate, int warm_steps, int warm_subits, int subits) {
  const auto sp = coarse_delta_spec();
  const auto g = make_delta_wing_grid(sp);
  const WingPlane w = wing_plane(sp);
  SchemeParameters par;
  par.pseudo_cfl = pseudo_cfl;
  par.extrapolate_first_iterate = extrapolate;
  EulerSolver solver(g, par, FreeStream{0.87, 0.0});
  solver.apply_boundary_conditions();
  const double dt = 0.30, steps_per_period = 131.0, omega = 2.0 * kPi / (steps_per_period * dt);
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, w, kRootChordM), dt);
  StepConvergence out;
  for (int n = 1; n <= warm_steps + 1; ++n) {
    flow.begin_step();
    flow.move_grid(bending(g, w, 0.004 * std::sin(omega * n * dt)));
    const int p_max = n <= warm_steps ? warm_subits : subits;
    for (int p = 0; p < p_max; ++p) {
      try {
        flow.subiteration(dt);
      } catch (const PositivityError&) {
        out.positive = false;
        return out;
      }
      if (n > warm_steps) out.update_rms.push_back(flow.solver().last_update_norm().rms);
    }
    flow.commit();
  }
  return out;
}

double orders(const std::vector<double>& rms) { return std::log10(rms.front() / rms.back()); }

TEST(SubiterationConvergence, DualTimeBoundConvergesAtDtsEqualDtOnTheCoarseWing) {
  // Measured (this test, Release, 1 thread): CFL_tau = 20, step 21 after 20 steps of 10
  // subiterations: the update RMS falls 1.60 orders in 20 subiterations (1.4e-5 -> 3.5e-7; 1.58
  // at step 41). The paper's step (pseudo_cfl = 0) gives 0.32 orders at step 41 and fails it.
  // Asserted: at least one order in 20, and no subiteration that doubles the update.
  const StepConvergence bound = run(20.0, false, 20, 10, 20);
  ASSERT_TRUE(bound.positive) << "negative density or pressure with the dual-time bound";
  ASSERT_EQ(bound.update_rms.size(), 20u);
  const double drop = orders(bound.update_rms);
  std::printf("CFL_tau 20, dtau = dt: update RMS %.3e -> %.3e, %.2f orders in 20 subiterations\n",
              bound.update_rms.front(), bound.update_rms.back(), drop);
  EXPECT_GE(drop, 1.0) << "the dual-time subiterations do not converge at dtau = dt";
  for (std::size_t p = 1; p < bound.update_rms.size(); ++p)
    EXPECT_LT(bound.update_rms[p], 2.0 * bound.update_rms[p - 1]) << "subiteration " << p + 1;
}

}  // namespace
}  // namespace aero::fluid
