#pragma once
// Equation numbers of the nodal DOFs: six a node (ux, uy, uz [m], theta_x, theta_y, theta_z [rad],
// global frame), fixed DOFs removed so the assembled matrices are those of the free DOFs only.
#include <vector>

#include <Eigen/Core>

namespace aero::structure {

class DofMap {
 public:
  /// All DOFs free. Call order: fix()/clamp() as needed, then number(), then query.
  explicit DofMap(int n_nodes);
  void fix(int node, int dof);
  void clamp(int node);
  /// Assigns equation numbers 0..n_free-1 to the free DOFs in node-major order.
  void number();

  /// Equation number of DOF `dof` (0..5) of `node`, or -1 when fixed.
  [[nodiscard]] int equation(int node, int dof) const { return eq_[6 * node + dof]; }
  [[nodiscard]] int n_free() const { return n_free_; }
  [[nodiscard]] int n_nodes() const { return static_cast<int>(eq_.size() / 6); }
  /// Free-DOF vector -> full nodal vector (6 per node, zero at fixed DOFs).
  [[nodiscard]] Eigen::VectorXd expand(const Eigen::VectorXd& free) const;

 private:
  std::vector<int> eq_;
  std::vector<char> fixed_;
  int n_free_ = 0;
};

}  // namespace aero::structure
