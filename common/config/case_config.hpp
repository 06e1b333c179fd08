#pragma once
// The case file: one TOML file per case with sections [case], [fluid], [structure], [coupler].
// Every node reads the same file through load_case_config(); the resolved configuration (every
// key, defaults included) is echoed, written to the run folder, and hashed, and nodes whose
// hashes differ refuse to run together. Two hashes, one rule each:
//   hash          every key but [coupler] restart_step: the handshake (the nodes of a run read the
//                 same case) and summary.json;
//   restart_hash  every key but those declared Restart::may_change (config/key_table.hpp; the
//                 "restart" column of docs/configuration.md): what every node's checkpoint carries
//                 and checks on RESTART, so that a restart may lengthen the run or change its
//                 outputs but nothing the checkpointed state depends on;
//   steady_flow_hash  only the keys declared SteadyFlow::defines (the "steady flow" column): what
//                 the fluid's steady-start file (steady_flow.bin) carries and checks, so that one
//                 steady flow serves every dynamic pressure, structure and unsteady scheme.
#include <cstdint>
#include <string>
#include <vector>

#include "common/config/case_section.hpp"
#include "common/config/coupler_section.hpp"
#include "common/config/fluid_section.hpp"
#include "common/config/structure_section.hpp"

namespace aero::config {

struct CaseConfig {
  std::string file;  ///< the case file it was read from
  CaseSection case_;
  FluidSection fluid;
  StructureSection structure;
  CouplerSection coupler;
  std::string resolved_toml;           ///< every key with its resolved value, as TOML
  std::uint64_t hash = 0;              ///< FNV-1a 64 of resolved_toml (without restart_step)
  std::uint64_t restart_hash = 0;      ///< FNV-1a 64 of the keys that enter the restart hash
  std::uint64_t steady_flow_hash = 0;  ///< FNV-1a 64 of the keys that define the steady flow
  /// The text restart_hash is the hash of: a "section.key = value" line for every key that enters
  /// it, in the order read (config/restart_record.hpp keeps it with the checkpoints).
  std::string restart_record;
  /// "section.key" of every key that took its default (named neither in the file nor in an override).
  std::vector<std::string> defaulted;

  /// The hash as 16 hex digits.
  [[nodiscard]] std::string hash_hex() const;
  /// The restart hash as 16 hex digits (the checkpoints' config_hash).
  [[nodiscard]] std::string restart_hash_hex() const;
  /// The steady-flow hash as 16 hex digits (the steady-start file's steady_flow_hash).
  [[nodiscard]] std::string steady_flow_hash_hex() const;
};

/// Whether `section`.`key` may differ between a run and its restart (Restart::may_change).
bool may_change_on_restart(const std::string& section, const std::string& key);
/// Whether `section`.`key` is declared Restart::fixed_default_as_before (its default does what the
/// code did before the key existed).
bool restart_default_as_before(const std::string& section, const std::string& key);
/// Whether `section`.`key` may differ between a run and its continuation from another run's
/// checkpoints (Restart::may_change_on_continuation; [coupler] continued_from).
bool may_change_on_continuation(const std::string& section, const std::string& key);
/// Whether `cfg` is the launch of a continuation: the restart from the step it was continued from
/// ([coupler] continued_from_step > 0 and restart_step equal to it). A later restart of the
/// continued run, from a step of its own, is a plain restart.
bool is_continuation_start(const CaseConfig& cfg);
/// Whether `section`.`key` is a declared key.
bool is_declared_key(const std::string& section, const std::string& key);
/// Whether `section`.`key` defines the non-dimensional steady flow (SteadyFlow::defines).
bool enters_steady_flow_hash(const std::string& section, const std::string& key);

/// A section with its keys as declared in its KeyTable.
struct DeclaredSection {
  std::string section;  ///< e.g. "coupler"
  std::vector<KeyDoc> keys;
};
/// The four sections, in the order of the file and of docs/configuration.md.
std::vector<DeclaredSection> declared_sections();

/// Reads and validates `path`. `overrides` are "section.key=value" with a TOML value
/// (e.g. "case.dynamic_pressure_psi=5.46", "structure.model=\"von-karman\""), applied before
/// validation, so they are checked like the file's own keys. Throws ConfigError.
CaseConfig load_case_config(const std::string& path, const std::vector<std::string>& overrides = {});

/// Writes the resolved configuration to `path` atomically (temporary file, then rename).
void write_resolved_config(const CaseConfig& cfg, const std::string& path);

/// FNV-1a, 64 bit.
std::uint64_t fnv1a64(const std::string& text);
/// A hash as 16 hex digits (the form the checkpoints and the handshake carry).
std::string hex16(std::uint64_t h);

}  // namespace aero::config
