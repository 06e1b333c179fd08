#include "common/config/config_reader.hpp"
#include <algorithm>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace aero::config {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  std::string s = o.str();
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

// A TOML basic string: quotes, backslashes and control characters escaped, so that the resolved
// configuration stays one key a line and parses back to the same value.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      q += buf;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

std::string show(const toml::node& n) {
  std::ostringstream o;
  if (auto s = n.as_string()) o << quoted(s->get());
  else if (n.is_table()) o << "{...}";
  else n.visit([&](auto&& v) { o << v; });
  return o.str();
}

}  // namespace

bool Range::contains(double v) const {
  // inf and nan are never valid values, also where a bound is infinite: "(0, inf)" means every
  // positive finite number.
  if (!std::isfinite(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  std::ostringstream o;
  o << (lo_open || std::isinf(lo) ? "(" : "[");
  if (std::isinf(lo)) o << "-inf";
  else o << lo;
  o << ", ";
  if (std::isinf(hi)) o << "inf";
  else o << hi;
  o << (hi_open || std::isinf(hi) ? ")" : "]");
  return o.str();
}

SectionReader::SectionReader(const toml::table* table, std::string file, std::string section)
    : table_(table), file_(std::move(file)), section_(std::move(section)) {}

const toml::node* SectionReader::find(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  if (!table_) return nullptr;
  return table_->get(key);
}

std::string SectionReader::where(std::string_view key) const {
  std::ostringstream o;
  o << file_;
  if (table_) {
    if (const toml::node* n = table_->get(key)) {
      if (n->source().begin.line > 0) o << ":" << n->source().begin.line;
      else o << " (--set on the command line)";
    }
  }
  o << ": [" << section_ << "] " << key;
  return o.str();
}

void SectionReader::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(where(key) + ": " + what);
}

void SectionReader::check_range(std::string_view key, double v, const Range& range) const {
  if (!range.contains(v)) {
    std::ostringstream o;
    o.precision(12);
    if (!std::isfinite(v)) o << "value " << v << " is not a finite number: give a finite number in " << range.describe();
    else o << "value " << v << " is out of range: it must lie in " << range.describe();
    fail(key, o.str());
  }
}

void SectionReader::record(std::string_view key, std::string toml_value) {
  resolved_.emplace_back(std::string(key), std::move(toml_value));
}

double SectionReader::get_double(std::string_view key, double default_value, Range range) {
  const toml::node* n = find(key);
  double v = default_value;
  if (n) {
    if (auto f = n->as_floating_point()) v = f->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    else fail(key, "expected a number, got " + type_name(*n) + " " + show(*n));
  }
  check_range(key, v, range);
  record(key, num(v));
  return v;
}

double SectionReader::require_double(std::string_view key, Range range) {
  if (!find(key)) fail(key, "required key is missing: add `" + std::string(key) + " = <number>` to [" + section_ + "]");
  return get_double(key, 0.0, range);
}

std::int64_t SectionReader::get_int(std::string_view key, std::int64_t default_value, Range range) {
  const toml::node* n = find(key);
  std::int64_t v = default_value;
  if (n) {
    if (auto i = n->as_integer()) v = i->get();
    else fail(key, "expected an integer, got " + type_name(*n) + " " + show(*n));
  }
  check_range(key, static_cast<double>(v), range);
  record(key, std::to_string(v));
  return v;
}

std::int64_t SectionReader::require_int(std::string_view key, Range range) {
  if (!find(key)) fail(key, "required key is missing: add `" + std::string(key) + " = <integer>` to [" + section_ + "]");
  return get_int(key, 0, range);
}

bool SectionReader::get_bool(std::string_view key, bool default_value) {
  const toml::node* n = find(key);
  bool v = default_value;
  if (n) {
    if (auto b = n->as_boolean()) v = b->get();
    else fail(key, "expected true or false, got " + type_name(*n) + " " + show(*n));
  }
  record(key, v ? "true" : "false");
  return v;
}

std::string SectionReader::get_string(std::string_view key, std::string default_value) {
  const toml::node* n = find(key);
  std::string v = std::move(default_value);
  if (n) {
    if (auto s = n->as_string()) v = s->get();
    else fail(key, "expected a string, got " + type_name(*n) + " " + show(*n));
  }
  record(key, quoted(v));
  return v;
}

std::string SectionReader::require_string(std::string_view key) {
  if (!find(key)) fail(key, "required key is missing: add `" + std::string(key) + " = \"...\"` to [" + section_ + "]");
  return get_string(key, "");
}

std::string SectionReader::get_choice(std::string_view key, std::string default_value,
                                      const std::vector<std::string>& choices) {
  const std::size_t before = resolved_.size();
  std::string v = get_string(key, std::move(default_value));
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    resolved_.resize(before);
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + quoted(c);
    std::string hint;
    if (auto m = closest_match(v, choices); !m.empty()) hint = " (did you mean " + quoted(m) + "?)";
    fail(key, "value " + quoted(v) + " is not one of " + list + hint);
  }
  return v;
}

