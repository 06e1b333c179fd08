#pragma once
// Standalone modes of the fluid node (no DDS):
//   --steady [--alpha-deg A] [--mach M] [--json FILE]
//       steady solution with local time stepping; writes FILE = {"cl","cd","cm","iterations",
//       "residual_drop_orders"} atomically, and to the run folder: residual_history.csv,
//       surface_pressure.csv (Cp on both faces and the pressure jump [Pa] on the wing-surface
//       points), flow.vts (ParaView) and the resolved configuration.
//   --forced-motion [--restart FILE] [--json FILE]
//       steady start (or, with --restart, the committed state of an earlier run's
//       fluid_checkpoint.bin, same case but for [fluid] forced_periods), then the prescribed motion
//       of [fluid] forced_* up to forced_periods periods; force_history.csv (the steps run),
//       fluid_checkpoint.bin (the last committed state) in the run folder.
#include <vector>

#include "common/cli/node_main.hpp"
#include "fluid_node/case_setup.hpp"

namespace aero::fluid {
/// The node-specific flags of the standalone modes (no DDS).
const std::vector<cli::FlagSpec>& standalone_flags();
/// True when the command line asks for a standalone mode rather than the bus.
bool wants_standalone(const cli::NodeArgs& args);
/// Runs the standalone mode asked for. Returns the exit code.
int run_standalone(const cli::NodeArgs& args, const config::CaseConfig& cfg);

}  // namespace aero::fluid
