// coupler_node on the DDS bus: owns time and orders the two other nodes.
//
// Two bus modes, chosen by [coupler] mode (the same for all three nodes; it is part of the
// configuration hash and of the announcement):
//   "coupled"          (the default) the coupling scheme: coupled_bus.cpp (loop/coupling_loop.hpp);
//   "transport-check"  (only when the case names it) the scaffolding below.
//
// The "transport check" mode (idl/support/transport_check.hpp): honest
// scaffolding, NOT the coupling scheme. It runs the real protocol at full size: handshake
// (configuration hashes), both interface meshes, then [coupler] steps x max_subiterations
// exchanges of
//     SUBITERATE -> fluid_node       + Displacement on the fluid points
//     fluid_node -> SurfacePressure  + Status
//     SUBITERATE -> structure_node   + StructuralLoads on the structure nodes
//     structure_node -> Displacement + Status
// then COMMIT each step and STOP at the end, with synthetic values checked exactly on both sides.
// It computes no physics and says so: summary.json (status, mode "transport-check", verdict
// kNoPhysics) and the last log line; it has no history.csv (nothing to post-process).
#include "coupler_node/bus.hpp"

#include "coupler_node/coupled_bus.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "common/io/atomic_file.hpp"
#include "common/io/json_file.hpp"
#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/support/transport_check.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::coupler {

namespace {
/// The q-quantile (0..1) of `v` [same unit], by nearest rank; v is reordered.
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::min<double>(v.size() - 1, q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// What a transport check's summary.json and last line say of it.
constexpr const char* kNoPhysics = "transport check: no physics computed";

/// summary.json of a transport check: status running, completed or failed (with failed_node),
/// the mode and the verdict kNoPhysics. Written atomically; a final state that cannot be written
/// so (a full disk) overwrites the file in place, as the coupled mode's.
void write_check_summary(const std::string& path, const std::string& run_id, const config::CaseConfig& cfg,
                         const std::string& status, const std::string& message, const std::string& failed_node = "") {
  io::Json j;
  j["case"] = cfg.case_.name;
  j["run_id"] = run_id;
  j["config_hash"] = cfg.hash_hex();
  j["mode"] = bus::check::kMode;
  j["status"] = status;
  j["verdict"] = kNoPhysics;
  j["message"] = message;
  if (!failed_node.empty()) j["failed_node"] = failed_node;
  j["steps_requested"] = cfg.coupler.steps;
  try {
    io::write_json_atomic(path, j);
  } catch (const io::FileError&) {
    if (status == "running") throw;
    io::overwrite_in_place(path, io::json_text(j));
  }
}
}  // namespace

int run_bus(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (cfg.coupler.mode == "coupled") return run_coupled(args, cfg);
  using namespace transport;
  namespace check = bus::check;
  using Clock = std::chrono::steady_clock;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kCouplerNode, check::kMode);
  const std::string summary_path = setup.run_dir + "/summary.json";

