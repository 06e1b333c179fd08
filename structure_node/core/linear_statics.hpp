#pragma once
// Linear statics K u = f of a shell model (CHOLMOD).
#include "structure_node/core/linear_shell_model.hpp"

namespace aero::structure {

/// Solves K u = f for the free DOFs; returns the full nodal vector (6 a node, global frame) [m, rad].
/// Several load vectors share one factorization (columns of `f`).
Eigen::MatrixXd solve_linear_static(const LinearShellModel& model, const Eigen::MatrixXd& f);

}  // namespace aero::structure
