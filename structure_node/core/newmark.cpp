#include "structure_node/core/newmark.hpp"

#include <stdexcept>

namespace aero::structure {

void rayleigh_from_ratios(double zeta1, double omega1, double zeta2, double omega2, double& alpha, double& beta) {
  // [1/(2 w1), w1/2; 1/(2 w2), w2/2] [alpha; beta] = [zeta1; zeta2].
  const double det = 0.25 * (omega2 / omega1 - omega1 / omega2);
  alpha = (zeta1 * 0.5 * omega2 - zeta2 * 0.5 * omega1) / det;
  beta = (zeta2 / (2.0 * omega1) - zeta1 / (2.0 * omega2)) / det;
}

NewmarkIntegrator::NewmarkIntegrator(const NonlinearShellModel& model, const SparseMatrix& M, double rayleigh_alpha,
                                     double rayleigh_beta, NewtonOptions newton)
    : model_(model), M_(M), K0_(model.base().make_matrix()), alpha_(rayleigh_alpha), beta_(rayleigh_beta), newton_(model, newton) {
  model.base().assemble_stiffness(K0_);
}

DynamicState NewmarkIntegrator::initial(const Eigen::VectorXd* v0) const {
  DynamicState d;
  d.s = model_.initial_state();
  d.v = v0 ? *v0 : Eigen::VectorXd::Zero(model_.n_free());
  d.a = Eigen::VectorXd::Zero(model_.n_free());  // at rest, unloaded, undeformed: M a = -C v
  if (v0 && (alpha_ != 0.0 || beta_ != 0.0)) {
    UnsymmetricSolver m;  // LU: M is badly conditioned by the small rotary inertia
    m.compute(M_);
    if (m.info() != Eigen::Success) throw std::runtime_error("Newmark: the mass matrix is singular");
    const Eigen::VectorXd cv = alpha_ * (M_ * d.v) + beta_ * (K0_ * d.v);
    d.a = -m.solve(cv);
  }
  return d;
}

NewtonReport NewmarkIntegrator::step(const DynamicState& c, double dt, const ExternalForce& external,
                                     DynamicState& next) {
  next = c;
  Eigen::VectorXd D = Eigen::VectorXd::Zero(model_.n_free());
  return step_from(c, dt, external, next, D);
}

NewtonReport NewmarkIntegrator::step_from(const DynamicState& c, double dt, const ExternalForce& external,
                                          DynamicState& next, Eigen::VectorXd& D) {
  const double c1 = 4.0 / (dt * dt), c2 = 2.0 / dt;
  if (D.size() != model_.n_free()) throw std::invalid_argument("Newmark step: the increment has the wrong size");
  Eigen::VectorXd fi(model_.n_free()), fe, acc, vel, ma;
  const int nnz = static_cast<int>(M_.nonZeros());
  const NewtonOptions& opt = newton_.options();
  auto residual = [&](const ShellState& s, Eigen::VectorXd& r, SparseMatrix* K) {
    double magnitude = 0.0;
    model_.internal_force(s, fi, K, opt.tangent, &magnitude);
    acc = c1 * (D - dt * c.v) - c.a;
    vel = c.v + 0.5 * dt * (c.a + acc);
    ma.noalias() = M_ * acc;
    r = fi + ma;
    if (alpha_ != 0.0) r.noalias() += alpha_ * (M_ * vel);
    if (beta_ != 0.0) r.noalias() += beta_ * (K0_ * vel);
    double ext = 0.0;
    if (external) {
      external(s, fe, opt.tangent == TangentKind::consistent ? K : nullptr);
      r -= fe;
      ext = fe.norm();
    }
    if (K) {  // K_t + c1 M + c2 (alpha M + beta K0): the same pattern, add the value arrays
      double* k = K->valuePtr();
      const double* m = M_.valuePtr();
      const double* k0 = K0_.valuePtr();
      const double cm = c1 + c2 * alpha_, ck = c2 * beta_;
      for (int i = 0; i < nnz; ++i) k[i] += cm * m[i] + ck * k0[i];
    }
    // Scale of the force test: the external and inertial forces.
    return NewtonSolver::Scale{std::max(ext, ma.norm()), magnitude};
  };
  ShellState s = next.s;
  const NewtonReport rep = newton_.solve(s, residual, &D);  // D accumulates Newton's increments
  next.s = std::move(s);
  next.a = c1 * (D - dt * c.v) - c.a;
  next.v = c.v + 0.5 * dt * (c.a + next.a);
  next.step = c.step + 1;
  next.time_s = c.time_s + dt;
  return rep;
}

double NewmarkIntegrator::kinetic_energy(const DynamicState& d) const { return 0.5 * d.v.dot(M_ * d.v); }

double NewmarkIntegrator::strain_energy(const DynamicState& d) const {
  Eigen::VectorXd f(model_.n_free());
  return model_.internal_force(d.s, f, nullptr);
}

}  // namespace aero::structure
