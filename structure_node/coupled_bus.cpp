// structure_node, bus mode "coupled": the structural half of the partitioned coupling.
//
//   join -> InterfaceMesh (the structural mesh nodes, step 0)
//   INIT        model, mass, Rayleigh damping, initial condition ([structure]), the lowest mode
//               shapes to structure_modes.vtu -> READY
//   RESTART k   the committed state of step k from checkpoints/structure_node_step_<k>.bin
//               (config hash, model and step checked) -> READY
//   SUBITERATE  StructuralLoads(step, p): pressure jump p_lower - p_upper at each node [Pa],
//               +z positive; Newmark step n -> n+1 from the committed state n (any number of
//               times, bitwise identical for identical loads); Displacement(step, p) of each
//               node (translation [m], rotation vector [rad]) -> SUBITERATED (residual: final
//               Newton force residual [N], iterations: Newton iterations)
//   COMMIT      step n+1 becomes the committed state -> COMMITTED; VTK every vtk_interval (and wing.pvd)
//   CHECKPOINT  the committed state to checkpoints/structure_node_step_<n>.bin -> CHECKPOINTED
//   STOP        -> STOPPED, return 0
// SUBITERATED, COMMITTED and CHECKPOINTED carry the node's timing record in their message
// (common/timing/timing_record.hpp: wait_s, work_s; a subiteration adds Newton's assembly_s,
// factorization_s, solve_s and factorizations).
// Any failure (Newton, non-finite loads or results, a command out of order): FAILED with the
// node, step, subiteration and what to do, then the exception leaves (non-zero exit).
// The StructuralStepper (core/structural_stepper.hpp) does the physics; this file is the bus.
#include "coupled_bus.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "io/atomic_file.hpp"
#include "error/failure.hpp"
#include "error/stop_signal.hpp"
#include "initial_condition.hpp"
#include "log/log.hpp"
#include "model_setup.hpp"
#include "node_checkpoint.hpp"
#include "structural_stepper.hpp"
#include "support/bus_setup.hpp"
#include "surface_strain.hpp"
#include "timing/timing_record.hpp"
#include "transport/coupling.hpp"
#include "vtk/pvd_collection.hpp"
#include "vtu_writer.hpp"

namespace aero::structure {

namespace {

inline constexpr const char* kMode = "coupled";
inline constexpr int kModeShapes = 6;  ///< mode shapes written at INIT (structure_modes.vtu)

/// An error of the command (step, subiteration) of this node, with its context.
Failure failure(std::int32_t step, std::int32_t sub, const std::string& what, ExitCode kind = ExitCode::protocol) {
  return Failure(kind, transport::kStructureNode, step, sub, what);
}

transport::InterfaceMesh interface_mesh(const ShellMesh& m) {
  transport::InterfaceMesh out;
  const int n = m.n_nodes();
  out.point_ids.resize(static_cast<std::size_t>(n));
  out.coordinates_m.resize(static_cast<std::size_t>(3 * n));
  for (int v = 0; v < n; ++v) {
    out.point_ids[static_cast<std::size_t>(v)] = v;
    for (int c = 0; c < 3; ++c) out.coordinates_m[static_cast<std::size_t>(3 * v + c)] = m.nodes_m[v](c);
  }
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) out.quads.push_back(q[static_cast<std::size_t>(k)]);
  return out;
}

/// The deformed wing of the committed state with its displacement and rotation, the last
/// pressure jump (point data) and its strain (cell data, surface_strain.hpp), to
/// RUN_DIR/structure_step_<n, 6 digits>.vtu; then RUN_DIR/wing.pvd, the collection of those files
/// with their physical times (ParaView opens the series as one animation).
void write_step_vtu(const std::string& run_dir, const ShellMesh& mesh, const DynamicState& d,
                    const Eigen::VectorXd& pressure_pa, double thickness_m, double dt_s) {
  ShellMesh deformed = mesh;
  for (int v = 0; v < mesh.n_nodes(); ++v) deformed.nodes_m[v] += d.s.q.segment<3>(6 * v);
  std::vector<io::VtuField> fields = io::displacement_fields("", d.s.q);
  fields.push_back({"pressure_jump_pa", 1, std::vector<double>(pressure_pa.data(), pressure_pa.data() + pressure_pa.size())});
  const std::vector<ElementStrain> strain = element_strains(mesh, d.s.q, thickness_m);
  io::VtuField membrane{"membrane_strain", 3, {}}, curvature{"curvature_per_m", 3, {}},
      surface{"surface_strain_equivalent", 1, {}};
  for (const auto& e : strain) {
    for (int c = 0; c < 3; ++c) {
      membrane.values.push_back(e.membrane(c));
      curvature.values.push_back(e.curvature(c));
    }
    surface.values.push_back(e.surface_equivalent);
  }
  char name[64];
  std::snprintf(name, sizeof name, "/structure_step_%06ld.vtu", d.step);
  io::write_vtu(run_dir + name, deformed, fields, {membrane, curvature, surface});
  ::aero::io::write_file_atomic(run_dir + "/wing.pvd",
                                vtk::collection_text(vtk::scan_series(run_dir, "structure_step_", ".vtu", d.step, dt_s)));
}

}  // namespace

