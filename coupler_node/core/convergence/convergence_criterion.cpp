#include "coupler_node/core/convergence/convergence_criterion.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace aero::coupler {

void ConvergenceCriterion::validate() const {
  auto bad_tol = [](double v) { return !(v >= 0.0) || !std::isfinite(v); };
  if (bad_tol(relative_tolerance)) {
    throw std::invalid_argument("relative_tolerance = " + std::to_string(relative_tolerance) +
                                ": must be a finite number >= 0 (e.g. 1e-4)");
  }
  if (bad_tol(absolute_tolerance_m)) {
    throw std::invalid_argument("absolute_tolerance_m = " + std::to_string(absolute_tolerance_m) +
                                " m: must be a finite number >= 0 (e.g. 1e-9)");
  }
  if (relative_tolerance == 0.0 && absolute_tolerance_m == 0.0) {
    throw std::invalid_argument(
        "relative_tolerance and absolute_tolerance_m are both 0: no subiteration could ever "
        "converge; give at least one of them a positive value");
  }
  if (min_subiterations < 1) {
    throw std::invalid_argument("min_subiterations = " + std::to_string(min_subiterations) +
                                ": must be at least 1");
  }
  if (bad_tol(fluid_tolerance)) {
    throw std::invalid_argument("fluid_tolerance = " + std::to_string(fluid_tolerance) +
                                ": must be a finite number >= 0 (0: not tested)");
  }
  if (max_subiterations < min_subiterations) {
    throw std::invalid_argument("max_subiterations = " + std::to_string(max_subiterations) +
                                " is below min_subiterations = " +
                                std::to_string(min_subiterations));
  }
}

ResidualNorms residual_norms(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) {
  if (x.size() != x_tilde.size() || x.size() == 0) {
    throw std::invalid_argument("residual_norms: sizes " + std::to_string(x.size()) + " and " +
                                std::to_string(x_tilde.size()) + " (must be equal and > 0)");
  }
  const double r = (x_tilde - x).norm();
  const double xt = x_tilde.norm();
  ResidualNorms n;
  n.absolute_rms = r / std::sqrt(static_cast<double>(x.size()));
  n.relative = xt > 0.0 ? r / xt : (r > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
  return n;
}

SubiterationDecision decide(const ConvergenceCriterion& c, int subiteration,
                            const ResidualNorms& norms, double fluid_residual) {
  if (!std::isfinite(norms.absolute_rms) || !std::isfinite(fluid_residual)) return SubiterationDecision::kNotFinite;
  const bool fluid_ok = !(c.fluid_tolerance > 0.0) || fluid_residual <= c.fluid_tolerance;
  const bool small = fluid_ok &&
                     ((c.relative_tolerance > 0.0 && norms.relative <= c.relative_tolerance) ||
                      (c.absolute_tolerance_m > 0.0 && norms.absolute_rms <= c.absolute_tolerance_m));
  if (subiteration >= c.min_subiterations && small) return SubiterationDecision::kConverged;
  if (subiteration >= c.max_subiterations) return SubiterationDecision::kMaxReached;
  return SubiterationDecision::kContinue;
}

}  // namespace aero::coupler
