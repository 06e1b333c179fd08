#include "coupler_node/core/analysis/growth_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace aero::coupler {

const char* to_string(EnvelopeTrend t) {
  switch (t) {
    case EnvelopeTrend::kGrowing: return "growing";
    case EnvelopeTrend::kDecaying: return "decaying";
    case EnvelopeTrend::kLevelled: return "levelled";
    case EnvelopeTrend::kUndetermined: return "undetermined";
  }
  return "?";
}

namespace {

/// The extremum of the parabola through samples k-1, k, k+1 (time and value).
TurningPoint refined(const std::vector<double>& t, const std::vector<double>& y, std::size_t k, bool maximum) {
  TurningPoint p{t[k], y[k], maximum};
  if (k == 0 || k + 1 >= y.size()) return p;
  const double a = y[k - 1], b = y[k], c = y[k + 1];
  const double den = a - 2.0 * b + c;
  if (den == 0.0) return p;
  const double d = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);  // vertex offset in samples
  p.value = b - 0.25 * (a - c) * d;
  p.time_s = t[k] + d * (d > 0 ? t[k + 1] - t[k] : t[k] - t[k - 1]);
  return p;
}

/// Least-squares slope of ln(swing) against time over half cycles [first, last].
double log_slope(const std::vector<HalfCycle>& h, std::size_t first, std::size_t last) {
  const double n = static_cast<double>(last - first + 1);
  double st = 0.0, sl = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    st += h[i].time_s;
    sl += std::log(h[i].swing);
  }
  const double tm = st / n, lm = sl / n;
  double num = 0.0, den = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    num += (h[i].time_s - tm) * (std::log(h[i].swing) - lm);
    den += (h[i].time_s - tm) * (h[i].time_s - tm);
  }
  return den > 0.0 ? num / den : 0.0;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

std::vector<TurningPoint> turning_points(const std::vector<double>& t, const std::vector<double>& y,
                                         double reversal_fraction) {
  if (t.size() != y.size())
    throw std::invalid_argument("turning points: " + std::to_string(t.size()) + " times but " +
                                std::to_string(y.size()) + " values");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]) || !std::isfinite(y[k]))
      throw std::invalid_argument("turning points: sample " + std::to_string(k) +
                                  " is not finite or its time does not increase");
  std::vector<TurningPoint> out;
  if (y.size() < 3) return out;
  double scale = 0.0;
  for (double v : y) scale = std::max(scale, std::abs(v));
  const double floor = 1e-14 * scale;
  int dir = 0;           // +1 rising towards a maximum, -1 falling towards a minimum
  std::size_t cand = 0;  // the candidate extremum of the current leg
  double leg_start = y[0];
  for (std::size_t k = 1; k < y.size(); ++k) {
    if (dir == 0) {
      if (std::abs(y[k] - y[0]) > floor) {
        dir = y[k] > y[0] ? 1 : -1;
        cand = k;
      }
      continue;
    }
    const bool further = dir > 0 ? y[k] >= y[cand] : y[k] <= y[cand];
    if (further) {
      cand = k;
      continue;
    }
    const double threshold = std::max(reversal_fraction * std::abs(y[cand] - leg_start), floor);
    if (std::abs(y[cand] - y[k]) > threshold) {
      out.push_back(refined(t, y, cand, dir > 0));
      leg_start = y[cand];
      dir = -dir;
      cand = k;
    }
  }
  return out;
}

std::vector<HalfCycle> half_cycles(const std::vector<TurningPoint>& p) {
  std::vector<HalfCycle> h;
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    h.push_back({0.5 * (p[i].time_s + p[i + 1].time_s), std::abs(p[i + 1].value - p[i].value), p[i + 1].time_s});
  return h;
}

