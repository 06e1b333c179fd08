// Temporal order of accuracy of Eq. 3 with subiterations on a deforming grid (fluid part 2
// issue): a small delta wing plunging as h(t) = h0 (1 - cos(omega t))^2 / 4 (zero velocity and
// acceleration at t = 0, so no acoustic ringing of the small domain is excited; with an
// abrupt start the ringing at omega ~ 30 made the differences erratic) from the uniform stream at
// alpha = 0 (an exact steady solution of the aligned wing). The lift coefficient at T = 1 c_r/U
// from three step sizes dt, dt/2, dt/4 gives the observed order
//   p = log2(|C_L(dt) - C_L(dt/2)| / |C_L(dt/2) - C_L(dt/4)|),
// required >= 1.8 for phi = 1/2 and about 1 for phi = 0. Subiterations run until the residual
// of Eq. 3 is below 1e-8 with dtau = dt / 4 (so the factorisation error is gone).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/forced_motion.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid {
namespace {

constexpr double kRootChordM = 0.381;
constexpr double kTolerance = 1e-8;  // RMS density residual of Eq. 3 ending the subiterations
constexpr double kDtauRatio = 0.25;  // dtau / dt: converges about an order per 10 subiterations here

double lift_at_end(double phi, int steps, double t_end) {
  DeltaWingGridSpec sp;
  sp.n = {27, 19, 21};
  sp.surface.n_chord = 11;
  sp.surface.n_span = 9;
  sp.wall_spacing = 0.03;  // mild clustering: keeps the test cheap (fast subiteration convergence)
  sp.upstream = sp.downstream = sp.normal = 1.5;
  geometry::CroppedDeltaPlanform pl;
  pl.root_chord_m = kRootChordM;
  sp.planform = pl;
  const auto g = make_delta_wing_grid(sp);
  SchemeParameters par;
  par.phi = phi;
  EulerSolver solver(g, par, FreeStream{0.5, 0.0});
  solver.apply_boundary_conditions();
  solver.set_time_levels_from_state();
  const double dt = t_end / steps;
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, *g.slot, kRootChordM), dt);
  ForcedMotion fm;
  fm.kind = ForcedKind::plunge;
  fm.history = TimeHistory::smooth_start;
  fm.amplitude = 0.02 * kRootChordM;
  fm.omega = 2.0;  // reduced frequency k = 1 on the root chord
  const auto pts = geometry::wing_surface_points(sp.planform, sp.surface);
  std::vector<double> d;
  ForceReference ref;
  ref.area = slot_planform_area(g);
  for (int n = 0; n < steps; ++n) {
    flow.begin_step();
    fm.displacement((n + 1) * dt, pts, kRootChordM, d);
    flow.move_grid(d);
    for (int p = 0; p < 120; ++p) {
      const double r = flow.subiteration(dt * kDtauRatio);
      if (p > 0 && r <= kTolerance) break;
      if (p == 119) ADD_FAILURE() << "subiterations did not converge: residual " << r << " in step " << n;
    }
    flow.commit();
  }
  return integrate_forces(flow.solver(), ref).cl;
}

constexpr double kT = 1.0;  // end time [c_r / U_inf]

TEST(TemporalOrder, SecondOrderWithPhiHalfFirstOrderWithPhiZero) {
  const int n0 = 16;
  const double c1 = lift_at_end(0.5, n0, kT), c2 = lift_at_end(0.5, 2 * n0, kT), c3 = lift_at_end(0.5, 4 * n0, kT);
  const double p2 = std::log2(std::abs(c1 - c2) / std::abs(c2 - c3));
  std::printf("phi = 0.5: C_L(T) = %.10f %.10f %.10f (dt = %g, %g, %g): order %.3f\n", c1, c2, c3, kT / n0,
              0.5 * kT / n0, 0.25 * kT / n0, p2);
  EXPECT_GE(p2, 1.8);
  // phi = 0: errors against the Richardson extrapolation of the phi = 1/2 sequence (first-order
  // differences alone mix the dt and dt^2 terms on these step sizes).
  const double ref = c3 + (c3 - c2) / (std::pow(2.0, p2) - 1.0);
  const double e1 = std::abs(lift_at_end(0.0, 2 * n0, kT) - ref), e2 = std::abs(lift_at_end(0.0, 4 * n0, kT) - ref);
  const double p1 = std::log2(e1 / e2);
  std::printf("phi = 0: errors %.3e %.3e against C_L = %.10f: order %.3f\n", e1, e2, ref, p1);
  EXPECT_GT(p1, 0.8);
  EXPECT_LT(p1, 1.3);
}

}  // namespace
}  // namespace aero::fluid
