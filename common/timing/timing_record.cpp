#include "common/timing/timing_record.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace aero::timing {

namespace {
constexpr std::string_view kTag = "timing";

bool valid_key(std::string_view k) {
  if (k.empty()) return false;
  for (const char c : k)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}
}  // namespace

void StageTimes::add(std::string_view name, double value) {
  for (auto& [k, v] : entries_)
    if (k == name) {
      v += value;
      return;
    }
  entries_.emplace_back(std::string(name), value);
}

double StageTimes::get(std::string_view name) const {
  for (const auto& [k, v] : entries_)
    if (k == name) return v;
  return 0.0;
}

bool StageTimes::has(std::string_view name) const {
  for (const auto& [k, v] : entries_)
    if (k == name) return true;
  return false;
}

std::string format_record(const StageTimes& t) {
  std::string out(kTag);
  char buf[32];
  for (const auto& [k, v] : t.entries()) {
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out += ' ';
    out += k;
    out += '=';
    out += buf;
  }
  return out;
}

std::optional<StageTimes> parse_record(const std::string& message) {
  const std::string_view m(message);
  if (m.substr(0, kTag.size()) != kTag || (m.size() > kTag.size() && m[kTag.size()] != ' ')) return std::nullopt;
  StageTimes t;
  std::size_t pos = kTag.size();
  while (pos < m.size()) {
    while (pos < m.size() && m[pos] == ' ') ++pos;
    if (pos == m.size()) break;
    std::size_t end = m.find(' ', pos);
    if (end == std::string_view::npos) end = m.size();
    const std::string_view item = m.substr(pos, end - pos);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || !valid_key(item.substr(0, eq))) return std::nullopt;
    const std::string value(item.substr(eq + 1));
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if (value.empty() || stop != value.c_str() + value.size() || !std::isfinite(v)) return std::nullopt;
    t.add(item.substr(0, eq), v);
    pos = end;
  }
  return t;
}

std::string NodeTimer::record() {
  const Clock::time_point now = Clock::now();
  StageTimes t;
  t.add("wait_s", std::chrono::duration<double>(t_work_ - t_wait_).count());
  t.add("work_s", std::chrono::duration<double>(now - t_work_).count());
  for (const auto& [k, v] : stages_.entries()) t.add(k, v);
  stages_.clear();
  return format_record(t);
}

}  // namespace aero::timing
