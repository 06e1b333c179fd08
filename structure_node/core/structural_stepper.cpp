#include "structure_node/core/structural_stepper.hpp"

#include "common/error/assert.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>  // determinant() of the invariant check in commit() (builds with assertions)

namespace aero::structure {

StructuralStepper::StructuralStepper(const NonlinearShellModel& model, const SparseMatrix& M, double rayleigh_alpha,
                                     double rayleigh_beta, NewtonOptions newton, const Eigen::VectorXd* v0,
                                     TimeIntegration scheme)
    : model_(model),
      newmark_(model, M, rayleigh_alpha, rayleigh_beta, newton, scheme),
      follower_stiffness_(newton.tangent == TangentKind::consistent),
      warm_start_(newton.warm_start) {
  committed_ = newmark_.initial(v0);
  trial_ = committed_;
}

StepStatus StructuralStepper::subiterate(double dt_s, const Eigen::VectorXd& p) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("structure step: the time step must be > 0 s");
  if (!p.allFinite()) throw std::runtime_error("structure step: the pressure jump has non-finite values");
  const auto external = [&](const ShellState& s, Eigen::VectorXd& f, SparseMatrix* dK) {
    model_.pressure_field_force(s, p, f, follower_stiffness_ ? dK : nullptr);
  };
  if (!(warm_start_ && trial_of_this_step_)) {
    trial_ = committed_;
    increment_.setZero(model_.n_free());
  }
  trial_of_this_step_ = false;  // until this solve succeeds
  const NewtonReport rep = newmark_.step_from(committed_, dt_s, external, trial_, increment_);
  if (!rep.converged || !trial_.s.q.allFinite()) {
    std::ostringstream o;
    o << "structure step " << committed_.step + 1 << " (t = " << committed_.time_s + dt_s << " s): Newton failed: "
      << (rep.converged ? "non-finite displacements" : rep.failure) << " after " << rep.iterations << " iterations";
    throw std::runtime_error(o.str());
  }
  trial_of_this_step_ = true;
  return {rep.iterations, rep.residual_n, rep.factorizations, rep.assembly_s, rep.factorization_s, rep.solve_s};
}

void StructuralStepper::commit() {
#ifndef NDEBUG
  // Invariant of a committed state (Debug builds): orthonormal nodal frames, R^T R = I, det R = 1.
  for (std::size_t v = 0; v < trial_.s.R.size(); ++v) {
    const Eigen::Matrix3d& R = trial_.s.R[v];
    AERO_ASSERT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 && std::abs(R.determinant() - 1.0) < 1e-9,
                "nodal rotation of node " << v << " is not orthonormal (|R^T R - I| = "
                                          << (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() << ")");
  }
#endif
  committed_ = trial_;
  trial_of_this_step_ = false;
}

void StructuralStepper::restore(const DynamicState& d) {
  const int n = model_.base().mesh().n_nodes();
  if (d.s.q.size() != 6 * n || static_cast<int>(d.s.R.size()) != n || d.v.size() != model_.n_free() ||
      d.a.size() != model_.n_free() || d.g.size() != committed_.g.size())
    throw std::invalid_argument("StructuralStepper::restore: a state of another model size or time integration");
  committed_ = d;
  trial_ = committed_;
  trial_of_this_step_ = false;
  newmark_.forget_newton_history();
}

void StructuralStepper::nodal_motion(Eigen::VectorXd& translation_m, Eigen::VectorXd& rotation_rad) const {
  const int n = model_.base().mesh().n_nodes();
  translation_m.resize(3 * n);
  rotation_rad.resize(3 * n);
  for (int v = 0; v < n; ++v) {
    translation_m.segment<3>(3 * v) = trial_.s.q.segment<3>(6 * v);
    rotation_rad.segment<3>(3 * v) = trial_.s.q.segment<3>(6 * v + 3);
  }
}

}  // namespace aero::structure
