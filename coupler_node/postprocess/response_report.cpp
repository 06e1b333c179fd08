#include "coupler_node/postprocess/response_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace aero::coupler {

const char* to_string(ResponseKind k) {
  switch (k) {
    case ResponseKind::kLimitCycle: return "limit-cycle";
    case ResponseKind::kFlutter: return "flutter";
    case ResponseKind::kStable: return "stable";
    case ResponseKind::kInconclusive: return "inconclusive";
  }
  return "?";
}

namespace {

/// A displacement column (name ending in _m) is shown in millimetres, anything else as it is.
struct DisplayUnit {
  double scale = 1.0;
  std::string name;
};
DisplayUnit display_unit(const std::string& signal) {
  if (signal.size() > 2 && signal.compare(signal.size() - 2, 2, "_m") == 0) return {1e3, "mm"};
  return {1.0, "(" + signal + " units)"};
}

std::string printf_string(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

/// Digits after the point: the uncertainty's first significant digit, but no more than four
/// significant digits of the value (an uncertainty of round-off size is not news).
int decimals_for(double value, double uncertainty) {
  const int by_value = 3 - static_cast<int>(std::floor(std::log10(std::max(std::abs(value), 1e-300))));
  const int by_uncertainty =
      uncertainty > 0.0 ? -static_cast<int>(std::floor(std::log10(uncertainty))) : by_value;
  return std::clamp(std::min(by_value, by_uncertainty), 0, 6);
}

void set_verdict(ResponseReport& r) {
  const DisplayUnit u = display_unit(r.signal);
  if (r.growth.trend == EnvelopeTrend::kLevelled && !r.window_given) {
    r.kind = ResponseKind::kLimitCycle;
    if (!r.have_lco) {
      r.verdict = "limit cycle: the amplitude levels off at about " +
                  printf_string("%.3g ", 0.5 * r.growth.late_swing * u.scale) + u.name +
                  ", but too few cycles for its amplitude and frequency (" + r.lco_message + ")";
      return;
    }
    const int da = decimals_for(r.lco.amplitude * u.scale, r.lco.amplitude_uncertainty * u.scale);
    const int df = decimals_for(r.lco.frequency_Hz, r.lco.frequency_uncertainty_Hz);
    char buf[256];
    std::snprintf(buf, sizeof buf, "limit cycle: %.*f +- %.*f %s at %.*f Hz", da, r.lco.amplitude * u.scale, da,
                  r.lco.amplitude_uncertainty * u.scale, u.name.c_str(), df, r.lco.frequency_Hz);
    r.verdict = buf;
    if (r.lco.settled)
      r.verdict += " (settled)";
    else
      r.verdict += printf_string(" (not settled: the amplitude changes by %.2g %% over the last %.0f cycles; run longer)",
                                 100.0 * r.lco.relative_drift, r.lco.cycles_used);
    return;
  }
  if (!r.have_oscillation) {
    r.kind = ResponseKind::kInconclusive;
    r.verdict = "inconclusive: no oscillation in the window (" + r.oscillation_message + ")";
    return;
  }
  const double sigma = r.dominant.growth_rate_per_s, f = r.dominant.frequency_Hz;
  if (sigma > 0.0) {
    r.kind = ResponseKind::kFlutter;
    r.verdict = printf_string("flutter: growing at %+.3g 1/s at %.3g Hz", sigma, f);
    if (r.growth.slowing && !r.window_given) r.verdict += " (the growth slows: levelling off; run longer for the limit cycle)";
  } else {
    r.kind = ResponseKind::kStable;
    r.verdict = printf_string("stable: decaying at %+.3g 1/s at %.3g Hz", sigma, f);
  }
  if (r.growth.trend == EnvelopeTrend::kUndetermined && !r.window_given)
    r.verdict += " (short history: " + std::to_string(r.growth.half_cycles) + " half cycles)";
}

}  // namespace

ResponseReport analyse_response(const History& h, const ResponseOptions& o) {
  const auto& t = h.column("time_s");
  const auto& y = h.column(o.signal);
  ResponseReport r;
  r.signal = o.signal;
  try {
    r.growth = growth_window(t, y, o.growth);
  } catch (const std::exception& e) {
    throw std::runtime_error(h.path + ": " + e.what());
  }
  r.window_given = std::isfinite(o.window_start_s) || std::isfinite(o.window_end_s);
  const double w0 = r.window_given ? o.window_start_s : r.growth.start_s;
  const double w1 = r.window_given ? o.window_end_s : r.growth.end_s;
  r.window_reason = r.window_given ? "the window given (--window)" : r.growth.reason;

  // Window, decimated to at most max_samples (uniform sampling kept).
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= w0 && t[i] <= w1) idx.push_back(i);
  if (idx.size() < 8)
    throw std::runtime_error(h.path + ": " + std::to_string(idx.size()) + " samples in the window [" +
                             std::to_string(w0) + ", " + std::to_string(w1) +
                             "] s; the matrix pencil needs at least 8 (run more steps or widen the window)");
  r.decimation = static_cast<int>((idx.size() + static_cast<std::size_t>(o.max_samples) - 1) /
                                  static_cast<std::size_t>(std::max(8, o.max_samples)));
  r.decimation = std::max(1, r.decimation);
  std::vector<double> tw, yw;
  for (std::size_t k = 0; k < idx.size(); k += static_cast<std::size_t>(r.decimation)) {
    tw.push_back(t[idx[k]]);
    yw.push_back(y[idx[k]]);
  }
  r.window_start_s = tw.front();
  r.window_end_s = tw.back();
  r.window_samples = static_cast<int>(tw.size());
  try {
    const auto modes = matrix_pencil_window(tw, yw, tw.front(), tw.back());
    r.dominant = dominant_oscillation(modes, tw.back() - tw.front());
    r.have_oscillation = true;
  } catch (const std::exception& e) {
    r.oscillation_message = e.what();
  }