std::vector<double> SectionReader::get_double_array(std::string_view key, std::vector<double> default_value,
                                                    Range range, std::size_t length) {
  const toml::node* n = find(key);
  std::vector<double> v = std::move(default_value);
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of numbers, got " + type_name(*n) + " " + show(*n));
    v.clear();
    for (const auto& e : *a) {
      if (auto f = e.as_floating_point()) v.push_back(f->get());
      else if (auto i = e.as_integer()) v.push_back(static_cast<double>(i->get()));
      else fail(key, "expected an array of numbers, but an element is " + type_name(e) + " " + show(e));
    }
  }
  if (length != 0 && v.size() != length)
    fail(key, "expected " + std::to_string(length) + " numbers, got " + std::to_string(v.size()));
  if (length == 0 && v.empty()) fail(key, "expected a non-empty array of numbers");
  std::string text = "[";
  for (std::size_t k = 0; k < v.size(); ++k) {
    check_range(key, v[k], range);
    text += (k ? ", " : "") + num(v[k]);
  }
  record(key, text + "]");
  return v;
}

std::vector<std::int64_t> SectionReader::get_int_array(std::string_view key, std::vector<std::int64_t> default_value,
                                                       Range range, std::size_t length) {
  const toml::node* n = find(key);
  std::vector<std::int64_t> v = std::move(default_value);
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of integers, got " + type_name(*n) + " " + show(*n));
    v.clear();
    for (const auto& e : *a) {
      if (auto i = e.as_integer()) v.push_back(i->get());
      else fail(key, "expected an array of integers, but an element is " + type_name(e) + " " + show(e));
    }
  }
  if (length != 0 && v.size() != length)
    fail(key, "expected " + std::to_string(length) + " integers, got " + std::to_string(v.size()));
  if (length == 0 && v.empty()) fail(key, "expected a non-empty array of integers");
  std::string text = "[";
  for (std::size_t k = 0; k < v.size(); ++k) {
    check_range(key, static_cast<double>(v[k]), range);
    text += (k ? ", " : "") + std::to_string(v[k]);
  }
  record(key, text + "]");
  return v;
}

bool SectionReader::has(std::string_view key) { return find(key) != nullptr; }

void SectionReader::declare(std::string_view key) { find(key); }

void SectionReader::finish() const {
  if (!table_) return;
  std::string errors;
  for (const auto& [k, node] : *table_) {
    const std::string key(k.str());
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    const auto line = node.source().begin.line;
    std::string msg = file_ + (line > 0 ? ":" + std::to_string(line) : std::string(" (--set on the command line)")) +
                      ": [" + section_ + "] " + key + ": unknown key";
    if (auto m = closest_match(key, known_); !m.empty()) msg += " (did you mean '" + m + "'?)";
    else msg += " (remove it; see docs/configuration.md for the keys of [" + section_ + "])";
    errors += (errors.empty() ? "" : "\n") + msg;
  }
  if (!errors.empty()) throw ConfigError(errors);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string();
}

}  // namespace aero::config
