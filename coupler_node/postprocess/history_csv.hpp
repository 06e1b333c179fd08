#pragma once
// Reading history.csv (loop/run_outputs.hpp): a header line of column names, then one line of
// numbers per committed step. Every malformed input is an error naming the file, the line and
// what is wrong.
#include <string>
#include <vector>

namespace aero::coupler {

struct History {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  ///< values[c][row]

  /// The column named `name`; throws std::runtime_error listing the columns when absent.
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
};

/// The rows of `h` whose `step` column is > `step` (a continuation from step `step`: the steps
/// this run computed; docs/coupling.md section 6). Throws std::runtime_error when h has no `step`
/// column.
History rows_after_step(const History& h, int step);

/// Throws std::runtime_error: file missing/unreadable, empty, a line with another number of
/// fields than the header, a field that is not a finite number (line and column named).
History read_history_csv(const std::string& path);

}  // namespace aero::coupler
