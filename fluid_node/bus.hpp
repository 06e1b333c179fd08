#pragma once
#include "common/cli/node_main.hpp"

namespace aero::fluid {
/// Runs the fluid node on the DDS bus under the coupler's commands. Returns the exit code.
int run_bus(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::fluid
