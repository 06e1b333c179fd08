#include "coupler_node/core/analysis/matrix_pencil.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace aero::coupler {

std::vector<ExponentialMode> matrix_pencil(const std::vector<double>& samples, double dt_s,
                                           const MatrixPencilOptions& options) {
  using cd = std::complex<double>;
  const auto n = static_cast<Eigen::Index>(samples.size());
  if (n < 8) {
    throw std::invalid_argument("matrix pencil: " + std::to_string(n) +
                                " samples; at least 8 are needed (a longer window is better)");
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("matrix pencil: dt = " + std::to_string(dt_s) + " s must be > 0");
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(samples[static_cast<std::size_t>(k)])) {
      throw std::invalid_argument("matrix pencil: sample " + std::to_string(k) + " is not finite");
    }
  }
  const Eigen::Index l = std::clamp<Eigen::Index>(
      static_cast<Eigen::Index>(std::lround(options.pencil_fraction * static_cast<double>(n))), 2,
      n - 2);
  // 1. Hankel matrix.
  Eigen::MatrixXd y(n - l, l + 1);
  for (Eigen::Index a = 0; a < n - l; ++a) {
    for (Eigen::Index b = 0; b <= l; ++b) y(a, b) = samples[static_cast<std::size_t>(a + b)];
  }
  // 2. SVD and model order.
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(y, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  Eigen::Index m = options.model_order;
  if (m <= 0) {
    m = 0;
    while (m < s.size() && s(m) > options.singular_value_threshold * s(0)) ++m;
  }
  const Eigen::Index max_order = std::min<Eigen::Index>(l, n - l) - 1;
  if (m < 1 || m > max_order) {
    throw std::invalid_argument("matrix pencil: model order " + std::to_string(m) +
                                " outside 1.." + std::to_string(max_order) +
                                " for a pencil parameter L = " + std::to_string(l));
  }
  // 3. Shift invariance of the signal subspace: V2 = V1 T, eig(T) = z.
  const Eigen::MatrixXd vp = svd.matrixV().leftCols(m);
  const Eigen::MatrixXd v1 = vp.topRows(l), v2 = vp.bottomRows(l);
  const Eigen::MatrixXd t = v1.completeOrthogonalDecomposition().solve(v2);
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(t, false).eigenvalues();
  // 4. Residues R from the Vandermonde least-squares fit.
  Eigen::MatrixXcd vand(n, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    cd p(1.0, 0.0);
    for (Eigen::Index k = 0; k < n; ++k) {
      vand(k, i) = p;
      p *= z(i);
    }
  }
  Eigen::VectorXcd yc(n);
  for (Eigen::Index k = 0; k < n; ++k) yc(k) = samples[static_cast<std::size_t>(k)];
  const Eigen::VectorXcd res = vand.colPivHouseholderQr().solve(yc);

  std::vector<ExponentialMode> modes;
  for (Eigen::Index i = 0; i < m; ++i) {
    const cd si = std::log(z(i)) / dt_s;
    const double omega = si.imag();
    if (omega < 0.0) continue;  // the conjugate partner of a mode with omega > 0
    ExponentialMode mode;
    mode.growth_rate_per_s = si.real();
    mode.frequency_Hz = omega / (2.0 * std::numbers::pi);
    // A real z (omega = 0 up to round-off) is a single non-oscillating term.
    const bool real_pole = std::abs(z(i).imag()) <= 1e-12 * std::abs(z(i));
    if (real_pole) {
      mode.frequency_Hz = 0.0;
      mode.amplitude = res(i).real();
      mode.phase_rad = 0.0;
    } else {
      mode.amplitude = 2.0 * std::abs(res(i));
      mode.phase_rad = std::arg(res(i));
    }
    const double w = real_pole ? 0.0 : omega;
    const double mag = std::hypot(mode.growth_rate_per_s, w);
    mode.damping_ratio = mag > 0.0 ? -mode.growth_rate_per_s / mag : 0.0;
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const ExponentialMode& a, const ExponentialMode& b) {
    return std::abs(a.amplitude) > std::abs(b.amplitude);
  });
  return modes;
}

std::vector<ExponentialMode> matrix_pencil_window(const std::vector<double>& t_s,
                                                  const std::vector<double>& y, double t_start_s,
                                                  double t_end_s,
                                                  const MatrixPencilOptions& options) {
  if (t_s.size() != y.size()) {
    throw std::invalid_argument("matrix pencil window: " + std::to_string(t_s.size()) +
                                " times but " + std::to_string(y.size()) + " values");
  }
  std::vector<double> w;
  double dt = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < t_start_s || t_s[k] > t_end_s) continue;
    if (!w.empty()) {
      const double step = t_s[k] - previous;
      if (w.size() == 1) dt = step;
      if (!(step > 0.0) || std::abs(step - dt) > 1e-6 * dt) {
        std::ostringstream msg;
        msg << "matrix pencil window: time step " << step << " s at sample " << k << " (t = "
            << t_s[k] << " s) differs from the first step " << dt
            << " s; the method needs uniform sampling";
        throw std::invalid_argument(msg.str());
      }
    }
    previous = t_s[k];
    w.push_back(y[k]);
  }
  if (w.size() < 2) {
    throw std::invalid_argument("matrix pencil window: fewer than 2 samples between t = " +
                                std::to_string(t_start_s) + " s and " + std::to_string(t_end_s) +
                                " s");
  }
  return matrix_pencil(w, dt, options);
}

ExponentialMode dominant_oscillation(const std::vector<ExponentialMode>& modes, double window_s) {
  double largest_start = 0.0;
  for (const auto& m : modes)
    if (m.frequency_Hz > 0.0) largest_start = std::max(largest_start, std::abs(m.amplitude));
  const ExponentialMode* best = nullptr;
  double best_end = -1.0;
  for (const auto& m : modes) {
    if (!(m.frequency_Hz > 0.0) || std::abs(m.amplitude) < 1e-2 * largest_start) continue;
    const double end = std::abs(m.amplitude) * std::exp(m.growth_rate_per_s * window_s);
    if (end > best_end) {
      best_end = end;
      best = &m;
    }
  }
  if (best == nullptr) throw std::runtime_error("matrix pencil: no oscillating mode in the window");
  return *best;
}

}  // namespace aero::coupler
