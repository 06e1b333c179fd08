#pragma once
// Predictor of the interface displacement for the first subiteration of a time step, by
// polynomial extrapolation in time of the converged displacements of the previous steps
// (constant dt; e.g. Piperno & Farhat, Comput. Methods Appl. Mech. Eng. 190, 2001; Kuettler &
// Wall, Comput. Mech. 43, 2008):
//   order 0 (constant)   x^{n+1,0} = x^n                                  error O(dt)
//   order 1 (linear)     x^{n+1,0} = 2 x^n - x^{n-1}                      error O(dt^2)
//   order 2 (quadratic)  x^{n+1,0} = 3 x^n - 3 x^{n-1} + x^{n-2}          error O(dt^3)
// While fewer than order + 1 converged steps are known, the highest order they allow is used.
#include <deque>

#include <Eigen/Core>

namespace aero::coupler {

class Predictor {
 public:
  /// order: 0, 1 or 2 (std::invalid_argument otherwise).
  explicit Predictor(int order);

  /// Record the converged interface displacement of a committed step (oldest first overall).
  void push_converged(const Eigen::VectorXd& x);
  /// The prediction for the next step; requires at least one push_converged (std::logic_error).
  [[nodiscard]] Eigen::VectorXd predict() const;
  /// The order predict() uses now: min(order, number of known steps - 1).
  [[nodiscard]] int effective_order() const;
  void clear() { history_.clear(); }
  /// The recorded converged steps, newest first (at most 3), e.g. for a restart file.
  [[nodiscard]] const std::deque<Eigen::VectorXd>& history() const { return history_; }
  /// Replaces the recorded steps (newest first, at most 3, all of one size; std::invalid_argument
  /// otherwise): the exact state of a predictor that recorded them, for a restart.
  void restore(const std::deque<Eigen::VectorXd>& newest_first);

 private:
  int order_;
  std::deque<Eigen::VectorXd> history_;  ///< newest first: x^n, x^{n-1}, x^{n-2}
};

}  // namespace aero::coupler
