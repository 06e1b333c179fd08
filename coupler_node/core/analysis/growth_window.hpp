#pragma once
// The linear part of a response history: where the oscillation still grows (or decays)
// exponentially, before its amplitude levels off into a limit cycle. A growth rate has a meaning
// only there: a damped-exponential fit (the matrix pencil) over a nonlinear limit cycle has none.
//
// Turning points: the extrema of the signal, found with a reversal threshold (a "zigzag"): a
// maximum is confirmed once the signal has fallen from it by more than reversal_fraction times
// the rise that led to it (and the same for a minimum), so that small wiggles of higher modes
// are not taken as half cycles. Peaks are refined by the parabola through the extreme sample and
// its neighbours. The start of the history is not a turning point.
// Half cycle i: between turning points i and i+1; its swing S_i = |v_{i+1} - v_i| (peak to peak,
// independent of a mean offset) at the time tau_i = (t_i + t_{i+1}) / 2.
// Rates: the least-squares slope of ln S_i against tau_i [1/s] over a set of half cycles:
//   late rate  r_L over the last `late_half_cycles` half cycles, with level S_L = their mean swing;
//   early rate r_E over the half cycles from the first up to the one whose swing first reaches
//              half_level * S_L (growth) or falls to S_L / half_level (decay), at least three.
// Classification:
//   levelled:  |ln(S_L / S_0)| < ln(1 + constant_tolerance): the same swing from the first half
//              cycle to the last (neither growth nor decay; the whole history is the window);
//   growing:   S_L > S_0 and r_L >= still_linear_ratio * r_E  (exponential to the end: the
//              window is the whole history);
//   decaying:  S_L < S_0 and r_L <= still_linear_ratio * r_E  (the same, for decay);
//   levelled:  |r_L| < levelled_ratio * |r_E|: the window ends at the end of that half cycle;
//   slowing:   in between (the amplitude starts to level off but has not yet): same window end,
//              trend growing or decaying;
//   undetermined: fewer than 2 * late_half_cycles half cycles.
// For the Stuart-Landau envelope a' = sigma a (1 - a^2/A^2) of a supercritical Hopf bifurcation
// the local rate at a = A/2 is 0.75 sigma: the window keeps the part within 25 % of the
// linear rate.
#include <string>
#include <vector>

namespace aero::coupler {

struct TurningPoint {
  double time_s = 0.0;
  double value = 0.0;
  bool maximum = true;
};

struct HalfCycle {
  double time_s = 0.0;  ///< tau_i [s]
  double swing = 0.0;   ///< S_i, peak to peak [units of the signal]
  double end_s = 0.0;   ///< time of the turning point that ends it [s]
};

enum class EnvelopeTrend { kGrowing,
                           kDecaying,
                           kLevelled,
                           kUndetermined };
const char* to_string(EnvelopeTrend t);

struct GrowthWindowOptions {
  double reversal_fraction = 0.1;    ///< zigzag threshold, fraction of the last leg [-]
  int late_half_cycles = 4;          ///< half cycles of the late rate and level [-]
  double half_level = 0.5;           ///< early part: swings up to this fraction of S_L [-]
  double levelled_ratio = 0.25;      ///< |r_L| / |r_E| below this: levelled [-]
  double still_linear_ratio = 0.75;  ///< r_L / r_E above this: exponential to the end [-]
  double constant_tolerance = 0.02;  ///< |S_L / S_0 - 1| below about this: constant amplitude [-]
};

struct GrowthWindow {
  double start_s = 0.0, end_s = 0.0;  ///< the linear part [s]
  EnvelopeTrend trend = EnvelopeTrend::kUndetermined;
  bool slowing = false;           ///< the window was cut short of the end (not levelled yet)
  int half_cycles = 0;            ///< half cycles in the whole history
  int window_half_cycles = 0;     ///< half cycles ending inside the window
  double early_rate_per_s = 0.0;  ///< r_E [1/s]
  double late_rate_per_s = 0.0;   ///< r_L [1/s]
  double late_swing = 0.0;        ///< S_L, peak to peak [units of the signal]
  std::string reason;             ///< why the window ends where it does, in words
};

/// Throws std::invalid_argument when the sizes differ or t does not increase.
std::vector<TurningPoint> turning_points(const std::vector<double>& t_s, const std::vector<double>& y,
                                         double reversal_fraction = 0.1);
std::vector<HalfCycle> half_cycles(const std::vector<TurningPoint>& points);

/// The linear part of the history (t_s increasing). Throws std::invalid_argument as above.
GrowthWindow growth_window(const std::vector<double>& t_s, const std::vector<double>& y,
                           const GrowthWindowOptions& options = {});

}  // namespace aero::coupler
