#pragma once
// Aitken's dynamic relaxation (Irons & Tuck, "A version of the Aitken accelerator for computer
// iteration", Int. J. Numer. Meth. Eng. 1, 1969; for FSI: Kuettler & Wall, "Fixed-point
// fluid-structure interaction solvers with dynamic relaxation", Comput. Mech. 43, 2008):
//   x_{k+1} = x_k + omega_k r_k,                      r_k = x~_k - x_k,
//   omega_k = -omega_{k-1} r_{k-1}^T (r_k - r_{k-1}) / |r_k - r_{k-1}|^2      (k >= 1),
// omega_0 = initial_omega at the first subiteration of every step. The factor is kept when
// r_k = r_{k-1} (no information), and |omega_k| is limited to max_omega.
#include "coupler_node/core/acceleration/acceleration.hpp"

namespace aero::coupler {

class AitkenRelaxation final : public Acceleration {
 public:
  /// initial_omega in (0, 1] typically; max_omega > 0 bounds |omega| [-].
  explicit AitkenRelaxation(double initial_omega, double max_omega = 10.0);
  void begin_step() override;
  [[nodiscard]] Eigen::VectorXd next(const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& x_tilde) override;
  void end_step() override;
  [[nodiscard]] std::string name() const override;
  /// The factor used by the last call of next() [-].
  [[nodiscard]] double last_omega() const { return omega_; }
  /// Sets the factor last_omega() reports (between steps, for a restart). The next step starts
  /// from initial_omega in any case: between steps Aitken carries no other state.
  void restore_last_omega(double omega) { omega_ = omega; }

 private:
  double initial_omega_, max_omega_;
  double omega_ = 0.0;
  bool have_previous_ = false;
  Eigen::VectorXd r_previous_;
};

}  // namespace aero::coupler
