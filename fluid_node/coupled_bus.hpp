#pragma once
// fluid_node in the "coupled" bus mode ([coupler] mode = "coupled"): the Euler solver on its
// deforming grid under the coupler's commands (docs/protocol.md, docs/fluid.md "Coupled mode").
#include "common/cli/node_main.hpp"

namespace aero::fluid {

inline constexpr const char* kCoupledMode = "coupled";

/// Runs the coupled mode until STOP (returns 0) or ABORT/failure (throws). Every failure is first
/// reported to the coupler as FAILED with a message naming the node, step and subiteration.
int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg);

}  // namespace aero::fluid
