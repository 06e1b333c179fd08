#include "common/config/case_config.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <sstream>

#include "common/io/atomic_file.hpp"

namespace aero::config {

namespace {

const std::vector<std::string> kSections = {"case", "fluid", "structure", "coupler"};

void apply_override(toml::table& root, const std::string& file, const std::string& ov) {
  const auto eq = ov.find('=');
  const auto dot = ov.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw ConfigError("override '" + ov + "': expected section.key=value (e.g. case.dynamic_pressure_psi=5.46)");
  const std::string section = ov.substr(0, dot);
  const std::string key = ov.substr(dot + 1, eq - dot - 1);
  const std::string value = ov.substr(eq + 1);
  // One override is one key: a line break would let the rest of the value be read as further keys
  // (or silently dropped).
  for (const char c : ov)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw ConfigError("override '" + section + "." + key + "=...': the value contains a control character (a line "
                                                             "break or tab): give one value per --set, e.g. --set case.mach=0.8 --set coupler.steps=10");
  if (key.empty()) throw ConfigError("override '" + ov + "': the key is empty (expected section.key=value)");
  if (std::find(kSections.begin(), kSections.end(), section) == kSections.end()) {
    std::string hint;
    if (auto m = closest_match(section, kSections); !m.empty()) hint = " (did you mean '" + m + "'?)";
    throw ConfigError("override '" + ov + "': unknown section [" + section + "]" + hint);
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
    if (parsed.size() != 1) throw ConfigError("override '" + ov + "': the value holds more than one key");
  } catch (const toml::parse_error&) {
    // Bare words are taken as strings, so that --set structure.model=von-karman works.
    parsed = toml::table{{"v", value}};
  }
  if (!root.contains(section)) root.insert(section, toml::table{});
  toml::table* t = root[section].as_table();
  if (!t) throw ConfigError(file + ": [" + section + "] is not a table");
  t->insert_or_assign(key, *parsed.get("v"));
}

}  // namespace

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string CaseConfig::hash_hex() const { return hex16(hash); }
std::string CaseConfig::restart_hash_hex() const { return hex16(restart_hash); }
std::string CaseConfig::steady_flow_hash_hex() const { return hex16(steady_flow_hash); }

std::vector<DeclaredSection> declared_sections() {
  return {{"case", case_keys().docs()},
          {"fluid", fluid_keys().docs()},
          {"structure", structure_keys().docs()},
          {"coupler", coupler_keys().docs()}};
}

namespace {

const KeyDoc* declared_key(const std::string& section, const std::string& key) {
  static const std::vector<DeclaredSection> declared = declared_sections();
  for (const auto& s : declared) {
    if (s.section != section) continue;
    for (const KeyDoc& d : s.keys)
      if (d.name == key) return &d;
  }
  return nullptr;
}

}  // namespace

bool may_change_on_restart(const std::string& section, const std::string& key) {
  const KeyDoc* d = declared_key(section, key);
  return d && d->restart == Restart::may_change;
}

bool restart_default_as_before(const std::string& section, const std::string& key) {
  const KeyDoc* d = declared_key(section, key);
  return d && d->restart == Restart::fixed_default_as_before;
}

bool may_change_on_continuation(const std::string& section, const std::string& key) {
  const KeyDoc* d = declared_key(section, key);
  return d && d->restart == Restart::may_change_on_continuation;
}

bool is_continuation_start(const CaseConfig& cfg) {
  return cfg.coupler.continued_from_step > 0 && cfg.coupler.restart_step == cfg.coupler.continued_from_step;
}

bool is_declared_key(const std::string& section, const std::string& key) { return declared_key(section, key) != nullptr; }

bool enters_steady_flow_hash(const std::string& section, const std::string& key) {
  const KeyDoc* d = declared_key(section, key);
  return d && d->steady_flow == SteadyFlow::defines;
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

CaseConfig load_case_config(const std::string& path, const std::vector<std::string>& overrides) {
  if (!std::filesystem::exists(path))
    throw ConfigError(path + ": case file not found (give an existing file, e.g. configs/delta_wing_coarse.toml)");
  if (std::filesystem::is_directory(path))
    throw ConfigError(path + ": is a folder, not a case file (give a .toml file, e.g. configs/delta_wing_coarse.toml)");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": TOML syntax error: "
      << e.description();
    throw ConfigError(o.str());
  }
  for (const auto& ov : overrides) apply_override(root, path, ov);

  std::string errors;
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    if (std::find(kSections.begin(), kSections.end(), key) != kSections.end()) {
      if (!node.is_table()) errors += path + ":" + std::to_string(node.source().begin.line) + ": '" + key +
                                      "' must be a section [" + key + "]\n";
      continue;
    }
    std::string msg = path + ":" + std::to_string(node.source().begin.line) + ": unknown top-level key or section '" +
                      key + "'";
    if (auto m = closest_match(key, kSections); !m.empty()) msg += " (did you mean [" + m + "]?)";
    else msg += " (the sections are [case], [fluid], [structure], [coupler])";
    errors += msg + "\n";
  }
  if (!errors.empty()) {
    errors.pop_back();
    throw ConfigError(errors);
  }

