#include "coupler_node/loop/timing_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "coupler_node/loop/history_truncation.hpp"
#include "coupler_node/loop/json_object.hpp"

namespace aero::coupler {

std::string timing_csv_header() {
  std::string h = "step,wall_s";
  for (const TimingColumn& c : timing_columns()) h += std::string(",") + c.name;
  return h + ",subiterations,newton_iterations,factorizations";
}

TimingCsv::TimingCsv(const std::string& run_dir, int restart_step) : path_(run_dir + "/timing.csv") {
  const bool append = restart_step > 0 && std::filesystem::exists(path_);
  if (append) truncate_to_step(path_, restart_step);
  file_ = std::fopen(path_.c_str(), append ? "a" : "w");
  if (!file_) throw std::runtime_error(path_ + ": cannot be created (does the run folder exist and is it writable?)");
  if (!append) std::fprintf(file_, "%s\n", timing_csv_header().c_str());
  flush();
}

TimingCsv::~TimingCsv() {
  if (file_) std::fclose(file_);
}

void TimingCsv::write(const StepTimingRow& r) {
  std::fprintf(file_, "%d,%.6g", r.step, r.wall_s);
  for (const TimingColumn& c : timing_columns()) std::fprintf(file_, ",%.6g", r.*c.seconds);
  std::fprintf(file_, ",%d,%d,%d\n", r.subiterations, r.newton_iterations, r.factorizations);
}

void TimingCsv::flush() {
  if (file_) std::fflush(file_);
}

std::string timing_summary_json(const StepTimingRow& sum, int rows) {
  const double n = std::max(rows, 1);
  const double wall = sum.wall_s / n;
  JsonObject per_step, share;
  per_step.set("wall_s", wall);
  for (const TimingColumn& c : timing_columns()) {
    per_step.set(c.name, sum.*c.seconds / n);
    share.set(c.name, wall > 0.0 ? 100.0 * (sum.*c.seconds / n) / wall : 0.0);
  }
  const double subs = std::max(sum.subiterations, 1);
  JsonObject j;
  j.set("steps", static_cast<long>(rows));
  j.set_string("note", "means over the steps of this launch after its first; waits overlap the other items");
  j.set_raw("mean_per_step_s", per_step.text(4));
  j.set_raw("percent_of_step", share.text(4));
  j.set("subiterations_per_step", sum.subiterations / n);
  j.set("newton_iterations_per_subiteration", sum.newton_iterations / subs);
  j.set("factorizations_per_subiteration", sum.factorizations / subs);
  j.set("newton_iterations_per_step", sum.newton_iterations / n);
  j.set("factorizations_per_step", sum.factorizations / n);
  return j.text(2);
}

}  // namespace aero::coupler
