#include "coupler_node/core/analysis/lco_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aero::coupler {
namespace {

/// Extreme value of the parabola through (k-1, k, k+1), the refined peak of sample k.
double parabolic_peak(const std::vector<double>& y, std::size_t k) {
  if (k == 0 || k + 1 >= y.size()) return y[k];
  const double a = y[k - 1], b = y[k], c = y[k + 1];
  const double den = a - 2.0 * b + c;
  if (den == 0.0) return b;
  const double d = 0.5 * (a - c) / den;  // vertex offset, |d| <= 1/2 at a discrete extremum
  return b - 0.25 * (a - c) * d;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stddev_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

LcoEstimate estimate_lco(const std::vector<double>& t_s, const std::vector<double>& y,
                         const LcoOptions& options) {
  const std::size_t n = y.size();
  if (t_s.size() != n) {
    throw std::invalid_argument("LCO estimate: " + std::to_string(t_s.size()) + " times but " +
                                std::to_string(n) + " values");
  }
  if (options.cycles < 2) {
    throw std::invalid_argument("LCO estimate: cycles = " + std::to_string(options.cycles) +
                                " must be at least 2");
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(y[k]) || !std::isfinite(t_s[k]) || (k > 0 && !(t_s[k] > t_s[k - 1]))) {
      throw std::invalid_argument("LCO estimate: sample " + std::to_string(k) +
                                  " is not finite or its time does not increase");
    }
  }
  if (n < 8) throw std::invalid_argument("LCO estimate: fewer than 8 samples");

  // Mid level and hysteresis from the last half.
  const auto half = static_cast<std::ptrdiff_t>(n / 2);
  const auto [lo, hi] = std::minmax_element(y.begin() + half, y.end());
  const double mid = 0.5 * (*lo + *hi);
  const double hyst = 0.1 * 0.5 * (*hi - *lo);

  // Upward crossings: armed once the signal has been below mid - hyst.
  std::vector<double> t_cross;
  std::vector<std::size_t> k_cross;
  bool armed = false;
  for (std::size_t k = 1; k < n; ++k) {
    if (y[k - 1] < mid - hyst) armed = true;
    if (armed && y[k - 1] < mid && y[k] >= mid) {
      const double frac = (mid - y[k - 1]) / (y[k] - y[k - 1]);
      t_cross.push_back(t_s[k - 1] + frac * (t_s[k] - t_s[k - 1]));
      k_cross.push_back(k);
      armed = false;
    }
  }
  const int full_cycles = static_cast<int>(t_cross.size()) - 1;
  if (full_cycles < options.cycles) {
    throw std::invalid_argument("LCO estimate: " + std::to_string(std::max(full_cycles, 0)) +
                                " full cycles found, " + std::to_string(options.cycles) +
                                " needed; run longer or lower the number of cycles");
  }
  std::vector<double> amps, periods, means;
  for (int c = full_cycles - options.cycles; c < full_cycles; ++c) {
    const std::size_t k0 = k_cross[static_cast<std::size_t>(c)];
    const std::size_t k1 = k_cross[static_cast<std::size_t>(c) + 1];
    std::size_t kmax = k0, kmin = k0;
    for (std::size_t k = k0; k < k1; ++k) {
      if (y[k] > y[kmax]) kmax = k;
      if (y[k] < y[kmin]) kmin = k;
    }
    const double ymax = parabolic_peak(y, kmax), ymin = parabolic_peak(y, kmin);
    amps.push_back(0.5 * (ymax - ymin));
    means.push_back(0.5 * (ymax + ymin));
    periods.push_back(t_cross[static_cast<std::size_t>(c) + 1] - t_cross[static_cast<std::size_t>(c)]);
  }
  LcoEstimate e;
  e.cycles_used = options.cycles;
  const double nc = static_cast<double>(options.cycles);
  e.amplitude = mean_of(amps);
  const double drift = std::abs(amps.back() - amps.front());
  e.relative_drift = e.amplitude > 0.0 ? drift / e.amplitude : 0.0;
  const double sa = stddev_of(amps);
  e.amplitude_uncertainty = std::sqrt(sa * sa / nc + 0.25 * drift * drift);
  const double tm = mean_of(periods);
  e.frequency_Hz = 1.0 / tm;
  e.frequency_uncertainty_Hz = e.frequency_Hz * (stddev_of(periods) / std::sqrt(nc)) / tm;
  e.mean = mean_of(means);
  e.settled = e.relative_drift <= options.settled_tolerance;
  return e;
}

}  // namespace aero::coupler
