#include "coupler_node/postprocess/response_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aero::coupler {

ResponseReport analyse_response(const History& h, const ResponseOptions& o) {
  const auto& t = h.column("time_s");
  const auto& y = h.column(o.signal);
  ResponseReport r;
  r.signal = o.signal;

  // Window, decimated to at most max_samples (uniform sampling kept).
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= o.window_start_s && t[i] <= o.window_end_s) idx.push_back(i);
  if (idx.size() < 8)
    throw std::runtime_error(h.path + ": " + std::to_string(idx.size()) + " samples in the window [" +
                             std::to_string(o.window_start_s) + ", " + std::to_string(o.window_end_s) +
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
    r.dominant = dominant_oscillation(modes);
    r.have_oscillation = true;
  } catch (const std::exception& e) {
    r.oscillation_message = e.what();
  }

  try {
    r.lco = estimate_lco(t, y, o.lco);
    r.have_lco = true;
  } catch (const std::exception& e) {
    r.lco_message = e.what();
  }

  // Envelope: strict local extrema of the samples.
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (y[i] > y[i - 1] && y[i] >= y[i + 1]) r.envelope.push_back({t[i], y[i], true});
    if (y[i] < y[i - 1] && y[i] <= y[i + 1]) r.envelope.push_back({t[i], y[i], false});
  }
  return r;
}

std::string report_json(const ResponseReport& r) {
  JsonObject j;
  j.set_string("signal", r.signal);
  j.set("window_start_s", r.window_start_s);
  j.set("window_end_s", r.window_end_s);
  j.set("window_samples", r.window_samples);
  j.set("decimation", r.decimation);
  if (r.have_oscillation) {
    j.set("growth_rate_per_s", r.dominant.growth_rate_per_s);
    j.set("frequency_Hz", r.dominant.frequency_Hz);
    j.set("damping_ratio", r.dominant.damping_ratio);
    j.set("amplitude_at_window_start", r.dominant.amplitude);
  } else {
    j.set_string("oscillation_error", r.oscillation_message);
  }
  if (r.have_lco) {
    JsonObject l;
    l.set("settled", r.lco.settled);
    l.set("amplitude", r.lco.amplitude);
    l.set("amplitude_uncertainty", r.lco.amplitude_uncertainty);
    l.set("frequency_Hz", r.lco.frequency_Hz);
    l.set("frequency_uncertainty_Hz", r.lco.frequency_uncertainty_Hz);
    l.set("cycles_used", r.lco.cycles_used);
    l.set("mean", r.lco.mean);
    l.set("relative_drift", r.lco.relative_drift);
    std::string text = l.text(6);
    text.pop_back();                        // the trailing newline
    text.insert(text.size() - 1, "    ");   // indent the closing brace
    j.set_raw("lco", text);
  } else {
    j.set_string("lco_error", r.lco_message);
  }
  std::string text = j.text(4);
  text.pop_back();
  text.insert(text.size() - 1, "  ");
  return text;  // nested in summary.json at indent 2
}

}  // namespace aero::coupler
