#include "coupler_node/loop/run_outputs.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "coupler_node/loop/history_truncation.hpp"

#include "log/log.hpp"

namespace aero::coupler {

const char* history_csv_header() {
  return "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations,converged,residual_abs_m,residual_rel,"
         "fluid_residual,newton_iterations";
}

namespace {
std::FILE* open_or_throw(const std::string& path, const char* mode = "w") {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw std::runtime_error(path + ": cannot be created (does the run folder exist and is it writable?)");
  return f;
}

std::string first_line(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}
}  // namespace

RunOutputs::RunOutputs(const std::string& run_dir, bool iterations_log, int flush_interval, int progress_interval,
                       int restart_step)
    : history_path_(run_dir + "/history.csv"),
      progress_path_(run_dir + "/progress.txt"),
      flush_interval_(std::max(1, flush_interval)),
      progress_interval_(std::max(1, progress_interval)) {
  const std::string iterations_path = run_dir + "/iterations.log";
  const char* iterations_header =
      "# step subiteration time_s residual_abs_m residual_rel decision fluid_residual fluid_iterations "
      "structure_residual newton_iterations\n";
  if (restart_step > 0) {
    if (first_line(history_path_) != history_csv_header() && std::filesystem::exists(history_path_))
      throw std::runtime_error(history_path_ + ": its header is not that of this coupler's history.csv ('" +
                               std::string(history_csv_header()) + "'): not the history of a run of this tool");
    const TruncationResult h = truncate_to_step(history_path_, restart_step);
    if (h.last_step != restart_step || h.lines_kept != restart_step)
      throw std::runtime_error(history_path_ + ": holds " + std::to_string(h.lines_kept) + " lines up to step " +
                               std::to_string(h.last_step) + ", a restart from step " + std::to_string(restart_step) +
                               " needs the lines of steps 1.." + std::to_string(restart_step) +
                               " (was the history edited, or is this another run's folder?)");
    log::info("restart: ", history_path_, " cut back to steps 1..", restart_step, " (", h.lines_dropped,
              " later lines dropped)");
    history_ = open_or_throw(history_path_, "a");
    if (iterations_log) {
      if (std::filesystem::exists(iterations_path)) {
        const TruncationResult it = truncate_to_step(iterations_path, restart_step);
        log::info("restart: ", iterations_path, " cut back to steps 1..", restart_step, " (", it.lines_dropped,
                  " later lines dropped)");
        iterations_ = open_or_throw(iterations_path, "a");
      } else {
        log::warn("restart: ", iterations_path, " missing: a new one holds the subiterations from step ",
                  restart_step + 1, " on");
        iterations_ = open_or_throw(iterations_path);
        std::fputs(iterations_header, iterations_);
      }
    }
    flush();
    return;
  }
  history_ = open_or_throw(history_path_);
  std::fprintf(history_, "%s\n", history_csv_header());
  if (iterations_log) {
    iterations_ = open_or_throw(iterations_path);
    std::fputs(iterations_header, iterations_);
  }
  flush();
}

RunOutputs::~RunOutputs() {
  if (history_) std::fclose(history_);
  if (iterations_) std::fclose(iterations_);
}

void RunOutputs::flush() {
  if (history_) std::fflush(history_);
  if (iterations_) std::fflush(iterations_);
}

void RunOutputs::start_progress(int first_step, int last_step, std::function<double()> wall_s) {
  wall_s_ = std::move(wall_s);
  last_step_ = last_step;
  meter_.emplace(first_step, last_step, wall_s_());
}

void RunOutputs::on_subiteration(const SubiterationRecord& r) {
  if (!iterations_) return;
  std::fprintf(iterations_, "%d %d %.17g %.17g %.17g %s %.17g %d %.17g %d\n", r.step, r.subiteration, r.time_s,
               r.norms.absolute_rms, r.norms.relative, to_string(r.decision), r.fluid_residual, r.fluid_iterations,
               r.structure_residual, r.newton_iterations);
}

void RunOutputs::on_step(const StepRecord& r) {
  std::fprintf(history_, "%d,%.17g,%.17g,%.17g,%.17g,%d,%d,%.17g,%.17g,%.17g,%d\n", r.step, r.time_s,
               r.tip_displacement_m.x(), r.tip_displacement_m.y(), r.tip_displacement_m.z(), r.subiterations,
               r.converged ? 1 : 0, r.norms.absolute_rms, r.norms.relative, r.fluid_residual, r.newton_iterations);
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
      if (std::fclose(f) == 0 && ok) {
        std::error_code ignored;
        std::filesystem::rename(tmp, progress_path_, ignored);
      }
    }
    progress += "  |  ";
  } else {
    progress = "step " + std::to_string(r.step) + "  ";
  }
  if (r.step % progress_interval_ == 0 || !r.converged || (meter_ && r.step == last_step_))
    log::info(progress, "t = ", r.time_s, " s  TE tip (", r.tip_displacement_m.x(), ", ", r.tip_displacement_m.y(), ", ",
              r.tip_displacement_m.z(), ") m  subiterations ", r.subiterations, "  |r|_rms ", r.norms.absolute_rms,
              " m  rel ", r.norms.relative, "  fluid res ", r.fluid_residual, "  Newton ", r.newton_iterations,
              r.checkpointed ? "  [checkpoint]" : "");
}

}  // namespace aero::coupler
