#pragma once
// The structure node's checkpoint file of a committed step (docs/protocol.md, CHECKPOINT /
// RESTART): <run_dir>/checkpoints/structure_node_step_<n, 6 digits>.bin.
//
// Layout: the core's exact state record (StructuralStepper::checkpoint: u, v, a, the nodal
// rotation matrices, step, time; binary doubles), then a fixed 56-byte trailer naming the case:
//   "AEROSNC1" | config hash (16 hex digits) | model name (16 bytes, NUL padded) |
//   step (int64) | length of the state record in bytes (uint64)
// Written through PATH.part and a rename, so a file under PATH is always complete. Reading
// checks the trailer (magic, length, hash, model, step) before the state is restored.
#include <string>

#include "structural_stepper.hpp"

namespace aero::structure {

struct CheckpointTag {
  std::string config_hash;  ///< config::CaseConfig::hash_hex()
  std::string model;        ///< linear | corotational | von-karman
  long step = 0;            ///< the committed step
};

/// <run_dir>/checkpoints/structure_node_step_<step, 6 digits>.bin
std::string checkpoint_path(const std::string& run_dir, long step);

/// Writes the stepper's committed state with `tag` to `path` (creating its folder). Throws
/// std::runtime_error naming the file.
void write_node_checkpoint(const std::string& path, const StructuralStepper& stepper, const CheckpointTag& tag);

/// Restores `stepper`'s committed state from `path` after checking that it was written for
/// `expected` (hash, model, step). Throws std::runtime_error naming the file and what differs.
void restore_node_checkpoint(const std::string& path, StructuralStepper& stepper, const CheckpointTag& expected);

}  // namespace aero::structure
