// fluid_node on the DDS bus: dispatches on [coupler] mode.
//   "coupled":          the flow solver under the coupler (coupled_bus.cpp).
//   "transport-check":  below (idl/support/transport_check.hpp): honest scaffolding, NOT a flow
// solver. It runs the real protocol at full size (handshake, its
// interface mesh, every command, a Displacement in and a SurfacePressure out per subiteration)
// with synthetic values that the coupler checks exactly, and checks the coupler's in turn.
#include "fluid_node/bus.hpp"

#include "fluid_node/coupled_bus.hpp"

#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/support/transport_check.hpp"
#include "idl/support/transport_check_node.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::fluid {

int run_bus(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (cfg.coupler.mode == kCoupledMode) return run_coupled(args, cfg);
  using namespace transport;
  namespace check = bus::check;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kFluidNode, check::kMode);

  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  auto& mesh_out = session.writer<InterfaceMesh>(topics::kFluidMesh, QosKind::latched, {{kCouplerNode}});
  auto& displacement_in = session.reader<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kCouplerNode}});
  auto& pressure_out = session.writer<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kCouplerNode}});

  try {
    link.join();
    InterfaceMesh mesh = check::fluid_mesh(cfg);
    mesh.header = session.header(0, 0, 0.0);
    mesh_out.write(mesh);
    const std::size_t n = mesh.n_points();
    log::info("transport check (scaffolding, not a flow solver): joined the run; interface mesh of ", n, " points (",
              cfg.fluid.grid_points[0], " x ", cfg.fluid.grid_points[1], ")");

    SurfacePressure pressure;
    pressure.pressure_jump_pa.resize(n);
    return check::answer_commands(link, setup.timeout_s, n, {"displacements", "points"}, displacement_in,
                                  [&](const Command& c) {
                                    const std::int32_t step = c.header.step, sub = c.header.subiteration;
                                    const Displacement d = session.await(displacement_in, {step, sub, kCouplerNode}, setup.timeout_s,
                                                                         "the displacement of the fluid points");
                                    // transport check: verify what came, send synthetic pressures
                                    check::verify(check::Field::fluid_translation, step, sub, d.translation_m, 3 * n, "fluid displacement");
                                    check::verify(check::Field::fluid_rotation, step, sub, d.rotation_rad, 3 * n, "fluid rotation");
                                    check::fill(check::Field::pressure_jump, step, sub, pressure.pressure_jump_pa);
                                    pressure.header = session.header(step, sub, c.header.time_s);
                                    pressure_out.write(pressure);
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

}  // namespace aero::fluid
