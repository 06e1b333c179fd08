#pragma once
// Fixed-size Eigen types of the four-node shell element.
//
// Element DOF layout (24 entries, node-major): for node a = 0..3 the six entries 6a+0..6a+5 are
//   (u, v, w, theta_x, theta_y, theta_z): translations [m] and rotation-vector components [rad],
// expressed in whichever frame the routine names (element frame or global frame).
#include <Eigen/Core>

namespace aero::structure {

using Mat24 = Eigen::Matrix<double, 24, 24>;
using Vec24 = Eigen::Matrix<double, 24, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using QuadXY = Eigen::Matrix<double, 4, 2>;   ///< in-plane node coordinates in the element frame [m]
using QuadXYZ = Eigen::Matrix<double, 4, 3>;  ///< node coordinates, one row a node [m]

inline constexpr int kDofsPerNode = 6;
inline constexpr int kElementDofs = 24;

/// Bilinear quadrilateral: natural node coordinates (xi_a, eta_a) counter-clockwise from (-1,-1).
inline constexpr double kXiNode[4] = {-1.0, 1.0, 1.0, -1.0};
inline constexpr double kEtaNode[4] = {-1.0, -1.0, 1.0, 1.0};
/// 2 x 2 Gauss-Legendre points +-1/sqrt(3), unit weights.
inline constexpr double kGauss2 = 0.57735026918962576451;

}  // namespace aero::structure
