// coupler_node, bus mode "coupled": the real coupling scheme on the DDS bus.
//
//   handshake (mode "coupled": both physics nodes must run it too) -> both InterfaceMesh ->
//   mappings (identity if coincident, else thin-plate spline; logged) -> INIT (the fluid's steady
//   flow, the structure's initial state) -> CouplingLoop over [coupler] steps, whose callbacks are
//   the exchanges below -> STOP. Outputs: history.csv, iterations.log, summary.json.
//
//   fluid callback:      Displacement(step, k) on the fluid points + SUBITERATE -> fluid_node;
//                        SurfacePressure(step, k) + Status{SUBITERATED, residual, iterations}
//   structure callback:  StructuralLoads(step, k) + SUBITERATE -> structure_node;
//                        Displacement(step, k) + Status{SUBITERATED, residual, Newton iterations}
//   commit:              COMMIT(step) -> all, Status{COMMITTED} from each
//   checkpoint:          CHECKPOINT(step) -> all, Status{CHECKPOINTED} from each, then the
//                        coupler's own state -> checkpoints/coupler_node_step_<step>.bin
//   restart ([coupler] restart_step = k > 0): the coupler's checkpoint of step k is read first,
//   RESTART(k) -> all instead of INIT, Status{READY, step k} from each; history.csv and
//   iterations.log cut back to steps 1..k; the loop restored and run over steps k+1..steps.
//   continuation ([coupler] continued_from_step = restart_step = k: another run's checkpoint set
//   copied into this run folder, loop/continuation.hpp): the same restart, where the checkpoints
//   may be of another dynamic pressure (config::judge_restart_hash); then the IQN-ILS reuse
//   columns (of the old q's interface operator) are dropped; summary.json "continued_from".
//   timing: every exchange's round trip is timed here and joined with the nodes' timing records
//   (their Status messages) into one row a step of timing.csv and summary.json's "timing"
//   (loop/step_timing.hpp, docs/performance.md).
#include "coupler_node/coupled_bus.hpp"

#include <chrono>
#include <optional>
#include <sstream>

#include "coupler_node/loop/continuation.hpp"
#include "coupler_node/loop/coupler_checkpoint.hpp"
#include "coupler_node/loop/coupling_loop.hpp"
#include "coupler_node/core/mapping/interface_overlap.hpp"
#include "coupler_node/loop/loop_config.hpp"
#include "coupler_node/loop/run_outputs.hpp"
#include "coupler_node/loop/step_timing.hpp"
#include "coupler_node/loop/timing_outputs.hpp"
#include "common/error/stop_signal.hpp"
#include "common/io/atomic_file.hpp"
#include "common/config/restart_record.hpp"
#include "common/io/json_file.hpp"
#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::coupler {