  Session session(setup.session);
  CouplerLink link(session, {kFluidNode, kStructureNode}, setup.timeout_s);
  auto& fluid_mesh_in = session.reader<InterfaceMesh>(topics::kFluidMesh, QosKind::latched, {{kFluidNode}});
  auto& structure_mesh_in = session.reader<InterfaceMesh>(topics::kStructureMesh, QosKind::latched, {{kStructureNode}});
  auto& to_fluid = session.writer<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kFluidNode}});
  auto& from_fluid = session.reader<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kFluidNode}});
  auto& to_structure = session.writer<StructuralLoads>(topics::kStructureLoads, QosKind::bulk, {{kStructureNode}});
  auto& from_structure =
      session.reader<Displacement>(topics::kStructureDisplacement, QosKind::bulk, {{kStructureNode}});

  try {
    write_check_summary(summary_path, args.run_id, cfg, "running", "synthetic fields only: no physics is computed");
    link.join();
    const double timeout = setup.timeout_s;
    const InterfaceMesh fluid_mesh = session.await(fluid_mesh_in, {0, 0, kFluidNode}, timeout, "the fluid interface mesh");
    const InterfaceMesh structure_mesh =
        session.await(structure_mesh_in, {0, 0, kStructureNode}, timeout, "the structure interface mesh");
    check::verify_mesh(fluid_mesh, check::fluid_mesh(cfg), "fluid interface mesh");
    check::verify_mesh(structure_mesh, check::structure_mesh(cfg), "structure interface mesh");
    const std::size_t nf = fluid_mesh.n_points(), ns = structure_mesh.n_points();
    const int steps = cfg.coupler.steps, subs = cfg.coupler.max_subiterations;
    const double dt = cfg.coupler.dt_s;
    log::info("transport check (scaffolding, not the coupling scheme): both nodes joined; fluid mesh ", nf,
              " points, structure mesh ", ns, " nodes; running ", steps, " steps x ", subs, " subiterations");

    const auto t_start = Clock::now();
    link.command(CommandKind::init, "", 0, 0, 0.0, dt);
    for (const auto& node : link.nodes()) link.await_status(node, 0, 0, NodeState::ready);

    Displacement d_fluid;
    d_fluid.translation_m.resize(3 * nf);
    d_fluid.rotation_rad.resize(3 * nf);
    StructuralLoads loads;
    loads.pressure_jump_pa.resize(ns);
    // One round trip an exchange, for the percentiles at the end: memory grows with the exchanges
    // done (8 bytes each), never with the run's length. (Reserving steps x subiterations took
    // 16 GB for a run "until stopped" of 1e8 steps x 20, which is out of memory on an 8 GB
    // machine, and its release under AddressSanitizer took longer than the lease.)
    constexpr std::size_t kReservedRoundTrips = std::size_t{1} << 20;
    std::vector<double> round_trip_ms;
    round_trip_ms.reserve(
        std::min(kReservedRoundTrips, static_cast<std::size_t>(steps) * static_cast<std::size_t>(subs)));

    for (int step = 1; step <= steps; ++step) {
      const double t = step * dt;
      for (int sub = 1; sub <= subs; ++sub) {
        // --- transport check: synthetic displacement (the predictor / relaxation goes here)
        check::fill(check::Field::fluid_translation, step, sub, d_fluid.translation_m);
        check::fill(check::Field::fluid_rotation, step, sub, d_fluid.rotation_rad);
        // ---
        const auto t0 = Clock::now();
        d_fluid.header = session.header(step, sub, t);
        to_fluid.write(d_fluid);
        link.command(CommandKind::subiterate, kFluidNode, step, sub, t, dt);
        const SurfacePressure p =
            session.await(from_fluid, {step, sub, kFluidNode}, timeout, "the pressure from " + std::string(kFluidNode));
        round_trip_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        link.await_status(kFluidNode, step, sub, NodeState::subiterated);
        // --- transport check: verify the pressure, synthetic loads (the mapping goes here)
        check::verify(check::Field::pressure_jump, step, sub, p.pressure_jump_pa, nf, "fluid pressure");
        check::fill(check::Field::loads, step, sub, loads.pressure_jump_pa);
        // ---
        loads.header = session.header(step, sub, t);
        to_structure.write(loads);
        link.command(CommandKind::subiterate, kStructureNode, step, sub, t, dt);
        const Displacement d_structure = session.await(from_structure, {step, sub, kStructureNode}, timeout,
                                                       "the displacement from " + std::string(kStructureNode));
        link.await_status(kStructureNode, step, sub, NodeState::subiterated);
        // --- transport check: verify the displacement (the convergence test goes here)
        check::verify(check::Field::structure_translation, step, sub, d_structure.translation_m, 3 * ns,
                      "structure displacement");
        check::verify(check::Field::structure_rotation, step, sub, d_structure.rotation_rad, 3 * ns,
                      "structure rotation");
        // ---
      }
      link.command(CommandKind::commit, "", step, 0, t, dt);
      for (const auto& node : link.nodes()) link.await_status(node, step, 0, NodeState::committed);
      if (step % 50 == 0 || step == steps) log::info("step ", step, " of ", steps, " committed");
    }
    // Nothing duplicated or reordered (a lost sample would have timed out above).
    for (const EndpointBase* r : std::initializer_list<const EndpointBase*>{&from_fluid, &from_structure})
      if (r->dropped() != 0 || r->repeated() != 0)
        throw std::runtime_error("transport check: topic '" + r->topic_name() + "': " + std::to_string(r->dropped()) +
                                 " sample(s) dropped (foreign or stale), " + std::to_string(r->repeated()) +
                                 " repeated or out of order");
    link.stop(steps, steps * dt, "transport check complete");
    const double wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    const std::size_t exchanges = round_trip_ms.size();
    const double median = quantile(round_trip_ms, 0.5), p95 = quantile(round_trip_ms, 0.95),
                 p999 = quantile(round_trip_ms, 0.999), worst = quantile(round_trip_ms, 1.0);
    log::info("transport check passed: ", exchanges, " exchanges (", steps, " steps x ", subs,
              " subiterations), every value checked, none lost, duplicated or reordered; fluid round trip (", 6 * nf,
              " displacement values out, ", nf, " pressures back) median ", median, " ms, 95th percentile ", p95,
              " ms, 99.9th percentile ", p999, " ms, max ", worst, " ms; ", wall_s, " s in all, ",
              static_cast<double>(exchanges) / wall_s, " exchanges/s");
    const std::string outcome = std::string(kNoPhysics) + " (" + std::to_string(exchanges) +
                                " exchanges of synthetic fields passed; [coupler] mode = \"coupled\" runs the case)";
    write_check_summary(summary_path, args.run_id, cfg, "completed", outcome);
    log::info(outcome);
    return 0;
  } catch (const std::exception& e) {
    link.abort(std::string(kCouplerNode) + " stopped the run: " + e.what());
    try {
      write_check_summary(summary_path, args.run_id, cfg, "failed", e.what(), failed_node_of(std::current_exception()));
    } catch (const std::exception& x) {
      log::warn("summary.json: ", x.what());
    }
    throw;
  }
}

}  // namespace aero::coupler
