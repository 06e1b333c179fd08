#include "structure_node/core/follower_pressure.hpp"

#include <Eigen/Geometry>

#include "structure_node/core/rotation.hpp"

namespace aero::structure {

void follower_pressure(const QuadXYZ& x, double p_pa, Vec24& f, Mat24* dfdx) {
  follower_pressure(x, Eigen::Vector4d::Constant(p_pa), f, dfdx);
}

void follower_pressure(const QuadXYZ& x, const Eigen::Vector4d& p_nodes_pa, Vec24& f, Mat24* dfdx) {
  f.setZero();
  if (dfdx) dfdx->setZero();
  for (int gi = 0; gi < 2; ++gi)
    for (int gj = 0; gj < 2; ++gj) {
      const double xi = gi ? kGauss2 : -kGauss2, eta = gj ? kGauss2 : -kGauss2;
      Eigen::Vector4d N, Nxi, Neta;
      for (int a = 0; a < 4; ++a) {
        N(a) = 0.25 * (1.0 + xi * kXiNode[a]) * (1.0 + eta * kEtaNode[a]);
        Nxi(a) = 0.25 * kXiNode[a] * (1.0 + eta * kEtaNode[a]);
        Neta(a) = 0.25 * kEtaNode[a] * (1.0 + xi * kXiNode[a]);
      }
      const Eigen::Vector3d x_xi = x.transpose() * Nxi, x_eta = x.transpose() * Neta;
      const Eigen::Vector3d n = x_xi.cross(x_eta);
      const double p_pa = N.dot(p_nodes_pa);
      for (int a = 0; a < 4; ++a) f.segment<3>(6 * a) += p_pa * N(a) * n;
      if (!dfdx) continue;
      const Eigen::Matrix3d Sxi = skew(x_xi), Seta = skew(x_eta);
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          dfdx->block<3, 3>(6 * a, 6 * b) += (p_pa * N(a)) * (Neta(b) * Sxi - Nxi(b) * Seta);
    }
}

}  // namespace aero::structure
