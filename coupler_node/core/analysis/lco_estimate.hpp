#pragma once
// Limit-cycle amplitude and frequency of a settled oscillation, e.g. the wingtip trailing-edge
// displacement history (paper: LCO amplitude and frequency against dynamic pressure).
//
// Cycles: the signal is cut into cycles at its upward crossings of the mid level
//   m = (max + min) / 2  over the last half of the history,
// with a hysteresis of 10 % of the half range there so that noise does not add crossings; the
// crossing times t_c are interpolated linearly between samples.
// Per cycle c (between consecutive upward crossings):
//   amplitude  a_c = (max_c - min_c) / 2       (half peak to peak; peaks refined by a parabola
//                                               through the extreme sample and its neighbours)
//   period     T_c = t_{c+1} - t_c
// Over the last n cycles (n = options.cycles):
//   A = mean(a_c),  f = 1 / mean(T_c),
//   u_A = sqrt( s_a^2 / n + (drift / 2)^2 ),   drift = |a_last - a_first|,
//   u_f = f * (s_T / sqrt(n)) / mean(T_c),
// s_a and s_T the sample standard deviations; the drift term is a systematic bound for an
// amplitude that is still changing. The signal counts as settled when
//   drift / A <= options.settled_tolerance.
#include <string>
#include <vector>

namespace aero::coupler {

struct LcoOptions {
  int cycles = 5;                   ///< full cycles at the end of the history to use [-]
  double settled_tolerance = 0.02;  ///< largest relative amplitude drift over those cycles [-]
};

struct LcoEstimate {
  bool settled = false;                   ///< drift / A <= settled_tolerance
  int cycles_used = 0;                    ///< n
  double amplitude = 0.0;                 ///< A [units of the signal, e.g. m]
  double amplitude_uncertainty = 0.0;     ///< u_A [same]
  double frequency_Hz = 0.0;              ///< f [Hz]
  double frequency_uncertainty_Hz = 0.0;  ///< u_f [Hz]
  double mean = 0.0;                      ///< mean level of the signal over the cycles used
  double relative_drift = 0.0;            ///< drift / A [-]
};

/// Throws std::invalid_argument when the sizes differ, t is not increasing, a value is not
/// finite, or fewer than options.cycles full cycles are found (the message gives the count).
[[nodiscard]] LcoEstimate estimate_lco(const std::vector<double>& t_s, const std::vector<double>& y,
                                       const LcoOptions& options = {});

}  // namespace aero::coupler
