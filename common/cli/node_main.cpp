#include "common/cli/node_main.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "common/config/case_section.hpp"
#include "common/error/failure.hpp"
#include "common/error/stop_signal.hpp"
#include "common/log/log.hpp"

namespace aero::cli {

namespace {

const std::vector<FlagSpec> kCommon = {
    {"config", true, "case file (TOML), required"},
    {"set", true, "override a key: SECTION.KEY=VALUE (repeatable)"},
    {"domain", true, "DDS domain id, 0..230"},
    {"run-id", true, "run id carried by every DDS sample"},
    {"dds-profile", true, "Cyclone DDS XML profile"},
    {"run-dir", true, "folder for results and logs"},
    {"log-level", true, "debug | info | warn | error"},
    {"help", false, "print this help"},
};

/// The CLI11 application of one node: every flag of kCommon and `extra` as "--name", the values
/// kept as text (converted, strictly, by NodeArgs), --set repeatable, any other flag given twice
/// taken at its last value.
struct Parser {
  CLI::App app;
  std::vector<std::string> overrides;
  std::map<std::string, std::string> values;
  std::map<std::string, bool> switches;
  std::map<std::string, CLI::Option*> options;

  Parser(const std::string& node, const std::vector<FlagSpec>& extra) : app("", node) {
    app.set_help_flag();  // --help is an ordinary switch here; node_main prints help()
    app.allow_extras();   // unknown flags and stray words are reported with a hint, below
    app.get_formatter()->column_width(30);
    for (const auto* list : {&kCommon, &extra})
      for (const auto& f : *list) {
        CLI::Option* o = nullptr;
        if (f.name == "set") {
          o = app.add_option("--set", overrides, f.help)->allow_extra_args(false)->type_name("SEC.KEY=VALUE");
        } else if (f.takes_value) {
          o = app.add_option("--" + f.name, values[f.name], f.help)
                  ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
                  ->type_name("VALUE");
        } else {
          o = app.add_flag("--" + f.name, switches[f.name], f.help);  // "=x" is refused, "=false" allowed
        }
        options[f.name] = o;
      }
  }
};

[[nodiscard]] std::string usage(const std::string& node, const std::vector<FlagSpec>& extra) {
  Parser p(node, extra);
  return help_text(p.app, node + " --config FILE [options]");
}

}  // namespace

bool NodeArgs::has(const std::string& flag) const {
  for (const auto& [k, v] : flags)
    if (k == flag) return true;
  return false;
}

std::string NodeArgs::value(const std::string& flag) const {
  std::optional<std::string> out;
  for (const auto& [k, v] : flags)
    if (k == flag) out = v;
  if (!out) throw UsageError("--" + flag + " is required here");
  return *out;
}

std::vector<double> NodeArgs::doubles(const std::string& flag) const {
  const std::string text = value(flag);
  std::vector<double> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const auto v = whole_double(item);
    if (!v) throw UsageError("--" + flag + " " + text + ": '" + item + "' is not a number (give e.g. 100,200.5,1e3)");
    if (!std::isfinite(*v)) throw UsageError("--" + flag + " " + text + ": '" + item + "' is not a finite number");
    out.push_back(*v);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

double NodeArgs::number(const std::string& flag, const config::Range& range) const {
  return number_value("--" + flag, value(flag), range);
}

int NodeArgs::integer(const std::string& flag) const { return integer_value("--" + flag, value(flag)); }

std::string NodeArgs::ensure_run_dir(const config::CaseConfig& cfg) const {
  const std::string dir = run_dir.empty() ? "runs/" + config::run_folder_name(cfg.case_.name) : run_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw Failure(ExitCode::output, "cannot create the run folder " + dir + " (" + ec.message() +
                                        "): give a writable folder with --run-dir");
  return dir;
}

void check_run_id(const std::string& run_id) {
  if (run_id.empty() || run_id.size() > kMaxRunIdLength)
    throw UsageError("--run-id: the run id has " + std::to_string(run_id.size()) + " characters: give 1 to " +
                     std::to_string(kMaxRunIdLength));
  for (const char c : run_id) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u >= 0x7f || std::string_view("*?[]\\").find(c) != std::string_view::npos)
      throw UsageError("--run-id: the run id may hold printable ASCII characters other than a space and * ? [ ] \\ "
                       "(they are DDS partition wildcards); give e.g. myrun-2");
  }
}

