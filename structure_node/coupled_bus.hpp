#pragma once
#include "common/cli/node_main.hpp"

namespace aero::structure {
/// structure_node in the "coupled" bus mode ([coupler] mode = "coupled"): the Newmark structure
/// under the coupler's commands (docs/protocol.md, docs/structure.md "Coupled mode"). Returns
/// the exit code; throws (after a FAILED status) on any failure.
int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::structure
