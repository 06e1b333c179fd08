// postprocess RUN_DIR [options]: the response analysis of a coupled run (response_report.hpp).
// Reads RUN_DIR/history.csv; prints the verdict first, then the window of the growth-rate fit and
// the figures; merges "verdict" and a "postprocess" member into RUN_DIR/summary.json (atomic;
// created if absent); writes RUN_DIR/response.csv (the figures as one CSV row),
// RUN_DIR/envelope.csv (time_s,value,upper: the turning points) and RUN_DIR/plot_labels.gp (gnuplot
// definitions of the title and labels). Called by scripts/postprocess.sh, which draws the plots.
// Exit status: 0 done, 2 bad arguments or a missing/malformed history.csv, 6 an output could not
// be written (disk full; the files are left as they were), 1 an unexpected error.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/cli/command_line.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/json_file.hpp"
#include "coupler_node/postprocess/response_report.hpp"

namespace {

/// The options as CLI11 collects them (text, converted strictly by cli/command_line.hpp).
struct Options {
  CLI::App app{"", "postprocess"};
  bool help = false;
  std::string dir, signal, cycles, settled_tolerance, max_samples;
  std::vector<std::string> window;

  Options() {
    app.set_help_flag();  // --help is an ordinary switch, so that it needs no RUN_DIR
    app.allow_extras();   // unknown flags and stray words get cli::parse_command_line's hints
    app.get_formatter()->column_width(28);
    app.add_option("RUN_DIR", dir, "the run folder (its history.csv is read)")->type_name("");
    app.add_option("--signal", signal, "history.csv column to analyse (default tip_uz_m, the trailing-edge tip z [m])")
        ->type_name("COLUMN");
    app.add_option("--window", window,
                   "time window of the growth-rate fit [s] (default: the linear part of the history, before the "
                   "amplitude levels off)")
        ->expected(2)
        ->type_name("T0 T1");
    app.add_option("--cycles", cycles, "cycles at the end used for the LCO amplitude and frequency (default 5)")
        ->type_name("N");
    app.add_option("--settled-tolerance", settled_tolerance,
                   "largest relative amplitude drift over those cycles for 'settled' (default 0.02)")
        ->type_name("X");
    app.add_option("--max-samples", max_samples,
                   "decimate the window to at most N samples for the matrix pencil (default 600)")
        ->type_name("N");
    app.add_flag("--help,-h", help, "print this help");
  }

  [[nodiscard]] std::string usage() const {
    return aero::cli::help_text(app, "postprocess RUN_DIR [--signal COLUMN] [--window T0 T1] [--cycles N] "
                                     "[--settled-tolerance X] [--max-samples N]");
  }