GrowthWindow growth_window(const std::vector<double>& t, const std::vector<double>& y, const GrowthWindowOptions& o) {
  GrowthWindow w;
  std::vector<HalfCycle> h = half_cycles(turning_points(t, y, o.reversal_fraction));
  w.start_s = t.empty() ? 0.0 : t.front();
  w.end_s = t.empty() ? 0.0 : t.back();
  // A decay down to round-off: the half cycles below 1e-6 of the largest swing are noise.
  double largest = 0.0;
  for (const auto& c : h) largest = std::max(largest, c.swing);
  for (std::size_t i = 0; i < h.size(); ++i)
    if (!(h[i].swing > 1e-6 * largest)) {
      h.resize(i);
      if (i > 0) w.end_s = h.back().end_s;
      break;
    }
  w.half_cycles = static_cast<int>(h.size());
  w.window_half_cycles = w.half_cycles;
  const auto late_n = static_cast<std::size_t>(std::max(2, o.late_half_cycles));
  if (h.size() < 2 * late_n) {
    w.reason = std::to_string(h.size()) + " half cycles in the history, " + std::to_string(2 * late_n) +
               " needed to tell growth from a limit cycle: the whole history is the window";
    return w;
  }
  const std::size_t n = h.size();
  w.late_rate_per_s = log_slope(h, n - late_n, n - 1);
  double level = 0.0;
  for (std::size_t i = n - late_n; i < n; ++i) level += h[i].swing;
  w.late_swing = level /= static_cast<double>(late_n);
  if (std::abs(std::log(level / h.front().swing)) < std::log1p(o.constant_tolerance)) {
    w.trend = EnvelopeTrend::kLevelled;
    w.reason = fmt("the swing is constant to %.3g %% from the first half cycle to the last (no growth or decay to fit): "
                   "the whole history is the window",
                   100.0 * o.constant_tolerance);
    return w;
  }
  const bool grows = level > h.front().swing;
  // The early part: up to the first half cycle at half the late level (growth) or at twice it
  // (decay), at least three half cycles.
  std::size_t i_end = 0;
  while (i_end + 1 < n && (grows ? h[i_end].swing < o.half_level * level : h[i_end].swing > level / o.half_level))
    ++i_end;
  i_end = std::max<std::size_t>(i_end, 2);
  w.early_rate_per_s = log_slope(h, 0, i_end);
  const double re = w.early_rate_per_s, rl = w.late_rate_per_s;
  const bool exponential_to_the_end = grows ? (re > 0.0 && rl >= o.still_linear_ratio * re)
                                            : (re < 0.0 && rl <= o.still_linear_ratio * re);
  if (exponential_to_the_end || re == 0.0 || (grows ? re < 0.0 : re > 0.0)) {
    w.trend = grows ? EnvelopeTrend::kGrowing : EnvelopeTrend::kDecaying;
    w.reason = fmt(grows ? "the amplitude grows exponentially to the end of the history (rate %+.3g 1/s early, %+.3g 1/s "
                           "over the last half cycles): the whole history is the window"
                         : "the amplitude decays exponentially to the end of the history (rate %+.3g 1/s early, %+.3g "
                           "1/s over the last half cycles): the whole history is the window",
                   re, rl);
    return w;
  }
  w.end_s = h[i_end].end_s;
  w.window_half_cycles = static_cast<int>(i_end) + 1;
  if (std::abs(rl) < o.levelled_ratio * std::abs(re)) {
    w.trend = EnvelopeTrend::kLevelled;
    w.reason = fmt(grows ? "up to t = %.4g s, where the swing first reaches half its final level; after that the "
                           "amplitude levels off (rate %+.3g 1/s early, %+.3g 1/s over the last half cycles)"
                         : "up to t = %.4g s, where the swing first falls to twice its final level; after that the "
                           "amplitude levels off (rate %+.3g 1/s early, %+.3g 1/s over the last half cycles)",
                   w.end_s, re, rl);
  } else {
    w.trend = grows ? EnvelopeTrend::kGrowing : EnvelopeTrend::kDecaying;
    w.slowing = true;
    w.reason = fmt(grows ? "up to t = %.4g s, where the swing first reaches half its latest level; after that the growth "
                           "slows (rate %+.3g 1/s early, %+.3g 1/s over the last half cycles): levelling off, not settled"
                         : "up to t = %.4g s, where the swing first falls to twice its latest level; after that the "
                           "decay slows (rate %+.3g 1/s early, %+.3g 1/s over the last half cycles)",
                   w.end_s, re, rl);
  }
  return w;
}

}  // namespace aero::coupler
