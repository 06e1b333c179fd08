// The shared wing-surface point distribution (fluid surface points = matched structural nodes).
#include <gtest/gtest.h>

#include <cmath>

#include "common/geometry/wing_planform.hpp"

using namespace aero::geometry;

TEST(Planform, TipChordMatchesTheCaseFile) {
  // docs/references.md (working values): tip chord 15 - 9 (tan 47.8 + tan 8.7) = 3.70 in.
  CroppedDeltaPlanform p;
  EXPECT_NEAR(p.tip_chord_m() / 0.0254, 3.70, 0.005);
}

TEST(Planform, InvalidPlanformIsRefusedWithTheTipChord) {
  CroppedDeltaPlanform p;
  p.semispan_m = 1.0;  // the leading and trailing edges cross before the tip
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tip chord"), std::string::npos) << e.what();
  }
}

TEST(SurfaceDistribution, PointsLieOnTheEdgesAndAreMonotone) {
  CroppedDeltaPlanform p;
  SurfaceDistribution d{21, 17, 0.5, 0.5};
  const auto pts = wing_surface_points(p, d);
  ASSERT_EQ(pts.size(), 21u * 17u);
  for (int j = 0; j < d.n_span; ++j) {
    const auto& le = pts[static_cast<std::size_t>(j * d.n_chord)];
    const auto& te = pts[static_cast<std::size_t>(j * d.n_chord + d.n_chord - 1)];
    EXPECT_NEAR(le.x_m, p.x_le(le.y_m), 1e-15);
    EXPECT_NEAR(te.x_m, p.x_te(te.y_m), 1e-15);
    for (int i = 1; i < d.n_chord; ++i)
      EXPECT_GT(pts[static_cast<std::size_t>(j * d.n_chord + i)].x_m, pts[static_cast<std::size_t>(j * d.n_chord + i - 1)].x_m);
  }
  EXPECT_DOUBLE_EQ(pts.front().y_m, 0.0);
  EXPECT_DOUBLE_EQ(pts.back().y_m, p.semispan_m);
}

TEST(SurfaceDistribution, ClusteringRefinesTheEdges) {
  SurfaceDistribution uniform{41, 5, 0.0, 0.0}, clustered{41, 5, 1.0, 1.0};
  const auto su = uniform.chord_fractions(), sc = clustered.chord_fractions();
  EXPECT_NEAR(su[1], 1.0 / 40, 1e-15);
  // Full cosine clustering: s_1 = (1 - cos(pi/40))/2.
  EXPECT_NEAR(sc[1], 0.5 * (1.0 - std::cos(M_PI / 40)), 1e-15);
  EXPECT_LT(sc[1], su[1]);
  EXPECT_LT(1.0 - sc[39], 1.0 - su[39]);
  const auto ec = clustered.span_fractions();
  EXPECT_LT(ec[4] - ec[3], ec[1] - ec[0]);  // finer toward the tip
}

TEST(SurfaceDistribution, BadCountsAreRefused) {
  SurfaceDistribution d{1, 5, 0.5, 0.5};
  EXPECT_THROW(d.validate(), std::invalid_argument);
  d = {5, 5, 1.5, 0.5};
  EXPECT_THROW(d.validate(), std::invalid_argument);
}
