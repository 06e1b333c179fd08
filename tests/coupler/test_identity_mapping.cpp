// Coincident-point detection (coupler_node/core/mapping/identity_mapping.hpp): the paper's
// matched meshes (section 3: structural nodes on the fluid surface points) map by identity.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "coupler_node/core/mapping/identity_mapping.hpp"
#include "coupler_node/core/mapping/interface_mapping.hpp"
#include "common/geometry/wing_planform.hpp"

using namespace aero::coupler;

namespace {

PointMatrix wing(int nc, int ns, double chord_clustering = 0.5) {
  const auto pts = aero::geometry::wing_surface_points(
      aero::geometry::CroppedDeltaPlanform{}, aero::geometry::SurfaceDistribution{nc, ns, chord_clustering, 0.5});
  PointMatrix p(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    p.row(static_cast<Eigen::Index>(i)) << pts[i].x_m, pts[i].y_m, 0.0;
  }
  return p;
}

}  // namespace

TEST(IdentityMapping, FindsThePermutationAndTheMaxDistance) {
  const PointMatrix s = wing(21, 17);
  std::vector<int> perm(static_cast<std::size_t>(s.rows()));
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(42));
  PointMatrix t(s.rows(), 3);
  for (Eigen::Index i = 0; i < s.rows(); ++i) t.row(i) = s.row(perm[static_cast<std::size_t>(i)]);
  t(5, 2) += 3e-9;  // within the 1e-8 m tolerance: still coincident, and reported
  const CoincidenceReport r = match_coincident_points(s, t, 1e-8);
  ASSERT_TRUE(r.coincident) << r.summary();
  EXPECT_FALSE(r.in_order);
  EXPECT_EQ(r.source_of_target, perm);
  EXPECT_NEAR(r.max_distance_m, 3e-9, 1e-15);
  EXPECT_NE(r.summary().find("renumbered by a permutation"), std::string::npos) << r.summary();

  const CoincidenceReport same = match_coincident_points(s, s, 1e-8);
  EXPECT_TRUE(same.coincident && same.in_order);
  EXPECT_EQ(same.max_distance_m, 0.0);
}

TEST(IdentityMapping, DifferentMeshesAreNotCoincident) {
  const PointMatrix s = wing(21, 17);
  PointMatrix t = s;
  t(7, 0) += 1e-6;  // one point moved beyond the tolerance
  const CoincidenceReport r = match_coincident_points(s, t, 1e-8);
  EXPECT_FALSE(r.coincident);
  EXPECT_EQ(r.unmatched_targets, 1);
  // A subset of the points: every target matches but the counts differ.
  const PointMatrix sub = s.topRows(100);
  const CoincidenceReport r2 = match_coincident_points(s, sub, 1e-8);
  EXPECT_FALSE(r2.coincident);
  EXPECT_EQ(r2.unmatched_targets, 0);
  EXPECT_NE(r2.summary().find(std::to_string(s.rows()) + " source, 100 target"), std::string::npos)
      << r2.summary();
  // Two target points nearest to the same source point.
  PointMatrix t3 = s;
  t3.row(3) = s.row(4);
  EXPECT_EQ(match_coincident_points(s, t3, 1e-8).shared_sources, 1);
}

TEST(IdentityMapping, InterfaceMappingUsesItAndMapsExactly) {
  const PointMatrix s = wing(13, 11);
  PointMatrix t = s.colwise().reverse();  // reversed numbering
  const InterfaceMapping m(s, t);
  ASSERT_TRUE(m.is_identity()) << m.description();
  Eigen::MatrixXd f = Eigen::MatrixXd::Random(s.rows(), 6);
  const Eigen::MatrixXd g = m.map_consistent(f);
  EXPECT_EQ(g, Eigen::MatrixXd(f.colwise().reverse()));
  EXPECT_EQ(m.map_conservative(g), f);  // the transpose of a permutation is its inverse

  MappingOptions require;
  require.method = MappingMethod::kIdentity;
  PointMatrix moved = s;
  moved(0, 1) += 1e-3;
  try {
    InterfaceMapping bad(s, moved, require);
    FAIL() << "non-coincident meshes accepted for the identity mapping";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not coincident"), std::string::npos) << e.what();
  }
}
