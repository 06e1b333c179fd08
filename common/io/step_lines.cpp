#include "common/io/step_lines.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>

#include "common/io/atomic_file.hpp"

namespace aero::io {

namespace {

/// The step number a line starts with, or -1 when it does not start with an integer field.
long leading_step(const std::string& line) {
  if (line.empty() || line[0] < '0' || line[0] > '9') return -1;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(line.c_str(), &end, 10);
  if (errno != 0 || (*end != ',' && *end != ' ' && *end != '\0')) return -1;
  return v;
}

StepLines cut(const std::string& path, long step, std::string* kept) {
  std::ifstream in(path);
  if (!in)
    throw FileError(path, "not found or unreadable; a restart continues the run folder of the run that wrote the "
                          "checkpoints (scripts/run.sh --restart RUN_DIR --from-step K)");
  StepLines r;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) r.header = line;
    first = false;
    const long s = leading_step(line);
    // Dropped: later steps, a step number going backwards, and a last line without its newline
    // (a write cut off by a kill).
    if (s > step || (s >= 0 && s < r.last_step) || (s >= 0 && in.eof())) {
      ++r.lines_dropped;
      continue;
    }
    if (s >= 0) {
      ++r.lines_kept;
      r.last_step = s;
    }
    if (kept) {
      *kept += line;
      *kept += '\n';
    }
  }
  if (in.bad()) throw FileError(path, "cannot be read");
  return r;
}

}  // namespace

StepLines scan_to_step(const std::string& path, long step) { return cut(path, step, nullptr); }

StepLines truncate_to_step(const std::string& path, long step) {
  std::string kept;
  const StepLines r = cut(path, step, &kept);
  write_file_atomic(path, kept);
  return r;
}

}  // namespace aero::io
