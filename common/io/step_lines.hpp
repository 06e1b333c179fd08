#pragma once
// Restart of the per-step text files of a run folder (history.csv, iterations.log,
// fluid_history.csv): the file cut back to the restart step k, so that the continued run appends
// to exactly the lines of steps 1..k. A line whose first field is a step number (an integer,
// then ',' or ' ' or the end of the line) is kept when that step is <= k; other lines (headers,
// '#' comments) are kept. Lines a kill can leave are dropped too: a last line without its
// newline, and a step line whose step is below the one before it. The file is rewritten
// atomically (io/atomic_file.hpp): either the old or the cut file.
#include <string>

namespace aero::io {

struct StepLines {
  long lines_kept = 0;     ///< step lines kept
  long lines_dropped = 0;  ///< step lines dropped (steps > k, out of order, cut off)
  long last_step = 0;      ///< step of the last line kept (0: none)
  std::string header;      ///< the first line of the file (without its newline)
};

/// What truncate_to_step would keep of `path`, without changing it. Throws io::FileError
/// naming the file when it is missing or unreadable.
StepLines scan_to_step(const std::string& path, long step);

/// Cuts `path` to the steps <= `step` (atomically). Throws io::FileError naming the file when
/// it is missing or cannot be rewritten (then it is left as it was).
StepLines truncate_to_step(const std::string& path, long step);

}  // namespace aero::io
