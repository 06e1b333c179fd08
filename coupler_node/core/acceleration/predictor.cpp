#include "coupler_node/core/acceleration/predictor.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace aero::coupler {

Predictor::Predictor(int order) : order_(order) {
  if (order < 0 || order > 2) {
    throw std::invalid_argument("predictor order " + std::to_string(order) +
                                ": must be 0 (constant), 1 (linear) or 2 (quadratic)");
  }
}

void Predictor::push_converged(const Eigen::VectorXd& x) {
  if (!history_.empty() && history_.front().size() != x.size()) {
    throw std::invalid_argument("predictor: step with " + std::to_string(x.size()) +
                                " entries after steps with " +
                                std::to_string(history_.front().size()));
  }
  history_.push_front(x);
  while (history_.size() > 3) history_.pop_back();
}

void Predictor::restore(const std::deque<Eigen::VectorXd>& newest_first) {
  if (newest_first.size() > 3) {
    throw std::invalid_argument("predictor: restore with " + std::to_string(newest_first.size()) +
                                " steps (at most 3 are kept)");
  }
  for (const auto& x : newest_first) {
    if (x.size() != newest_first.front().size()) {
      throw std::invalid_argument("predictor: restore with steps of different sizes");
    }
  }
  history_ = newest_first;
}

int Predictor::effective_order() const {
  return std::min(order_, static_cast<int>(history_.size()) - 1);
}

Eigen::VectorXd Predictor::predict() const {
  if (history_.empty()) {
    throw std::logic_error("predictor: predict() before any converged step was recorded");
  }
  switch (effective_order()) {
    case 0:
      return history_[0];
    case 1:
      return 2.0 * history_[0] - history_[1];
    default:
      return 3.0 * history_[0] - 3.0 * history_[1] + history_[2];
  }
}

}  // namespace aero::coupler
