#pragma once
// The wall-time breakdown in the run folder (docs/performance.md):
//   timing.csv   header, then one line per committed step: step, wall_s, the timed columns of
//                step_timing.hpp [s], subiterations, newton_iterations, factorizations
//   summary.json member "timing" (timing_summary_json): the mean per step [s] and its share of
//                the step [%] of every column over the steps after the first of this launch,
//                with the counts per step and per subiteration
// On a restart from step k the lines of steps <= k are kept and the new ones appended
// (io/step_lines.hpp); lines go out whole (io/line_file.hpp).
#include <memory>
#include <string>

#include "coupler_node/loop/step_timing.hpp"
#include "common/io/json_file.hpp"
#include "common/io/line_file.hpp"

namespace aero::coupler {

class TimingCsv {
 public:
  /// Creates run_dir/timing.csv (restart_step > 0: keeps its lines of steps <= restart_step, or
  /// starts a new one when it is missing). Throws io::FileError naming the file.
  TimingCsv(const std::string& run_dir, int restart_step = 0);
  ~TimingCsv();
  TimingCsv(const TimingCsv&) = delete;
  TimingCsv& operator=(const TimingCsv&) = delete;

  void write(const StepTimingRow& row);
  /// Writes the pending lines. Throws io::FileError (the file then ends with a whole line).
  void flush();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<io::LineFile> file_;
};

/// The header line of timing.csv (without the newline).
std::string timing_csv_header();

/// The JSON object of summary.json's "timing" member for the sum of `rows` steps.
io::Json timing_summary_json(const StepTimingRow& sum, int rows);

}  // namespace aero::coupler
