#pragma once
// The coupler's own checkpoint (docs/coupling.md section 6, "Restart"):
//   <run_dir>/checkpoints/coupler_node_step_<n, 6 digits>.bin
// written on every CHECKPOINT after both nodes answered CHECKPOINTED (so that the coupler's
// file of step n means a complete set), holding the CouplingLoopState of committed step n and
// the case configuration hash. A record file (io/record_file.hpp: checksummed, written
// atomically with fsync) of kind "coupler_checkpoint"; records:
//   config_hash (text), step acceleration n total_subiterations steps_done unconverged_steps
//   max_subiterations_used predictor_steps iqn_size iqn_past_steps (int64), aitken_omega
//   (float64), committed (n), predictor_<i> (n, newest first), for each IQN-ILS past step k:
//   iqn_columns_<k> (int64), iqn_dr_<k> iqn_dxt_<k> (columns x n, column after column).
#include <functional>
#include <string>
#include <vector>

#include "coupler_node/loop/coupling_loop.hpp"

namespace aero::coupler {

/// <run_dir>/checkpoints/<node>_step_<step, 6 digits>.bin (the file name of every node's
/// checkpoint, docs/protocol.md).
std::string checkpoint_path(const std::string& run_dir, const std::string& node, int step);

/// Writes `state` with `config_hash` to `path` (creating its folder). Throws io::FileError
/// naming the file when it cannot be written; nothing is left under `path` then.
void write_coupler_checkpoint(const std::string& path, const std::string& config_hash, const CouplingLoopState& state);

/// What a checkpoint written with another restart hash than this run's gets: true to accept it,
/// and in `why` the reason given either way (config::judge_restart_hash: which keys differ).
using OtherHashRule = std::function<bool(const std::string& written_hash, std::string& why)>;

/// Reads the state of `path`, checking that it is a coupler checkpoint of `step` written with
/// `config_hash` (or a hash `other_hash` accepts) for interface vectors of `n` entries. Throws
/// std::runtime_error naming the file and what is wrong (missing: which checkpoints the folder
/// has; damaged or edited (checksum); old format; other hash, with `other_hash`'s reason; other
/// size).
CouplingLoopState read_coupler_checkpoint(const std::string& path, const std::string& config_hash, int step,
                                          Eigen::Index n, const OtherHashRule& other_hash = {});

/// The restart hash `path` (a coupler checkpoint) was written with, after checking the whole file
/// (checksum, kind). Throws std::runtime_error naming the file (missing, damaged).
std::string coupler_checkpoint_hash(const std::string& path);

/// Before a restart from `step` changes anything: checks every node's checkpoint of that step in
/// `run_dir` (present, complete, checksum, kind, step) without reading its state. Throws
/// std::runtime_error naming the first bad file.
void check_checkpoint_set(const std::string& run_dir, const std::vector<std::string>& nodes, int step);

}  // namespace aero::coupler
