#pragma once
// The coupling protocol on top of a Session (docs/protocol.md): topic names, and the two sides
// of the command loop, so that a bus mode only says what a node does with each command.
//
//   node side (fluid_node, structure_node)        coupler side (coupler_node)
//   NodeLink link(session, node);                  CouplerLink link(session, {fluid, structure});
//   ... its own data endpoints ...                 ... its data endpoints ...
//   link.join(timeout);                            link.join(timeout);
//   for (;;) { Command c = link.next_command(t);   link.command(kind, ..);  link.await_status(..);
//              ...; link.report(c, state, ...); }  link.stop(timeout);
//
// The coupler owns time: it sends every Command; nodes answer each with a Status.
#include <string>
#include <vector>

#include "idl/transport/session.hpp"
#include "idl/transport/watchdog.hpp"

namespace aero::transport {

namespace topics {
inline constexpr const char* kFluidMesh = "aero_fluid_mesh";                          ///< InterfaceMesh, fluid -> all
inline constexpr const char* kStructureMesh = "aero_structure_mesh";                  ///< InterfaceMesh, structure -> all
inline constexpr const char* kFluidDisplacement = "aero_fluid_displacement";          ///< Displacement, coupler -> fluid
inline constexpr const char* kFluidPressure = "aero_fluid_pressure";                  ///< SurfacePressure, fluid -> coupler
inline constexpr const char* kStructureLoads = "aero_structure_loads";                ///< StructuralLoads, coupler -> structure
inline constexpr const char* kStructureDisplacement = "aero_structure_displacement";  ///< Displacement, structure -> coupler
inline constexpr const char* kCommand = "aero_command";                               ///< Command, coupler -> nodes
inline constexpr const char* kStatus = "aero_status";                                 ///< Status, nodes -> coupler
}  // namespace topics

/// The node side: takes the coupler's commands, answers with Status.
class NodeLink {
 public:
  NodeLink(Session& session, double timeout_s);

  /// Handshake: announce (joining), wait for the coupler (same hash), wait until every endpoint
  /// of the session matched, announce ready. Create the data endpoints before calling it. Then
  /// the watchdog (transport/watchdog.hpp) watches the coupler while the node computes.
  void join();

  /// The next command for this node. Throws RunAborted on ABORT (with the coupler's reason),
  /// PeerLost when the coupler is gone, TransportError when none comes within the timeout.
  Command next_command();

  /// Answers `c` with `state` (header: the command's step, subiteration and time).
  void report(const Command& c, NodeState state, const std::string& message = "", double residual = 0.0,
              std::int32_t iterations = 0);

  /// Best-effort FAILED status (from the node's error handler), so that the coupler can stop
  /// the others with this node's reason. Never throws; writes nothing when the session refused
  /// a run id in use (RunIdInUse): that run's coupler must not hear of this node.
  void report_failure(const std::string& message) noexcept;

  /// Waits until the coupler has every Status written (before exiting).
  void flush(double timeout_s);

  [[nodiscard]] double timeout_s() const { return timeout_s_; }

 private:
  Session& session_;
  double timeout_s_;
  Reader<Command>& commands_;
  Writer<Status>& status_;
  Command last_;       // the last command taken (for report_failure's header)
  Watchdog watchdog_;  // armed once joined: an ABORT or the coupler's loss while the node computes
};

/// The coupler side: orders the nodes, collects their answers.
class CouplerLink {
 public:
  CouplerLink(Session& session, std::vector<std::string> nodes, double timeout_s);

  /// Handshake: announce, wait for every node (same hash), match endpoints, wait until every
  /// node is ready, announce ready.
  void join();

  /// Sends a command to `target` ("" for every node).
  void command(CommandKind kind, const std::string& target, std::int32_t step, std::int32_t subiteration,
               double time_s, double dt_s, const std::string& reason = "");

  /// Waits for `node`'s Status for (step, subiteration) and checks that its state is `expected`.
  /// Throws TransportError with the node's message when it reports FAILED or another state.
  Status await_status(const std::string& node, std::int32_t step, std::int32_t subiteration, NodeState expected);

  /// STOP to every node, wait for each STOPPED, and release them. Returns normally on a clean stop.
  void stop(std::int32_t step, double time_s, const std::string& reason);

  /// Best-effort ABORT to every node with `reason` (from the coupler's error handler). Never
  /// throws; writes nothing when the session refused a run id in use (the nodes there belong to
  /// the other run).
  void abort(const std::string& reason) noexcept;

  [[nodiscard]] const std::vector<std::string>& nodes() const { return nodes_; }
  [[nodiscard]] double timeout_s() const { return timeout_s_; }

 private:
  Session& session_;
  std::vector<std::string> nodes_;
  double timeout_s_;
  Writer<Command>& commands_;
  Reader<Status>& status_;
};

}  // namespace aero::transport
