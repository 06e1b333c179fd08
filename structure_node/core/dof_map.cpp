#include "structure_node/core/dof_map.hpp"

#include <stdexcept>

namespace aero::structure {

DofMap::DofMap(int n_nodes) : eq_(6 * n_nodes, -1), fixed_(6 * n_nodes, 0) {}

void DofMap::fix(int node, int dof) {
  if (node < 0 || 6 * node + dof >= static_cast<int>(fixed_.size()) || dof < 0 || dof > 5)
    throw std::invalid_argument("DofMap::fix: node or DOF out of range");
  fixed_[6 * node + dof] = 1;
}

void DofMap::clamp(int node) {
  for (int d = 0; d < 6; ++d) fix(node, d);
}

void DofMap::number() {
  n_free_ = 0;
  for (std::size_t k = 0; k < eq_.size(); ++k) eq_[k] = fixed_[k] ? -1 : n_free_++;
}

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& free) const {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(eq_.size()));
  for (std::size_t k = 0; k < eq_.size(); ++k)
    if (eq_[k] >= 0) full(static_cast<Eigen::Index>(k)) = free(eq_[k]);
  return full;
}

}  // namespace aero::structure
