#pragma once
// A text file that grows by whole lines (history.csv, iterations.log, fluid_history.csv): lines
// are collected in memory and go to the file with one write(2) of whole lines each flush (and
// when 64 KiB are pending), so that a process killed at any moment leaves only complete lines.
// When a write fails (disk full), the file is cut back to its last complete line and an
// io::FileError names it.
#include <string>
#include <string_view>

namespace aero::io {

class LineFile {
 public:
  enum class Mode { fresh,
                    append };
  /// Opens `path` (fresh: created or emptied; append: created if missing). Throws FileError.
  LineFile(const std::string& path, Mode mode);
  ~LineFile();  ///< flushes; errors then are dropped (call flush() to see them)
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  /// Adds one line (its newline is added).
  void line(std::string_view text);
  /// Writes the pending lines. Throws FileError (the file then ends with its last whole line).
  void flush();

  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_, pending_;
  int fd_ = -1;
};

}  // namespace aero::io
