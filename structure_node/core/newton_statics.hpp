#pragma once
// Newton-Raphson for the geometrically nonlinear models: the generic solver (residual and tangent
// from a callback, used by the statics below and by Newmark) and static load stepping with
// automatic step cutting.
//
// Convergence (both required): force residual |r| <= force_tol * |f_ext| + roundoff_factor * eps *
// sum_e |f_e| (the second term is the round-off floor of the assembled internal force) and energy
// norm |dq . r| <= energy_tol * |dq_0 . r_0| of the last increment (Bathe, "Finite Element
// Procedures", 1996, Sec. 8.4.3), |dq_0 . r_0| being the largest first-iteration energy this solver
// has seen (so that cut, small load steps are not held to a tighter standard than large ones,
// whose first energy scales with the square of the step). A residual that stagnates within 10x
// the force tolerance while the energy norm is met is accepted as round-off (report.stagnated).
//
// Modified Newton (NewtonOptions::reuse_factorization; Bathe 1996, Sec. 8.4.1; Crisfield,
// "Non-linear Finite Element Analysis of Solids and Structures" vol. 1, 1991, Sec. 9.3): the
// factored tangent is kept across iterations and solves, and only the residual is assembled;
// the tangent is formed afresh (refreshed, with the tangent of NewtonOptions::tangent) when there
// is none; at the iterate before a kept tangent's increment that, from the second increment of a
// solve on, would leave |r| above refresh_ratio times the |r| before it (the increment is taken
// back: the safeguard below); and at the current iterate when a fresh tangent's increment did
// that, or when the contraction is so slow that the force test would take more iterations than
// are left, while the force test is not met. A solve that fails drops it. Modified Newton
// converges linearly, so it is held to both tests (force and energy norm) without full Newton's
// shortcuts (a starting point within the
// force tolerance, the round-off floor), except where the external and inertial forces are
// themselves below the round-off floor (a wing at rest in a uniform flow: the residual at the
// floor is accepted); the converged state then differs from full Newton's by no more than the
// tolerances allow. The result depends on which factorization the solve
// started from (drop_factorization() makes a solve start afresh).
//
// Safeguard (both variants; a backtracking line search on |r|, Crisfield 1991, Sec. 9.5): a trial
// iterate that an element cannot evaluate (a co-rotational deformational rotation beyond 90
// degrees) or whose residual is not finite is taken back and the increment halved (at most
// max_backtracks times); a kept tangent whose increment raises |r| above backtrack_ratio times
// the |r| before it is re-formed at the iterate before the increment. After that, or after a
// solve's first increment raised |r| that much, the rest of the solve is full Newton. A kept
// tangent's increment that lowers |r| by less than refresh_ratio is taken back the same way (the
// refresh rule above), but modified Newton then goes on with the re-formed tangent.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "structure_node/core/linear_solver.hpp"
#include "structure_node/core/nonlinear_shell_model.hpp"

