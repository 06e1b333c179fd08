// InterfaceMapping with the thin-plate spline (coupler_node/core/mapping/interface_mapping.hpp)
// on the wing: linear fields exact in 6 components, conservation of force and moment by the
// conservative (transposed) mapping, a tilted plane, degenerate meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "coupler_node/core/mapping/interface_mapping.hpp"
#include "tests/coupler/mapping_test_points.hpp"

using namespace aero::coupler;
using aero::coupler::test::wing;

namespace {

/// 6 components linear in (x, y): a rigid rotation plus a linear twist and bending.
Eigen::MatrixXd linear6(const PointMatrix& p) {
  Eigen::MatrixXd f(p.rows(), 6);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double x = p(i, 0), y = p(i, 1);
    f.row(i) << 1e-3 - 2e-3 * y, 2e-3 * x, 0.01 + 0.05 * x - 0.2 * y, 0.02 * x, -0.3, 0.1 * y;
  }
  return f;
}

}  // namespace

TEST(InterfaceMapping, LinearDisplacementsAreExactOnTheWingInSixComponents) {
  const PointMatrix structure = wing(15, 13, 0.3), fluid = wing(31, 25, 0.5);
  for (auto app : {TpsApplication::kPrecomputedMatrix, TpsApplication::kOnTheFly}) {
    MappingOptions o;
    o.application = app;
    const InterfaceMapping s2f(structure, fluid, o);
    ASSERT_FALSE(s2f.is_identity()) << s2f.description();
    const Eigen::MatrixXd d = s2f.map_consistent(linear6(structure));
    EXPECT_LT((d - linear6(fluid)).cwiseAbs().maxCoeff(), 1e-10) << s2f.description();
  }
}

TEST(InterfaceMapping, ConservativeMappingConservesForceAndMoment) {
  // F_s = H^T F_f; H reproduces 1, x and y (linear reproduction), hence
  //   sum_s F_s = (H 1)^T F_f = sum_f F_f,   sum_s x_s F_s = (H x_s)^T F_f = sum_f x_f F_f.
  const PointMatrix structure = wing(12, 10, 0.3), fluid = wing(29, 23, 0.5);
  for (auto app : {TpsApplication::kPrecomputedMatrix, TpsApplication::kOnTheFly}) {
    MappingOptions o;
    o.application = app;
    const InterfaceMapping s2f(structure, fluid, o);
    Eigen::MatrixXd ff(fluid.rows(), 3);  // a pressure-like load: F_z = p(x, y) dA [N]
    for (Eigen::Index i = 0; i < fluid.rows(); ++i) {
      ff.row(i) << 0.0, 0.0, 3.0 + std::sin(10.0 * fluid(i, 0)) * std::cos(7.0 * fluid(i, 1));
    }
    test::expect_force_and_moment_conserved(structure, fluid, ff, s2f.map_conservative(ff));
  }
}

TEST(InterfaceMapping, TiltedPlaneUsesTheFittedInPlaneCoordinates) {
  // The same meshes rotated out of z = 0 by 30 deg about x: a field linear in the 3-D
  // coordinates is linear in the plane's (xi, eta) and must still be exact.
  const double a = 30.0 * 3.14159265358979 / 180.0;
  Eigen::Matrix3d rot;
  rot << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  const PointMatrix s = (wing(11, 9, 0.3) * rot.transpose()).eval();
  const PointMatrix t = (wing(23, 19, 0.5) * rot.transpose()).eval();
  const InterfaceMapping m(s, t);
  auto field = [](const PointMatrix& p) {
    return Eigen::MatrixXd(((p.col(0) * 2.0 - p.col(1) + p.col(2) * 3.0).array() + 0.5).matrix());
  };
  EXPECT_LT((m.map_consistent(field(s)) - field(t)).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(InterfaceMapping, DegenerateMeshesAreRefused) {
  PointMatrix line(4, 3);
  for (int i = 0; i < 4; ++i) line.row(i) << 0.1 * i, 0.0, 0.0;
  const PointMatrix target = wing(5, 5, 0.5);
  auto message = [&](const PointMatrix& s) -> std::string {
    try {
      InterfaceMapping m(s, target);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  EXPECT_NE(message(line).find("collinear"), std::string::npos) << message(line);
  EXPECT_NE(message(line.topRows(2)).find("at least 3 non-collinear"), std::string::npos);
  PointMatrix nan = wing(5, 5, 0.3);
  nan(7, 2) = std::nan("");
  EXPECT_NE(message(nan).find("point 7 has a non-finite coordinate"), std::string::npos)
      << message(nan);
  PointMatrix dup = wing(5, 5, 0.3);
  dup.row(9) = dup.row(2);
  EXPECT_NE(message(dup).find("points 2 and 9 coincide"), std::string::npos) << message(dup);
  EXPECT_NE(message(PointMatrix(0, 3)).find("no points"), std::string::npos);
}
