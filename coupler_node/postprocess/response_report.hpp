#pragma once
// Response analysis of a coupled run's history (scripts/postprocess.sh; docs/coupling.md
// section 5): from the trailing-edge tip displacement (default column tip_uz_m) of history.csv,
//   - the linear part of the response (core/analysis/growth_window.hpp): the window before the
//     amplitude levels off, and whether it levels off;
//   - the growth or decay rate sigma [1/s] and frequency f [Hz] of the dominant oscillation over
//     that window (or the one given), by the matrix pencil method
//     (core/analysis/matrix_pencil.hpp); the window's samples are decimated to at most
//     max_samples (the SVD of the Hankel matrix costs O(N^3));
//   - the LCO amplitude (half peak to peak) and frequency over the last cycles with their
//     uncertainties and whether they have settled (core/analysis/lco_estimate.hpp);
//   - the verdict, what the run shows, in one line:
//       "limit cycle: 4.48 +- 0.02 mm at 33.61 Hz (settled)"   the amplitude levelled off
//       "flutter: growing at +22.9 1/s at 31.3 Hz"             still growing (sigma > 0)
//       "stable: decaying at -17.7 1/s at 24.8 Hz"             decaying (sigma <= 0)
//       "inconclusive: ..."                                    too short, or no oscillation
//   - the envelope (the turning points) for the plot.
#include <limits>
#include <string>
#include <vector>

#include "coupler_node/core/analysis/growth_window.hpp"
#include "coupler_node/core/analysis/lco_estimate.hpp"
#include "coupler_node/core/analysis/matrix_pencil.hpp"
#include "coupler_node/postprocess/history_csv.hpp"
#include "common/io/json_file.hpp"

namespace aero::coupler {

struct ResponseOptions {
  std::string signal = "tip_uz_m";  ///< history column to analyse
  /// Growth-rate window [s]; both infinite (the default): the linear part, found by growth_window.
  double window_start_s = -std::numeric_limits<double>::infinity();
  double window_end_s = std::numeric_limits<double>::infinity();
  int max_samples = 600;       ///< decimate the window to at most this many samples [-]
  LcoOptions lco;              ///< cycles and settled tolerance
  GrowthWindowOptions growth;  ///< how the linear part is found
};

struct EnvelopePoint {
  double time_s = 0.0;
  double value = 0.0;
  bool upper = true;  ///< a local maximum (else a minimum)
};

enum class ResponseKind { kLimitCycle,
                          kFlutter,
                          kStable,
                          kInconclusive };
const char* to_string(ResponseKind k);  ///< "limit-cycle", "flutter", "stable", "inconclusive"

struct ResponseReport {
  std::string signal;
  ResponseKind kind = ResponseKind::kInconclusive;
  std::string verdict;                              ///< the one line above
  GrowthWindow growth;                              ///< the linear part found in the history
  bool window_given = false;                        ///< the window came from the options, not from `growth`
  std::string window_reason;                        ///< why the window is what it is, in words
  double window_start_s = 0.0, window_end_s = 0.0;  ///< the window used [s]
  int window_samples = 0, decimation = 1;
  bool have_oscillation = false;
  ExponentialMode dominant;         ///< growth rate [1/s], frequency [Hz], amplitude, damping ratio
  std::string oscillation_message;  ///< why there is none, when have_oscillation is false
  bool have_lco = false;            ///< estimate_lco found enough cycles
  LcoEstimate lco;                  ///< amplitude [signal unit], frequency [Hz], uncertainties, settled
  std::string lco_message;          ///< why there is none, when have_lco is false
  std::vector<EnvelopePoint> envelope;
};

/// Throws std::runtime_error when the history lacks time_s or the signal column, or has fewer
/// than 8 samples in the window (naming the file and window).
ResponseReport analyse_response(const History& h, const ResponseOptions& o);

/// The report as a JSON object (the "postprocess" member of summary.json).
io::Json report_json(const ResponseReport& r);

/// The figures of the report as two CSV lines (header, values) for response.csv and the
/// flutter sweep's table: response, growth rate and window, frequency, LCO amplitude [mm],
/// frequency, settled.
std::string report_csv(const ResponseReport& r);

}  // namespace aero::coupler