namespace aero::structure {

struct NewtonOptions {
  double force_tol = 1e-8;       ///< relative force-residual tolerance [-]
  double energy_tol = 1e-14;     ///< relative energy-norm tolerance [-]
  double roundoff_factor = 1e3;  ///< multiple of machine epsilon times sum_e |f_e| accepted [-]
  int max_iterations = 25;
  /// symmetric: CHOLMOD on the symmetric tangent; consistent: UMFPACK on the exact unsymmetric
  /// tangent (with the follower-load stiffness of the pressure).
  TangentKind tangent = TangentKind::symmetric;
  /// Modified Newton (above): keep the factored tangent; false: factor it at every iteration.
  bool reuse_factorization = false;
  /// A kept tangent's increment k -> k+1 (k >= 1) with |r_k+1| > refresh_ratio |r_k| (force test
  /// not met) is taken back and the tangent re-formed at iterate k; a fresh tangent's such increment
  /// refreshes the tangent at k+1 [-], in (0, 1). Also refreshed when, at the contraction
  /// |r_k| / |r_k-1|, the force test would take more iterations than are left.
  double refresh_ratio = 0.5;
  /// StructuralStepper: start each subiteration after the first of a time step from the answer
  /// of the one before (else every subiteration starts from the committed state).
  bool warm_start = false;
  /// Safeguard (newton_statics.cpp): at most this many times an iteration's trial iterate is
  /// taken back (a kept tangent re-formed, a fresh tangent's increment halved) [-].
  int max_backtracks = 6;
  /// Safeguard: a kept tangent's trial iterate with |r| above this multiple of the |r| before it
  /// is taken back and the tangent re-formed there [-], > 1. Measured: at most 1.76 on the
  /// coarse wing's 2 psi steps (ModifiedNewton.CoupledWingSteps...), which converge anyway; 7.2 to
  /// 7.8 in the first increments of the 5.46 psi steps at 20 mm, which then diverged.
  double backtrack_ratio = 2.0;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual_n = 0.0;   ///< final |r| [N]
  double force_scale = 0.0;  ///< |f_ext| used in the test [N]
  /// Converged by stagnation at round-off: energy norm below its tolerance, |r| no longer
  /// decreasing and within 10 times the force tolerance (newton_statics.cpp).
  bool stagnated = false;
  /// Trial iterates taken back by the safeguard (invalid element state, or |r| raised by a kept
  /// tangent's increment) [-].
  int backtracks = 0;
  /// Kept tangents' increments that contracted |r| by less than refresh_ratio, taken back and
  /// the tangent re-formed at the iterate before them (modified Newton) [-].
  int refreshes_before = 0;
  std::string failure;  ///< why it did not converge
  // Where the solve's wall time went (steady clock) and how often the tangent was factored.
  int factorizations = 0;        ///< numeric factorizations of the tangent [-]
  double assembly_s = 0.0;       ///< residual (and tangent) evaluations [s]
  double factorization_s = 0.0;  ///< numeric factorizations [s]
  double solve_s = 0.0;          ///< triangular solves [s]
};

/// Newton iterations on residual(state, r, K) = 0 (K the tangent dr/dq, pattern of the model).
/// The factorizations' symbolic analysis is done once per solver object.
class NewtonSolver {
 public:
  /// The scales of the force-residual test of one residual evaluation [N].
  struct Scale {
    double external = 0.0;   ///< |f_ext|
    double magnitude = 0.0;  ///< sum of element force norms (internal, inertial, ...)
  };
  /// r = residual, K = its tangent (nullptr: not needed); returns the scales.
  using Residual = std::function<Scale(const ShellState&, Eigen::VectorXd& r, SparseMatrix* K)>;

  NewtonSolver(const NonlinearShellModel& model, NewtonOptions options);
  /// Iterates from `s` (updated in place, also when it fails). When `accumulated` != nullptr,
  /// every increment is also added to it (Newmark's step increment; read by the residual).
  NewtonReport solve(ShellState& s, const Residual& residual, Eigen::VectorXd* accumulated = nullptr);
  [[nodiscard]] const NewtonOptions& options() const { return opt_; }

  /// Modified Newton: forget the kept factorization; the next solve factors at its start.
  void drop_factorization() { factor_.drop(); }
  /// Forget everything earlier solves left behind (the kept factorization and the energy scale
  /// of the convergence test): the next solve behaves as the first of a new solver would.
  void forget_history() {
    factor_.drop();
    e_scale_ = 0.0;
  }

 private:
  const NonlinearShellModel& model_;
  NewtonOptions opt_;
  SparseMatrix K_;
  NewtonReport iterate(ShellState& s, const Residual& residual, Eigen::VectorXd* accumulated);

  TangentFactorization factor_;
  double e_scale_ = 0.0;  // largest first-iteration energy norm so far [J]
  // Work space of iterate(), kept between solves (no allocation per iteration).
  Eigen::VectorXd r_, dq_, accumulated_before_;
  ShellState trial_;
};

/// Reference load: f_ext(lambda, s) = lambda (nodal + pressure(p_ref, s)).
struct LoadCase {
  Eigen::VectorXd nodal;     ///< fixed-direction nodal forces/moments, free DOFs [N, N m] (or empty)
  double pressure_pa = 0.0;  ///< uniform pressure jump [Pa] (follows the surface: nonlinear models)
};

struct StaticStep {
  double load_factor = 0.0;
  ShellState state;
  int iterations = 0;  ///< Newton iterations summed over the substeps to this load
};

/// Thrown when load stepping cannot go on; names the last converged load factor.
struct StaticFailure : std::runtime_error {
  StaticFailure(const std::string& what, double last) : std::runtime_error(what), last_converged(last) {}
  double last_converged;
};

struct LoadStepping {
  double max_increment = 0.1;   ///< largest load-factor increment of a substep [-]
  double min_increment = 1e-6;  ///< give up below this increment [-]
};

/// Solves the equilibrium at each load factor of `targets` (ascending), stepping from zero with
/// substeps of at most max_increment, halved when Newton fails (not converged, NaN, element
/// inverted) and grown back after two successes.
std::vector<StaticStep> solve_static_path(const NonlinearShellModel& model, const LoadCase& load,
                                          const std::vector<double>& targets, const NewtonOptions& newton,
                                          const LoadStepping& stepping = {});

}  // namespace aero::structure
