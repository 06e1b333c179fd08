#pragma once
// A flat view of one JSON object for summary.json: its top-level members as (key, raw JSON text
// of the value), in order. Enough to merge sections written by different tools (the coupler
// writes the run's figures, scripts/postprocess.sh adds "postprocess") without a JSON library:
// values are kept verbatim, only the top level is parsed (strings, nesting and escapes are
// skipped correctly). Written atomically (temporary file in the same folder, then rename).
#include <string>
#include <utility>
#include <vector>

namespace aero::coupler {

class JsonObject {
 public:
  /// Parses the text of one JSON object. Throws std::runtime_error naming `what` and the
  /// offset when the text is not an object of "key": value members.
  static JsonObject parse(const std::string& text, const std::string& what);
  /// Reads and parses `path` (std::runtime_error naming it when unreadable or malformed).
  static JsonObject read(const std::string& path);

  /// Sets member `key` to the raw JSON `value` (replacing it in place if present).
  void set_raw(const std::string& key, const std::string& value);
  void set(const std::string& key, double value);
  void set(const std::string& key, long value);
  void set(const std::string& key, int value) { set(key, static_cast<long>(value)); }
  void set(const std::string& key, bool value);
  void set_string(const std::string& key, const std::string& value);
  [[nodiscard]] const std::string* find(const std::string& key) const;
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& members() const { return members_; }

  /// Pretty text: one member a line, nested values verbatim.
  [[nodiscard]] std::string text(int indent = 2) const;
  /// Writes text() to `path` atomically (io/atomic_file.hpp): a reader sees the old or the new
  /// file, never a half-written one. Throws io::FileError naming the path.
  void write_atomic(const std::string& path) const;

 private:
  std::vector<std::pair<std::string, std::string>> members_;
};

/// `s` as a JSON string literal (quotes, backslash, control characters escaped).
std::string json_quote(const std::string& s);
/// A number as JSON (non-finite values as null, JSON has no NaN), 17 significant digits.
std::string json_number(double v);

}  // namespace aero::coupler
