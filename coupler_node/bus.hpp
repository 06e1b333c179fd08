#pragma once
#include "common/cli/node_main.hpp"

namespace aero::coupler {
/// Runs the coupling loop over the DDS bus. Returns the exit code.
int run_bus(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::coupler
