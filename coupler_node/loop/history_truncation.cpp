#include "coupler_node/loop/history_truncation.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace aero::coupler {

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
}  // namespace

TruncationResult truncate_to_step(const std::string& path, int step) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": not found or unreadable; a restart continues the run folder of the run that "
                             "wrote the checkpoints (give that folder as --run-dir / scripts/run.sh --restart RUN_DIR)");
  TruncationResult r;
  std::string kept, line;
  while (std::getline(in, line)) {
    const long s = leading_step(line);
    // Dropped: later steps, a step number going backwards, and a last line without its newline
    // (a write cut off by a kill).
    if (s > step || (s >= 0 && s < r.last_step) || (s >= 0 && in.eof())) {
      ++r.lines_dropped;
      continue;
    }
    if (s >= 0) {
      ++r.lines_kept;
      r.last_step = static_cast<int>(s);
    }
    kept += line;
    kept += '\n';
  }
  in.close();
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::trunc);
    out << kept;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(part, ec);
      throw std::runtime_error("cannot write " + part + " (disk full? folder writable?); " + path + " left as it was");
    }
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + part + " to " + path + ": " + ec.message());
  return r;
}

}  // namespace aero::coupler
