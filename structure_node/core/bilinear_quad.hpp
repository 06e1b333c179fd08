#pragma once
// Bilinear (four-node isoparametric) quadrilateral geometry at a point (xi, eta) of [-1, 1]^2.
#include "structure_node/core/element_types.hpp"

#include <Eigen/LU>

namespace aero::structure {

struct BilinearPoint {
  Eigen::Vector4d N;               ///< shape functions N_a = (1 + xi xi_a)(1 + eta eta_a) / 4
  Eigen::Matrix<double, 2, 4> dN;  ///< physical derivatives (d/dx; d/dy) of N_a [1/m]
  Eigen::Matrix2d J;               ///< Jacobian [[x_xi, y_xi], [x_eta, y_eta]] [m]
  double detJ;                     ///< det J [m^2]
};

/// Evaluates the bilinear map of the element-frame nodes `xy` at (xi, eta).
inline BilinearPoint bilinear_point(const QuadXY& xy, double xi, double eta) {
  BilinearPoint p;
  Eigen::Matrix<double, 2, 4> dnat;
  for (int a = 0; a < 4; ++a) {
    p.N(a) = 0.25 * (1.0 + xi * kXiNode[a]) * (1.0 + eta * kEtaNode[a]);
    dnat(0, a) = 0.25 * kXiNode[a] * (1.0 + eta * kEtaNode[a]);
    dnat(1, a) = 0.25 * kEtaNode[a] * (1.0 + xi * kXiNode[a]);
  }
  p.J = dnat * xy;
  p.detJ = p.J.determinant();
  p.dN = p.J.inverse() * dnat;
  return p;
}

}  // namespace aero::structure
