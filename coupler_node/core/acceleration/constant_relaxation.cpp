#include "coupler_node/core/acceleration/constant_relaxation.hpp"

#include <cmath>
#include <stdexcept>

namespace aero::coupler {

ConstantRelaxation::ConstantRelaxation(double omega) : omega_(omega) {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw std::invalid_argument("constant relaxation factor omega = " + std::to_string(omega) +
                                ": must be finite and > 0 (e.g. 0.5)");
  }
}

Eigen::VectorXd ConstantRelaxation::next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) {
  if (x.size() != x_tilde.size()) {
    throw std::invalid_argument("constant relaxation: x has " + std::to_string(x.size()) +
                                " entries, x~ has " + std::to_string(x_tilde.size()));
  }
  return x + omega_ * (x_tilde - x);
}

std::string ConstantRelaxation::name() const {
  return "constant relaxation (omega = " + std::to_string(omega_) + ")";
}

}  // namespace aero::coupler
