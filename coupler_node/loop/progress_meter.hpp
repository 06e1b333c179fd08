#pragma once
// How far a coupled run is and how long it will take, for the progress line (docs/coupling.md
// section 5): step k of N, percent, wall time elapsed since the coupler started, the estimated
// time left, and the current amplitude of the trailing-edge tip displacement.
//   time left  = (N - k) * (wall time of the steps done by this launch) / (their number)
//                (the mean rate since the loop started; the steady start and INIT are not steps)
//   amplitude  = (last local maximum - last local minimum) / 2 of the committed tip z history
//                (half peak to peak of the latest half cycle); before the first maximum and
//                minimum, the largest |z| so far.
// Knows nothing of clocks or files: the caller passes the wall time.
#include <string>

namespace aero::coupler {

struct ProgressReport {
  int step = 0, total = 0;       ///< k of N
  double percent = 0.0;          ///< 100 k / N [%]
  double elapsed_s = 0.0;        ///< wall time since the coupler started [s]
  bool have_estimate = false;    ///< a step of this launch is done
  double remaining_s = 0.0;      ///< estimated wall time to step N [s]
  double tip_amplitude_m = 0.0;  ///< see above [m]
};

class ProgressMeter {
 public:
  /// first_step: the first step this launch runs (1, or the restart step + 1); last_step: N;
  /// loop_start_s: the wall time when the loop starts [s], on the clock of update().
  ProgressMeter(int first_step, int last_step, double loop_start_s);
  /// After committed step `step` at wall time now_s [s] with tip z displacement tip_z_m [m].
  ProgressReport update(int step, double now_s, double tip_z_m);

 private:
  int first_step_, last_step_;
  double loop_start_s_;
  int samples_ = 0;
  double y1_ = 0.0, y2_ = 0.0;  ///< the last two tip displacements (y1_ the newer)
  bool have_max_ = false, have_min_ = false;
  double last_max_ = 0.0, last_min_ = 0.0, largest_abs_ = 0.0;
};

/// "45 s", "2 min 05 s", "1 h 07 min".
std::string format_duration(double seconds);

/// "step 250 of 1000 (25 %), 2 min 31 s elapsed, about 7 min 33 s left, tip amplitude 1.23 mm".
std::string progress_text(const ProgressReport& r);

}  // namespace aero::coupler