int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  using namespace transport;
  using Clock = std::chrono::steady_clock;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kStructureNode, kMode);
  const std::string model_kind = model_name(args, cfg);
  const auto& sc = cfg.structure;

  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  auto& mesh_out = session.writer<InterfaceMesh>(topics::kStructureMesh, QosKind::latched, {{kCouplerNode}});
  auto& loads_in = session.reader<StructuralLoads>(topics::kStructureLoads, QosKind::bulk, {{kCouplerNode}});
  auto& displacement_out =
      session.writer<Displacement>(topics::kStructureDisplacement, QosKind::bulk, {{kCouplerNode}});

  try {
    // The model first (its mesh is the interface mesh); the initial state at INIT / RESTART.
    const LinearShellModel base = build_model(cfg, setup.run_dir);
    const NonlinearShellModel model(base, model_kind_from_name(model_kind));
    SparseMatrix M = base.make_matrix();
    base.assemble_mass(M);
    const RayleighDamping damping = rayleigh(sc);
    const NewtonOptions newton = newton_options(sc);
    const ShellMesh& mesh = base.mesh();
    const int n = mesh.n_nodes();
    const CheckpointTag tag{cfg.hash_hex(), model_kind, 0};
    log::info("structure model ", model_kind, ": ", n, " nodes, ", model.n_free(), " free DOFs; Newton tolerance ",
              newton.force_tol, " (force), ", newton.energy_tol, " (energy), at most ", newton.max_iterations,
              " iterations, ", newton.tangent == TangentKind::consistent ? "consistent tangent with the follower-load stiffness"
                                                                          : "symmetric tangent");

    link.join();
    InterfaceMesh im = interface_mesh(mesh);
    im.header = session.header(0, 0, 0.0);
    mesh_out.write(im);
    log::info("coupled mode: joined the run; interface mesh of ", n, " structure nodes, ", mesh.n_elements(), " quads");

    std::unique_ptr<StructuralStepper> stepper;
    Eigen::VectorXd pressure(n), translation(3 * n), rotation(3 * n);
    Displacement out;
    out.translation_m.resize(static_cast<std::size_t>(3 * n));
    out.rotation_rad.resize(static_cast<std::size_t>(3 * n));
    long committed = 0;
    std::int32_t subiterated = 0;  // the last subiteration of step committed + 1 (0: none yet)
    long subiterations = 0, newton_total = 0, checkpoints = 0;
    const auto t_start = Clock::now();
    timing::NodeTimer timer;

    for (;;) {
      if (const int sig = stop_requested()) {  // between commands (error/stop_signal.hpp)
        link.report_failure(std::string(kStructureNode) + ": stopped by " + signal_name(sig) + " after step " +
                            std::to_string(committed));
        log::error("stopped by ", signal_name(sig));
        return 128 + sig;
      }
      timer.begin_wait();
      const Command c = link.next_command();
      timer.work_started();  // SUBITERATE restarts it once its loads are in
      const std::int32_t step = c.header.step, sub = c.header.subiteration;
      switch (c.kind) {
        case CommandKind::init: {
          if (step != 0) throw failure(step, 0, "INIT for step " + std::to_string(step) + " (expected 0)");
          // The lowest mode shapes of the undeformed wing, for ParaView (structure_modes.vtu).
          (void)write_mode_shapes(base, kModeShapes, setup.run_dir);
          const InitialCondition ic = initial_condition(sc, base, M);
          stepper = std::make_unique<StructuralStepper>(model, M, damping.alpha_per_s, damping.beta_s, newton,
                                                        ic.velocity());
          committed = 0;
          subiterated = 0;
          link.report(c, NodeState::ready);
          break;
        }
        case CommandKind::restart: {
          if (step < 1) throw failure(step, 0, "RESTART needs the step of a checkpoint (>= 1)");
          auto st = std::make_unique<StructuralStepper>(model, M, damping.alpha_per_s, damping.beta_s, newton);
          CheckpointTag want = tag;
          want.step = step;
          const std::string path = checkpoint_path(setup.run_dir, step);
          try {
            restore_node_checkpoint(path, *st, want);
          } catch (const std::exception& e) {
            throw failure(step, 0, std::string("RESTART: ") + e.what(), ExitCode::input);
          }
          stepper = std::move(st);
          committed = step;
          subiterated = 0;
          log::info("restarted from ", path, ": step ", step, ", t = ", stepper->committed().time_s, " s");
          link.report(c, NodeState::ready);
          break;
        }
        case CommandKind::subiterate: {
          if (!stepper) throw failure(step, sub, "SUBITERATE before INIT or RESTART");
          if (step != committed + 1)
            throw failure(step, sub, "SUBITERATE of step " + std::to_string(step) + " while step " +
                                         std::to_string(committed) + " is the last committed one");
          if (c.dt_s != cfg.coupler.dt_s)
            throw failure(step, sub, "the command's time step " + std::to_string(c.dt_s) +
                                         " s differs from [coupler] dt_s = " + std::to_string(cfg.coupler.dt_s) +
                                         " s (the nodes read different case files?)");
          const StructuralLoads loads =
              session.await(loads_in, {step, sub, kCouplerNode}, setup.timeout_s, "the loads on the structure nodes");
          timer.work_started();
          if (loads.pressure_jump_pa.size() != static_cast<std::size_t>(n))
            throw failure(step, sub, "StructuralLoads with " + std::to_string(loads.pressure_jump_pa.size()) +
                                         " pressure values for " + std::to_string(n) + " structure nodes");
          int bad = -1, n_bad = 0;
          for (int v = 0; v < n; ++v) {
            pressure(v) = loads.pressure_jump_pa[static_cast<std::size_t>(v)];
            if (!std::isfinite(pressure(v)) && n_bad++ == 0) bad = v;
          }
          if (bad >= 0) {
            const Eigen::Vector3d& x = mesh.nodes_m[bad];
            std::ostringstream o;
            o << "the pressure jump from the coupler is not finite (" << pressure(bad) << " Pa) at structure node "
              << bad << " (" << x.x() << ", " << x.y() << ", " << x.z() << ") m and " << n_bad - 1
              << " other nodes: the fluid solution or the mapping produced NaN; look at the fluid_node log";
            throw failure(step, sub, o.str(), ExitCode::numerical);
          }
          StepStatus status;
          try {
            status = stepper->subiterate(c.dt_s, pressure);
          } catch (const std::exception& e) {
            throw failure(step, sub, std::string(e.what()) +
                                         ". Try a smaller [coupler] dt_s, [structure] follower_load_stiffness = true "
                                         "(the pressure's load stiffness in the tangent), or a larger "
                                         "newton_max_iterations; check that the loads are physical",
                          ExitCode::numerical);
          }
          stepper->nodal_motion(translation, rotation);
          for (Eigen::Index i = 0; i < 3 * n; ++i) {
            out.translation_m[static_cast<std::size_t>(i)] = translation(i);
            out.rotation_rad[static_cast<std::size_t>(i)] = rotation(i);
          }
          timer.stage("assembly_s", status.assembly_s);
          timer.stage("factorization_s", status.factorization_s);
          timer.stage("solve_s", status.solve_s);
          timer.stage("factorizations", status.factorizations);
          const std::string record = timer.record();
          out.header = session.header(step, sub, c.header.time_s);
          displacement_out.write(out);
          link.report(c, NodeState::subiterated, record, status.residual_n, status.newton_iterations);
          log::debug("step ", step, " subiteration ", sub, ": ", status.newton_iterations, " Newton iterations, |r| = ",
                     status.residual_n, " N");
          subiterated = sub;
          ++subiterations;
          newton_total += status.newton_iterations;
          break;
        }
        case CommandKind::commit: {
          if (step != committed + 1 || subiterated == 0)
            throw failure(step, 0, "COMMIT of step " + std::to_string(step) + " without a subiteration of it (last "
                                   "committed step " + std::to_string(committed) + ")");
          stepper->commit();
          committed = step;
          subiterated = 0;
          const DynamicState& d = stepper->committed();
          if (sc.vtk_interval > 0 && committed % sc.vtk_interval == 0)
            write_step_vtu(setup.run_dir, mesh, d, pressure, sc.thickness_m, cfg.coupler.dt_s);
          double uz_max = 0.0;
          for (int v = 0; v < n; ++v) uz_max = std::max(uz_max, std::abs(d.s.q(6 * v + 2)));
          const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
          if (committed % 50 == 0)
            log::info("step ", committed, "  t = ", d.time_s, " s  max |u_z| = ", uz_max, " m  (", subiterations,
                      " subiterations, ", newton_total, " Newton iterations so far, ", wall, " s)");
          else
            log::debug("step ", committed, "  t = ", d.time_s, " s  max |u_z| = ", uz_max, " m");
          link.report(c, NodeState::committed, timer.record());
          break;
        }
        case CommandKind::checkpoint: {
          if (!stepper || step != committed)
            throw failure(step, 0, "CHECKPOINT of step " + std::to_string(step) + " but the last committed step is " +
                                   std::to_string(committed));
          CheckpointTag t = tag;
          t.step = step;
          const std::string path = checkpoint_path(setup.run_dir, step);
          write_node_checkpoint(path, *stepper, t);
          ++checkpoints;
          log::info("checkpoint of step ", step, " written to ", path);
          link.report(c, NodeState::checkpointed, timer.record());
          break;
        }
        case CommandKind::stop: {
          std::ostringstream msg;
          msg << model_kind << " structure: committed through step " << committed << "; this process: "
              << subiterations << " subiterations, " << newton_total << " Newton iterations, " << checkpoints
              << " checkpoints, " << std::chrono::duration<double>(Clock::now() - t_start).count() << " s";
          link.report(c, NodeState::stopped, msg.str());
          link.flush(setup.timeout_s);
          log::info("coupled mode done: ", msg.str(), "; stopping (", c.reason, ")");
          return 0;
        }
        default:
          throw failure(step, sub, std::string("unexpected command ") + to_string(c.kind) + " in the coupled mode");
      }
    }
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
