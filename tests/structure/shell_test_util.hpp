#pragma once
// Helpers of the structure tests: dense global matrices of small models, prescribed-DOF solves.
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "structure_node/core/linear_shell_model.hpp"

namespace aero::structure::test {

/// A model with every DOF free (for patch tests and rigid-body checks).
inline LinearShellModel free_model(ShellMesh mesh, ShellMaterial mat, ShellElementOptions opt = {}) {
  DofMap d(mesh.n_nodes());
  d.number();
  return LinearShellModel(std::move(mesh), mat, opt, std::move(d));
}

inline Eigen::MatrixXd dense_stiffness(const LinearShellModel& m) {
  SparseMatrix K = m.make_matrix();
  m.assemble_stiffness(K);
  return Eigen::MatrixXd(K);
}

inline Eigen::MatrixXd dense_mass(const LinearShellModel& m) {
  SparseMatrix M = m.make_matrix();
  m.assemble_mass(M);
  return Eigen::MatrixXd(M);
}

/// Solves K u = 0 for the DOFs not in `prescribed`, with u = exact on the prescribed DOFs
/// (K of an all-free model, 6 DOFs a node). Returns the full u.
inline Eigen::VectorXd solve_prescribed(const Eigen::MatrixXd& K, const std::vector<int>& prescribed,
                                        const Eigen::VectorXd& exact) {
  const int n = static_cast<int>(K.rows());
  std::vector<char> is_p(n, 0);
  for (int p : prescribed) is_p[p] = 1;
  std::vector<int> f;
  for (int i = 0; i < n; ++i)
    if (!is_p[i]) f.push_back(i);
  Eigen::MatrixXd Kff(f.size(), f.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(f.size());
  for (std::size_t a = 0; a < f.size(); ++a) {
    for (std::size_t b = 0; b < f.size(); ++b) Kff(a, b) = K(f[a], f[b]);
    for (int p : prescribed) rhs(a) -= K(f[a], p) * exact(p);
  }
  const Eigen::VectorXd uf = Kff.ldlt().solve(rhs);
  Eigen::VectorXd u = exact;
  for (std::size_t a = 0; a < f.size(); ++a) u(f[a]) = uf(a);
  return u;
}

/// Rigid motion u = t + omega x (X - X0), theta = omega, as a 6N vector [m, rad].
inline Eigen::VectorXd rigid_motion(const ShellMesh& mesh, const Eigen::Vector3d& t, const Eigen::Vector3d& omega) {
  Eigen::VectorXd u(6 * mesh.n_nodes());
  for (int v = 0; v < mesh.n_nodes(); ++v) {
    u.segment<3>(6 * v) = t + omega.cross(mesh.nodes_m[v]);
    u.segment<3>(6 * v + 3) = omega;
  }
  return u;
}

}  // namespace aero::structure::test