  if (r.have_oscillation) {
    const double cycles = (r.window_end_s - r.window_start_s) * r.dominant.frequency_Hz;
    if (cycles < 3.0)
      r.window_reason += printf_string("; the window holds %.2g cycles only, so the growth rate is a rough estimate (a "
                                       "smaller start, [structure] initial_velocity_m_s, gives a longer linear part)",
                                       cycles);
  }

  try {
    r.lco = estimate_lco(t, y, o.lco);
    r.have_lco = true;
  } catch (const std::exception& e) {
    r.lco_message = e.what();
  }
  set_verdict(r);

  for (const auto& p : turning_points(t, y, o.growth.reversal_fraction)) r.envelope.push_back({p.time_s, p.value, p.maximum});
  return r;
}

io::Json report_json(const ResponseReport& r) {
  io::Json j;
  j["verdict"] = r.verdict;
  j["response"] = to_string(r.kind);
  j["signal"] = r.signal;
  // The growth-rate fit and its window.
  j["window_start_s"] = r.window_start_s;
  j["window_end_s"] = r.window_end_s;
  j["window"] = r.window_reason;
  j["window_samples"] = r.window_samples;
  j["decimation"] = r.decimation;
  if (r.have_oscillation) {
    j["growth_rate_per_s"] = r.dominant.growth_rate_per_s;
    j["frequency_Hz"] = r.dominant.frequency_Hz;
    j["damping_ratio"] = r.dominant.damping_ratio;
    j["window_cycles"] = (r.window_end_s - r.window_start_s) * r.dominant.frequency_Hz;
  } else {
    j["oscillation_error"] = r.oscillation_message;
  }
  j["envelope_trend"] = to_string(r.growth.trend);
  j["half_cycles"] = r.growth.half_cycles;
  j["early_envelope_rate_per_s"] = r.growth.early_rate_per_s;
  j["late_envelope_rate_per_s"] = r.growth.late_rate_per_s;
  if (r.have_lco) {
    io::Json& l = j["lco"];
    l["settled"] = r.lco.settled;
    l["amplitude"] = r.lco.amplitude;
    l["amplitude_uncertainty"] = r.lco.amplitude_uncertainty;
    l["frequency_Hz"] = r.lco.frequency_Hz;
    l["frequency_uncertainty_Hz"] = r.lco.frequency_uncertainty_Hz;
    l["cycles_used"] = r.lco.cycles_used;
    l["mean"] = r.lco.mean;
    l["relative_drift"] = r.lco.relative_drift;
  } else {
    j["lco_error"] = r.lco_message;
  }
  return j;
}

std::string report_csv(const ResponseReport& r) {
  const DisplayUnit u = display_unit(r.signal);
  const std::string unit = u.name == "mm" ? "mm" : "signal";
  std::string head = "response,growth_rate_per_s,frequency_Hz,damping_ratio,window_start_s,window_end_s,lco_amplitude_" +
                     unit + ",lco_amplitude_uncertainty_" + unit + ",lco_frequency_Hz,lco_settled\n";
  const auto num = [](double v) { return printf_string("%.6g", v); };
  const std::string nan = "nan";
  // The LCO columns only for a limit cycle: an estimate over the last cycles of a growing or
  // decaying run is not the amplitude of a limit cycle.
  const bool lco = r.kind == ResponseKind::kLimitCycle && r.have_lco;
  std::string row = std::string(to_string(r.kind)) + "," +
                    (r.have_oscillation ? num(r.dominant.growth_rate_per_s) + "," + num(r.dominant.frequency_Hz) + "," +
                                              num(r.dominant.damping_ratio)
                                        : nan + "," + nan + "," + nan) +
                    "," + num(r.window_start_s) + "," + num(r.window_end_s) + "," +
                    (lco ? num(r.lco.amplitude * u.scale) + "," + num(r.lco.amplitude_uncertainty * u.scale) + "," +
                               num(r.lco.frequency_Hz) + "," + (r.lco.settled ? "true" : "false")
                         : nan + "," + nan + "," + nan + "," + "false") +
                    "\n";
  return head + row;
}

}  // namespace aero::coupler
