#include "coupler_node/loop/run_outputs.hpp"

#include <filesystem>
#include <cstdio>
#include <stdexcept>

#include "common/io/step_lines.hpp"

#include "common/log/log.hpp"

namespace aero::coupler {

const char* history_csv_header() {
  return "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations,converged,residual_abs_m,residual_rel,"
         "fluid_residual,newton_iterations,fluid_subiterations";
}

namespace {

constexpr const char* kIterationsHeader =
    "# step subiteration time_s residual_abs_m residual_rel decision fluid_residual fluid_iterations "
    "structure_residual newton_iterations";

}  // namespace

void RunOutputs::check_restart(const std::string& run_dir, int restart_step) {
  const std::string path = run_dir + "/history.csv";
  const io::StepLines h = io::scan_to_step(path, restart_step);
  if (h.header != history_csv_header())
    throw Failure(ExitCode::input, path + ": its header is not that of this coupler's history.csv ('" +
                                       std::string(history_csv_header()) + "'): not the history of a run of this tool");
  if (h.last_step != restart_step || h.lines_kept != restart_step)
    throw Failure(ExitCode::input, path + ": holds " + std::to_string(h.lines_kept) + " lines up to step " +
                                       std::to_string(h.last_step) + ", a restart from step " + std::to_string(restart_step) +
                                       " needs the lines of steps 1.." + std::to_string(restart_step) +
                                       " (was the history edited, or is this another run's folder?)");
}

RunOutputs::RunOutputs(const std::string& run_dir, bool iterations_log, int flush_interval, int progress_interval,
                       int restart_step)
    : history_path_(run_dir + "/history.csv"),
      progress_path_(run_dir + "/progress.txt"),
      flush_interval_(std::max(1, flush_interval)),
      progress_interval_(std::max(1, progress_interval)) {
  using Mode = io::LineFile::Mode;
  const std::string iterations_path = run_dir + "/iterations.log";
  if (restart_step > 0) {
    check_restart(run_dir, restart_step);
    const io::StepLines h = io::truncate_to_step(history_path_, restart_step);
    log::info("restart: ", history_path_, " cut back to steps 1..", restart_step, " (", h.lines_dropped,
              " later lines dropped)");
    history_ = std::make_unique<io::LineFile>(history_path_, Mode::append);
    if (iterations_log) {
      if (std::filesystem::exists(iterations_path)) {
        const io::StepLines it = io::truncate_to_step(iterations_path, restart_step);
        log::info("restart: ", iterations_path, " cut back to steps 1..", restart_step, " (", it.lines_dropped,
                  " later lines dropped)");
        iterations_ = std::make_unique<io::LineFile>(iterations_path, Mode::append);
      } else {
        log::warn("restart: ", iterations_path, " missing: a new one holds the subiterations from step ",
                  restart_step + 1, " on");
        iterations_ = std::make_unique<io::LineFile>(iterations_path, Mode::fresh);
        iterations_->line(kIterationsHeader);
      }
    }
    flush();
    return;
  }
  history_ = std::make_unique<io::LineFile>(history_path_, Mode::fresh);
  history_->line(history_csv_header());
  if (iterations_log) {
    iterations_ = std::make_unique<io::LineFile>(iterations_path, Mode::fresh);
    iterations_->line(kIterationsHeader);
  }
  flush();
}

RunOutputs::~RunOutputs() = default;

void RunOutputs::flush() {
  if (history_) history_->flush();
  if (iterations_) iterations_->flush();
}

void RunOutputs::start_progress(int first_step, int last_step, std::function<double()> wall_s) {
  wall_s_ = std::move(wall_s);
  last_step_ = last_step;
  meter_.emplace(first_step, last_step, wall_s_());
}

void RunOutputs::on_subiteration(const SubiterationRecord& r) {
  if (!iterations_) return;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d %d %.17g %.17g %.17g %s %.17g %d %.17g %d", r.step, r.subiteration, r.time_s,
                r.norms.absolute_rms, r.norms.relative, to_string(r.decision), r.fluid_residual, r.fluid_iterations,
                r.structure_residual, r.newton_iterations);
  iterations_->line(buf);
}

void RunOutputs::on_step(const StepRecord& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%.17g,%d,%d", r.step, r.time_s,
                r.tip_displacement_m.x(), r.tip_displacement_m.y(), r.tip_displacement_m.z(), r.subiterations,
                r.converged ? 1 : 0, r.norms.absolute_rms, r.norms.relative, r.fluid_residual, r.newton_iterations,
                r.fluid_iterations);
  history_->line(buf);
  if (r.step % flush_interval_ == 0) flush();
  if (!r.converged)
    log::warn("step ", r.step, ": not converged after ", r.subiterations, " subiterations (|r|_rms ",
              r.norms.absolute_rms, " m, relative ", r.norms.relative,
              "); continuing as [coupler] on_max_subiterations = \"continue\" asks");
  std::string progress;
  if (meter_) {
    progress = progress_text(meter_->update(r.step, wall_s_(), r.tip_displacement_m.z()));
    // Rewritten whole and renamed, so that a reader never sees half a line; a failure here
    // costs the display only, not the run.
    const std::string tmp = progress_path_ + ".tmp";
    if (std::FILE* f = std::fopen(tmp.c_str(), "w")) {
      const bool ok = std::fprintf(f, "%s\n", progress.c_str()) > 0;
      std::error_code ignored;
      if (std::fclose(f) == 0 && ok) std::filesystem::rename(tmp, progress_path_, ignored);
      else std::filesystem::remove(tmp, ignored);  // a full disk: no temporary file is left
    }
    progress += "  |  ";
  } else {
    progress = "step " + std::to_string(r.step) + "  ";
  }
  if (r.step % progress_interval_ == 0 || !r.converged || (meter_ && r.step == last_step_))
    log::info(progress, "t = ", r.time_s, " s  TE tip (", r.tip_displacement_m.x(), ", ", r.tip_displacement_m.y(), ", ",
              r.tip_displacement_m.z(), ") m  subiterations ", r.subiterations, "  |r|_rms ", r.norms.absolute_rms,
              " m  rel ", r.norms.relative, "  fluid res ", r.fluid_residual, "  Newton ", r.newton_iterations,
              "  fluid ", r.fluid_iterations, r.checkpointed ? "  [checkpoint]" : "");
}

}  // namespace aero::coupler
