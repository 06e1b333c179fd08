#include "common/log/log.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <stdexcept>

namespace aero::log {

namespace {
std::mutex g_mutex;
std::string g_node = "aeroelastic";
Level g_level = Level::info;
std::ofstream g_file;

const char* name(Level l) {
  switch (l) {
    case Level::debug: return "DEBUG";
    case Level::info: return "INFO ";
    case Level::warn: return "WARN ";
    default: return "ERROR";
  }
}

std::string timestamp() {
  using namespace std::chrono;
  const auto now = system_clock::now();
  const std::time_t t = system_clock::to_time_t(now);
  const auto ms = duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}
}  // namespace

void set_node(std::string node) {
  std::lock_guard lock(g_mutex);
  g_node = std::move(node);
}

void set_level(Level level) {
  std::lock_guard lock(g_mutex);
  g_level = level;
}

void set_file(const std::string& path) {
  std::lock_guard lock(g_mutex);
  if (g_file.is_open()) g_file.close();
  if (path.empty()) return;
  g_file.open(path, std::ios::app);
  if (!g_file) throw std::runtime_error("cannot open log file " + path + " for writing");
}

void write(Level level, std::string_view message) {
  std::lock_guard lock(g_mutex);
  if (level < g_level) return;
  const std::string line = timestamp() + " [" + g_node + "] " + name(level) + " " + std::string(message) + "\n";
  std::cerr << line << std::flush;
  if (g_file.is_open()) g_file << line << std::flush;
}

}  // namespace aero::log
