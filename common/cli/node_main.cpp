#include "cli/node_main.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

#include "log/log.hpp"

namespace aero::cli {

namespace {

const std::vector<FlagSpec> kCommon = {
    {"config", true, "case file (TOML), required"},
    {"set", true, "override a key: SECTION.KEY=VALUE (repeatable)"},
    {"domain", true, "DDS domain id"},
    {"run-id", true, "run id carried by every DDS sample"},
    {"dds-profile", true, "Cyclone DDS XML profile"},
    {"run-dir", true, "folder for results and logs"},
    {"log-level", true, "debug | info | warn | error"},
    {"help", false, "print this help"},
};

std::string usage(const std::string& node, const std::vector<FlagSpec>& extra) {
  std::ostringstream o;
  o << "usage: " << node << " --config FILE [options]\n";
  for (const auto* list : {&kCommon, &extra})
    for (const auto& f : *list) {
      std::string lhs = "--" + f.name + (f.takes_value ? " VALUE" : "");
      o << "  " << lhs << std::string(lhs.size() < 26 ? 26 - lhs.size() : 1, ' ') << f.help << "\n";
    }
  return o.str();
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
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("--" + flag + " " + text + ": '" + item + "' is not a number (give e.g. 100,200.5,1e3)");
    }
  }
  if (out.empty()) throw UsageError("--" + flag + ": give at least one number");
  return out;
}

int NodeArgs::integer(const std::string& flag) const {
  const std::string text = value(flag);
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw UsageError("--" + flag + " " + text + ": not an integer");
  }
}

std::string NodeArgs::ensure_run_dir(const config::CaseConfig& cfg) const {
  const std::string dir = run_dir.empty() ? "runs/" + cfg.case_.name : run_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create run folder " + dir + ": " + ec.message());
  return dir;
}

NodeArgs parse_node_args(const std::string& node, int argc, const char* const* argv, const std::vector<FlagSpec>& extra) {
  NodeArgs a;
  a.node = node;
  std::vector<std::string> names;
  for (const auto* list : {&kCommon, &extra})
    for (const auto& f : *list) names.push_back(f.name);
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "' (flags start with --)");
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const FlagSpec* spec = nullptr;
    for (const auto* list : {&kCommon, &extra})
      for (const auto& f : *list)
        if (f.name == name) spec = &f;
    if (!spec) {
      std::string hint;
      if (auto m = config::closest_match(name, names); !m.empty()) hint = " (did you mean --" + m + "?)";
      throw UsageError("unknown flag --" + name + hint);
    }
    std::string value;
    if (spec->takes_value) {
      if (inline_value) value = *inline_value;
      else if (i + 1 < argc) value = argv[++i];
      else throw UsageError("--" + name + " needs a value");
    } else if (inline_value) {
      throw UsageError("--" + name + " takes no value");
    }
    if (name == "config") a.config_path = value;
    else if (name == "set") a.overrides.push_back(value);
    else if (name == "domain") {
      try {
        a.domain = std::stoi(value);
      } catch (const std::exception&) {
        throw UsageError("--domain " + value + ": not an integer");
      }
      if (*a.domain < 0 || *a.domain > 230) throw UsageError("--domain must lie in [0, 230]");
    } else if (name == "run-id") a.run_id = value;
    else if (name == "dds-profile") a.dds_profile = value;
    else if (name == "run-dir") a.run_dir = value;
    else a.flags.emplace_back(name, value);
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
  } catch (const UsageError& e) {
    std::cerr << node << ": error: " << e.what() << "\n" << usage(node, extra);
    return 2;
  }
  config::CaseConfig cfg;
  try {
    cfg = config::load_case_config(args.config_path, args.overrides);
  } catch (const config::ConfigError& e) {
    std::cerr << node << ": error: " << e.what() << "\n";
    return 2;
  }
  if (args.run_id.empty()) args.run_id = cfg.case_.name;
  try {
    return body(args, cfg);
  } catch (const UsageError& e) {
    std::cerr << node << ": error: " << e.what() << "\n";
    return 2;
  } catch (const config::ConfigError& e) {
    std::cerr << node << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    log::error(e.what());
    std::cerr << node << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace aero::cli