NodeArgs parse_node_args(const std::string& node, int argc, const char* const* argv, const std::vector<FlagSpec>& extra) {
  Parser p(node, extra);
  parse_command_line(p.app, argc, argv);
  NodeArgs a;
  a.node = node;
  a.overrides = p.overrides;
  for (const auto& [name, opt] : p.options) {
    if (opt->count() == 0 || name == "set") continue;
    if (opt->get_expected() == 0 && !p.switches[name]) continue;  // --steady=false
    const std::string text = opt->get_expected() == 0 ? std::string() : p.values[name];
    if (name == "config") a.config_path = text;
    else if (name == "domain") {
      const int d = integer_value("--domain", text);
      if (d < 0 || d > 230) throw UsageError("--domain must lie in [0, 230]");
      a.domain = d;
    } else if (name == "run-id") {
      check_run_id(text);
      a.run_id = text;
    } else if (name == "dds-profile") a.dds_profile = text;
    else if (name == "run-dir") a.run_dir = text;
    else a.flags.emplace_back(name, text);
  }
  return a;
}

int node_main(const std::string& node, int argc, const char* const* argv, const std::vector<FlagSpec>& extra,
              const NodeBody& body) {
  log::set_node(node);
  NodeArgs args;
  try {
    args = parse_node_args(node, argc, argv, extra);
    if (args.has("help")) {
      std::cout << usage(node, extra);
      return 0;
    }
    if (args.has("log-level")) {
      const std::string l = args.value("log-level");
      if (l == "debug") log::set_level(log::Level::debug);
      else if (l == "info") log::set_level(log::Level::info);
      else if (l == "warn") log::set_level(log::Level::warn);
      else if (l == "error") log::set_level(log::Level::error);
      else throw UsageError("--log-level " + l + ": give debug, info, warn or error");
    }
    if (args.config_path.empty()) throw UsageError("--config FILE is required");
  } catch (const UsageError&) {
    std::cerr << usage(node, extra);  // then the one final line, as for every failure
    return report_exception(node);
  } catch (...) {
    return report_exception(node);
  }
  config::CaseConfig cfg;
  try {
    cfg = config::load_case_config(args.config_path, args.overrides);
  } catch (...) {
    return report_exception(node);
  }
  if (args.run_id.empty()) args.run_id = config::run_folder_name(cfg.case_.name);
  install_stop_handlers();
  try {
    return body(args, cfg);
  } catch (...) {
    return report_exception(node);
  }
}

int report_exception(const std::string& node) {
  const auto line = [&](std::string what) {
    const std::string prefix = node + ": ";
    while (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    log::error(what);
  };
  try {
    throw;
  } catch (const UsageError& e) {
    line(e.what());
    return code(ExitCode::usage);
  } catch (const config::ConfigError& e) {
    line(e.what());
    return code(ExitCode::usage);
  } catch (const Failure& e) {
    line(e.located());
    return code(e.kind());
  } catch (const std::bad_alloc&) {
    line("out of memory: the case is too large for this machine (fewer grid points, [structure] mesh_target_elements or modes), or another program holds the memory");
    return code(ExitCode::internal);
  } catch (const std::exception& e) {
    line(e.what());
    return code(ExitCode::internal);
  } catch (...) {
    line("an exception of unknown type (a defect of the tool: please report it with the log)");
    return code(ExitCode::internal);
  }
}

}  // namespace aero::cli
