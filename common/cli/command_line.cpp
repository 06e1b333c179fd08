#include "common/cli/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>

namespace aero::cli {

namespace {

/// "--name" of "--name" or "--name=value".
[[nodiscard]] std::string flag_of(const std::string& arg) {
  const auto eq = arg.find('=');
  return eq == std::string::npos ? arg : arg.substr(0, eq);
}

/// The option of `app` named by the long flag `flag` ("--cycles"), or nullptr.
[[nodiscard]] const CLI::Option* long_option(const CLI::App& app, const std::string& flag) {
  if (flag.rfind("--", 0) != 0) return nullptr;
  for (const CLI::Option* o : app.get_options())
    for (const auto& n : o->get_lnames())
      if ("--" + n == flag) return o;
  return nullptr;
}

/// CLI11's "--window: 2 required TEXT missing" and the like, in this tool's words.
[[noreturn]] void rethrow_parse_error(const CLI::App& app, const CLI::ParseError& e) {
  const std::string what = e.what();
  const std::string name = what.rfind("--", 0) == 0 ? what.substr(0, what.find(':')) : "";
  if (dynamic_cast<const CLI::ConversionError*>(&e) && what.find("Could not convert: --") != std::string::npos) {
    const std::string flag = what.substr(what.find("--"), what.find(" =") - what.find("--"));
    throw UsageError(flag + " takes no value");
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && !name.empty()) {
    const CLI::Option* o = long_option(app, name);
    const int n = o != nullptr ? o->get_items_expected_min() : 1;
    throw UsageError(n > 1 ? name + " needs " + std::to_string(n) + " values" : name + " needs a value");
  }
  throw UsageError(what);
}

}  // namespace

void parse_command_line(CLI::App& app, int argc, const char* const* argv, const std::vector<std::string>& may_be_empty) {
  std::vector<std::string> args;
  for (int i = argc - 1; i >= 1; --i) args.emplace_back(argv[i]);  // CLI11 takes them reversed
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    rethrow_parse_error(app, e);
  }
  // A value that is itself one of the flags (the flag before it lost its value), or is empty.
  for (const CLI::Option* o : app.get_options()) {
    if (o->count() == 0 || o->get_type_size_max() == 0 || o->get_lnames().empty()) continue;  // switches, positionals
    const std::string name = "--" + o->get_lnames().front();
    for (const std::string& text : o->results()) {
      if (text.empty() && std::find(may_be_empty.begin(), may_be_empty.end(), name) == may_be_empty.end())
        throw UsageError(name + " needs a value");
      if (long_option(app, flag_of(text)) != nullptr)
        throw UsageError(name + " needs a value (got the flag " + text + ")");
    }
  }
  // The first word CLI11 did not take: an unknown flag (with the closest known one) or a stray word.
  const std::vector<std::string> rest = app.remaining();
  if (rest.empty()) return;
  const std::string& arg = rest.front();
  if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "' (flags start with --)");
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options())
    for (const auto& n : o->get_lnames()) names.push_back(n);
  const std::string name = flag_of(arg).substr(2);
  std::string hint;
  if (const std::string m = config::closest_match(name, names); !m.empty()) hint = " (did you mean --" + m + "?)";
  throw UsageError("unknown flag --" + name + hint);
}

std::string help_text(const CLI::App& app, const std::string& usage) {
  std::string list = app.help("", CLI::AppFormatMode::Normal);
  if (list.rfind("Usage:", 0) == 0) list.erase(0, list.find('\n') + 1);
  return "usage: " + usage + "\n" + list;
}

std::optional<double> whole_double(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

int integer_value(const std::string& flag, const std::string& text) {
  int v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range) throw UsageError(flag + " " + text + ": integer out of range");
  if (ec != std::errc() || ptr != end) throw UsageError(flag + " " + text + ": not an integer");
  return v;
}

double number_value(const std::string& flag, const std::string& text, const config::Range& range) {
  const auto v = whole_double(text);
  if (!v) throw UsageError(flag + " " + text + ": not a number (give one number, e.g. 0.8 or 1e-3)");
  if (!range.contains(*v)) {
    std::ostringstream o;
    o << flag << " " << text << ": " << (std::isfinite(*v) ? "out of range" : "not a finite number")
      << ": give a number in " << range.describe();
    throw UsageError(o.str());
  }
  return *v;
}

}  // namespace aero::cli
