#pragma once
// The configuration of a shell structure: the nodal displacement vector and, for the
// co-rotational model, the nodal rotation matrices.
#include <vector>

#include <Eigen/Core>

namespace aero::structure {

struct ShellState {
  /// Full nodal vector, 6 a node (global frame): translations [m] and rotation vectors [rad].
  /// Linear and von Karman models: the rotations are the additive small rotations. Co-rotational
  /// model: the rotation vector log(R_a) of the nodal rotation matrix (derived from R, output only).
  Eigen::VectorXd q;
  /// Co-rotational model: nodal rotations (global), R_a <- exp([dphi]x) R_a; identity otherwise.
  std::vector<Eigen::Matrix3d> R;
};

}  // namespace aero::structure