  CaseConfig cfg;
  cfg.file = path;
  SectionReader rc(root["case"].as_table(), path, "case");
  SectionReader rf(root["fluid"].as_table(), path, "fluid");
  SectionReader rs(root["structure"].as_table(), path, "structure");
  SectionReader rk(root["coupler"].as_table(), path, "coupler");
  cfg.case_ = read_case_section(rc);
  cfg.fluid = read_fluid_section(rf);
  cfg.structure = read_structure_section(rs);
  cfg.coupler = read_coupler_section(rk);
  for (const SectionReader* r : {&rc, &rf, &rs, &rk}) r->finish();

  std::ostringstream o;
  o << "# resolved configuration of " << path << " (every key, defaults included)\n";
  for (const SectionReader* r : {&rc, &rf, &rs, &rk}) {
    o << "\n[" << r->section() << "]\n";
    for (const auto& [k, v] : r->resolved()) o << k << " = " << v << "\n";
  }
  cfg.resolved_toml = o.str();
  // Hash only the key = value lines, so that the file's name does not change the hash; without
  // [coupler] restart_step, so that a restarted run has the hash of the run it continues (whose
  // checkpoints carry that hash).
  std::string hashed = cfg.resolved_toml.substr(cfg.resolved_toml.find('\n') + 1);
  const std::string restart_line = "restart_step = " + std::to_string(cfg.coupler.restart_step) + "\n";
  if (const auto at = hashed.find("\n" + restart_line, hashed.find("[coupler]")); at != std::string::npos)
    hashed.erase(at + 1, restart_line.size());
  cfg.hash = fnv1a64(hashed);
  // The restart and steady-flow hashes: "section.key = value" lines of the keys each rule takes,
  // in the order read.
  std::string restart_hashed, steady_hashed;
  for (const SectionReader* r : {&rc, &rf, &rs, &rk}) {
    const toml::table* given = root[r->section()].as_table();
    for (const auto& [k, v] : r->resolved()) {
      const std::string line = r->section() + "." + k + " = " + v + "\n";
      if (!may_change_on_restart(r->section(), k)) restart_hashed += line;
      if (enters_steady_flow_hash(r->section(), k)) steady_hashed += line;
      if (!given || !given->contains(k)) cfg.defaulted.push_back(r->section() + "." + k);
    }
  }
  cfg.restart_record = restart_hashed;
  cfg.restart_hash = fnv1a64(restart_hashed);
  cfg.steady_flow_hash = fnv1a64(steady_hashed);
  return cfg;
}

void write_resolved_config(const CaseConfig& cfg, const std::string& path) {
  io::write_file_atomic(path, cfg.resolved_toml + "\n# hash " + cfg.hash_hex() + "\n");
}

}  // namespace aero::config
