#pragma once
// Response analysis of a coupled run's history (scripts/postprocess.sh; docs/coupling.md
// section 5): from the trailing-edge tip displacement (default column tip_uz_m) of history.csv,
//   - the growth or decay rate sigma [1/s] and frequency f [Hz] of the dominant oscillation over
//     a window, by the matrix pencil method (core/analysis/matrix_pencil.hpp); the window's
//     samples are decimated to at most max_samples (the SVD of the Hankel matrix costs O(N^3));
//   - once the amplitude has settled, the LCO amplitude (half peak to peak) and frequency with
//     their uncertainties (core/analysis/lco_estimate.hpp);
//   - the envelope (the local maxima and minima) for the plot.
#include <limits>
#include <string>
#include <vector>

#include "coupler_node/core/analysis/lco_estimate.hpp"
#include "coupler_node/core/analysis/matrix_pencil.hpp"
#include "coupler_node/loop/json_object.hpp"
#include "coupler_node/postprocess/history_csv.hpp"

namespace aero::coupler {

struct ResponseOptions {
  std::string signal = "tip_uz_m";  ///< history column to analyse
  double window_start_s = -std::numeric_limits<double>::infinity();  ///< growth-rate window [s]
  double window_end_s = std::numeric_limits<double>::infinity();
  int max_samples = 600;            ///< decimate the window to at most this many samples [-]
  LcoOptions lco;                   ///< cycles and settled tolerance
};

struct EnvelopePoint {
  double time_s = 0.0;
  double value = 0.0;
  bool upper = true;  ///< a local maximum (else a minimum)
};

struct ResponseReport {
  std::string signal;
  double window_start_s = 0.0, window_end_s = 0.0;  ///< the window used [s]
  int window_samples = 0, decimation = 1;
  bool have_oscillation = false;
  ExponentialMode dominant;          ///< growth rate [1/s], frequency [Hz], amplitude, damping ratio
  std::string oscillation_message;   ///< why there is none, when have_oscillation is false
  bool have_lco = false;             ///< estimate_lco found enough cycles
  LcoEstimate lco;                   ///< amplitude [signal unit], frequency [Hz], uncertainties, settled
  std::string lco_message;           ///< why there is none, when have_lco is false
  std::vector<EnvelopePoint> envelope;
};

/// Throws std::runtime_error when the history lacks time_s or the signal column, or has fewer
/// than 8 samples in the window (naming the file and window).
ResponseReport analyse_response(const History& h, const ResponseOptions& o);

/// The report as a JSON object (the "postprocess" member of summary.json).
std::string report_json(const ResponseReport& r);

}  // namespace aero::coupler
