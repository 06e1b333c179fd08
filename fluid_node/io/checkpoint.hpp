#pragma once
// Checkpoint file of the fluid node's committed state (deforming_flow.hpp: U^n, U^{n-1}, x^n,
// x^{n-1}, the previous-level flag, step, time, dt), binary, little-endian host order:
//   "AEFLCKP2" (8 bytes), int32 ni nj nk, int64 step, float64 time dt, int32 have_previous,
//   float64 mach alpha_deg, char[16] config hash, char[16] steady-flow hash (CheckpointInfo),
//   then float64 arrays U^n (5/node), U^{n-1} (5/node), x^n (3/node), x^{n-1} (3/node),
//   and the trailing magic "AEFLEND1". Version 1 ("AEFLCKP1": no mach .. hashes) is still read,
//   with an empty CheckpointInfo. Non-dimensional values (root chord, free-stream density
//   and velocity). Written atomically (temporary file, then rename), so a restart never reads a
//   half-written checkpoint.
#include <array>
#include <string>

#include "deforming_flow.hpp"

namespace aero::fluid::io {

/// What the state belongs to, so that a reader can check that it fits its case.
struct CheckpointInfo {
  double mach = 0.0;
  double alpha_deg = 0.0;
  std::string config_hash;       ///< 16 hex digits (e.g. fluid::restart_hash), "" = none
  std::string steady_flow_hash;  ///< 16 hex digits (fluid::steady_flow_hash), "" = none
  bool present = false;          ///< false when read from a version-1 file
};

void write_checkpoint(const std::string& path, const std::array<int, 3>& n, const CommittedState& s,
                      const CheckpointInfo& info = {});
/// Reads a checkpoint for a grid of `n` nodes; `info` (if given) gets the file's CheckpointInfo.
/// Throws std::runtime_error naming the file and the problem (missing, not a checkpoint, other
/// grid size, truncated).
CommittedState read_checkpoint(const std::string& path, const std::array<int, 3>& n, CheckpointInfo* info = nullptr);

}  // namespace aero::fluid::io
