#pragma once
#include <exception>
#include <string>

#include "common/cli/node_main.hpp"

namespace aero::coupler {
/// The "coupled" bus mode: the coupling loop (loop/coupling_loop.hpp) with the fluid and
/// structure solves as DDS exchanges (docs/protocol.md, "One time step"). Returns the exit code.
int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg);
/// The node whose failure ended the run (summary.json's failed_node): the one that answered
/// FAILED or vanished, else coupler_node.
std::string failed_node_of(const std::exception_ptr& e);
}  // namespace aero::coupler
