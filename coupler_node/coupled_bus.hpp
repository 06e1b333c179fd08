#pragma once
#include "cli/node_main.hpp"

namespace aero::coupler {
/// The "coupled" bus mode: the coupling loop (loop/coupling_loop.hpp) with the fluid and
/// structure solves as DDS exchanges (docs/protocol.md, "One time step"). Returns the exit code.
int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::coupler
