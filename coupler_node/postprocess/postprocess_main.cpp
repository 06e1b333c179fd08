// postprocess RUN_DIR [options]: the response analysis of a coupled run (response_report.hpp).
// Reads RUN_DIR/history.csv; writes RUN_DIR/envelope.csv (time_s,value,upper) for the plot and
// merges a "postprocess" member into RUN_DIR/summary.json (atomic; created if absent); prints
// the figures. Called by scripts/postprocess.sh, which also draws the PNG plots.
// Exit status: 0 done, 2 bad arguments or a missing/malformed history.csv.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "coupler_node/loop/json_object.hpp"
#include "coupler_node/postprocess/response_report.hpp"

namespace {

const char* kUsage =
    "usage: postprocess RUN_DIR [--signal COLUMN] [--window T0 T1] [--cycles N] [--settled-tolerance X]\n"
    "                   [--max-samples N]\n"
    "  --signal COLUMN          history.csv column to analyse (default tip_uz_m, the trailing-edge tip z [m])\n"
    "  --window T0 T1           time window of the growth-rate fit [s] (default: the whole history)\n"
    "  --cycles N               cycles at the end used for the LCO amplitude and frequency (default 5)\n"
    "  --settled-tolerance X    largest relative amplitude drift over those cycles for 'settled' (default 0.02)\n"
    "  --max-samples N          decimate the window to at most N samples for the matrix pencil (default 600)\n";

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') throw std::invalid_argument(flag + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace aero::coupler;
  try {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
      std::fputs(kUsage, argc < 2 ? stderr : stdout);
      return argc < 2 ? 2 : 0;
    }
    const std::string dir = argv[1];
    ResponseOptions o;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      const auto need = [&](int n) {
        if (i + n >= argc) throw std::invalid_argument(a + " needs " + std::to_string(n) + " value(s)");
      };
      if (a == "--signal") { need(1); o.signal = argv[++i]; }
      else if (a == "--window") { need(2); o.window_start_s = number(a, argv[i + 1]); o.window_end_s = number(a, argv[i + 2]); i += 2; }
      else if (a == "--cycles") { need(1); o.lco.cycles = static_cast<int>(number(a, argv[++i])); }
      else if (a == "--settled-tolerance") { need(1); o.lco.settled_tolerance = number(a, argv[++i]); }
      else if (a == "--max-samples") { need(1); o.max_samples = static_cast<int>(number(a, argv[++i])); }
      else throw std::invalid_argument("unknown option '" + a + "'\n" + kUsage);
    }
    if (o.lco.cycles < 1) throw std::invalid_argument("--cycles must be >= 1");
    if (o.max_samples < 8) throw std::invalid_argument("--max-samples must be >= 8");
    if (!(o.window_end_s > o.window_start_s)) throw std::invalid_argument("--window: T1 must be > T0");
    if (!std::filesystem::is_directory(dir)) throw std::invalid_argument(dir + ": not a folder (give the run folder)");

    const History h = read_history_csv(dir + "/history.csv");
    const ResponseReport r = analyse_response(h, o);

    std::string env = "time_s,value,upper\n";
    char buf[96];
    for (const auto& p : r.envelope) {
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%d\n", p.time_s, p.value, p.upper ? 1 : 0);
      env += buf;
    }
    write_file_atomic(dir + "/envelope.csv", env);

    const std::string summary = dir + "/summary.json";
    JsonObject j = std::filesystem::exists(summary) ? JsonObject::read(summary) : JsonObject{};
    j.set_raw("postprocess", report_json(r));
    j.write_atomic(summary);

    std::printf("%s: %zu samples of %s\n", h.path.c_str(), h.rows(), r.signal.c_str());
    if (r.have_oscillation)
      std::printf("matrix pencil over [%g, %g] s (%d samples, decimation %d): growth rate %.6g 1/s, frequency %.6g Hz, "
                  "damping ratio %.4g\n",
                  r.window_start_s, r.window_end_s, r.window_samples, r.decimation, r.dominant.growth_rate_per_s,
                  r.dominant.frequency_Hz, r.dominant.damping_ratio);
    else
      std::printf("no oscillation found in the window: %s\n", r.oscillation_message.c_str());
    if (r.have_lco)
      std::printf("LCO over the last %d cycles: amplitude %.6g +- %.2g, frequency %.6g +- %.2g Hz, %s (drift %.3g)\n",
                  r.lco.cycles_used, r.lco.amplitude, r.lco.amplitude_uncertainty, r.lco.frequency_Hz,
                  r.lco.frequency_uncertainty_Hz, r.lco.settled ? "settled" : "NOT settled", r.lco.relative_drift);
    else
      std::printf("no LCO estimate: %s\n", r.lco_message.c_str());
    std::printf("written: %s (member \"postprocess\"), %s/envelope.csv\n", summary.c_str(), dir.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "postprocess: error: %s\n", e.what());
    return 2;
  }
}