  /// The analysis options, every value checked.
  [[nodiscard]] aero::coupler::ResponseOptions response_options() const {
    using aero::cli::integer_value;
    using aero::cli::number_value;
    using aero::cli::UsageError;
    using aero::config::Range;
    aero::coupler::ResponseOptions o;
    if (!signal.empty()) o.signal = signal;
    if (!window.empty()) {
      o.window_start_s = number_value("--window", window[0], Range::non_negative());
      o.window_end_s = number_value("--window", window[1], Range::non_negative());
      if (!(o.window_end_s > o.window_start_s))
        throw UsageError("--window " + window[0] + " " + window[1] + ": T1 must be > T0");
    }
    if (!cycles.empty()) {
      o.lco.cycles = integer_value("--cycles", cycles);
      if (o.lco.cycles < 1) throw UsageError("--cycles " + cycles + ": give at least 1 cycle");
    }
    if (!settled_tolerance.empty())
      o.lco.settled_tolerance = number_value("--settled-tolerance", settled_tolerance, Range::positive());
    if (!max_samples.empty()) {
      o.max_samples = integer_value("--max-samples", max_samples);
      if (o.max_samples < 8) throw UsageError("--max-samples " + max_samples + ": give at least 8 samples");
    }
    return o;
  }
};

/// A gnuplot single-quoted string ('' is a quote inside).
std::string gp_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace aero::coupler;
  Options cli;
  try {
    aero::cli::parse_command_line(cli.app, argc, argv);
    if (cli.help) {
      std::fputs(cli.usage().c_str(), stdout);
      return 0;
    }
    if (cli.dir.empty()) throw aero::cli::UsageError("give the run folder: postprocess RUN_DIR [options]");
    const ResponseOptions o = cli.response_options();
    const std::string dir = cli.dir;
    if (!std::filesystem::is_directory(dir)) throw std::invalid_argument(dir + ": not a folder (give the run folder)");

    const std::string summary = dir + "/summary.json";
    using aero::io::Json;
    const Json old = std::filesystem::exists(summary) ? aero::io::read_json_object(summary) : Json::object();
    // A continuation (summary.json "continued_from", docs/coupling.md section 6): its history
    // begins with the steps 1..K of the run it continued, at that run's dynamic pressure; the
    // growth rate and the limit cycle are this run's, from the steps after K only.
    int continued_step = 0;
    std::string continued_dir;
    if (const auto c = old.find("continued_from"); c != old.end() && c->is_object()) {
      if (const auto k = c->find("step"); k != c->end() && k->is_number_integer()) continued_step = k->get<int>();
      continued_dir = aero::io::json_string(*c, "run_dir");
    }
    const History whole = read_history_csv(dir + "/history.csv");
    const History h = continued_step > 0 ? rows_after_step(whole, continued_step) : whole;
    const ResponseReport r = analyse_response(h, o);

    std::string env = "time_s,value,upper\n";
    char buf[160];
    for (const auto& p : r.envelope) {
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%d\n", p.time_s, p.value, p.upper ? 1 : 0);
      env += buf;
    }
    aero::io::write_file_atomic(dir + "/envelope.csv", env);

    // The verdict first, then the coupler's members as they were, then the figures.
    Json j;
    j["verdict"] = r.verdict;
    for (const auto& [key, value] : old.items())
      if (key != "verdict" && key != "postprocess") j[key] = value;
    j["postprocess"] = report_json(r);
    if (continued_step > 0) j["postprocess"]["analysed_from_step"] = continued_step + 1;
    aero::io::write_json_atomic(summary, j);
    aero::io::write_file_atomic(dir + "/response.csv", report_csv(r));

    // Title and labels of the plots (scripts/postprocess.sh loads them).
    const std::string case_name = aero::io::json_string(old, "case"), model = aero::io::json_string(old, "structure_model");
    std::string title = case_name.empty() ? dir : case_name;
    if (const auto q = old.find("dynamic_pressure_pa"); q != old.end() && q->is_number()) {
      char buf[96];
      const double q_pa = q->get<double>();
      std::snprintf(buf, sizeof buf, ", q = %.4g psi (%.4g kPa)", q_pa / 6894.757293168361, q_pa / 1e3);
      title += buf;
    }
    if (!model.empty()) title += ", " + model + " structure";
    if (continued_step > 0) {
      const Json& c = old.at("continued_from");
      title += ", continued from step " + std::to_string(continued_step);
      if (const auto q = c.find("dynamic_pressure_pa"); q != c.end() && q->is_number()) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " of a run at q = %.4g psi", q->get<double>() / 6894.757293168361);
        title += buf;
      }
    }
    std::string gp = "case_title = " + gp_quote(title) + "\n";
    gp += "verdict = " + gp_quote(r.verdict) + "\n";
    std::snprintf(buf, sizeof buf, "window_start_s = %.9g\nwindow_end_s = %.9g\n", r.window_start_s, r.window_end_s);
    gp += buf;
    std::string window_label = r.window_given ? "growth-rate fit (window given)" : "growth-rate fit (linear part)";
    if (r.have_oscillation) {
      std::snprintf(buf, sizeof buf, ": %+.3g 1/s at %.3g Hz", r.dominant.growth_rate_per_s, r.dominant.frequency_Hz);
      window_label += buf;
    }
    gp += "window_label = " + gp_quote(window_label) + "\n";
    if (continued_step > 0) {
      // Where the continuation began (the first time of its own steps, less one step).
      const auto& t = whole.column("time_s");
      const auto& steps = whole.column("step");
      double t_k = 0.0;
      for (std::size_t i = 0; i < steps.size(); ++i)
        if (steps[i] == continued_step) t_k = t[i];
      std::snprintf(buf, sizeof buf, "continued_at_s = %.9g\n", t_k);
      gp += buf;
    }
    gp += std::string("is_limit_cycle = ") + (r.kind == ResponseKind::kLimitCycle && r.have_lco ? "1" : "0") + "\n";
    if (r.have_lco) {
      std::snprintf(buf, sizeof buf, "lco_amplitude = %.9g\nlco_mean = %.9g\n", r.lco.amplitude, r.lco.mean);
      gp += buf;
    }
    aero::io::write_file_atomic(dir + "/plot_labels.gp", gp);

    std::printf("%s\n", r.verdict.c_str());
    if (continued_step > 0)
      std::printf("  %s: %zu samples of %s, the steps after %d (the %zu before are those of %s, which this run "
                  "continues from step %d)\n",
                  h.path.c_str(), h.rows(), r.signal.c_str(), continued_step, whole.rows() - h.rows(),
                  continued_dir.c_str(), continued_step);
    else
      std::printf("  %s: %zu samples of %s\n", h.path.c_str(), h.rows(), r.signal.c_str());
    std::printf("  growth-rate fit over [%.4g, %.4g] s: %s\n", r.window_start_s, r.window_end_s, r.window_reason.c_str());
    if (r.have_oscillation)
      std::printf("  matrix pencil there (%d samples, decimation %d): growth rate %+.4g 1/s, frequency %.4g Hz, "
                  "damping ratio %.3g, %.2g cycles\n",
                  r.window_samples, r.decimation, r.dominant.growth_rate_per_s, r.dominant.frequency_Hz,
                  r.dominant.damping_ratio, (r.window_end_s - r.window_start_s) * r.dominant.frequency_Hz);
    else
      std::printf("  no oscillation found in the window: %s\n", r.oscillation_message.c_str());
    if (r.have_lco)
      std::printf("  last %d cycles: amplitude %.6g +- %.2g, frequency %.6g +- %.2g Hz, drift %.3g (%s)\n",
                  r.lco.cycles_used, r.lco.amplitude, r.lco.amplitude_uncertainty, r.lco.frequency_Hz,
                  r.lco.frequency_uncertainty_Hz, r.lco.relative_drift, r.lco.settled ? "settled" : "NOT settled");
    else
      std::printf("  no estimate over the last cycles: %s\n", r.lco_message.c_str());
    std::printf("  written: %s (\"verdict\", \"postprocess\"), %s/response.csv, %s/envelope.csv\n", summary.c_str(),
                dir.c_str(), dir.c_str());
    return 0;
  } catch (const aero::cli::UsageError& e) {
    std::fprintf(stderr, "%spostprocess: error: %s\n", cli.usage().c_str(), e.what());
    return 2;
  } catch (const aero::io::FileError& e) {
    std::fprintf(stderr, "postprocess: error: %s\n", e.what());
    return e.kind() == aero::ExitCode::output ? aero::code(aero::ExitCode::output) : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "postprocess: error: %s\n", e.what());
    return 2;
  } catch (...) {
    std::fprintf(stderr, "postprocess: error: an exception of unknown type (a defect of the tool: please report it)\n");
    return 1;
  }
}
