#include "coupler_node/postprocess/history_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace aero::coupler {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) f.pop_back();
    while (!f.empty() && f.front() == ' ') f.erase(f.begin());
    out.push_back(f);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}
}  // namespace

History rows_after_step(const History& h, int step) {
  const std::vector<double>& steps = h.column("step");
  History out;
  out.path = h.path;
  out.columns = h.columns;
  out.values.resize(h.values.size());
  for (std::size_t r = 0; r < steps.size(); ++r) {
    if (!(steps[r] > step)) continue;
    for (std::size_t c = 0; c < h.values.size(); ++c) out.values[c].push_back(h.values[c][r]);
  }
  return out;
}

const std::vector<double>& History::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return values[c];
  std::string list;
  for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
  throw std::runtime_error(path + ": no column '" + name + "' (the columns are: " + list + ")");
}

History read_history_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot be read (is this a run folder of a coupled run? history.csv is written "
                                    "by coupler_node with [coupler] mode = \"coupled\")");
  History h;
  h.path = path;
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw std::runtime_error(path + ": empty file (expected a header line of column names)");
  h.columns = split(line);
  for (std::size_t c = 0; c < h.columns.size(); ++c)
    if (h.columns[c].empty())
      throw std::runtime_error(path + ":1: column " + std::to_string(c + 1) + " of the header has no name");
  h.values.assign(h.columns.size(), {});
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const auto f = split(line);
    if (f.size() != h.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + std::to_string(f.size()) +
                               " fields where the header has " + std::to_string(h.columns.size()) +
                               " (truncated or malformed line)");
    for (std::size_t c = 0; c < f.size(); ++c) {
      double v = 0.0;
      const char* b = f[c].data();
      const char* e = b + f[c].size();
      const auto r = std::from_chars(b, e, v);
      if (f[c].empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column '" + h.columns[c] + "': '" + f[c] +
                                 "' is not a finite number");
      h.values[c].push_back(v);
    }
  }
  return h;
}

}  // namespace aero::coupler
