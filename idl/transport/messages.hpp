#pragma once
// The C++ side of the DDS contract (../aero_bus.idl): owning mirrors of the generated C types,
// field for field, with the same units and layouts. Nodes fill and read these; wire.hpp converts
// them to and from the generated C types without the nodes ever touching the C API.
//
// Per-point arrays are flattened point-major: 3-vectors (v0x, v0y, v0z, v1x, ...), scalars
// (s0, s1, ...); point k is point_ids[k] of the sender's InterfaceMesh.
#include <cstdint>
#include <string>
#include <vector>

namespace aero::transport {

/// Node names, as announced and as carried in SampleHeader::sender.
inline constexpr const char* kFluidNode = "fluid_node";
inline constexpr const char* kStructureNode = "structure_node";
inline constexpr const char* kCouplerNode = "coupler_node";

struct SampleHeader {
  std::string run_id;             ///< run identifier (also the DDS partition)
  std::int32_t step = 0;          ///< time step n+1 the sample belongs to; 0 before the first step
  std::int32_t subiteration = 0;  ///< global subiteration p, 1-based; 0 outside the loop
  double time_s = 0.0;            ///< physical time t(n+1) [s]
  std::string sender;             ///< node that wrote the sample
  std::string sender_host;        ///< host of the writing process
  std::int32_t sender_pid = 0;    ///< process id of the writing process
};

/// One node process of a run (who an announcement runs with; who a sample came from).
struct NodeProcess {
  std::string node;
  std::string host;
  std::int32_t pid = 0;
  bool operator==(const NodeProcess& o) const { return node == o.node && host == o.host && pid == o.pid; }
  bool operator<(const NodeProcess& o) const {
    return node != o.node ? node < o.node : host != o.host ? host < o.host
                                                           : pid < o.pid;
  }
};

struct Announcement {
  std::string node;  ///< key (with host, pid): fluid_node | structure_node | coupler_node
  std::string run_id;
  std::string config_hash;  ///< 16 hex digits (config::CaseConfig::hash_hex)
  std::string mode;         ///< e.g. "transport-check"
  std::int32_t pid = 0;
  std::string host;
  bool ready = false;              ///< endpoints matched: the node takes commands
  std::vector<NodeProcess> peers;  ///< once ready: the processes it runs with
  [[nodiscard]] NodeProcess process() const { return {node, host, pid}; }
};

struct InterfaceMesh {
  SampleHeader header;
  std::vector<std::int32_t> point_ids;  ///< [-], n_points
  std::vector<double> coordinates_m;    ///< (x0, y0, z0, x1, ...) [m], 3 n_points
  std::vector<std::int32_t> quads;      ///< 4 point indices per quad, CCW from +z; may be empty
  [[nodiscard]] std::size_t n_points() const { return point_ids.size(); }
};

struct Displacement {
  SampleHeader header;
  std::vector<double> translation_m;  ///< (ux0, uy0, uz0, ux1, ...) [m], 3 n_points
  std::vector<double> rotation_rad;   ///< (rx0, ry0, rz0, rx1, ...) [rad], 3 n_points or empty
};

struct SurfacePressure {
  SampleHeader header;
  std::vector<double> pressure_jump_pa;  ///< p_lower - p_upper per fluid point [Pa]
};

struct StructuralLoads {
  SampleHeader header;
  std::vector<double> pressure_jump_pa;  ///< p_lower - p_upper per structure node [Pa]
};

enum class CommandKind { init,
                         subiterate,
                         commit,
                         checkpoint,
                         restart,
                         stop,
                         abort };

struct Command {
  SampleHeader header;
  CommandKind kind = CommandKind::init;
  std::string target;  ///< node the command is for, "" for every node
  double dt_s = 0.0;   ///< physical time step [s]
  std::string reason;
  [[nodiscard]] bool is_for(const std::string& node) const { return target.empty() || target == node; }
};

enum class NodeState { ready,
                       subiterated,
                       committed,
                       checkpointed,
                       stopped,
                       failed };

struct Status {
  SampleHeader header;
  std::string node;
  NodeState state = NodeState::ready;
  double residual = 0.0;  ///< solver-defined norm [-]
  std::int32_t iterations = 0;
  std::string message;
};

const char* to_string(CommandKind k);
const char* to_string(NodeState s);

}  // namespace aero::transport
