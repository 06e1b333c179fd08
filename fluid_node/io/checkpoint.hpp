#pragma once
// The fluid node's files of a committed state (deforming_flow.hpp: U^n, U^{n-1}, x^n, x^{n-1},
// the previous-level flag, step, time, dt): checkpoints (kind "fluid_checkpoint") and the steady
// start (steady_flow.bin, kind "fluid_steady_flow", step 0). Record files (io/record_file.hpp:
// checksummed, written atomically with fsync); records:
//   ni nj nk step have_previous (int64), time dt mach alpha_deg (float64),
//   config_hash steady_flow_hash (text, 16 hex digits or ""),
//   U_n U_nm1 (5 a node), x_n x_nm1 (3 a node) (float64 arrays).
// Non-dimensional values (root chord, free-stream density and velocity).
#include <array>
#include <string>

#include "fluid_node/core/deforming_flow.hpp"

namespace aero::fluid::io {

/// What the state belongs to, so that a reader can check that it fits its case.
struct CheckpointInfo {
  double mach = 0.0;
  double alpha_deg = 0.0;
  std::string config_hash;       ///< 16 hex digits (e.g. fluid::restart_hash), "" = none
  std::string steady_flow_hash;  ///< 16 hex digits (fluid::steady_flow_hash), "" = none
};

enum class StateFile { checkpoint,
                       steady_flow };

void write_checkpoint(const std::string& path, const std::array<int, 3>& n, const CommittedState& s,
                      const CheckpointInfo& info = {}, StateFile kind = StateFile::checkpoint);
/// Reads a state file of `kind` for a grid of `n` nodes; `info` (if given) gets its
/// CheckpointInfo. Throws aero::io::FileError naming the file and the problem (missing, not a
/// fluid file of that kind, damaged or edited (checksum), old format, other grid size).
CommittedState read_checkpoint(const std::string& path, const std::array<int, 3>& n, CheckpointInfo* info = nullptr,
                               StateFile kind = StateFile::checkpoint);

}  // namespace aero::fluid::io
