#include "coupler_node/core/acceleration/aitken_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aero::coupler {

AitkenRelaxation::AitkenRelaxation(double initial_omega, double max_omega)
    : initial_omega_(initial_omega), max_omega_(max_omega), omega_(initial_omega) {
  if (!(initial_omega > 0.0) || !std::isfinite(initial_omega)) {
    throw std::invalid_argument("Aitken initial relaxation factor = " +
                                std::to_string(initial_omega) + ": must be finite and > 0");
  }
  if (!(max_omega >= initial_omega) || !std::isfinite(max_omega)) {
    throw std::invalid_argument("Aitken maximum relaxation factor = " + std::to_string(max_omega) +
                                ": must be finite and >= the initial factor " +
                                std::to_string(initial_omega));
  }
}

void AitkenRelaxation::begin_step() { have_previous_ = false; }
void AitkenRelaxation::end_step() { have_previous_ = false; }

Eigen::VectorXd AitkenRelaxation::next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) {
  if (x.size() != x_tilde.size()) {
    throw std::invalid_argument("Aitken relaxation: x has " + std::to_string(x.size()) +
                                " entries, x~ has " + std::to_string(x_tilde.size()));
  }
  Eigen::VectorXd r = x_tilde - x;
  if (!have_previous_) {
    omega_ = initial_omega_;
  } else {
    const Eigen::VectorXd dr = r - r_previous_;
    const double dr2 = dr.squaredNorm();
    if (dr2 > 0.0) {
      omega_ = -omega_ * r_previous_.dot(dr) / dr2;  // Irons & Tuck; Kuettler & Wall
      omega_ = std::clamp(omega_, -max_omega_, max_omega_);
    }
  }
  Eigen::VectorXd x_next = x + omega_ * r;
  r_previous_ = std::move(r);
  have_previous_ = true;
  return x_next;
}

std::string AitkenRelaxation::name() const {
  return "Aitken relaxation (initial omega = " + std::to_string(initial_omega_) + ")";
}

}  // namespace aero::coupler
