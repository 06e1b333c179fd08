#include "idl/transport/wire.hpp"

#include <stdexcept>

namespace aero::transport {

namespace {

// Views: the generated sequence and string fields point into the C++ message. _release = false
// tells Cyclone the buffers are not its own; it only reads them during dds_write.
char* str(const std::string& s) { return const_cast<char*>(s.c_str()); }

dds_sequence_double seq(const std::vector<double>& v) {
  return {static_cast<uint32_t>(v.size()), static_cast<uint32_t>(v.size()), const_cast<double*>(v.data()), false};
}
dds_sequence_long seq(const std::vector<std::int32_t>& v) {
  return {static_cast<uint32_t>(v.size()), static_cast<uint32_t>(v.size()), const_cast<std::int32_t*>(v.data()),
          false};
}

std::string copy(const char* s) { return s ? std::string(s) : std::string(); }
std::vector<double> copy(const dds_sequence_double& s) { return {s._buffer, s._buffer + s._length}; }
std::vector<std::int32_t> copy(const dds_sequence_long& s) { return {s._buffer, s._buffer + s._length}; }

aero_bus_SampleHeader view_header(const SampleHeader& h) {
  return {str(h.run_id), h.step, h.subiteration, h.time_s, str(h.sender), str(h.sender_host), h.sender_pid};
}
SampleHeader copy_header(const aero_bus_SampleHeader& h) {
  return {copy(h.run_id), h.step, h.subiteration, h.time_s, copy(h.sender), copy(h.sender_host), h.sender_pid};
}

}  // namespace

const char* to_string(CommandKind k) {
  switch (k) {
    case CommandKind::init: return "INIT";
    case CommandKind::subiterate: return "SUBITERATE";
    case CommandKind::commit: return "COMMIT";
    case CommandKind::checkpoint: return "CHECKPOINT";
    case CommandKind::restart: return "RESTART";
    case CommandKind::stop: return "STOP";
    case CommandKind::abort: return "ABORT";
  }
  return "?";
}

const char* to_string(NodeState s) {
  switch (s) {
    case NodeState::ready: return "READY";
    case NodeState::subiterated: return "SUBITERATED";
    case NodeState::committed: return "COMMITTED";
    case NodeState::checkpointed: return "CHECKPOINTED";
    case NodeState::stopped: return "STOPPED";
    case NodeState::failed: return "FAILED";
  }
  return "?";
}

// The enumerators of messages.hpp and of the IDL are declared in the same order.
static_assert(static_cast<int>(CommandKind::abort) == aero_bus_CMD_ABORT);
static_assert(static_cast<int>(NodeState::failed) == aero_bus_STATE_FAILED);

aero_bus_Announcement Wire<Announcement>::view(const Announcement& m, std::vector<aero_bus_NodeProcess>& peers) {
  peers.clear();
  for (const NodeProcess& p : m.peers) peers.push_back({str(p.node), str(p.host), p.pid});
  const dds_sequence_aero_bus_NodeProcess seq_peers{static_cast<uint32_t>(peers.size()),
                                                    static_cast<uint32_t>(peers.size()), peers.data(), false};
  return {str(m.node), str(m.run_id), str(m.config_hash), str(m.mode), m.pid, str(m.host), m.ready, seq_peers};
}
Announcement Wire<Announcement>::from_c(const C& c) {
  Announcement a{copy(c.node), copy(c.run_id), copy(c.config_hash), copy(c.mode), c.pid, copy(c.host), c.ready, {}};
  for (uint32_t k = 0; k < c.peers._length; ++k)
    a.peers.push_back({copy(c.peers._buffer[k].node), copy(c.peers._buffer[k].host), c.peers._buffer[k].pid});
  return a;
}

aero_bus_InterfaceMesh Wire<InterfaceMesh>::view(const InterfaceMesh& m) {
  return {view_header(m.header), seq(m.point_ids), seq(m.coordinates_m), seq(m.quads)};
}
InterfaceMesh Wire<InterfaceMesh>::from_c(const C& c) {
  return {copy_header(c.header), copy(c.point_ids), copy(c.coordinates_m), copy(c.quads)};
}

aero_bus_Displacement Wire<Displacement>::view(const Displacement& m) {
  return {view_header(m.header), seq(m.translation_m), seq(m.rotation_rad)};
}
Displacement Wire<Displacement>::from_c(const C& c) {
  return {copy_header(c.header), copy(c.translation_m), copy(c.rotation_rad)};
}

aero_bus_SurfacePressure Wire<SurfacePressure>::view(const SurfacePressure& m) {
  return {view_header(m.header), seq(m.pressure_jump_pa)};
}
SurfacePressure Wire<SurfacePressure>::from_c(const C& c) {
  return {copy_header(c.header), copy(c.pressure_jump_pa)};
}

aero_bus_StructuralLoads Wire<StructuralLoads>::view(const StructuralLoads& m) {
  return {view_header(m.header), seq(m.pressure_jump_pa)};
}
StructuralLoads Wire<StructuralLoads>::from_c(const C& c) {
  return {copy_header(c.header), copy(c.pressure_jump_pa)};
}

aero_bus_Command Wire<Command>::view(const Command& m) {
  return {view_header(m.header), static_cast<aero_bus_CommandKind>(m.kind), str(m.target), m.dt_s, str(m.reason)};
}
Command Wire<Command>::from_c(const C& c) {
  if (c.kind < aero_bus_CMD_INIT || c.kind > aero_bus_CMD_ABORT)
    throw std::runtime_error("received a Command with unknown kind " + std::to_string(static_cast<int>(c.kind)));
  return {copy_header(c.header), static_cast<CommandKind>(c.kind), copy(c.target), c.dt_s, copy(c.reason)};
}

aero_bus_Status Wire<Status>::view(const Status& m) {
  return {view_header(m.header), str(m.node), static_cast<aero_bus_NodeState>(m.state), m.residual, m.iterations,
          str(m.message)};
}
Status Wire<Status>::from_c(const C& c) {
  if (c.state < aero_bus_STATE_READY || c.state > aero_bus_STATE_FAILED)
    throw std::runtime_error("received a Status with unknown state " + std::to_string(static_cast<int>(c.state)));
  return {copy_header(c.header), copy(c.node), static_cast<NodeState>(c.state), c.residual, c.iterations,
          copy(c.message)};
}

}  // namespace aero::transport
