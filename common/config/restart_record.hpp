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
#include <string>

#include "common/config/case_config.hpp"

namespace aero::config {

/// RUN_DIR/checkpoints/restart_config_<restart_hash_hex>.txt
std::string restart_record_path(const std::string& run_dir, const std::string& restart_hash_hex);

/// Writes cfg's record into run_dir's checkpoints folder (created), atomically, unless a file of
/// that name is there already (its name is its content's hash). Throws io::FileError.
void write_restart_record(const CaseConfig& cfg, const std::string& run_dir);

/// The verdict on a checkpoint written with restart hash `written` (16 hex digits) in run_dir,
/// when it is not cfg's.
struct OtherRestartHash {
  bool accepted = false;  ///< every difference is a key added since, declared fixed_default_as_before, at its default
  std::string why;        ///< the keys that differ and how, or why they cannot be named
};
OtherRestartHash judge_restart_hash(const CaseConfig& cfg, const std::string& run_dir, const std::string& written);

}  // namespace aero::config
