#pragma once
// Restart (docs/coupling.md section 6): the run folder's per-step files (history.csv,
// iterations.log) cut back to the restart step, so that the continued run appends to exactly the
// lines of steps 1..k. A line whose first field is a step number (an integer) is kept when that
// step is <= k; other lines (the header of history.csv, the '#' header of iterations.log) are
// kept. Lines a kill can leave are dropped too: a last line without its newline, and a step line
// whose step is below the one before it. The file is rewritten through PATH.part + rename: either the old or the cut file.
#include <string>

namespace aero::coupler {

struct TruncationResult {
  long lines_kept = 0;      ///< step lines kept
  long lines_dropped = 0;   ///< step lines of steps > k dropped
  int last_step = 0;        ///< step of the last line kept (0: none)
};

/// Cuts `path` to the steps <= `step`. Throws std::runtime_error naming the file when it is
/// missing or cannot be rewritten.
TruncationResult truncate_to_step(const std::string& path, int step);

}  // namespace aero::coupler
