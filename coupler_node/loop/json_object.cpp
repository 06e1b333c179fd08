#include "coupler_node/loop/json_object.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace aero::coupler {

namespace {
[[noreturn]] void malformed(const std::string& what, std::size_t at, const std::string& why) {
  throw std::runtime_error(what + ": not a JSON object (" + why + " at character " + std::to_string(at) + ")");
}

void skip_ws(const std::string& s, std::size_t& i) {
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
}

/// Index one past the end of the string literal starting at s[i] == '"'.
std::size_t end_of_string(const std::string& s, std::size_t i, const std::string& what) {
  for (std::size_t j = i + 1; j < s.size(); ++j) {
    if (s[j] == '\\') ++j;
    else if (s[j] == '"') return j + 1;
  }
  malformed(what, i, "unterminated string");
}

/// Index one past the end of the value starting at s[i] (object, array, string or scalar).
std::size_t end_of_value(const std::string& s, std::size_t i, const std::string& what) {
  if (i >= s.size()) malformed(what, i, "missing value");
  if (s[i] == '"') return end_of_string(s, i, what);
  if (s[i] == '{' || s[i] == '[') {
    int depth = 0;
    for (std::size_t j = i; j < s.size(); ++j) {
      if (s[j] == '"') { j = end_of_string(s, j, what) - 1; continue; }
      if (s[j] == '{' || s[j] == '[') ++depth;
      if (s[j] == '}' || s[j] == ']') {
        if (--depth == 0) return j + 1;
      }
    }
    malformed(what, i, "unbalanced brackets");
  }
  std::size_t j = i;
  while (j < s.size() && s[j] != ',' && s[j] != '}' && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
  if (j == i) malformed(what, i, "missing value");
  return j;
}
}  // namespace

JsonObject JsonObject::parse(const std::string& s, const std::string& what) {
  JsonObject o;
  std::size_t i = 0;
  skip_ws(s, i);
  if (i >= s.size() || s[i] != '{') malformed(what, i, "expected '{'");
  ++i;
  skip_ws(s, i);
  if (i < s.size() && s[i] == '}') return o;
  for (;;) {
    skip_ws(s, i);
    if (i >= s.size() || s[i] != '"') malformed(what, i, "expected a key");
    const std::size_t ke = end_of_string(s, i, what);
    std::string key = s.substr(i + 1, ke - i - 2);
    i = ke;
    skip_ws(s, i);
    if (i >= s.size() || s[i] != ':') malformed(what, i, "expected ':'");
    ++i;
    skip_ws(s, i);
    const std::size_t ve = end_of_value(s, i, what);
    o.members_.emplace_back(std::move(key), s.substr(i, ve - i));
    i = ve;
    skip_ws(s, i);
    if (i < s.size() && s[i] == ',') { ++i; continue; }
    if (i < s.size() && s[i] == '}') break;
    malformed(what, i, "expected ',' or '}'");
  }
  ++i;
  skip_ws(s, i);
  if (i != s.size()) malformed(what, i, "text after the object");
  return o;
}

JsonObject JsonObject::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

void JsonObject::set_raw(const std::string& key, const std::string& value) {
  for (auto& m : members_)
    if (m.first == key) {
      m.second = value;
      return;
    }
  members_.emplace_back(key, value);
}
void JsonObject::set(const std::string& key, double v) { set_raw(key, json_number(v)); }
void JsonObject::set(const std::string& key, long v) { set_raw(key, std::to_string(v)); }
void JsonObject::set(const std::string& key, bool v) { set_raw(key, v ? "true" : "false"); }
void JsonObject::set_string(const std::string& key, const std::string& v) { set_raw(key, json_quote(v)); }

const std::string* JsonObject::find(const std::string& key) const {
  for (const auto& m : members_)
    if (m.first == key) return &m.second;
  return nullptr;
}

std::string JsonObject::text(int indent) const {
  std::string out = "{\n";
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (std::size_t k = 0; k < members_.size(); ++k) {
    out += pad + json_quote(members_[k].first) + ": " + members_[k].second;
    out += k + 1 < members_.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

void JsonObject::write_atomic(const std::string& path) const { io::write_file_atomic(path, text()); }

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace aero::coupler
