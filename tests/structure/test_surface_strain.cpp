// Strain of a deformed shell for the result files (structure_node/core/surface_strain.hpp) on
// deformations with a closed-form strain.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "structure_node/core/shell_mesh.hpp"
#include "structure_node/core/surface_strain.hpp"

using namespace aero::structure;

namespace {
/// q of the displacement field u(x) and rotation field theta(x) at the nodes.
template <class U, class T>
Eigen::VectorXd field(const ShellMesh& m, U u, T theta) {
  Eigen::VectorXd q(6 * m.n_nodes());
  for (int v = 0; v < m.n_nodes(); ++v) {
    q.segment<3>(6 * v) = u(m.nodes_m[static_cast<std::size_t>(v)]);
    q.segment<3>(6 * v + 3) = theta(m.nodes_m[static_cast<std::size_t>(v)]);
  }
  return q;
}
const auto kNoRotation = [](const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
}  // namespace

TEST(SurfaceStrain, UniformStretchGivesTheGreenLagrangeStrain) {
  // u = (eps x, 0, 0): E_xx = eps + eps^2 / 2 exactly (F = diag(1 + eps, 1)), nothing else.
  const ShellMesh m = rectangle_mesh(0.4, 0.2, 5, 3);
  const double eps = 1e-3;
  const auto s = element_strains(m, field(
                                        m, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(eps * x.x(), 0, 0); }, kNoRotation),
                                 1e-3);
  for (const auto& e : s) {
    EXPECT_NEAR(e.membrane(0), eps + 0.5 * eps * eps, 1e-15);
    EXPECT_NEAR(e.membrane(1), 0.0, 1e-15);
    EXPECT_NEAR(e.membrane(2), 0.0, 1e-15);
    EXPECT_NEAR(e.surface_equivalent, 2.0 / std::sqrt(3.0) * (eps + 0.5 * eps * eps), 1e-15);
  }
}

TEST(SurfaceStrain, RigidMotionIsStrainFree) {
  // A rotation of 30 degrees about (1, 2, 3) and a translation: the Green-Lagrange strain is zero
  // to round-off; a uniform rotation field has no gradient, so no curvature. Round-off bound: each
  // p = R^T (x + u - centre) carries about 3 eps |x + u| (|x + u| <= 0.45 + 0.23 m), and F sums
  // four of them times |grad N| <= 1 / (2 h) (h = 0.067 m), so |dF| <= 4 * 3 eps * 0.68 / 0.13,
  // about 63 eps = 1.4e-14, and E = (F^T F - I) / 2 is zero within about that: 2e-14. Measured:
  // under 1e-15 in the -O3 build, 1.05e-15 at -O1 (the sanitizer build); the old bound of 1e-15
  // (4.5 eps) was tighter than the round-off and hung on how the compiler orders the sums.
  const ShellMesh m = rectangle_mesh(0.4, 0.2, 5, 3);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(std::acos(-1.0) / 6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d c(0.1, -0.2, 0.05), rv = Eigen::AngleAxisd(Q).angle() * Eigen::AngleAxisd(Q).axis();
  const auto s = element_strains(
      m, field(
             m, [&](const Eigen::Vector3d& x) { return (Q * x + c - x).eval(); }, [&](const Eigen::Vector3d&) { return rv; }),
      1e-3);
  for (const auto& e : s) {
    EXPECT_LT(e.membrane.norm(), 2e-14);
    EXPECT_LT(e.curvature.norm(), 1e-13);
  }
}

TEST(SurfaceStrain, CylindricalBendingGivesTheSurfaceStrainOfThePlate) {
  // w = kappa x^2 / 2 with the Kirchhoff slope theta_y = -w_,x = -kappa x: curvature (kappa, 0,
  // 0) exactly (theta is linear). The membrane strain is the von Karman term w_,x^2 / 2, and the
  // bilinear interpolation's slope at the centre is kappa x_c exactly, so E_xx = (kappa x_c)^2 / 2.
  // Surface strain E -+ (t/2) kappa (Reddy Eq. 3.3.9), the larger equivalent strain of the two.
  const ShellMesh m = rectangle_mesh(0.4, 0.2, 9, 5);
  const double kappa = 0.05, t = 8.89e-4;
  const auto s = element_strains(
      m,
      field(
          m, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(0, 0, 0.5 * kappa * x.x() * x.x()); },
          [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(0, -kappa * x.x(), 0); }),
      t);
  for (int e = 0; e < m.n_elements(); ++e) {
    const auto& quad = m.quads[static_cast<std::size_t>(e)];
    double xc = 0.0;
    for (int a : quad) xc += 0.25 * m.nodes_m[static_cast<std::size_t>(a)].x();
    const auto& r = s[static_cast<std::size_t>(e)];
    EXPECT_NEAR(r.curvature(0), kappa, 1e-12);
    EXPECT_NEAR(r.curvature(1), 0.0, 1e-12);
    EXPECT_NEAR(r.curvature(2), 0.0, 1e-12);
    const double exx = 0.5 * kappa * kappa * xc * xc;
    EXPECT_NEAR(r.membrane(0), exx, 1e-15);
    EXPECT_NEAR(r.membrane(1), 0.0, 1e-15);
    const double surface = std::max(std::abs(exx - 0.5 * t * kappa), exx + 0.5 * t * kappa);
    EXPECT_NEAR(r.surface_equivalent, 2.0 / std::sqrt(3.0) * surface, 1e-14);
  }
  EXPECT_THROW((void)element_strains(m, Eigen::VectorXd::Zero(5), t), std::invalid_argument);
}
