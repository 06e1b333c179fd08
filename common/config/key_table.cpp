#include "common/config/key_table.hpp"

#include <cmath>
#include <cstdio>

namespace aero::config {

std::string doc_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  // "1e-04" -> "1e-4", "1e+08" -> "1e8"
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent = exponent.substr(1);
  exponent.erase(0, exponent.find_first_not_of('0'));
  return mantissa + "e" + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
}

std::string doc_range(const Range& r) {
  const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
  if (!lo && !hi) return "";
  if (!hi) return (r.lo_open ? "> " : ">= ") + doc_number(r.lo);
  if (!lo) return (r.hi_open ? "< " : "<= ") + doc_number(r.hi);
  return std::string(r.lo_open ? "(" : "[") + doc_number(r.lo) + ", " + doc_number(r.hi) + (r.hi_open ? ")" : "]");
}

}  // namespace aero::config
