#include "coupler_node/core/acceleration/iqn_ils.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "coupler_node/core/acceleration/qr_filter.hpp"

namespace aero::coupler {

IqnIls::IqnIls(const IqnIlsOptions& options) : options_(options) {
  if (!(options.initial_omega > 0.0) || !std::isfinite(options.initial_omega)) {
    throw std::invalid_argument("IQN-ILS initial_omega = " + std::to_string(options.initial_omega) +
                                ": must be finite and > 0 (e.g. 0.5)");
  }
  if (options.reuse_steps < 0) {
    throw std::invalid_argument("IQN-ILS reuse_steps = " + std::to_string(options.reuse_steps) +
                                ": must be >= 0");
  }
  if (!(options.filter_epsilon > 0.0 && options.filter_epsilon < 1.0)) {
    throw std::invalid_argument("IQN-ILS filter_epsilon = " +
                                std::to_string(options.filter_epsilon) +
                                ": must lie in (0, 1) (e.g. 1e-6)");
  }
  if (options.max_columns < 1) {
    throw std::invalid_argument("IQN-ILS max_columns = " + std::to_string(options.max_columns) +
                                ": must be >= 1");
  }
}

void IqnIls::begin_step() {
  current_ = {};
  have_previous_ = false;
}

void IqnIls::end_step() {
  if (options_.reuse_steps > 0 && !current_.dr.empty()) {
    past_.push_front(std::move(current_));
    while (static_cast<int>(past_.size()) > options_.reuse_steps) past_.pop_back();
  }
  current_ = {};
  have_previous_ = false;
}

Eigen::VectorXd IqnIls::next(const Eigen::VectorXd& x, const Eigen::VectorXd& x_tilde) {
  if (x.size() != x_tilde.size() || (size_ >= 0 && x.size() != size_)) {
    throw std::invalid_argument("IQN-ILS: x has " + std::to_string(x.size()) + " entries, x~ has " +
                                std::to_string(x_tilde.size()) + ", earlier calls had " +
                                std::to_string(size_));
  }
  size_ = x.size();
  Eigen::VectorXd r = x_tilde - x;
  if (have_previous_) {
    current_.dr.push_front(r - r_previous_);
    current_.dxt.push_front(x_tilde - xt_previous_);
  }
  r_previous_ = r;
  xt_previous_ = x_tilde;
  have_previous_ = true;

  // Gather the columns, current step first, then past steps newest first, up to max_columns.
  struct Ref {
    StepColumns* step;
    std::size_t index;
  };
  std::vector<Ref> refs;
  for (std::size_t i = 0; i < current_.dr.size(); ++i) refs.push_back({&current_, i});
  for (auto& s : past_) {
    for (std::size_t i = 0; i < s.dr.size(); ++i) refs.push_back({&s, i});
  }
  if (static_cast<int>(refs.size()) > options_.max_columns) {
    refs.resize(static_cast<std::size_t>(options_.max_columns));
  }
  last_used_ = 0;
  last_filtered_ = 0;
  if (refs.empty()) return x + options_.initial_omega * r;

  Eigen::MatrixXd v(size_, static_cast<Eigen::Index>(refs.size()));
  for (std::size_t c = 0; c < refs.size(); ++c) {
    v.col(static_cast<Eigen::Index>(c)) = refs[c].step->dr[refs[c].index];
  }
  const FilteredQr f = qr_filter(v, options_.filter_epsilon);
  last_used_ = static_cast<int>(f.kept.size());
  last_filtered_ = static_cast<int>(refs.size() - f.kept.size());

  Eigen::VectorXd x_next = x_tilde;
  if (!f.kept.empty()) {
    // R c = -Q^T r  (least squares min |V c + r|), then x_{k+1} = x~_k + W c.
    const Eigen::VectorXd c =
        f.r.triangularView<Eigen::Upper>().solve(-(f.q.transpose() * r));
    for (std::size_t j = 0; j < f.kept.size(); ++j) {
      const Ref& ref = refs[static_cast<std::size_t>(f.kept[j])];
      x_next += c(static_cast<Eigen::Index>(j)) * ref.step->dxt[ref.index];
    }
  } else {
    x_next = x + options_.initial_omega * r;
  }

  // Remove the filtered columns for good (back to front so that indices stay valid).
  if (last_filtered_ > 0) {
    std::vector<bool> keep(refs.size(), false);
    for (int k : f.kept) keep[static_cast<std::size_t>(k)] = true;
    for (std::size_t c = refs.size(); c-- > 0;) {
      if (keep[c]) continue;
      auto& s = *refs[c].step;
      s.dr.erase(s.dr.begin() + static_cast<std::ptrdiff_t>(refs[c].index));
      s.dxt.erase(s.dxt.begin() + static_cast<std::ptrdiff_t>(refs[c].index));
    }
  }
  return x_next;
}

IqnReuseColumns IqnIls::reuse_columns() const {
  IqnReuseColumns c;
  c.size = size_;
  for (const auto& s : past_) {
    c.dr.emplace_back(s.dr.begin(), s.dr.end());
    c.dxt.emplace_back(s.dxt.begin(), s.dxt.end());
  }
  return c;
}

void IqnIls::restore_reuse_columns(const IqnReuseColumns& c) {
  if (c.dr.size() != c.dxt.size() || static_cast<int>(c.dr.size()) > options_.reuse_steps) {
    throw std::invalid_argument("IQN-ILS restore: " + std::to_string(c.dr.size()) + " V and " +
                                std::to_string(c.dxt.size()) + " W step groups for reuse_steps = " +
                                std::to_string(options_.reuse_steps));
  }
  std::deque<StepColumns> past;
  for (std::size_t s = 0; s < c.dr.size(); ++s) {
    if (c.dr[s].size() != c.dxt[s].size()) {
      throw std::invalid_argument("IQN-ILS restore: past step " + std::to_string(s) + " has " +
                                  std::to_string(c.dr[s].size()) + " V and " +
                                  std::to_string(c.dxt[s].size()) + " W columns");
    }
    StepColumns sc;
    for (std::size_t i = 0; i < c.dr[s].size(); ++i) {
      if (c.dr[s][i].size() != c.size || c.dxt[s][i].size() != c.size) {
        throw std::invalid_argument("IQN-ILS restore: a column of past step " + std::to_string(s) +
                                    " has the wrong size (expected " + std::to_string(c.size) + ")");
      }
      sc.dr.push_back(c.dr[s][i]);
      sc.dxt.push_back(c.dxt[s][i]);
    }
    past.push_back(std::move(sc));
  }
  past_ = std::move(past);
  size_ = c.size;
  current_ = {};
  have_previous_ = false;
}

std::string IqnIls::name() const {
  return "IQN-ILS (reuse " + std::to_string(options_.reuse_steps) + " steps, filter eps " +
         std::to_string(options_.filter_epsilon) + ")";
}

}  // namespace aero::coupler
