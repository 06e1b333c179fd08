#include "structure_node/core/newmark.hpp"

#include <stdexcept>

namespace aero::structure {

void rayleigh_from_ratios(double zeta1, double omega1, double zeta2, double omega2, double& alpha, double& beta) {
  // [1/(2 w1), w1/2; 1/(2 w2), w2/2] [alpha; beta] = [zeta1; zeta2].
  const double det = 0.25 * (omega2 / omega1 - omega1 / omega2);
  alpha = (zeta1 * 0.5 * omega2 - zeta2 * 0.5 * omega1) / det;
  beta = (zeta2 / (2.0 * omega1) - zeta1 / (2.0 * omega2)) / det;
}

TimeIntegration TimeIntegration::generalized_alpha(double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0))
    throw std::invalid_argument("generalized-alpha: the spectral radius rho_inf must lie in [0, 1]");
  // Chung & Hulbert 1993, Eqs. 25 (alpha_m, alpha_f) and 17, 20 (gamma, beta).
  TimeIntegration t;
  t.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  t.alpha_f = rho_inf / (rho_inf + 1.0);
  t.gamma = 0.5 - t.alpha_m + t.alpha_f;
  t.beta = 0.25 * (1.0 - t.alpha_m + t.alpha_f) * (1.0 - t.alpha_m + t.alpha_f);
  return t;
}

NewmarkIntegrator::NewmarkIntegrator(const NonlinearShellModel& model, const SparseMatrix& M, double rayleigh_alpha,
                                     double rayleigh_beta, NewtonOptions newton, TimeIntegration scheme)
    : model_(model),
      M_(M),
      K0_(model.base().make_matrix()),
      alpha_(rayleigh_alpha),
      beta_(rayleigh_beta),
      scheme_(scheme),
      newton_(model, newton) {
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
  if (scheme_.averaged()) {  // g = C v + f_int - f_ext: undeformed and unloaded, as a above
    d.g = Eigen::VectorXd::Zero(model_.n_free());
    if (v0) d.g = alpha_ * (M_ * d.v) + beta_ * (K0_ * d.v);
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
  // Newmark's relations a_{n+1} = c1 (D - dt v_n) - c3 a_n, v_{n+1} = v_n + dt ((1 - gamma) a_n +
  // gamma a_{n+1}); c1 = 4/dt^2, c3 = 1, c2 = gamma c1 dt = 2/dt for the average-acceleration rule.
  const TimeIntegration& t = scheme_;
  const double c1 = 1.0 / (t.beta * dt * dt), c2 = t.gamma / (t.beta * dt), c3 = (0.5 - t.beta) / t.beta;
  const bool averaged = t.averaged();
  if (averaged && c.g.size() != model_.n_free())
    throw std::invalid_argument("generalized-alpha step: the committed state has no force term g");
  // Residual divided by (1 - alpha_f): M (wm a_{n+1} + wn a_n) + g_{n+1} + wg g_n.
  const double wm = (1.0 - t.alpha_m) / (1.0 - t.alpha_f), wn = t.alpha_m / (1.0 - t.alpha_f),
               wg = t.alpha_f / (1.0 - t.alpha_f);
  if (D.size() != model_.n_free()) throw std::invalid_argument("Newmark step: the increment has the wrong size");
  Eigen::VectorXd fi(model_.n_free()), fe, acc, vel, ma, g, committed_part;
  // The committed step's part of the averaged residual, the same for every evaluation of the step.
  if (averaged) committed_part = wn * (M_ * c.a) + wg * c.g;
  const int nnz = static_cast<int>(M_.nonZeros());
  const NewtonOptions& opt = newton_.options();
  auto residual = [&](const ShellState& s, Eigen::VectorXd& r, SparseMatrix* K) {
    double magnitude = 0.0;
    model_.internal_force(s, fi, K, opt.tangent, &magnitude);
    acc = c1 * (D - dt * c.v) - c3 * c.a;
    vel = c.v + dt * ((1.0 - t.gamma) * c.a + t.gamma * acc);
    ma.noalias() = M_ * acc;
    if (averaged)
      r = fi;
    else
      r = fi + ma;  // (the order of the sums as it always was: the same bits)
    if (alpha_ != 0.0) r.noalias() += alpha_ * (M_ * vel);
    if (beta_ != 0.0) r.noalias() += beta_ * (K0_ * vel);
    double ext = 0.0;
    if (external) {
      external(s, fe, opt.tangent == TangentKind::consistent ? K : nullptr);
      r -= fe;
      ext = fe.norm();
    }
    if (averaged) {
      g = r;  // C v + f_int - f_ext of this iterate: the committed g of the step if it is the answer
      r = g + wm * ma + committed_part;
    }
    if (K) {  // K_t + wm c1 M + c2 (alpha M + beta K0): the same pattern, add the value arrays
      double* k = K->valuePtr();
      const double* m = M_.valuePtr();
      const double* k0 = K0_.valuePtr();
      const double cm = (averaged ? wm * c1 : c1) + c2 * alpha_, ck = c2 * beta_;
      for (int i = 0; i < nnz; ++i) k[i] += cm * m[i] + ck * k0[i];
    }
    // Scale of the force test: the external and inertial forces.
    return NewtonSolver::Scale{std::max(ext, ma.norm()), magnitude};
  };
  ShellState s = next.s;
  const NewtonReport rep = newton_.solve(s, residual, &D);  // D accumulates Newton's increments
  next.s = std::move(s);
  next.a = c1 * (D - dt * c.v) - c3 * c.a;
  next.v = c.v + dt * ((1.0 - t.gamma) * c.a + t.gamma * next.a);
  if (averaged) next.g = g;  // Newton's last evaluation is of the state it returns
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
