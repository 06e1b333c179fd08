#pragma once
// The record of the keys a restart hash covers, kept in the run folder with the checkpoints, so
// that a checkpoint refused for another restart hash (CaseConfig::restart_hash) can be told
// which keys differ, and so that a key added to the configuration after the checkpoint was
// written need not end the run when its declaration promises that its default does what the code
// did before (Restart::fixed_default_as_before, config/key_table.hpp).
//
//   RUN_DIR/checkpoints/restart_config_<restart hash>.txt   the "section.key = value" lines of
//   CaseConfig::restart_record, written by the coupler when a coupled run starts (before any
//   checkpoint of the run exists); its name and its content's FNV-1a hash are the restart hash.
//
// A run folder of a version before the record: the nodes' <node>.resolved.toml and the restart
// launches' restart-<k>.case.toml (every key of a launch) stand in for it when the lines they
// give, by this version's table of the keys that enter the hash (or with one key that may change
// now taken as fixed, as it was before it was declared so), hash to the checkpoint's restart
// hash (so they are the configuration that wrote it, not a later launch's).
//
// A continuation (a new run from another run's checkpoint set: [coupler] continued_from,
// continued_from_step; scripts/run.sh --continue-from) is judged by the same comparison, with one
// more allowance at its start: the keys declared Restart::may_change_on_continuation (the dynamic
// pressure) may differ. A later restart of the continued run from a step of its own is a plain one.
#include <string>
#include <vector>

#include "common/config/case_config.hpp"

namespace aero::config {

/// RUN_DIR/checkpoints/restart_config_<restart_hash_hex>.txt
std::string restart_record_path(const std::string& run_dir, const std::string& restart_hash_hex);

/// Writes cfg's record into run_dir's checkpoints folder (created), atomically, unless a file of
/// that name is there already (its name is its content's hash). Throws io::FileError.
void write_restart_record(const CaseConfig& cfg, const std::string& run_dir);

/// A key whose value differs between the checkpoint's record and this run ("" where absent).
struct KeyChange {
  std::string key;  ///< "section.key"
  std::string then, now;
};

/// The verdict on a checkpoint written with restart hash `written` (16 hex digits) in run_dir,
/// when it is not cfg's.
struct OtherRestartHash {
  /// every difference is a key added since, declared fixed_default_as_before, at its default, or,
  /// at the start of a continuation (is_continuation_start(cfg)), a key declared
  /// may_change_on_continuation
  bool accepted = false;
  std::string why;  ///< the keys that differ and how, or why they cannot be named
  /// At the start of a continuation: the keys declared may_change_on_continuation that differ
  /// (e.g. case.dynamic_pressure_psi), each accepted.
  std::vector<KeyChange> continued;
};
OtherRestartHash judge_restart_hash(const CaseConfig& cfg, const std::string& run_dir, const std::string& written);

}  // namespace aero::config
