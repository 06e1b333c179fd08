#pragma once
// The command loop of a physics node (fluid_node, structure_node) in the "transport check" mode
// (transport_check.hpp): scaffolding, not a solver. Shared so that the two nodes differ only in
// what they receive and send per subiteration.
#include <cstddef>
#include <functional>
#include <string>

#include "idl/transport/coupling.hpp"

namespace aero::bus::check {

/// Words for the node's log and STOP message, e.g. {"displacements", "points"} (fluid) or
/// {"loads", "nodes"} (structure).
struct NodeLabels {
  std::string received;  ///< what each subiteration receives and checks
  std::string points;    ///< what the interface mesh is made of
};

/// Answers the coupler's commands until STOP, checking their order (Bookkeeping): INIT -> READY,
/// SUBITERATE -> `subiterate(command)` (receive, verify, send) then SUBITERATED, COMMIT ->
/// COMMITTED, STOP -> STOPPED with what was checked, then returns 0. Any other command is an
/// error; exceptions propagate to the caller (who reports the failure). At STOP, a sample of
/// `data_in` (the node's data reader) that was dropped (foreign or stale) or arrived repeated or
/// out of order is an error too: nothing lost (a lost one times out), duplicated or reordered.
int answer_commands(transport::NodeLink& link, double timeout_s, std::size_t n_points, const NodeLabels& labels,
                    const transport::EndpointBase& data_in,
                    const std::function<void(const transport::Command&)>& subiterate);

}  // namespace aero::bus::check
