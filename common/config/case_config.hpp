#pragma once
// The case file: one TOML file per case with sections [case], [fluid], [structure], [coupler].
// Every node reads the same file through load_case_config(); the resolved configuration (every
// key, defaults included) is echoed, written to the run folder, and hashed, and nodes whose
// hashes differ refuse to run together.
#include <cstdint>
#include <string>
#include <vector>

#include "config/case_section.hpp"
#include "config/coupler_section.hpp"
#include "config/fluid_section.hpp"
#include "config/structure_section.hpp"

namespace aero::config {

struct CaseConfig {
  std::string file;            ///< the case file it was read from
  CaseSection case_;
  FluidSection fluid;
  StructureSection structure;
  CouplerSection coupler;
  std::string resolved_toml;   ///< every key with its resolved value, as TOML
  std::uint64_t hash = 0;      ///< FNV-1a 64 of resolved_toml

  /// The hash as 16 hex digits.
  [[nodiscard]] std::string hash_hex() const;
};

/// Reads and validates `path`. `overrides` are "section.key=value" with a TOML value
/// (e.g. "case.dynamic_pressure_psi=5.46", "structure.model=\"von-karman\""), applied before
/// validation, so they are checked like the file's own keys. Throws ConfigError.
CaseConfig load_case_config(const std::string& path, const std::vector<std::string>& overrides = {});

/// Writes the resolved configuration to `path` atomically (temporary file, then rename).
void write_resolved_config(const CaseConfig& cfg, const std::string& path);

/// FNV-1a, 64 bit.
std::uint64_t fnv1a64(const std::string& text);

}  // namespace aero::config
