#pragma once
// The coupler's own checkpoint (docs/coupling.md section 6, "Restart"):
//   <run_dir>/checkpoints/coupler_node_step_<n, 6 digits>.bin
// written on every CHECKPOINT after both nodes answered CHECKPOINTED (so that the coupler's
// file of step n means a complete set), holding the CouplingLoopState of committed step n and
// the case configuration hash. Written through PATH.part + fsync + rename: a file under PATH is
// always complete.
//
// Layout (little-endian as the machine writes it; read back on the same kind of machine):
//   "AEROCPL1" | u32 version (1) | config hash (16 hex digits) | i32 step | i32 acceleration kind |
//   i64 n (entries of one interface vector, 3 ns) | i64 total subiterations | i32 steps done |
//   i32 unconverged steps | i32 max subiterations used | f64 Aitken omega |
//   committed (n f64) | u32 predictor steps, each n f64 (newest first) |
//   i64 IQN-ILS vector size | u32 past steps, each: u32 columns, columns x (dr: n f64, dx~: n f64) |
//   "END.CPL1"
#include <string>

#include "coupler_node/loop/coupling_loop.hpp"

namespace aero::coupler {

/// <run_dir>/checkpoints/<node>_step_<step, 6 digits>.bin (the file name of every node's
/// checkpoint, docs/protocol.md).
std::string checkpoint_path(const std::string& run_dir, const std::string& node, int step);

/// Writes `state` with `config_hash` to `path` (creating its folder). Throws std::runtime_error
/// naming the file when it cannot be written; nothing is left under `path` then.
void write_coupler_checkpoint(const std::string& path, const std::string& config_hash, const CouplingLoopState& state);

/// Reads the state of `path`, checking that it is a coupler checkpoint of `step` written with
/// `config_hash` for interface vectors of `n` entries. Throws std::runtime_error naming the file
/// and what is wrong (missing: which checkpoints the folder has; other hash; other size; cut off).
CouplingLoopState read_coupler_checkpoint(const std::string& path, const std::string& config_hash, int step,
                                          Eigen::Index n);

}  // namespace aero::coupler
