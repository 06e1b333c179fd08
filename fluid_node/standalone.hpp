#pragma once
#include <vector>

#include "cli/node_main.hpp"

namespace aero::fluid {
/// The node-specific flags of the standalone modes (no DDS).
const std::vector<cli::FlagSpec>& standalone_flags();
/// True when the command line asks for a standalone mode rather than the bus.
bool wants_standalone(const cli::NodeArgs& args);
/// Runs the standalone mode asked for. Returns the exit code.
int run_standalone(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::fluid
