#include "structure_node/core/linear_statics.hpp"

#include "structure_node/core/linear_solver.hpp"

namespace aero::structure {

Eigen::MatrixXd solve_linear_static(const LinearShellModel& model, const Eigen::MatrixXd& f) {
  SparseMatrix K = model.make_matrix();
  model.assemble_stiffness(K);
  SpdSolver solver;
  solver.analyze(K);
  solver.factorize(K);
  Eigen::MatrixXd u(6 * model.mesh().n_nodes(), f.cols());
  for (Eigen::Index c = 0; c < f.cols(); ++c) u.col(c) = model.dofs().expand(solver.solve(f.col(c)));
  return u;
}

}  // namespace aero::structure
