#pragma once
// The coupler's files in the run folder (docs/coupling.md section 5):
//   history.csv     one line per committed step (header line first):
//                   step, time_s, tip_ux_m, tip_uy_m, tip_uz_m (trailing-edge tip node),
//                   subiterations, converged (1/0), residual_abs_m (|r|_rms), residual_rel,
//                   fluid_residual, newton_iterations (sum over the step's subiterations)
//   iterations.log  one line per subiteration (header line first):
//                   step subiteration time_s residual_abs_m residual_rel decision
//                   fluid_residual fluid_iterations structure_residual newton_iterations
// Numbers are written with 17 significant digits (lossless for a restart comparison).
// progress.txt   one line, rewritten (atomically) after every committed step once
//                 start_progress() was called: step k of N, percent, elapsed and estimated
//                 remaining wall time, tip amplitude (progress_meter.hpp); scripts/run.sh shows it
//                 as one updating line on an interactive terminal.
// The progress line (the same text, then time, TE tip, subiterations and residuals) is logged
// every `progress_interval` steps, at every step that did not converge, and at the last step.
// history.csv and iterations.log grow by whole lines (io/line_file.hpp), so that a killed
// coupler leaves no line cut off. On a restart from step k (restart_step > 0) both files are cut
// back to steps <= k (io/step_lines.hpp) and appended to; history.csv must then hold exactly
// steps up to k.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "coupler_node/loop/coupling_loop.hpp"
#include "coupler_node/loop/progress_meter.hpp"
#include "common/io/line_file.hpp"

namespace aero::coupler {

class RunOutputs final : public LoopObserver {
 public:
  /// Creates (truncates) run_dir/history.csv and, if iterations_log, run_dir/iterations.log.
  /// Throws std::runtime_error naming the file when it cannot be created.
  /// restart_step > 0: keep the existing files' lines of steps <= restart_step and append
  /// (throws naming history.csv when it is missing, has another header, or ends before that step).
  RunOutputs(const std::string& run_dir, bool iterations_log, int flush_interval, int progress_interval,
             int restart_step = 0);
  ~RunOutputs() override;
  /// What the constructor's restart would refuse, found without changing any file: throws
  /// std::runtime_error naming history.csv when it is missing, has another header, or does not
  /// hold exactly the lines of steps 1..restart_step.
  static void check_restart(const std::string& run_dir, int restart_step);
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  /// From now on, progress of steps first_step..last_step in progress.txt and the log;
  /// wall_s() is the wall time since the coupler started [s] (the loop starts at the call).
  void start_progress(int first_step, int last_step, std::function<double()> wall_s);

  void on_subiteration(const SubiterationRecord& r) override;
  void on_step(const StepRecord& r) override;
  /// Flushes both files (at the end, or before an abort).
  void flush();

  [[nodiscard]] const std::string& history_path() const { return history_path_; }

 private:
  std::string history_path_, progress_path_;
  std::unique_ptr<io::LineFile> history_, iterations_;
  int flush_interval_, progress_interval_;
  std::optional<ProgressMeter> meter_;
  int last_step_ = 0;
  std::function<double()> wall_s_;
};

/// The header line of history.csv (without the newline).
const char* history_csv_header();

}  // namespace aero::coupler