namespace {

inline constexpr const char* kMode = "coupled";

PointMatrix points_of(const transport::InterfaceMesh& m, const std::string& what) {
  if (m.coordinates_m.size() != 3 * m.n_points())
    throw std::runtime_error(what + ": " + std::to_string(m.coordinates_m.size()) + " coordinates for " +
                             std::to_string(m.n_points()) + " points (expected 3 per point)");
  PointMatrix p(static_cast<Eigen::Index>(m.n_points()), 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (int c = 0; c < 3; ++c) p(i, c) = m.coordinates_m[static_cast<std::size_t>(3 * i + c)];
  return p;
}

/// SIGTERM or SIGINT arrived: the run ends after the step `step` (error/stop_signal.hpp).
struct StopRequested {
  int signal, step;
};

/// After each step: its lines in the history files, its row of the wall-time breakdown, then the
/// look at the stop signals.
class StepOutputs final : public LoopObserver {
 public:
  StepOutputs(RunOutputs& outputs, TimingCsv& csv, StepTimingLog& log) : outputs_(outputs), csv_(csv), log_(log) {}
  void on_subiteration(const SubiterationRecord& r) override { outputs_.on_subiteration(r); }
  void on_step(const StepRecord& r) override {
    outputs_.on_step(r);
    csv_.write(log_.close_step(r.step, r.subiterations, r.mapping_s));
    csv_.flush();  // one write(2) of one line a step: a killed coupler loses no row
    if (const int sig = stop_requested()) {
      outputs_.flush();
      throw StopRequested{sig, r.step};
    }
  }

 private:
  RunOutputs& outputs_;
  TimingCsv& csv_;
  StepTimingLog& log_;
};

/// summary.json of the coupler (scripts/postprocess.sh adds its "postprocess" member). status:
/// running, completed, failed (failed_node: the node whose failure ended the run), stopped.
/// Written atomically; when that fails (a full disk) the final state overwrites the file in place
/// (io::overwrite_in_place), so that it never keeps saying "running".
void write_summary(const std::string& path, const std::string& run_id, const config::CaseConfig& cfg,
                   const io::Json& continued_from, const std::string& status, const std::string& message,
                   const CouplingLoop* loop,
                   const std::string& mapping, double wall_s, Eigen::Index nf, Eigen::Index ns, Eigen::Index tip,
                   const StepTimingLog* timing = nullptr, const std::string& failed_node = "") {
  io::Json j = io::Json::object();
  if (status != "running") {  // a fresh file at the start; later keep members written by others
    try {
      j = io::read_json_object(path);
    } catch (const std::exception&) {
    }
  }
  j["case"] = cfg.case_.name;
  j["run_id"] = run_id;  // which launch wrote it (build/bin/run_summary checks it)
  j["config_hash"] = cfg.hash_hex();
  j["status"] = status;
  j["message"] = message;
  if (!failed_node.empty()) j["failed_node"] = failed_node;
  j["steps_requested"] = cfg.coupler.steps;
  j["dt_s"] = cfg.coupler.dt_s;
  j["structure_model"] = cfg.structure.model;
  j["dynamic_pressure_pa"] = cfg.case_.dynamic_pressure_pa;
  j["acceleration"] = cfg.coupler.acceleration;
  j["mapping"] = mapping;
  j["fluid_points"] = static_cast<long>(nf);
  j["structure_nodes"] = static_cast<long>(ns);
  j["te_tip_node"] = static_cast<long>(tip);
  j["restart_step"] = cfg.coupler.restart_step;
  // A continuation: where its first continued_from_step steps (and its initial state) came from,
  // with the dynamic pressure they ran at (dynamic_pressure_pa above is this run's).
  if (continued_from.is_object()) j["continued_from"] = continued_from;
  if (loop) {
    const int n = loop->steps_done();
    j["steps_done"] = n;
    j["time_s"] = n * cfg.coupler.dt_s;
    j["mean_subiterations"] = n > 0 ? static_cast<double>(loop->total_subiterations()) / n : 0.0;
    j["max_subiterations_used"] = loop->max_subiterations_used();
    j["unconverged_steps"] = loop->unconverged_steps();
    // Inner iterations per step over the steps this process ran (a restart starts them again).
    const int m = loop->steps_run();
    j["mean_fluid_subiterations"] = m > 0 ? static_cast<double>(loop->fluid_iterations_run()) / m : 0.0;
    j["mean_newton_iterations"] = m > 0 ? static_cast<double>(loop->newton_iterations_run()) / m : 0.0;
  }
  j["wall_time_s"] = wall_s;
  if (timing && timing->steps_in_totals() > 0)
    j["timing"] = timing_summary_json(timing->totals(), timing->steps_in_totals());
  try {
    io::write_json_atomic(path, j);
  } catch (const io::FileError&) {
    if (status == "running") throw;
    io::overwrite_in_place(path, io::json_text(j));
  }
}

}  // namespace

std::string failed_node_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const transport::NodeFailed& f) {
    return f.node();
  } catch (const transport::PeerLost& f) {
    return f.node();
  } catch (...) {
  }
  return transport::kCouplerNode;
}

