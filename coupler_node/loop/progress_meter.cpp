#include "coupler_node/loop/progress_meter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aero::coupler {

ProgressMeter::ProgressMeter(int first_step, int last_step, double loop_start_s)
    : first_step_(first_step), last_step_(last_step), loop_start_s_(loop_start_s) {}

ProgressReport ProgressMeter::update(int step, double now_s, double tip_z_m) {
  // A strict local extremum at the previous sample (the signal is smooth at the steps of a run).
  if (samples_ >= 2) {
    if (y1_ > y2_ && y1_ >= tip_z_m) {
      last_max_ = y1_;
      have_max_ = true;
    } else if (y1_ < y2_ && y1_ <= tip_z_m) {
      last_min_ = y1_;
      have_min_ = true;
    }
  }
  y2_ = y1_;
  y1_ = tip_z_m;
  ++samples_;
  largest_abs_ = std::max(largest_abs_, std::abs(tip_z_m));

  ProgressReport r;
  r.step = step;
  r.total = last_step_;
  r.percent = last_step_ > 0 ? 100.0 * step / last_step_ : 0.0;
  r.elapsed_s = now_s;
  const int done = step - first_step_ + 1;
  if (done > 0 && now_s > loop_start_s_) {
    r.have_estimate = true;
    r.remaining_s = std::max(0, last_step_ - step) * (now_s - loop_start_s_) / done;
  }
  r.tip_amplitude_m = have_max_ && have_min_ ? 0.5 * (last_max_ - last_min_) : largest_abs_;
  return r;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[48];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return buf;
}

std::string progress_text(const ProgressReport& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "step %d of %d (%.0f %%), ", r.step, r.total, std::floor(r.percent));
  std::string s = buf;
  s += format_duration(r.elapsed_s) + " elapsed, ";
  s += r.have_estimate ? "about " + format_duration(r.remaining_s) + " left" : "time left not known yet";
  std::snprintf(buf, sizeof buf, ", tip amplitude %.3g mm", 1e3 * r.tip_amplitude_m);
  s += buf;
  return s;
}

}  // namespace aero::coupler
