#pragma once
// Implicit dynamics: average-acceleration Newmark (beta = 1/4, gamma = 1/2; Newmark, J. Eng.
// Mech. Div. ASCE 85, 1959), unconditionally stable and, for linear undamped systems, energy
// conserving, with a Newton solve of each step on
//   r = M a_{n+1} + C v_{n+1} + f_int(s_{n+1}) - f_ext = 0,
//   a_{n+1} = 4/dt^2 (D - dt v_n) - a_n,   v_{n+1} = v_n + dt/2 (a_n + a_{n+1}),
// D the step's increment over the free DOFs. Finite rotations: D's rotational entries are the
// sums of the step's spatial rotation increments, the nodal rotation matrices are updated
// multiplicatively with each Newton increment (R <- exp(dphi) R), and v, a are spatial angular
// velocities and accelerations with the constant rotary inertia of M (the gyroscopic terms of
// the plate's very small rotary inertia, rho t^3/12, are neglected).
// Tangent: K_t + 4/dt^2 M + 2/dt C. Rayleigh damping C = alpha M + beta K_0 (K_0 the stiffness
// of the undeformed structure). With modified Newton the tangent is only formed when Newton
// refreshes it; the other iterations evaluate the residual alone.
//
// Generalized-alpha (TimeIntegration::generalized_alpha; Chung & Hulbert, J. Appl. Mech. 60,
// 1993, Eqs. 4-6 and 25): second order with a chosen spectral radius rho_inf < 1 at dt omega ->
// infinity, the average-acceleration rule being rho_inf = 1 without the force averaging. For a
// nonlinear system the trapezoidal rule conserves no energy and can blow up (Simo & Tarnow, ZAMP
// 43, 1992; Kuhl & Crisfield, IJNME 45, 1999): the von Karman coarse wing in free vibration at
// 31 mm, undamped, grows to 33 mm and fails after 1500 steps of 0.4 ms, its membrane modes (dt
// omega >> 1) gaining what the bending loses. The equilibrium is enforced at the generalized
// midpoints, with the internal and external forces averaged (Kuhl & Crisfield's "GA-TR"):
//   r = M [(1 - a_m) a_{n+1} + a_m a_n] + (1 - a_f) g_{n+1} + a_f g_n,
//   g = C v + f_int(s) - f_ext(s),
//   a_{n+1} = (D - dt v_n - dt^2 (1/2 - beta) a_n) / (beta dt^2),
//   v_{n+1} = v_n + dt [(1 - gamma) a_n + gamma a_{n+1}],
// a_m = (2 rho - 1)/(rho + 1), a_f = rho/(rho + 1), gamma = 1/2 - a_m + a_f,
// beta = (1 - a_m + a_f)^2 / 4; g_n is kept in the committed state (DynamicState::g). The residual
// is solved divided by (1 - a_f), so that its force test compares forces of the step's size.
//
// Subiterations: step() never changes the committed state; solving the same step again from it
// with the same loads gives bit-identical results (the coupler relies on it).
#include <functional>
#include <string>

#include "structure_node/core/newton_statics.hpp"

namespace aero::structure {

struct DynamicState {
  ShellState s;
  Eigen::VectorXd v;  ///< velocities, free DOFs [m/s, rad/s]
  Eigen::VectorXd a;  ///< accelerations, free DOFs [m/s^2, rad/s^2]
  /// Generalized-alpha only (else empty): g = C v + f_int - f_ext of this state, free DOFs [N].
  Eigen::VectorXd g;
  long step = 0;
  double time_s = 0.0;
};

/// The parameters of the one-step family (Chung & Hulbert 1993): alpha_m, alpha_f, beta, gamma [-].
struct TimeIntegration {
  double alpha_m = 0.0, alpha_f = 0.0, beta = 0.25, gamma = 0.5;
  /// Average-acceleration Newmark (the default): unconditionally stable, no numerical dissipation.
  static TimeIntegration average_acceleration() { return {}; }
  /// Generalized-alpha with spectral radius rho_inf in [0, 1] at infinite dt omega.
  static TimeIntegration generalized_alpha(double rho_inf);
  [[nodiscard]] bool averaged() const { return alpha_m != 0.0 || alpha_f != 0.0; }
};

/// Rayleigh coefficients from two damping ratios zeta_i at two circular frequencies omega_i
/// [rad/s]: zeta = alpha / (2 omega) + beta omega / 2 (Chopra, "Dynamics of Structures", Eq. 11.4.9).
void rayleigh_from_ratios(double zeta1, double omega1, double zeta2, double omega2, double& alpha, double& beta);

class NewmarkIntegrator {
 public:
  /// External force of the step end: f (free DOFs) [N] and, when dK != nullptr, subtract its
  /// load stiffness from *dK. May be empty (free vibration).
  using ExternalForce = std::function<void(const ShellState&, Eigen::VectorXd& f, SparseMatrix* dK)>;

  NewmarkIntegrator(const NonlinearShellModel& model, const SparseMatrix& M, double rayleigh_alpha,
                    double rayleigh_beta, NewtonOptions newton,
                    TimeIntegration scheme = TimeIntegration::average_acceleration());

  /// A state at rest in the undeformed configuration, or with velocity v0 (free DOFs).
  [[nodiscard]] DynamicState initial(const Eigen::VectorXd* v0 = nullptr) const;
  /// Solves step n -> n+1 of size dt [s] from `committed` into `next`. Returns Newton's report.
  NewtonReport step(const DynamicState& committed, double dt, const ExternalForce& external, DynamicState& next);
  /// The same with Newton started from `next.s`, a state of step n+1 whose increment over
  /// `committed` is D (free DOFs: the sum of the Newton increments that led there, e.g. the
  /// answer of an earlier solve of the same step); D is updated with the new increments.
  NewtonReport step_from(const DynamicState& committed, double dt, const ExternalForce& external, DynamicState& next,
                         Eigen::VectorXd& D);
  /// Modified Newton (NewtonOptions::reuse_factorization, newton_statics.hpp): the next step()
  /// factors the tangent at its start instead of using the kept factorization.
  void drop_factorization() { newton_.drop_factorization(); }
  /// Newton forgets its earlier solves (NewtonSolver::forget_history): the next step() runs as
  /// the first of a new integrator would from the same state (restarts, checkpoints).
  void forget_newton_history() { newton_.forget_history(); }

  [[nodiscard]] const TimeIntegration& scheme() const { return scheme_; }

  /// Kinetic energy 1/2 v^T M v [J] and strain energy [J] of a state.
  [[nodiscard]] double kinetic_energy(const DynamicState& d) const;
  [[nodiscard]] double strain_energy(const DynamicState& d) const;

 private:
  const NonlinearShellModel& model_;
  const SparseMatrix& M_;
  SparseMatrix K0_;
  double alpha_, beta_;
  TimeIntegration scheme_;
  NewtonSolver newton_;
};

}  // namespace aero::structure