int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  using namespace transport;
  using Clock = std::chrono::steady_clock;
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kCouplerNode, kMode);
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

  const auto t_start = Clock::now();
  std::unique_ptr<CouplingLoop> loop;
  std::unique_ptr<RunOutputs> outputs;
  std::unique_ptr<TimingCsv> timing_csv;
  std::unique_ptr<StepOutputs> observer;
  StepTimingLog timing_log;
  std::string mapping_text = "(not built)";
  int last_checkpoint = cfg.coupler.restart_step;
  Eigen::Index nf = 0, ns = 0, tip = -1;
  // summary.json's "continued_from" (loop/continuation.hpp): found at the continuation's start
  // below; a later restart of the continued run keeps what its summary.json says.
  io::Json continued;
  if (cfg.coupler.continued_from_step > 0 && !config::is_continuation_start(cfg)) {
    try {
      const io::Json before = io::read_json_object(summary_path);
      if (const auto c = before.find("continued_from"); c != before.end() && c->is_object()) continued = *c;
    } catch (const std::exception&) {
    }
  }
  const auto wall = [&] { return std::chrono::duration<double>(Clock::now() - t_start).count(); };
  try {
    link.join();
    const double timeout = setup.timeout_s;
    const InterfaceMesh fluid_mesh = session.await(fluid_mesh_in, {0, 0, kFluidNode}, timeout, "the fluid interface mesh");
    const InterfaceMesh structure_mesh =
        session.await(structure_mesh_in, {0, 0, kStructureNode}, timeout, "the structure interface mesh");
    const PointMatrix pf = points_of(fluid_mesh, "fluid interface mesh");
    const PointMatrix ps = points_of(structure_mesh, "structure interface mesh");
    nf = pf.rows();
    ns = ps.rows();

    // Mappings on the undeformed meshes (docs/coupling.md section 1).
    const MappingOptions mo = mapping_options(cfg.coupler);
    check_interfaces_overlap(pf, ps);
    const auto t_map = Clock::now();
    const InterfaceMapping s2f(ps, pf, mo);  // displacements, structure -> fluid
    const InterfaceMapping f2s(pf, ps, mo);  // pressure jump, fluid -> structure
    mapping_text = "structure -> fluid: " + s2f.description() + "; fluid -> structure: " + f2s.description();
    log::info("mapping built in ", std::chrono::duration<double>(Clock::now() - t_map).count(), " s: ", mapping_text);
    tip = trailing_edge_tip(ps);
    log::info("trailing-edge tip node: index ", tip, " (id ", structure_mesh.point_ids[static_cast<std::size_t>(tip)],
              ") at (", ps(tip, 0), ", ", ps(tip, 1), ", ", ps(tip, 2), ") m");

    const double dt = cfg.coupler.dt_s;
    const int restart = cfg.coupler.restart_step;
    CouplingLoopState restored;
    if (restart > 0) {
      // Our own state first: a missing or foreign checkpoint stops the run before the nodes load theirs.
      const std::string path = checkpoint_path(setup.run_dir, kCouplerNode, restart);
      std::optional<config::OtherRestartHash> judged;
      restored = read_coupler_checkpoint(path, cfg.restart_hash_hex(), restart, 3 * ns,
                                         [&](const std::string& written, std::string& why) {
                                           judged = config::judge_restart_hash(cfg, setup.run_dir, written);
                                           why = judged->why;
                                           if (judged->accepted)
                                             log::warn("restart from step ", restart, ": ", path, " has restart hash ",
                                                       written, ", this run ", cfg.restart_hash_hex(), ": ", judged->why,
                                                       ": continued");
                                           return judged->accepted;
                                         });
      if (config::is_continuation_start(cfg)) {
        const double q_then = continued_dynamic_pressure_pa(cfg, judged ? &*judged : nullptr);
        continued = continued_from_json(cfg, q_then);
        log::info("continuation of ", cfg.coupler.continued_from, " from step ", restart, " at q = ",
                  cfg.case_.dynamic_pressure_pa, " Pa (its checkpoints at q = ", q_then, " Pa)");
        // The IQN-ILS reuse columns are secant pairs of the interface operator of the steps that
        // wrote them, whose loads scale with the old q: after a change of a key a continuation may
        // change they describe another operator, so IQN-ILS starts afresh, as at the first step
        // of a run. (Aitken's factor is kept for the record only: each step starts from omega_0.
        // The predictor's history is the motion itself, continuous at step k: kept.)
        if (judged && !judged->continued.empty() && !restored.iqn.dr.empty()) {
          restored.iqn = IqnReuseColumns{};
          log::info("continuation: the IQN-ILS reuse columns of the checkpoint (", judged->why,
                    ") are dropped: the first steps build them afresh");
        }
      }
      // Then every file the restart reads or cuts back, before anything is changed: the nodes'
      // checkpoints (complete, checksums, step) and history.csv (steps 1..k).
      check_checkpoint_set(setup.run_dir, {kFluidNode, kStructureNode}, restart);
      RunOutputs::check_restart(setup.run_dir, restart);
      log::info("restart from step ", restart, " (t = ", restart * dt, " s): ", path, "; RESTART to both nodes");
      link.command(CommandKind::restart, "", restart, 0, restart * dt, dt);
      for (const auto& node : link.nodes()) link.await_status(node, restart, 0, NodeState::ready);
    } else {
      link.command(CommandKind::init, "", 0, 0, 0.0, dt);
      for (const auto& node : link.nodes()) link.await_status(node, 0, 0, NodeState::ready);
    }

    Displacement d_fluid;
    d_fluid.translation_m.resize(static_cast<std::size_t>(3 * nf));
    StructuralLoads loads;
    loads.pressure_jump_pa.resize(static_cast<std::size_t>(ns));

    CoupledSolvers solvers;
    solvers.fluid = [&](int step, int k, double t, const Eigen::MatrixXd& d) {
      for (Eigen::Index i = 0; i < nf; ++i)
        for (int c = 0; c < 3; ++c) d_fluid.translation_m[static_cast<std::size_t>(3 * i + c)] = d(i, c);
      d_fluid.header = session.header(step, k, t);
      const auto t0 = timing::Clock::now();
      to_fluid.write(d_fluid);
      link.command(CommandKind::subiterate, kFluidNode, step, k, t, dt);
      // The Status first: a node that fails answers FAILED (with its reason) and sends no data.
      const Status st = link.await_status(kFluidNode, step, k, NodeState::subiterated);
      const SurfacePressure p = session.await(from_fluid, {step, k, kFluidNode}, timeout, "the pressure from fluid_node");
      timing_log.fluid_exchange(timing::seconds_since(t0), timing::parse_record(st.message));
      FluidAnswer a;
      a.pressure_jump_pa = Eigen::Map<const Eigen::VectorXd>(p.pressure_jump_pa.data(),
                                                             static_cast<Eigen::Index>(p.pressure_jump_pa.size()));
      a.residual = st.residual;
      a.iterations = st.iterations;
      return a;
    };
    solvers.structure = [&](int step, int k, double t, const Eigen::VectorXd& p_s) {
      for (Eigen::Index i = 0; i < ns; ++i) loads.pressure_jump_pa[static_cast<std::size_t>(i)] = p_s(i);
      loads.header = session.header(step, k, t);
      const auto t0 = timing::Clock::now();
      to_structure.write(loads);
      link.command(CommandKind::subiterate, kStructureNode, step, k, t, dt);
      const Status st = link.await_status(kStructureNode, step, k, NodeState::subiterated);
      const Displacement d =
          session.await(from_structure, {step, k, kStructureNode}, timeout, "the displacement from structure_node");
      timing_log.structure_exchange(timing::seconds_since(t0), timing::parse_record(st.message), st.iterations);
      StructureAnswer a;
      a.translation_m =
          Eigen::Map<const Eigen::VectorXd>(d.translation_m.data(), static_cast<Eigen::Index>(d.translation_m.size()));
      a.residual = st.residual;
      a.newton_iterations = st.iterations;
      return a;
    };
    // COMMIT or CHECKPOINT to both nodes, timed with their records.
    const auto to_both = [&](CommandKind kind, NodeState answer, int step, double t) {
      const auto t0 = timing::Clock::now();
      link.command(kind, "", step, 0, t, dt);
      const Status sf = link.await_status(kFluidNode, step, 0, answer);
      const Status ss = link.await_status(kStructureNode, step, 0, answer);
      timing_log.both_exchange(timing::seconds_since(t0), timing::parse_record(sf.message),
                               timing::parse_record(ss.message));
    };
    solvers.commit = [&](int step, double t) { to_both(CommandKind::commit, NodeState::committed, step, t); };
    solvers.checkpoint = [&](int step, double t) {
      outputs->flush();  // history.csv holds step `step` before any checkpoint of it exists
      timing_csv->flush();
      to_both(CommandKind::checkpoint, NodeState::checkpointed, step, t);
      // Last, so that the coupler's file of a step means that both nodes' files are complete.
      // The keys of the restart hash, for a later restart refused for another hash (which keys
      // differ) or a key added since (config/restart_record.hpp): before the coupler's file, which
      // completes the set.
      config::write_restart_record(cfg, setup.run_dir);
      write_coupler_checkpoint(checkpoint_path(setup.run_dir, kCouplerNode, step), cfg.restart_hash_hex(), loop->state());
      last_checkpoint = step;
    };

    outputs = std::make_unique<RunOutputs>(setup.run_dir, cfg.coupler.iterations_log, cfg.coupler.history_flush_interval,
                                           cfg.coupler.progress_interval, restart);
    timing_csv = std::make_unique<TimingCsv>(setup.run_dir, restart);
    observer = std::make_unique<StepOutputs>(*outputs, *timing_csv, timing_log);
    LoopOptions options = loop_options(cfg.coupler);
    // A step commits only once the fluid's surface load has converged to its tolerance too.
    options.criterion.fluid_tolerance = cfg.fluid.subiteration_tolerance;
    loop = std::make_unique<CouplingLoop>(options, s2f, f2s, tip, Eigen::VectorXd::Zero(3 * ns), std::move(solvers),
                                          observer.get());
    if (restart > 0) loop->restore(restored);
    log::info("coupled run: ", cfg.coupler.steps, " steps of ", dt, " s, acceleration ", loop->acceleration().name(),
              ", subiterations ", cfg.coupler.min_subiterations, "..", cfg.coupler.max_subiterations,
              ", tolerances relative ", cfg.coupler.relative_tolerance, ", absolute ", cfg.coupler.absolute_tolerance_m,
              " m, fluid ", cfg.fluid.subiteration_tolerance, "; history in ", outputs->history_path());
    write_summary(summary_path, args.run_id, cfg, continued, "running", "", loop.get(), mapping_text, wall(), nf, ns, tip);
    timing_log = StepTimingLog();  // the first step's time starts now
    outputs->start_progress(restart + 1, cfg.coupler.steps, wall);
    if (const int sig = stop_requested()) throw StopRequested{sig, restart};
    loop->run(restart + 1, cfg.coupler.steps);
    outputs->flush();
    timing_csv->flush();
    const int steps = cfg.coupler.steps;
    link.stop(steps, steps * dt, "coupled run complete");
    std::ostringstream msg;
    msg << steps << " steps";
    if (config::is_continuation_start(cfg))
      msg << " (" << steps - restart << " after the continuation of " << cfg.coupler.continued_from << " from step "
          << restart << ")";
    else if (restart > 0)
      msg << " (" << steps - restart << " after the restart from step " << restart << ")";
    msg << ", mean subiterations "
        << (steps > 0 ? static_cast<double>(loop->total_subiterations()) / steps : 0.0) << ", "
        << loop->unconverged_steps() << " steps not converged";
    write_summary(summary_path, args.run_id, cfg, continued, "completed", msg.str(), loop.get(), mapping_text, wall(), nf, ns, tip,
                  &timing_log);
    if (timing_log.steps_in_totals() > 0) {
      log::info("wall time per step (", timing_csv->path(), "; means over the steps after the first):");
      std::istringstream table(timing_table(timing_log.totals(), timing_log.steps_in_totals()));
      for (std::string line; std::getline(table, line);) log::info("  ", line);
    }
    log::info("coupled run complete: ", msg.str(), "; ", wall(), " s in all");
    return 0;
  } catch (const StopRequested& s) {
    // Between two steps: the nodes are told to stop (they exit cleanly), the files are complete.
    std::ostringstream msg;
    msg << "stopped by " << signal_name(s.signal) << " after step " << s.step << "; ";
    if (last_checkpoint > 0)
      msg << "continue from the last checkpoint with scripts/run.sh --restart " << setup.run_dir << " --from-step "
          << last_checkpoint;
    else
      msg << "no checkpoint was written ([coupler] checkpoint_interval)";
    try {
      if (outputs) outputs->flush();
      if (timing_csv) timing_csv->flush();
      link.stop(s.step, s.step * cfg.coupler.dt_s, msg.str());
    } catch (const std::exception& e) {
      log::warn("while stopping: ", e.what());
      link.abort(std::string(kCouplerNode) + ": " + msg.str());
    }
    write_summary(summary_path, args.run_id, cfg, continued, "stopped", msg.str(), loop.get(), mapping_text, wall(), nf, ns, tip,
                  &timing_log);
    log::info(msg.str());
    return 128 + s.signal;
  } catch (...) {
    // Every other exit path: the nodes are told, summary.json gets the final state, then the
    // exception leaves for node_main's final line and exit code.
    const auto e = std::current_exception();
    std::string what = "an exception of unknown type";
    try {
      throw;
    } catch (const std::exception& x) {
      what = x.what();
    } catch (...) {
    }
    try {
      if (outputs) outputs->flush();
    } catch (const std::exception& x) {
      log::warn(x.what());
    }
    try {
      if (timing_csv) timing_csv->flush();
    } catch (const std::exception& x) {
      log::warn(x.what());
    }
    link.abort(std::string(kCouplerNode) + " stopped the run: " + what);
    try {
      write_summary(summary_path, args.run_id, cfg, continued, "failed", what, loop.get(), mapping_text, wall(), nf, ns, tip,
                    &timing_log, failed_node_of(e));
    } catch (const std::exception& x) {
      log::warn("summary.json: ", x.what());
    }
    throw;
  }
}

}  // namespace aero::coupler
