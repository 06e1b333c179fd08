#pragma once
// Constant under-relaxation of the fixed-point iteration (e.g. Kuettler & Wall, Comput. Mech.
// 43, 2008):   x_{k+1} = x_k + omega r_k,   r_k = x~_k - x_k,   0 < omega <= 1 typically.
#include "coupler_node/core/acceleration/acceleration.hpp"

namespace aero::coupler {

class ConstantRelaxation final : public Acceleration {
 public:
  /// omega: the relaxation factor [-], finite and > 0 (std::invalid_argument otherwise).
  explicit ConstantRelaxation(double omega);
  void begin_step() override {}
  [[nodiscard]] Eigen::VectorXd next(const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& x_tilde) override;
  void end_step() override {}
  [[nodiscard]] std::string name() const override;

 private:
  double omega_;
};

}  // namespace aero::coupler
