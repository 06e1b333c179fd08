#pragma once
// Checkpoint file of the fluid node's committed state (deforming_flow.hpp: U^n, U^{n-1}, x^n,
// x^{n-1}, the previous-level flag, step, time, dt), binary, little-endian host order:
//   "AEFLCKP1" (8 bytes), int32 ni nj nk, int64 step, float64 time dt, int32 have_previous,
//   then float64 arrays U^n (5/node), U^{n-1} (5/node), x^n (3/node), x^{n-1} (3/node),
//   and the trailing magic "AEFLEND1". Non-dimensional values (root chord, free-stream density
//   and velocity). Written atomically (temporary file, then rename), so a restart never reads a
//   half-written checkpoint.
#include <array>
#include <string>

#include "deforming_flow.hpp"

namespace aero::fluid::io {

void write_checkpoint(const std::string& path, const std::array<int, 3>& n, const CommittedState& s);
/// Reads a checkpoint for a grid of `n` nodes. Throws std::runtime_error naming the file and the
/// problem (missing, not a checkpoint, other grid size, truncated).
CommittedState read_checkpoint(const std::string& path, const std::array<int, 3>& n);

}  // namespace aero::fluid::io
