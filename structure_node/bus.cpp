// structure_node on the DDS bus. Two bus modes, chosen by [coupler] mode (the same for all
// three nodes; part of the configuration hash):
//   "coupled"          the Newmark structure under the coupler's commands: coupled_bus.cpp;
//   "transport-check"  the scaffolding below.
//
// The "transport check" mode (idl/support/transport_check.hpp): honest
// scaffolding, NOT a structural solver. It runs the real protocol at full size (handshake, its
// interface mesh of the shared wing-surface points, every command, StructuralLoads in and a
// Displacement out per subiteration) with synthetic values that the coupler checks exactly, and
// checks the coupler's in turn.
#include "structure_node/bus.hpp"

#include "structure_node/coupled_bus.hpp"

#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/support/transport_check.hpp"
#include "idl/support/transport_check_node.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::structure {

int run_bus(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (cfg.coupler.mode == "coupled") return run_coupled(args, cfg);
  using namespace transport;
  namespace check = bus::check;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kStructureNode, check::kMode);

  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  auto& mesh_out = session.writer<InterfaceMesh>(topics::kStructureMesh, QosKind::latched, {{kCouplerNode}});
  auto& loads_in = session.reader<StructuralLoads>(topics::kStructureLoads, QosKind::bulk, {{kCouplerNode}});
  auto& displacement_out =
      session.writer<Displacement>(topics::kStructureDisplacement, QosKind::bulk, {{kCouplerNode}});

  try {
    link.join();
    InterfaceMesh mesh = check::structure_mesh(cfg);
    mesh.header = session.header(0, 0, 0.0);
    mesh_out.write(mesh);
    const std::size_t n = mesh.n_points();
    log::info("transport check (scaffolding, not a structural solver): joined the run; interface mesh of ", n,
              " nodes (", cfg.case_.surface.n_chord, " x ", cfg.case_.surface.n_span, "), model ", cfg.structure.model,
              " (not used in this mode)");

    Displacement displacement;
    displacement.translation_m.resize(3 * n);
    displacement.rotation_rad.resize(3 * n);
    return check::answer_commands(link, setup.timeout_s, n, {"loads", "nodes"}, loads_in, [&](const Command& c) {
      const std::int32_t step = c.header.step, sub = c.header.subiteration;
      const StructuralLoads loads =
          session.await(loads_in, {step, sub, kCouplerNode}, setup.timeout_s, "the loads on the structure nodes");
      // transport check: verify what came, send synthetic displacements
      check::verify(check::Field::loads, step, sub, loads.pressure_jump_pa, n, "structural loads");
      check::fill(check::Field::structure_translation, step, sub, displacement.translation_m);
      check::fill(check::Field::structure_rotation, step, sub, displacement.rotation_rad);
      displacement.header = session.header(step, sub, c.header.time_s);
      displacement_out.write(displacement);
    });
  } catch (const RunAborted&) {
    throw;  // the coupler knows
  } catch (const PeerLost&) {
    throw;  // nobody to tell
  } catch (const std::exception& e) {
    link.report_failure(e.what());
    throw;
  }
}

}  // namespace aero::structure
