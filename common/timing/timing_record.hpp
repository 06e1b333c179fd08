#pragma once
// Wall-clock timing of named stages, and the one-line record in which a physics node tells the
// coupler what it did with its time between two of its Status answers (docs/performance.md,
// docs/protocol.md "Timing record"). The record is the text of Status.message:
//
//   timing wait_s=0.0123 work_s=0.4512 flow_s=0.4103 grid_s=0.0211
//
// "timing" then space-separated key=value pairs; keys [a-z0-9_]+, values decimal numbers.
// Keys ending in _s are wall-clock seconds [s], the others counts [-]. Every record has
//   wait_s  the time the node waited for the command and its input data (idle) [s]
//   work_s  the time from having both to just before it wrote its answer [s]
// and the named stages of work_s that the node measures itself (work_s minus their sum is the
// node's unitemised remainder). Nothing here does I/O; the clock is std::chrono::steady_clock.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aero::timing {

using Clock = std::chrono::steady_clock;

/// Wall-clock seconds from t0 to now [s].
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Named values [s or -], in the order of their first add(); add() to a present name adds to it.
class StageTimes {
 public:
  void add(std::string_view name, double value);
  /// The value of `name`, 0 when absent.
  [[nodiscard]] double get(std::string_view name) const;
  [[nodiscard]] bool has(std::string_view name) const;
  [[nodiscard]] bool empty() const { return entries_.empty(); }
  void clear() { entries_.clear(); }
  [[nodiscard]] const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, double>> entries_;
};

/// "timing k=v k=v ..." with 6 significant digits (1 us of a second's stage).
[[nodiscard]] std::string format_record(const StageTimes& t);
/// The record that `message` starts with, or nullopt when it holds none or a malformed one
/// (a node that sends no record is not an error: its time is then not itemised).
[[nodiscard]] std::optional<StageTimes> parse_record(const std::string& message);

/// What a node measures between two of its Status answers. Call order per command:
///   begin_wait() before waiting for the command; work_started() once the command and its data
///   are in hand; stage(...) for each measured piece; record() just before writing the answer
///   (its data sample, then the Status with the record as its message).
class NodeTimer {
 public:
  void begin_wait() { t_wait_ = Clock::now(); }
  void work_started() { t_work_ = Clock::now(); }
  /// Adds `seconds` to stage `name` of the current work.
  void stage(std::string_view name, double seconds) { stages_.add(name, seconds); }
  /// The record of the current command: wait_s, work_s, then the stages; clears the stages.
  [[nodiscard]] std::string record();

 private:
  Clock::time_point t_wait_ = Clock::now(), t_work_ = Clock::now();
  StageTimes stages_;
};

}  // namespace aero::timing
