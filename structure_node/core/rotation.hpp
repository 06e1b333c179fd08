#pragma once
// Finite rotations: skew matrices, the exponential map (Rodrigues' formula) and its inverse, the
// rotation vector of a rotation matrix. Nodal rotations of the geometrically nonlinear models are
// stored as rotation matrices and updated multiplicatively, R <- exp([dtheta]x) R, with dtheta a
// spatial (global-frame) rotation increment [rad].
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aero::structure {

/// [a]x: the matrix with [a]x b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

/// exp([theta]x) = I + sin|theta|/|theta| [theta]x + (1 - cos|theta|)/|theta|^2 [theta]x^2
/// (Rodrigues), with the Taylor series of both coefficients below |theta| = 1e-4.
inline Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& theta) {
  const double t2 = theta.squaredNorm();
  double a, b;
  if (t2 < 1e-8) {
    a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    const double t = std::sqrt(t2);
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  const Eigen::Matrix3d S = skew(theta);
  return Eigen::Matrix3d::Identity() + a * S + b * S * S;
}

/// The rotation vector theta of R (|theta| in [0, pi]), R = exp([theta]x). Uses the axial vector
/// of the skew part and the trace through atan2 (accurate at all angles except near pi, where
/// the axis comes from the symmetric part).
inline Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
  const double s = v.norm(), c = 0.5 * (R.trace() - 1.0);
  const double angle = std::atan2(s, c);
  if (s < 1e-7) {
    if (c > 0.0) return (1.0 + s * s / 6.0) * v;  // near identity: angle / sin(angle) ~ 1 + s^2/6
    // Near pi: R = 2 a a^T - I (+ small skew part); axis from the largest diagonal of (R + I)/2.
    const Eigen::Matrix3d B = 0.5 * (R + Eigen::Matrix3d::Identity());
    int k;
    B.diagonal().maxCoeff(&k);
    Eigen::Vector3d axis = B.col(k) / std::sqrt(B(k, k));
    if (axis.dot(v) < 0.0) axis = -axis;
    return angle * axis.normalized();
  }
  return (angle / s) * v;
}

}  // namespace aero::structure
