#include "coupler_node/loop/timing_outputs.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/io/step_lines.hpp"

namespace aero::coupler {

std::string timing_csv_header() {
  std::string h = "step,wall_s";
  for (const TimingColumn& c : timing_columns()) h += std::string(",") + c.name;
  return h + ",subiterations,newton_iterations,factorizations";
}

TimingCsv::TimingCsv(const std::string& run_dir, int restart_step) : path_(run_dir + "/timing.csv") {
  const bool append = restart_step > 0 && std::filesystem::exists(path_);
  if (append) io::truncate_to_step(path_, restart_step);
  file_ = std::make_unique<io::LineFile>(path_, append ? io::LineFile::Mode::append : io::LineFile::Mode::fresh);
  if (!append) file_->line(timing_csv_header());
  flush();
}

TimingCsv::~TimingCsv() = default;

void TimingCsv::write(const StepTimingRow& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d,%.6g", r.step, r.wall_s);
  std::string line = buf;
  for (const TimingColumn& c : timing_columns()) {
    std::snprintf(buf, sizeof buf, ",%.6g", r.*c.seconds);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, ",%d,%d,%d", r.subiterations, r.newton_iterations, r.factorizations);
  file_->line(line + buf);
}

void TimingCsv::flush() { file_->flush(); }

io::Json timing_summary_json(const StepTimingRow& sum, int rows) {
  const double n = std::max(rows, 1);
  const double wall = sum.wall_s / n;
  io::Json per_step, share = io::Json::object();
  per_step["wall_s"] = wall;
  for (const TimingColumn& c : timing_columns()) {
    per_step[c.name] = sum.*c.seconds / n;
    share[c.name] = wall > 0.0 ? 100.0 * (sum.*c.seconds / n) / wall : 0.0;
  }
  const double subs = std::max(sum.subiterations, 1);
  io::Json j;
  j["steps"] = rows;
  j["note"] = "means over the steps of this launch after its first; waits overlap the other items";
  j["mean_per_step_s"] = per_step;
  j["percent_of_step"] = share;
  j["subiterations_per_step"] = sum.subiterations / n;
  j["newton_iterations_per_subiteration"] = sum.newton_iterations / subs;
  j["factorizations_per_subiteration"] = sum.factorizations / subs;
  j["newton_iterations_per_step"] = sum.newton_iterations / n;
  j["factorizations_per_step"] = sum.factorizations / n;
  return j;
}

}  // namespace aero::coupler
