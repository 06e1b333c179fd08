#pragma once
// What every node's bus mode does first: resolve the DDS domain, run id, profile and liveliness
// lease from the command line and the case file; write the resolved configuration to the run
// folder; log where the node is. Used by fluid_node/bus.cpp, structure_node/bus.cpp,
// coupler_node/bus.cpp.
#include <string>

#include "common/cli/node_main.hpp"
#include "idl/transport/session.hpp"

namespace aero::bus {

struct BusSetup {
  transport::SessionOptions session;
  double timeout_s = 30.0;  ///< [coupler] node_timeout_s: how long to wait for a peer or an answer [s]
  std::string run_dir;
};

/// The session options of `node` running `mode` (e.g. "transport-check"). Writes
/// <run dir>/<node>.resolved.toml and logs the domain, partition, profile and hash.
BusSetup bus_setup(const cli::NodeArgs& args, const config::CaseConfig& cfg, const std::string& node,
                   const std::string& mode);

}  // namespace aero::bus
