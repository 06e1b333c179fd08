#pragma once
// Typed, validated reading of one TOML section. Every key is declared where it is read, with its
// type, range and default (in the manner of deal.II's Patterns); required keys are required, and
// finish() rejects every key that was not read, with a "did you mean" suggestion.
//
// Call order: construct, read every key (get / require / choice ...), then finish().
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/config/config_error.hpp"

#include <toml++/toml.h>

namespace aero::config {

/// An interval for a numeric key; bounds are inclusive unless marked open.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }

  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;  ///< e.g. "(0, inf)" or "[-1, 0.5)"
};

/// Reads the keys of one table `section` of the file `file`. A missing section reads as empty
/// (so that all-default sections may be omitted).
class SectionReader {
 public:
  SectionReader(const toml::table* table, std::string file, std::string section);

  double get_double(std::string_view key, double default_value, Range range = Range::any());
  double require_double(std::string_view key, Range range = Range::any());
  std::int64_t get_int(std::string_view key, std::int64_t default_value, Range range = Range::any());
  std::int64_t require_int(std::string_view key, Range range = Range::any());
  bool get_bool(std::string_view key, bool default_value);
  std::string get_string(std::string_view key, std::string default_value);
  std::string require_string(std::string_view key);
  /// A string that must be one of `choices`; the error lists them.
  std::string get_choice(std::string_view key, std::string default_value,
                         const std::vector<std::string>& choices);
  /// An array of numbers, each in `range`; `length` 0 accepts any non-empty length.
  std::vector<double> get_double_array(std::string_view key, std::vector<double> default_value,
                                       Range range = Range::any(), std::size_t length = 0);
  std::vector<std::int64_t> get_int_array(std::string_view key, std::vector<std::int64_t> default_value,
                                          Range range = Range::any(), std::size_t length = 0);
  /// True when the key is present in the file (it is then also marked as known).
  bool has(std::string_view key);
  /// Marks a key as known without reading it (for keys handled elsewhere).
  void declare(std::string_view key);

  /// Throws ConfigError naming each key of the section that was never read, with the closest
  /// known key as a suggestion. Call after reading every key.
  void finish() const;

  /// The resolved key = value lines (defaults included) in the order read, as TOML text.
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& resolved() const { return resolved_; }
  [[nodiscard]] const std::string& section() const { return section_; }
  [[nodiscard]] const std::string& file() const { return file_; }

  /// "FILE:LINE: [section] key" for messages about a key (LINE omitted when absent from file).
  [[nodiscard]] std::string where(std::string_view key) const;

 private:
  const toml::node* find(std::string_view key);
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  void check_range(std::string_view key, double v, const Range& range) const;
  void record(std::string_view key, std::string toml_value);

  const toml::table* table_;
  std::string file_;
  std::string section_;
  std::vector<std::string> known_;
  std::vector<std::pair<std::string, std::string>> resolved_;
};

/// Levenshtein edit distance (for "did you mean").
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate closest to `word`, or empty when none is close (distance > max(2, |word|/3)).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace aero::config
