#pragma once
// Logging shared by the node mains: one line per message,
//   2026-12-14T20:38:00.123Z [fluid_node] INFO  message
// on stderr, and also appended to a log file when one is set. Thread-safe.
#include <sstream>
#include <string>
#include <string_view>

namespace aero::log {

enum class Level { debug = 0,
                   info = 1,
                   warn = 2,
                   error = 3 };

/// Sets the node name shown on each line (e.g. "fluid_node").
void set_node(std::string node);
/// Messages below `level` are dropped.
void set_level(Level level);
/// Also append every line to `path` (empty: stderr only). Throws std::runtime_error if unwritable.
void set_file(const std::string& path);

void write(Level level, std::string_view message);

/// Concatenates its arguments with operator<< (no format strings: g++ 12 has no <format>).
template <class... Args>
std::string cat(const Args&... args) {
  std::ostringstream o;
  (o << ... << args);
  return o.str();
}

template <class... Args>
void debug(const Args&... a) { write(Level::debug, cat(a...)); }
template <class... Args>
void info(const Args&... a) { write(Level::info, cat(a...)); }
template <class... Args>
void warn(const Args&... a) { write(Level::warn, cat(a...)); }
template <class... Args>
void error(const Args&... a) { write(Level::error, cat(a...)); }

}  // namespace aero::log
