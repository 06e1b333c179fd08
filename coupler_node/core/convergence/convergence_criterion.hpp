#pragma once
// Convergence test of the global subiteration of one time step.
//
// The interface residual of subiteration k is r_k = x~_k - x_k, where x_k is the interface
// displacement sent to the fluid and x~_k the displacement the structure returns for the loads
// of that fluid solution. Its norms (Kuettler & Wall, Comput. Mech. 43, 2008, sec. 3; the
// convergence measures of preCICE, Bungartz et al., Comput. Fluids 141, 2016):
//   absolute  |r_k|_rms = |r_k|_2 / sqrt(N)       [m for translations; N = number of entries]
//   relative  |r_k|_2 / |x~_k|_2                  [-]
// The step is converged at subiteration k (1-based) when k >= min_subiterations and
//   relative <= relative_tolerance  OR  absolute <= absolute_tolerance_m.
// The absolute test decides where the displacement itself is near zero (the first steps from
// the undeformed wing), the relative one elsewhere. A tolerance of 0 disables that measure.
// With fluid_tolerance > 0 the fluid must also report a residual (its own within-step measure:
// the relative update of its last Newton-like subiteration) at or below it, so that a step is
// never committed on a fluid that has not converged its Eq. 3; 0 disables the test.
// At k = max_subiterations without convergence the decision is kMaxReached; what follows
// (continue with a warning, or stop) is the caller's choice. A NaN or infinite residual gives
// kNotFinite at once.
#include <Eigen/Core>

namespace aero::coupler {

struct ConvergenceCriterion {
  double relative_tolerance = 1e-4;   ///< on |r|_2 / |x~|_2 [-]
  double absolute_tolerance_m = 0.0;  ///< on |r|_rms [m]
  int min_subiterations = 1;          ///< never converged before this subiteration [-]
  int max_subiterations = 10;         ///< at most this many subiterations [-]
  double fluid_tolerance = 0.0;       ///< on the fluid's reported residual [-]; 0 = not tested

  /// Throws std::invalid_argument naming the field and value when a tolerance is negative or not
  /// finite, both tolerances are 0, min < 1, or max < min.
  void validate() const;
};

struct ResidualNorms {
  double absolute_rms = 0.0;  ///< |x~ - x|_2 / sqrt(N)
  double relative = 0.0;      ///< |x~ - x|_2 / |x~|_2 (0 if both are 0, +inf if only x~ is 0)
};

/// The residual norms of x~ against x (same size; throws std::invalid_argument otherwise).
[[nodiscard]] ResidualNorms residual_norms(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde);

enum class SubiterationDecision {
  kContinue,    ///< not converged, subiterate again
  kConverged,   ///< commit the step
  kMaxReached,  ///< max_subiterations done without convergence: the caller warns or stops
  kNotFinite    ///< the residual is NaN or infinite: the coupled solution diverged; stop
};

/// The decision after subiteration k (1-based) with the given residual norms and the fluid's
/// reported residual of that subiteration (only tested with fluid_tolerance > 0).
[[nodiscard]] SubiterationDecision decide(const ConvergenceCriterion& criterion, int subiteration,
                                          const ResidualNorms& norms, double fluid_residual = 0.0);

}  // namespace aero::coupler
