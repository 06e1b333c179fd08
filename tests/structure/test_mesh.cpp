// The matched wing mesh reproduces the shared wing-surface points; quality measures.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "structure_node/core/mesh_quality.hpp"
#include "structure_node/core/shell_mesh.hpp"

using namespace aero::structure;
namespace geo = aero::geometry;

TEST(MatchedWingMesh, NodesAreTheSharedSurfacePoints) {
  geo::CroppedDeltaPlanform pf;
  geo::SurfaceDistribution d{21, 17, 0.5, 0.5};
  const ShellMesh m = matched_wing_mesh(pf, d);
  const auto pts = geo::wing_surface_points(pf, d);
  ASSERT_EQ(m.n_nodes(), static_cast<int>(pts.size()));
  EXPECT_EQ(m.n_elements(), 20 * 16);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_EQ(static_cast<int>(k), pts[k].j_span * d.n_chord + pts[k].i_chord);
    EXPECT_EQ(m.nodes_m[k].x(), pts[k].x_m);
    EXPECT_EQ(m.nodes_m[k].y(), pts[k].y_m);
  }
  ASSERT_EQ(static_cast<int>(m.clamped_nodes.size()), d.n_chord);
  for (int v : m.clamped_nodes) EXPECT_EQ(m.nodes_m[v].y(), 0.0);
  // Tip trailing edge node: (x_TE(b), b).
  const int tip = tip_trailing_edge_node(m, pf);
  EXPECT_EQ(tip, (d.n_span - 1) * d.n_chord + d.n_chord - 1);
  // Every element counter-clockwise seen from +z (normal +z).
  for (int e = 0; e < m.n_elements(); ++e) {
    const auto X = m.element_nodes(e);
    const Eigen::Vector3d n = (X.row(2) - X.row(0)).cross(X.row(3) - X.row(1));
    EXPECT_GT(n.z(), 0.0) << "element " << e;
  }
}

TEST(MeshQuality, SquareIsPerfectAndDistortionIsMeasured) {
  Eigen::Matrix<double, 4, 3> X;
  X << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  ElementQuality q = element_quality(X);
  EXPECT_DOUBLE_EQ(q.aspect_ratio, 1.0);
  EXPECT_NEAR(q.skew_deg, 0.0, 1e-12);
  EXPECT_NEAR(q.warping, 0.0, 1e-15);
  EXPECT_NEAR(q.jacobian_ratio, 1.0, 1e-14);
  // 2 x 1 rectangle sheared by 45 deg: midlines at 45 deg -> skew 45 deg; edges 2 and sqrt(2).
  X << 0, 0, 0, 2, 0, 0, 3, 1, 0, 1, 1, 0;
  q = element_quality(X);
  EXPECT_NEAR(q.aspect_ratio, 2.0 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(q.skew_deg, 45.0, 1e-9);
  // Unit square with node 2 lifted by h: offsets +-h/4 from the mean plane.
  X << 0, 0, 0, 1, 0, 0, 1, 1, 0.04, 0, 1, 0;
  q = element_quality(X);
  EXPECT_NEAR(q.warping, 0.01, 2e-4);
}
