#pragma once
// The structure node's checkpoint file of a committed step (docs/protocol.md, CHECKPOINT /
// RESTART): <run_dir>/checkpoints/structure_node_step_<n, 6 digits>.bin, a record file
// (io/record_file.hpp: checksummed, written atomically with fsync) of kind
// "structure_checkpoint" holding the core's committed state (StructuralStepper::committed())
// exactly and the case it belongs to; records:
//   config_hash model (text), step n_nodes n_free (int64), time_s (float64),
//   q (6 a node: translations [m], rotation vectors [rad]), R (the nodal rotation matrices, 9 a
//   node, column-major), v a (free DOFs) (float64 arrays).
// Reading checks the file in full, then hash, model, step and sizes, before the state is restored.
#include <functional>
#include <string>

#include "structure_node/core/structural_stepper.hpp"

namespace aero::structure {

struct CheckpointTag {
  std::string config_hash;  ///< config::CaseConfig::restart_hash_hex()
  std::string model;        ///< linear | corotational | von-karman
  long step = 0;            ///< the committed step
};

/// <run_dir>/checkpoints/structure_node_step_<step, 6 digits>.bin
std::string checkpoint_path(const std::string& run_dir, long step);

/// Writes the stepper's committed state with `tag` to `path` (creating its folder). Throws
/// io::FileError naming the file.
void write_node_checkpoint(const std::string& path, const StructuralStepper& stepper, const CheckpointTag& tag);

/// What a checkpoint of another restart hash than `expected`'s gets: true to accept it, and in
/// `why` the reason given either way (config::judge_restart_hash: which keys differ).
using OtherHashRule = std::function<bool(const std::string& written_hash, std::string& why)>;

/// Restores `stepper`'s committed state from `path` after checking that it was written for
/// `expected` (hash, or one `other_hash` accepts; model, step). Throws io::FileError naming the
/// file and what differs.
void restore_node_checkpoint(const std::string& path, StructuralStepper& stepper, const CheckpointTag& expected,
                             const OtherHashRule& other_hash = {});

}  // namespace aero::structure
