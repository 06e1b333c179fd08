// Free-stream preservation: with metrics in the symmetric conservative form of Thomas & Lombard
// (AIAA J. 17(10), 1979) and the same central operators for the fluxes, a uniform stream is an
// exact discrete solution. Requirement (fluid core issue): the largest change of any conserved
// variable after 100 steps stays below 1e-12.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid {
namespace {

double max_change_after_steps(EulerSolver& s, int steps, double dt, int subits) {
  const std::vector<double> u0 = s.state();
  for (int n = 0; n < steps; ++n) {
    s.begin_step();
    for (int p = 0; p < subits; ++p) s.subiteration(dt, dt);
    s.commit();
  }
  double m = 0.0;
  for (std::size_t q = 0; q < u0.size(); ++q) m = std::max(m, std::abs(s.state()[q] - u0[q]));
  return m;
}

TEST(FreeStream, PreservedOnStronglyPerturbedPeriodicGrid) {
  const auto g = make_periodic_box({16, 14, 12}, {1.0, 1.0, 1.0}, 0.06);
  // Strongly curvilinear: the cell volumes vary by more than a factor 2.
  FreeStream fs{0.8, 0.3};
  EulerSolver s(g, SchemeParameters{}, fs);
  double jmin = 1e300, jmax = 0;
  for (std::size_t p = 0; p < g.points(); ++p) {
    jmin = std::min(jmin, s.metrics().at(p)[kJinv]);
    jmax = std::max(jmax, s.metrics().at(p)[kJinv]);
  }
  EXPECT_GT(jmax / jmin, 2.0) << "the perturbed grid is not strongly curvilinear";
  const double change = max_change_after_steps(s, 100, 0.05, 1);
  EXPECT_LT(change, 1e-12) << "uniform stream not preserved on the perturbed periodic grid";
}

TEST(FreeStream, PreservedOnDeltaWingGridWithoutWing) {
  DeltaWingGridSpec spec;
  spec.n = {41, 31, 45};
  spec.surface.n_chord = 21;
  spec.surface.n_span = 17;
  spec.with_wing = false;
  const auto g = make_delta_wing_grid(spec);
  FreeStream fs{0.87, 2.0 * M_PI / 180.0};
  EulerSolver s(g, SchemeParameters{}, fs);
  const double change = max_change_after_steps(s, 100, 0.02, 1);
  EXPECT_LT(change, 1e-12) << "uniform stream not preserved on the delta wing H-H grid";
  // Also with local time stepping (steady mode).
  const std::vector<double> u0 = s.state();
  for (int it = 0; it < 100; ++it) s.steady_iteration(5.0);
  double m = 0.0;
  for (std::size_t q = 0; q < u0.size(); ++q) m = std::max(m, std::abs(s.state()[q] - u0[q]));
  EXPECT_LT(m, 1e-12) << "steady iterations drift from the uniform stream";
}

}  // namespace
}  // namespace aero::fluid

namespace aero::fluid {
namespace {

TEST(FreeStream, AlignedWingSlotAtZeroIncidenceStaysUniform) {
  // At alpha = 0 the zero-thickness wing is aligned with the stream: the uniform flow satisfies
  // the slot wall conditions exactly, and the one-sided differencing on the slot faces keeps it.
  DeltaWingGridSpec spec;
  spec.n = {41, 31, 45};
  spec.surface.n_chord = 21;
  spec.surface.n_span = 17;
  spec.wall_spacing = 2e-3;
  EulerSolver s(make_delta_wing_grid(spec), SchemeParameters{}, FreeStream{0.87, 0.0});
  s.apply_boundary_conditions();
  const std::vector<double> u0 = s.state();
  for (int it = 0; it < 50; ++it) s.steady_iteration(10.0);
  double m = 0.0;
  for (std::size_t q = 0; q < u0.size(); ++q) m = std::max(m, std::abs(s.state()[q] - u0[q]));
  EXPECT_LT(m, 1e-12) << "the aligned wing disturbs the uniform stream";
}

}  // namespace
}  // namespace aero::fluid
