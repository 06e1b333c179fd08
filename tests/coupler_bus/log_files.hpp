#pragma once
// Reading what the nodes leave in a run folder, for the tests that drive scripts/run.sh.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace aero::test {

/// The whole file (empty if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Seconds since the epoch of the timestamp of the first log line holding `marker`
/// (log/log.hpp: 2026-12-14T23:19:04.123Z ...); NaN when there is none.
inline double stamp_of(const std::string& log, const std::string& marker) {
  const auto at = log.find(marker);
  if (at == std::string::npos) return NAN;
  const auto bol = log.rfind('\n', at);
  const std::string line = log.substr(bol == std::string::npos ? 0 : bol + 1, 23);
  std::tm tm{};
  int ms = 0;
  if (std::sscanf(line.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                  &tm.tm_min, &tm.tm_sec, &ms) != 7)
    return NAN;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<double>(timegm(&tm)) + ms * 1e-3;
}

}  // namespace aero::test
