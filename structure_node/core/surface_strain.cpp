#include "structure_node/core/surface_strain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace aero::structure {

double equivalent_strain(const Eigen::Vector3d& e) {
  return 2.0 / std::sqrt(3.0) * std::sqrt(e(0) * e(0) + e(1) * e(1) + e(0) * e(1) + 0.25 * e(2) * e(2));
}

std::vector<ElementStrain> element_strains(const ShellMesh& mesh, const Eigen::VectorXd& q, double t) {
  if (q.size() != 6 * mesh.n_nodes())
    throw std::invalid_argument("element strains: " + std::to_string(q.size()) + " DOF values for " +
                                std::to_string(mesh.n_nodes()) + " nodes (6 a node expected)");
  // Bilinear shape-function derivatives at the centre (xi = eta = 0), nodes counter-clockwise.
  const double dn_dxi[4] = {-0.25, 0.25, 0.25, -0.25}, dn_deta[4] = {-0.25, -0.25, 0.25, 0.25};
  std::vector<ElementStrain> out(static_cast<std::size_t>(mesh.n_elements()));
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const auto& quad = mesh.quads[static_cast<std::size_t>(e)];
    Eigen::Vector3d x[4];
    for (int a = 0; a < 4; ++a) x[a] = mesh.nodes_m[static_cast<std::size_t>(quad[static_cast<std::size_t>(a)])];
    const Eigen::Vector3d centre = 0.25 * (x[0] + x[1] + x[2] + x[3]);
    const Eigen::Vector3d e1 = (x[1] - x[0] + x[2] - x[3]).normalized();
    const Eigen::Vector3d n = (x[2] - x[0]).cross(x[3] - x[1]).normalized();
    const Eigen::Vector3d e2 = n.cross(e1);
    Eigen::Matrix3d R;  // columns e1, e2, n: local = R^T global
    R << e1, e2, n;
    // Jacobian of (x, y) in the element frame with respect to (xi, eta), and grad N.
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    Eigen::Vector2d xy[4];
    for (int a = 0; a < 4; ++a) {
      const Eigen::Vector3d l = R.transpose() * (x[a] - centre);
      xy[a] = l.head<2>();
      J(0, 0) += dn_dxi[a] * xy[a](0);
      J(0, 1) += dn_dxi[a] * xy[a](1);
      J(1, 0) += dn_deta[a] * xy[a](0);
      J(1, 1) += dn_deta[a] * xy[a](1);
    }
    const Eigen::Matrix2d Jinv = J.inverse();
    Eigen::Matrix<double, 3, 2> F = Eigen::Matrix<double, 3, 2>::Zero();
    Eigen::Vector3d kappa = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) {
      const Eigen::Vector2d g = Jinv * Eigen::Vector2d(dn_dxi[a], dn_deta[a]);  // (N_a,x, N_a,y)
      const int v = quad[static_cast<std::size_t>(a)];
      const Eigen::Vector3d p = R.transpose() * (x[a] + q.segment<3>(6 * v) - centre);
      F += p * g.transpose();
      const Eigen::Vector3d th = R.transpose() * q.segment<3>(6 * v + 3);
      kappa(0) += -th(1) * g(0);                // w_,xx = d(-theta_y)/dx
      kappa(1) += th(0) * g(1);                 // w_,yy = d(theta_x)/dy
      kappa(2) += th(0) * g(0) - th(1) * g(1);  // 2 w_,xy
    }
    const Eigen::Matrix2d E = 0.5 * (F.transpose() * F - Eigen::Matrix2d::Identity());
    ElementStrain& s = out[static_cast<std::size_t>(e)];
    s.membrane = Eigen::Vector3d(E(0, 0), E(1, 1), 2.0 * E(0, 1));
    s.curvature = kappa;
    s.surface_equivalent =
        std::max(equivalent_strain(s.membrane - 0.5 * t * kappa), equivalent_strain(s.membrane + 0.5 * t * kappa));
  }
  return out;
}

}  // namespace aero::structure
