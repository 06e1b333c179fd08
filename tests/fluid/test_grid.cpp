// Grid generators and patch bookkeeping.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/metrics.hpp"

namespace aero::fluid {
namespace {

TEST(Stretching, FirstSpacingAndEnds) {
  const auto t = stretch_one_sided(20, 1e-3);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
  EXPECT_NEAR(t[1], 1e-3, 1e-9);
  for (std::size_t m = 1; m < t.size(); ++m) EXPECT_GT(t[m], t[m - 1]);
}

TEST(DeltaWingGrid, SurfaceNodesAreTheSharedWingSurfacePoints) {
  DeltaWingGridSpec spec;
  spec.n = {41, 31, 45};
  spec.surface.n_chord = 21;
  spec.surface.n_span = 17;
  const auto g = make_delta_wing_grid(spec);
  ASSERT_TRUE(g.slot.has_value());
  const auto pts = geometry::wing_surface_points(spec.planform, spec.surface);
  const double cr = spec.planform.root_chord_m;
  for (const auto& p : pts) {
    for (int k : {g.slot->k_lower, g.slot->k_lower + 1}) {
      const double* x = g.xyz.data() + 3 * g.index(g.slot->i0 + p.i_chord, g.slot->j0 + p.j_span, k);
      EXPECT_NEAR(x[0], p.x_m / cr, 1e-14);
      EXPECT_NEAR(x[1], p.y_m / cr, 1e-14);
    }
  }
  // Slot thickness and extents (fluid core issue: 2 chords up/downstream and normal, 2.8 semispans).
  const double zl = g.xyz[3 * g.index(0, 0, g.slot->k_lower) + 2], zu = g.xyz[3 * g.index(0, 0, g.slot->k_lower + 1) + 2];
  EXPECT_NEAR(zu - zl, 5e-5, 1e-15);
  EXPECT_NEAR(g.xyz[0], -2.0, 1e-12);
  EXPECT_NEAR(g.xyz[3 * g.index(g.n[0] - 1, 0, 0)], 3.0, 1e-12);
  const double b = spec.planform.semispan_m / cr;
  EXPECT_NEAR(g.xyz[3 * g.index(0, g.n[1] - 1, 0) + 1], b * 3.8, 1e-12);
  EXPECT_NEAR(g.xyz[3 * g.index(0, 0, 0) + 2], -2.0 - 2.5e-5, 1e-12);
}

TEST(DeltaWingGrid, RejectsTooFewNodesWithAMessage) {
  DeltaWingGridSpec spec;
  spec.n = {20, 31, 45};
  spec.surface.n_chord = 21;
  try {
    make_delta_wing_grid(spec);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("streamwise nodes"), std::string::npos) << e.what();
  }
}

TEST(Metrics, CartesianGridHasIdentityMetrics) {
  const auto g = make_periodic_box({8, 8, 8}, {2.0, 1.0, 4.0}, 0.0);
  Metrics m;
  MetricWorkspace ws;
  compute_metrics(g, {}, m, ws);
  const double h[3] = {2.0 / 8, 1.0 / 8, 4.0 / 8};
  const double vol = h[0] * h[1] * h[2];
  for (std::size_t p = 0; p < g.points(); ++p) {
    const NodeMetrics q = m.at(p);
    EXPECT_NEAR(q[kJinv], vol, 1e-14);
    EXPECT_NEAR(q[kXiX], vol / h[0], 1e-14);
    EXPECT_NEAR(q[kEtaY], vol / h[1], 1e-14);
    EXPECT_NEAR(q[kZetaZ], vol / h[2], 1e-14);
    EXPECT_NEAR(q[kXiY], 0.0, 1e-14);
  }
}

TEST(AirfoilGrid, RightHandedAndClosed) {
  AirfoilOGridSpec spec;
  spec.n_around = 64;
  spec.n_normal = 17;
  const auto g = make_naca0012_ogrid(spec);
  Metrics m;
  MetricWorkspace ws;
  EXPECT_NO_THROW(compute_metrics(g, {}, m, ws));  // throws on a non-positive Jacobian
}

}  // namespace
}  // namespace aero::fluid

#include "fluid_node/core/euler_solver.hpp"

namespace aero::fluid {
namespace {

TEST(Positivity, ViolationNamesTheNodeAndValues) {
  const auto g = make_periodic_box({6, 5, 4}, {1.0, 1.0, 1.0}, 0.0);
  EulerSolver s(g, SchemeParameters{}, FreeStream{0.5, 0.0});
  EXPECT_NO_THROW(s.check_positivity());
  double* u = s.state().data() + kNumCons * g.index(3, 2, 1);
  u[kEnergy] = 0.1 * 0.5 * (u[kMomX] * u[kMomX]) / u[kRho];  // kinetic energy exceeds total: p < 0
  try {
    s.check_positivity();
    FAIL() << "expected PositivityError";
  } catch (const PositivityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("pressure"), std::string::npos) << m;
    EXPECT_NE(m.find("(3,2,1)"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace aero::fluid
