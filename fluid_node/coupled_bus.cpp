// fluid_node, bus mode "coupled" (the node half of docs/protocol.md's coupled contract; the
// coupler half is coupler_node/coupled_bus.cpp):
//
//   join -> InterfaceMesh (the wing-surface points, i_chord + n_chord j_span order, z = 0 [m])
//   INIT       steady start at the case's alpha (local time stepping), or [fluid] steady_start_file;
//              writes <run_dir>/steady_flow.bin when computed; then the deforming-grid flow with
//              dt = [coupler] dt_s / t_scale, t_scale = c_r / U_inf             -> READY
//   RESTART k  the committed state of step k from checkpoints/fluid_node_step_<k>.bin -> READY
//   SUBITERATE (n+1, p)  Displacement(n+1, p) [m] -> p == 1: begin_step(); move_grid(d);
//              [fluid] subiterations_per_exchange Newton-like subiterations with
//              dtau = dt [fluid] dt_subiteration_ratio (paper Eq. 3) -> SurfacePressure(n+1, p)
//              p_lower - p_upper [Pa] -> SUBITERATED (residual: last density residual)
//              Repeating p starts again from the iterate after p - 1 (p = 1: from U^n), so
//              identical displacements give bitwise identical pressures.
//   COMMIT     working state -> committed; fluid_history.csv row (after a RESTART k the first
//              COMMIT cuts the file back to steps <= k); VTK every [fluid] vtk_interval (and flow.pvd)
//   CHECKPOINT n  checkpoints/fluid_node_step_<n>.bin (atomic), with the restart hash
//   STOP       STOPPED with a summary
// SUBITERATED, COMMITTED and CHECKPOINTED carry the node's timing record in their message
// (common/timing/timing_record.hpp: wait_s, work_s; a subiteration adds grid_s, the grid motion
// and metrics, and flow_s, the flow subiterations).
// Failures (non-finite residual or state, folded grid, bad input) are reported as FAILED naming
// fluid_node, the step, the subiteration and, for a non-finite state, the node (i, j, k) and its
// position (x, y, z) [m]. The command loop and its rules (order, dt) are
// idl/support/node_command_loop.hpp; CoupledFluid answers the commands it has checked.
//
// On several MPI ranks (mpirun -np N fluid_node ..., docs/fluid.md "Parallel (MPI)") every rank
// holds one block of the grid; rank 0 alone joins the bus and runs the command loop, and each of
// its handlers first tells the other ranks (FlowRanks::broadcast of an Op) to run the same
// handler, collectively: the displacement is broadcast, the wing-surface pressures, the forces'
// state and the checkpoints are gathered to rank 0, which writes every file. A failure that every
// rank sees (non-finite or non-positive state, folded grid) is FAILED on the bus from rank 0,
// then MPI_Abort ends all ranks; any other failure on another rank ends all ranks by MPI_Abort
// at once (the coupler then reports the node lost).
#include "fluid_node/coupled_bus.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/case_setup.hpp"
#include "fluid_node/io/checkpoint.hpp"
#include "fluid_node/flow_ranks.hpp"
#include "common/io/line_file.hpp"
#include "common/io/step_lines.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/grid_motion.hpp"
#include "common/config/restart_record.hpp"
#include "common/error/failure.hpp"
#include "common/log/log.hpp"
#include "idl/support/bus_setup.hpp"
#include "idl/support/node_command_loop.hpp"
#include "idl/support/transport_check.hpp"
#include "common/timing/timing_record.hpp"
#include "idl/transport/coupling.hpp"

namespace aero::fluid {

namespace {

namespace fs = std::filesystem;
using namespace transport;

/// Thrown for a failure at a known step and subiteration; what() is the whole message (it names
/// the node, step and subiteration: where()); the kind is the exit code (error/failure.hpp).
class StepFailure : public Failure {
 public:
  explicit StepFailure(const std::string& what, ExitCode kind = ExitCode::protocol) : Failure(kind, what) {}
};

std::string where(std::int32_t step, std::int32_t sub) {
  return std::string(kFluidNode) + ": step " + std::to_string(step) + " subiteration " + std::to_string(sub) + ": ";
}

std::string xyz_text(const double* x, double scale) {
  std::ostringstream o;
  o << std::setprecision(6) << "(" << x[0] * scale << ", " << x[1] * scale << ", " << x[2] * scale << ") m";
  return o.str();
}

/// fluid_history.csv: one row per committed step, flushed every kFlushEvery rows (whole lines).
class History {
 public:
  static constexpr int kFlushEvery = 10;
  static constexpr const char* kHeader = "step,time_s,cl,cd,cm,subiteration_residual,min_volume_ratio";
  /// A fresh file, or (restart_step > 0) the file cut back to the rows of steps <= restart_step
  /// (io/step_lines.hpp; a fresh file when there is none).
  History(const std::string& path, std::int64_t restart_step) : path_(path) {
    const bool keep = restart_step > 0 && fs::exists(path);
    if (keep) {
      const auto cut = aero::io::truncate_to_step(path, restart_step);
      log::info("fluid: restart: ", path, " cut back to steps 1..", cut.last_step, " (", cut.lines_dropped,
                " later lines dropped)");
    } else if (restart_step > 0) {
      log::warn("fluid: restart: ", path, " missing: a new one holds the steps from ", restart_step + 1, " on");
    }
    out_.emplace(path, keep ? aero::io::LineFile::Mode::append : aero::io::LineFile::Mode::fresh);
    if (!keep) out_->line(kHeader);
    line_ << std::setprecision(12);
  }
  void row(std::int64_t step, double time_s, const ForceCoefficients& fc, double residual, double min_ratio) {
    line_.str("");
    line_ << step << ',' << time_s << ',' << fc.cl << ',' << fc.cd << ',' << fc.cm << ',' << residual << ',' << min_ratio;
    out_->line(line_.str());
    if (++rows_ % kFlushEvery == 0) flush();
  }
  void flush() { out_->flush(); }

 private:
  std::string path_;
  std::optional<aero::io::LineFile> out_;
  std::ostringstream line_;
  long rows_ = 0;
};

/// What rank 0 tells the other ranks to run (several MPI ranks).
enum class Op : std::int64_t { init,
                               restart,
                               subiterate,
                               commit,
                               checkpoint,
                               stop };

/// The solver of this process: the whole grid, or this rank's block of it.
EulerSolver working_solver(const config::CaseConfig& cfg, const StructuredGrid& whole, FlowRanks* ranks) {
  if (!ranks) return EulerSolver(whole, make_scheme_parameters(cfg), case_free_stream(cfg));
  if (cfg.fluid.subiteration_method != "factored")
    throw Failure(ExitCode::usage, cfg.file + ": [fluid] subiteration_method = \"" + cfg.fluid.subiteration_method +
                                       "\" runs on one process only; use \"factored\" on several MPI ranks");
  const BlockDecomposition& dec = ranks->decomposition();
  EulerSolver s(block_grid(whole, dec.extended(ranks->rank())), make_scheme_parameters(cfg), case_free_stream(cfg));
  s.set_block(block_placement(dec, ranks->rank()), &ranks->exchange());
  return s;
}

/// The fluid node's coupled-mode state and one handler per command (node_command_loop.hpp has
/// checked the command's order and dt before each call).
class CoupledFluid final : public bus::CoupledNode<Displacement, SurfacePressure> {
 public:
  CoupledFluid(const config::CaseConfig& cfg, std::string run_dir, FlowRanks* ranks = nullptr)
      : cfg_(cfg),
        run_dir_(std::move(run_dir)),
        sc_(flow_scales(cfg)),
        dt_(cfg.coupler.dt_s / sc_.time_s),
        dtau_(dt_ * cfg.fluid.dt_subiteration_ratio),
        ranks_(ranks),
        g0_(make_case_grid(cfg)),
        solver_(working_solver(cfg, g0_, ranks)),
        points_(geometry::wing_surface_points(cfg.case_.planform, cfg.case_.surface)),
        ref_(wing_force_reference(g0_)) {
    if (ranks_ && ranks_->root()) mirror_.emplace(g0_, make_scheme_parameters(cfg), case_free_stream(cfg));
    if (!g0_.slot) throw std::runtime_error("fluid_node: the coupled mode needs the wing slot in the grid");
    const Slot& s = *g0_.slot;
    const std::size_t slot_points = static_cast<std::size_t>(s.i1 - s.i0 + 1) * static_cast<std::size_t>(s.j1 - s.j0 + 1);
    if (slot_points != points_.size())
      throw std::runtime_error("fluid_node: the grid's wing slot has " + std::to_string(slot_points) +
                               " nodes but [case] has " + std::to_string(points_.size()) + " wing-surface points");
  }

  InterfaceMesh mesh() override {
    std::vector<double> xyz;
    xyz.reserve(3 * points_.size());
    for (const auto& p : points_) xyz.insert(xyz.end(), {p.x_m, p.y_m, 0.0});
    return bus::check::structured_mesh(cfg_.case_.surface.n_chord, cfg_.case_.surface.n_span, std::move(xyz));
  }
  [[nodiscard]] std::int64_t committed_step() const { return flow_ ? flow_->step() : 0; }

  void init() override {
    const auto& f = cfg_.fluid;
    command(Op::init);
    if (!f.steady_start_file.empty()) {
      read_steady_start(f.steady_start_file);
    } else {
      log::info("fluid: steady start at M = ", cfg_.case_.mach, ", alpha = ", cfg_.case_.alpha_deg, " deg on ", g0_.n[0],
                " x ", g0_.n[1], " x ", g0_.n[2], " nodes (", omp_get_max_threads(), " threads)");
      const SteadyStartResult st = converge_steady(solver_, f, true);
      solver_.set_time_levels_from_state();
      sync_whole(solver_, g0_.xyz);
      if (root()) {
        log::info("fluid: steady start ", st.iterations, " iterations, residual drop ", st.drop_orders, " orders, CL ",
                  integrate_forces(io_solver(), ref_).cl);
        if (st.drop_orders < f.steady_residual_drop_orders && !st.at_floor)
          log::warn("fluid: the steady residual fell only ", st.drop_orders, " orders (asked for ",
                    f.steady_residual_drop_orders, "): raise [fluid] steady_max_iterations");
        const auto& u = io_solver().state();
        const CommittedState s{u, u, g0_.xyz, g0_.xyz, false, 0, 0.0, 0.0};
        const std::string path = run_dir_ + "/steady_flow.bin";
        io::write_checkpoint(path, g0_.n, s, info(), io::StateFile::steady_flow);
        log::info("fluid: steady flow saved to ", path, " (reusable as [fluid] steady_start_file for any dynamic pressure)");
      }
    }
    start_flow(0);
  }

  void restart(std::int32_t k) override {
    CommittedState s;
    if (root()) s = read_restart(k);
    command(Op::restart, k);
    start_flow(k);
    flow_->restore(ranks_ ? scatter_committed(s) : s);
    log::info("fluid: restarted from ", checkpoint_path(k), " (step ", k, ", t = ", flow_->time() * sc_.time_s, " s)");
  }

  /// One global subiteration; fills the pressure jump [Pa] of `out`. Answers the surface-load
  /// change of the last flow subiteration and the flow subiterations used. The grid motion
  /// (grid_s) and the flow subiterations (flow_s) are timed into `timer`.
  bus::SubiterationAnswer subiterate(const Command& c, bus::SubiterationKind kind, const Displacement& d,
                                     SurfacePressure& out, timing::NodeTimer& timer) override {
    check_displacement(d, c.header.step, c.header.subiteration);
    command(Op::subiterate, static_cast<std::int64_t>(kind), c.header.step, c.header.subiteration);
    return subiterate_collective(c.header.step, c.header.subiteration, kind, d.translation_m, out.pressure_jump_pa, &timer);
  }

  /// The body of subiterate() on every rank (`displacement_m` is rank 0's, broadcast; `pressure`
  /// is filled on rank 0).
  bus::SubiterationAnswer subiterate_collective(std::int32_t step, std::int32_t sub, bus::SubiterationKind kind,
                                                const std::vector<double>& displacement_m, std::vector<double>& pressure,
                                                timing::NodeTimer* timer) {
    pressure.resize(points_.size());
    if (ranks_) {
      displacement_ = displacement_m;
      ranks_->broadcast(displacement_);
    }
    const std::vector<double>& disp = ranks_ ? displacement_ : displacement_m;
    auto& u = flow_->solver().state();
    if (kind == bus::SubiterationKind::first) {
      flow_->begin_step();  // U^p = U^n (or extrapolated)
      limited_ = false;
    } else if (kind == bus::SubiterationKind::next) {
      std::copy(u.begin(), u.end(), u_before_.begin());  // the iterate after p - 1, kept for repeats
    } else {
      std::copy(u_before_.begin(), u_before_.end(), u.begin());  // repeat p from the same iterate
    }
    DeformationCheck chk;
    auto t0 = timing::Clock::now();
    try {
      chk = flow_->move_grid(disp);
    } catch (const GridFoldError& e) {
      throw StepFailure(where(step, sub) + "the displacement folds the fluid grid: " + e.what() +
                            " (a smaller [coupler] dt_s or stronger relaxation keeps the subiterates smaller)",
                        ExitCode::numerical);
    }
    if (timer) timer->stage("grid_s", timing::seconds_since(t0));
    t0 = timing::Clock::now();
    // Up to subiterations_per_exchange Newton-like subiterations, fewer once the surface load has
    // converged: the change of the pressure jump over the wing in the last subiteration, relative
    // to the jump itself (surface_load_change), at or below [fluid] subiteration_tolerance. That
    // change is the residual the coupler tests (ConvergenceCriterion::fluid_tolerance), the
    // measure of what the fluid passes on. (Several ranks: rank 0 decides and tells the others.)
    const double tol = cfg_.fluid.subiteration_tolerance;
    double rel = 0.0;
    used_ = 0;
    surface_jump(previous_);
    for (int q = 1; q <= cfg_.fluid.subiterations_per_exchange; ++q) {
      double res = 0.0;
      try {
        res = flow_->subiteration(dtau_);
      } catch (const PositivityError& e) {
        throw StepFailure(where(step, sub) + "fluid subiteration " + std::to_string(q) + ": " +
                              (ranks_ ? std::string() : first_bad_node() + " (") + e.what() + (ranks_ ? "" : ")") +
                              "; lower [coupler] dt_s or [fluid] subiteration_cfl",
                          ExitCode::numerical);
      }
      ++subiterations_done_;
      ++used_;
      check_finite(res, step, sub, q);
      if (flow_->solver().last_update_norm().limited_nodes > 0) limited_ = true;
      surface_jump(pressure);
      std::int64_t stop = 0;
      if (root()) {
        rel = surface_load_change(pressure, previous_, sc_.dynamic_pressure_pa());
        stop = tol > 0.0 && rel <= tol ? 1 : 0;
      }
      if (ranks_) ranks_->broadcast(&stop, 1);
      std::swap(pressure, previous_);
      if (stop) break;
    }
    std::swap(pressure, previous_);  // the jump of the last subiteration
    if (timer) timer->stage("flow_s", timing::seconds_since(t0));
    residual_ = rel;
    min_ratio_ = chk.min_jinv_ratio;
    return {rel, used_};
  }

  void commit(std::int32_t) override {
    command(Op::commit);
    flow_->commit();
    if (limited_) ++limited_steps_;
    if (limited_ && root()) {
      log::warn("fluid: step ", flow_->step(), ": the update limit ([fluid] update_limit) scaled down the updates of some "
                                               "nodes: the subiterations were running away (",
                limited_steps_, " such steps so far)");
    }
    sync_surfaces(flow_->solver(), flow_->whole_coordinates());
    const int vi = cfg_.fluid.vtk_interval;
    const bool vtk = vi > 0 && flow_->step() % vi == 0;
    if (vtk && ranks_) write_flow_pieces();
    if (!root()) return;
    const ForceCoefficients fc = integrate_forces(io_solver(), ref_);
    if (!history_) history_.emplace(run_dir_ + "/fluid_history.csv", history_from_);
    history_->row(flow_->step(), flow_->time() * sc_.time_s, fc, residual_, min_ratio_);
    if (vtk && !ranks_) {
      write_flow_vts(run_dir_ + "/" + flow_file_stem() + ".vts", io_solver(), cfg_, &flow_->grid_velocity());
      write_flow_collection(run_dir_, flow_->step(), cfg_);
    }
    if (flow_->step() % 10 == 0)
      log::info("fluid: step ", flow_->step(), " t = ", flow_->time() * sc_.time_s, " s, CL ", fc.cl, ", residual ",
                residual_, ", min volume ratio ", min_ratio_);
  }

  void checkpoint(std::int32_t step) override {
    command(Op::checkpoint, step);
    const CommittedState s = ranks_ ? gather_committed() : flow_->committed();
    if (!root()) return;
    fs::create_directories(run_dir_ + "/checkpoints");
    const std::string path = checkpoint_path(step);
    io::write_checkpoint(path, g0_.n, s, info());
    flush();
    log::info("fluid: checkpoint of step ", step, " in ", path);
  }

  /// Several ranks, ranks other than 0: runs the handlers rank 0 tells it to, until STOP.
  /// Failures that every rank sees (the flow, the grid) wait for rank 0's MPI_Abort; any other
  /// ends all ranks at once.
  int serve() {
    for (;;) {
      std::int64_t op[4] = {0, 0, 0, 0};
      ranks_->broadcast_command(op, 4);
      try {
        switch (static_cast<Op>(op[0])) {
          case Op::init: init(); break;
          case Op::restart: restart(static_cast<std::int32_t>(op[1])); break;
          case Op::subiterate: {
            std::vector<double> none, pressure;
            subiterate_collective(static_cast<std::int32_t>(op[2]), static_cast<std::int32_t>(op[3]),
                                  static_cast<bus::SubiterationKind>(op[1]), none, pressure, nullptr);
            break;
          }
          case Op::commit: commit(0); break;
          case Op::checkpoint: checkpoint(static_cast<std::int32_t>(op[1])); break;
          case Op::stop: return 0;
        }
      } catch (const StepFailure& e) {
        if (e.kind() != ExitCode::numerical) throw;
        log::debug("fluid: rank ", ranks_->rank(), ": ", e.what(), " (rank 0 reports it)");
        for (;;) ranks_->broadcast_command(op, 4);  // until rank 0's MPI_Abort
      }
    }
  }

  std::string summary() override {
    return "fluid: " + std::to_string(committed_step()) + " steps committed, " + std::to_string(subiterations_done_) +
           " fluid subiterations, " + std::to_string(limited_steps_) + " steps with limited updates";
  }

  void flush() override {
    if (history_) history_->flush();
  }

 private:
  [[nodiscard]] bool root() const { return !ranks_ || ranks_->root(); }
  /// Rank 0 of several: tells the other ranks to run handler `op` (serve()).
  void command(Op op, std::int64_t a = 0, std::int64_t b = 0, std::int64_t c = 0) {
    if (!ranks_ || !ranks_->root()) return;
    std::int64_t m[4] = {static_cast<std::int64_t>(op), a, b, c};
    ranks_->broadcast_command(m, 4);
  }
  /// "flow_step_<step, 6 digits>": the flow output of the committed step (write_flow_collection).
  [[nodiscard]] std::string flow_file_stem() const {
    char name[64];
    std::snprintf(name, sizeof name, "flow_step_%06lld", static_cast<long long>(flow_->step()));
    return name;
  }
  /// Several ranks: every rank writes its piece of the flow output, <stem>_<rank>.vts (its owned
  /// nodes and the face it shares with the next block: BlockDecomposition::output_piece), then
  /// rank 0 the .pvts that joins the pieces and flow.pvd, which names the .pvts files. No gather:
  /// the pieces are the blocks' own values (the overlap holds the owners' values at a commit).
  /// Collective.
  void write_flow_pieces() {
    const BlockDecomposition& dec = ranks_->decomposition();
    const std::string stem = flow_file_stem();
    write_flow_vts_piece(run_dir_ + "/" + flow_piece_file(stem, ranks_->rank()), flow_->solver(), cfg_, &flow_->grid_velocity(),
                         dec, ranks_->rank());
    double written = 1.0;
    ranks_->exchange().sum(&written, 1);  // every piece is complete before the .pvts names it
    if (!root()) return;
    write_flow_pvts(run_dir_ + "/" + stem + ".pvts", dec, stem);
    write_flow_collection(run_dir_, flow_->step(), cfg_, ".pvts");
  }
  [[nodiscard]] IndexBox whole_box() const { return {{0, 0, 0}, {g0_.n[0] - 1, g0_.n[1] - 1, g0_.n[2] - 1}}; }
  /// The solver the outputs read: the flow's (one process) or rank 0's mirror.
  [[nodiscard]] const EulerSolver& io_solver() const { return mirror_ ? *mirror_ : flow_ ? flow_->solver()
                                                                                         : solver_; }
  /// Several ranks: rank 0's mirror gets the whole state of `s` (this rank's block) and the
  /// whole-grid coordinates `xyz`. Collective.
  void sync_whole(const EulerSolver& s, const std::vector<double>& xyz) {
    if (!ranks_) return;
    ranks_->gather(s.state().data(), kNumCons, whole_box(), mirror_ ? mirror_->state().data() : nullptr);
    if (mirror_) mirror_->mutable_grid().xyz = xyz;
  }
  /// Several ranks: rank 0's mirror gets the state and the coordinates of the nodes the forces
  /// read (force_surface_boxes: the wing slot planes), not the whole grid. Collective.
  void sync_surfaces(const EulerSolver& s, const std::vector<double>& xyz) {
    if (!ranks_) return;
    for (const IndexBox& b : force_boxes_) {
      ranks_->gather(s.state().data(), kNumCons, b, mirror_ ? mirror_->state().data() : nullptr);
      if (mirror_) copy_block_to_box(whole_box(), xyz.data(), b, g0_.n, 3, mirror_->mutable_grid().xyz.data());
    }
  }
  /// The pressure jump [Pa] at the wing-surface points (rank 0; several ranks: the two slot
  /// planes are gathered into the mirror first). Collective.
  void surface_jump(std::vector<double>& out) {
    if (ranks_) {
      const Slot& sl = *g0_.slot;
      const IndexBox planes{{sl.i0, sl.j0, sl.k_lower}, {sl.i1, sl.j1, sl.k_lower + 1}};
      ranks_->gather(flow_->solver().state().data(), kNumCons, planes, mirror_ ? mirror_->state().data() : nullptr);
    }
    if (root()) surface_pressure_jump_pa(io_solver(), sc_, out);
  }
  /// Several ranks: the committed state of the whole grid on rank 0 (empty elsewhere). Collective.
  [[nodiscard]] CommittedState gather_committed() {
    const CommittedState b = flow_->committed();
    CommittedState w = b;
    const std::size_t np = g0_.points();
    w.un.assign(root() ? kNumCons * np : 0, 0.0);
    w.unm1.assign(w.un.size(), 0.0);
    w.xn.assign(root() ? 3 * np : 0, 0.0);
    w.xnm1.assign(w.xn.size(), 0.0);
    ranks_->gather(b.un.data(), kNumCons, whole_box(), w.un.data());
    ranks_->gather(b.unm1.data(), kNumCons, whole_box(), w.unm1.data());
    ranks_->gather(b.xn.data(), 3, whole_box(), w.xn.data());
    ranks_->gather(b.xnm1.data(), 3, whole_box(), w.xnm1.data());
    return w;
  }
  /// Several ranks: this rank's block of rank 0's whole committed state `w`. Collective.
  [[nodiscard]] CommittedState scatter_committed(const CommittedState& w) {
    const std::size_t nb = flow_->solver().grid().points();
    CommittedState b;
    b.un.resize(kNumCons * nb);
    b.unm1.resize(kNumCons * nb);
    b.xn.resize(3 * nb);
    b.xnm1.resize(3 * nb);
    ranks_->scatter(w.un.data(), kNumCons, b.un.data());
    ranks_->scatter(w.unm1.data(), kNumCons, b.unm1.data());
    ranks_->scatter(w.xn.data(), 3, b.xn.data());
    ranks_->scatter(w.xnm1.data(), 3, b.xnm1.data());
    std::vector<double> scalars{w.have_previous ? 1.0 : 0.0, static_cast<double>(w.step), w.time, w.dt};
    ranks_->broadcast(scalars);
    b.have_previous = scalars[0] != 0.0;
    b.step = static_cast<std::int64_t>(scalars[1]);
    b.time = scalars[2];
    b.dt = scalars[3];
    return b;
  }

  [[nodiscard]] std::string checkpoint_path(std::int64_t step) const {
    char name[64];
    std::snprintf(name, sizeof name, "/checkpoints/%s_step_%06lld.bin", kFluidNode, static_cast<long long>(step));
    return run_dir_ + name;
  }

  [[nodiscard]] io::CheckpointInfo info() const {
    io::CheckpointInfo ci;
    ci.mach = cfg_.case_.mach;
    ci.alpha_deg = cfg_.case_.alpha_deg;
    ci.config_hash = cfg_.restart_hash_hex();
    ci.steady_flow_hash = steady_flow_hash(cfg_);
    return ci;
  }

  /// Reads and checks checkpoint k (rank 0); throws StepFailure naming the file.
  [[nodiscard]] CommittedState read_restart(std::int32_t k) const {
    const std::string path = checkpoint_path(k);
    io::CheckpointInfo ci;
    CommittedState s;
    try {
      s = io::read_checkpoint(path, g0_.n, &ci);
    } catch (const std::exception& e) {
      throw StepFailure(where(k, 0) + "RESTART: " + e.what() + " (write it with CHECKPOINT at step " + std::to_string(k) +
                            " of a run with this case and --run-dir " + run_dir_ + ")",
                        ExitCode::input);
    }
    const std::string h = cfg_.restart_hash_hex();
    if (ci.config_hash != h) {
      const config::OtherRestartHash j = config::judge_restart_hash(cfg_, run_dir_, ci.config_hash);
      if (!j.accepted)
        throw StepFailure(where(k, 0) + "RESTART: '" + path + "' was written for a case with restart hash '" +
                              ci.config_hash + "', this case has '" + h + "': " + j.why +
                              ": restart with the case file of that run (only the keys docs/configuration.md marks "
                              "\"may change\" on a restart may differ)",
                          ExitCode::input);
      log::warn("RESTART: ", path, " has restart hash ", ci.config_hash, ": ", j.why, ": continued");
    }
    if (s.step != k)
      throw StepFailure(where(k, 0) + "RESTART: '" + path + "' holds step " + std::to_string(s.step) + ", not " +
                            std::to_string(k),
                        ExitCode::input);
    if (s.dt != dt_)
      throw StepFailure(where(k, 0) + "RESTART: '" + path + "' was written with another time step", ExitCode::input);
    return s;
  }

  void read_steady_start(const std::string& path) {
    CommittedState s;
    if (root()) s = read_steady_file(path);
    if (ranks_) {
      solver_.state().resize(kNumCons * solver_.grid().points());
      ranks_->scatter(s.un.data(), kNumCons, solver_.state().data());
    } else {
      solver_.state() = s.un;
    }
    solver_.set_time_levels_from_state();
    sync_whole(solver_, g0_.xyz);
    if (root()) log::info("fluid: steady flow read from ", path, ", CL ", integrate_forces(io_solver(), ref_).cl);
  }

  [[nodiscard]] CommittedState read_steady_file(const std::string& path) const {
    const std::string key = cfg_.file + ": [fluid] steady_start_file '" + path + "': ";
    io::CheckpointInfo ci;
    CommittedState s;
    try {
      s = io::read_checkpoint(path, g0_.n, &ci, io::StateFile::steady_flow);
    } catch (const std::exception& e) {
      throw StepFailure(where(0, 0) + key + e.what(), ExitCode::input);
    }
    if (ci.mach != cfg_.case_.mach || ci.alpha_deg != cfg_.case_.alpha_deg) {
      std::ostringstream o;
      o << where(0, 0) << key << "computed at M = " << ci.mach << ", alpha = " << ci.alpha_deg
        << " deg, the case has M = " << cfg_.case_.mach << ", alpha = " << cfg_.case_.alpha_deg
        << " deg: the steady flow depends on both (leave steady_start_file empty to compute it)";
      throw StepFailure(o.str(), ExitCode::input);
    }
    if (ci.steady_flow_hash != steady_flow_hash(cfg_))
      throw StepFailure(where(0, 0) + key + "computed with other grid, geometry or scheme settings (steady-flow hash '" +
                            ci.steady_flow_hash + "', this case '" + steady_flow_hash(cfg_) +
                            "'): compute it again (leave steady_start_file empty)",
                        ExitCode::input);
    if (s.step != 0)
      throw StepFailure(where(0, 0) + key + "a checkpoint of step " + std::to_string(s.step) + ", not a steady flow",
                        ExitCode::input);
    return s;
  }

  void start_flow(std::int64_t restart_step) {
    if (root()) log_courant_numbers(solver_, dt_);  // several ranks: rank 0's block
    AlgebraicGridMotion motion(g0_, *g0_.slot, sc_.length_m, deformation_options(cfg_));
    if (ranks_)
      flow_.emplace(std::move(solver_), std::move(motion), dt_, ranks_->decomposition().extended(ranks_->rank()));
    else
      flow_.emplace(std::move(solver_), std::move(motion), dt_);
    u_before_.assign(flow_->solver().state().size(), 0.0);
    history_from_ = restart_step;  // the file is opened (a restart: cut back) at the first COMMIT
    log::info("fluid: time stepping with dt = ", cfg_.coupler.dt_s, " s (", dt_, " c_r/U_inf), dtau/dt = ",
              cfg_.fluid.dt_subiteration_ratio, ", ", cfg_.fluid.subiterations_per_exchange,
              " fluid subiteration(s) per exchange, phi = ", cfg_.fluid.phi);
  }

  void check_displacement(const Displacement& d, std::int32_t step, std::int32_t sub) const {
    if (d.translation_m.size() != 3 * points_.size())
      throw StepFailure(where(step, sub) + "the displacement has " + std::to_string(d.translation_m.size()) +
                        " values, expected 3 per fluid point (" + std::to_string(3 * points_.size()) + ")");
    for (std::size_t q = 0; q < d.translation_m.size(); ++q)
      if (!std::isfinite(d.translation_m[q])) {
        const auto& p = points_[q / 3];
        std::ostringstream o;
        o << where(step, sub) << "non-finite displacement " << d.translation_m[q] << " (component "
          << "xyz"[q % 3]
          << ") at wing-surface point " << q / 3 << " (i_chord " << p.i_chord << ", j_span " << p.j_span << ") at (" << p.x_m
          << ", " << p.y_m << ", 0) m: the structure or the coupler diverged";
        throw StepFailure(o.str(), ExitCode::numerical);
      }
  }

  /// "the flow is not finite / not positive ... at grid node (i, j, k) = (..) at (x, y, z) m" for
  /// the first node with a non-finite value, else the first with rho <= 0 or p <= 0; "" if none.
  [[nodiscard]] std::string first_bad_node() const {
    const auto& u = flow_->solver().state();
    const auto& g = flow_->solver().grid();
    const double gamma = flow_->solver().parameters().gamma;
    const std::size_t np = g.points();
    std::size_t bad = np;
    bool finite = true;
    for (std::size_t k = 0; k < u.size(); ++k)
      if (!std::isfinite(u[k])) {
        bad = k / kNumCons;
        finite = false;
        break;
      }
    if (finite)
      for (std::size_t p = 0; p < np; ++p) {
        const auto w = to_primitive(u.data() + kNumCons * p, gamma);
        if (!(w.rho > 0.0) || !(w.p > 0.0)) {
          bad = p;
          break;
        }
      }
    if (bad == np) return "";
    const std::size_t ni = static_cast<std::size_t>(g.n[0]), nj = static_cast<std::size_t>(g.n[1]);
    std::ostringstream o;
    o << (finite ? "the density or pressure is not positive" : "the flow is not finite") << " at grid node (i, j, k) = ("
      << bad % ni << ", " << (bad / ni) % nj << ", " << bad / (ni * nj) << ") at "
      << xyz_text(g.xyz.data() + 3 * bad, sc_.length_m);
    return o.str();
  }

  void check_finite(double res, std::int32_t step, std::int32_t sub, int q) const {
    const auto& u = flow_->solver().state();
    bool ok = std::isfinite(res);
    for (std::size_t k = 0; ok && k < u.size(); ++k) ok = std::isfinite(u[k]);
    if (ranks_) {
      // Several ranks: every rank fails alike; the first non-finite node in the global order.
      const BlockPlacement& pl = flow_->solver().placement();
      const auto& g = flow_->solver().grid();
      double first = ok ? 1e300 : static_cast<double>(g0_.points());
      for (std::size_t k = 0; !ok && k < u.size(); ++k)
        if (!std::isfinite(u[k])) {
          const std::size_t p = k / kNumCons;
          const int i = static_cast<int>(p % static_cast<std::size_t>(g.n[0])) + pl.offset[0];
          const int j = static_cast<int>((p / static_cast<std::size_t>(g.n[0])) % static_cast<std::size_t>(g.n[1])) + pl.offset[1];
          const int kk = static_cast<int>(p / (static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]))) + pl.offset[2];
          first = static_cast<double>(g0_.index(i, j, kk));
          break;
        }
      std::int64_t rank = ranks_->rank();
      ranks_->exchange().min_location(first, rank);
      if (first >= 1e300 && std::isfinite(res)) return;
      std::ostringstream o;
      o << where(step, sub) << "fluid subiteration " << q << ": ";
      if (first < 1e300) {
        const auto gp = static_cast<std::size_t>(first);
        const std::size_t ni = static_cast<std::size_t>(g0_.n[0]), nj = static_cast<std::size_t>(g0_.n[1]);
        o << "the flow is not finite at grid node (i, j, k) = (" << gp % ni << ", " << (gp / ni) % nj << ", " << gp / (ni * nj)
          << ") (undeformed position " << xyz_text(g0_.xyz.data() + 3 * gp, sc_.length_m) << ") on rank " << rank;
      } else {
        o << "the density residual is not finite";
      }
      o << "; residual " << res << ": lower [coupler] dt_s or [fluid] dt_subiteration_ratio";
      throw StepFailure(o.str(), ExitCode::numerical);
    }
    if (ok) return;
    std::ostringstream o;
    o << where(step, sub) << "fluid subiteration " << q << ": ";
    const std::string at = first_bad_node();
    o << (at.empty() ? "the density residual is not finite" : at) << "; residual " << res
      << ": lower [coupler] dt_s or [fluid] dt_subiteration_ratio";
    throw StepFailure(o.str(), ExitCode::numerical);
  }

  const config::CaseConfig& cfg_;
  std::string run_dir_;
  FlowScales sc_;
  double dt_, dtau_;    // non-dimensional physical step and pseudo-time (subiteration) step dtau
  FlowRanks* ranks_;    // several MPI ranks, or nullptr
  StructuredGrid g0_;   // the undeformed (reference) whole grid
  EulerSolver solver_;  // the whole grid or this rank's block, until INIT/RESTART moves it into flow_
  /// Several ranks, rank 0: the whole grid's solver that the outputs read (state and coordinates
  /// gathered from the blocks when needed; its metrics are the undeformed grid's).
  std::optional<EulerSolver> mirror_;
  std::vector<IndexBox> force_boxes_ = force_surface_boxes(g0_);  ///< what the forces read
  std::vector<geometry::SurfacePoint> points_;
  ForceReference ref_;
  std::optional<DeformingGridFlow> flow_;
  std::optional<History> history_;
  std::int64_t history_from_ = 0;     // the restart step whose history the first COMMIT keeps
  std::vector<double> u_before_;      // the iterate before the current global subiteration (p > 1)
  std::vector<double> displacement_;  // several ranks: the broadcast displacement [m]
  std::vector<double> previous_;      // pressure jump of the previous fluid subiteration [Pa]
  bool limited_ = false;              // the update limit acted in this step
  long limited_steps_ = 0;
  double residual_ = 0.0, min_ratio_ = 0.0;
  long subiterations_done_ = 0;
  int used_ = 0;
};

}  // namespace

int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (cfg.fluid.threads > 0) omp_set_num_threads(cfg.fluid.threads);
  std::unique_ptr<FlowRanks> ranks;
  try {
    ranks = start_flow_ranks(make_case_grid(cfg), cfg.fluid.decomposition);
  } catch (const std::invalid_argument& e) {
    throw Failure(ExitCode::usage, cfg.file + ": " + e.what());
  }
  if (ranks && !ranks->root()) {
    // Not a DDS participant: runs what rank 0 says; a failure of its own ends every rank.
    log::set_level(log::Level::warn);
    try {
      std::string run_dir;  // rank 0's (bus_setup), where this rank writes its VTK pieces
      ranks->broadcast(run_dir);
      CoupledFluid node(cfg, run_dir, ranks.get());
      return node.serve();
    } catch (const std::exception& e) {
      log::error("fluid_node rank ", ranks->rank(), ": ", e.what(), "; ending every rank of the fluid node");
      const auto* f = dynamic_cast<const Failure*>(&e);
      ranks->abort(f ? code(f->kind()) : code(ExitCode::internal));
    }
  }
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kFluidNode, kCoupledMode);
  if (ranks) {
    std::string run_dir = setup.run_dir;
    ranks->broadcast(run_dir);
  }
  if (ranks)
    log::info("fluid: ", ranks->size(), " MPI ranks, decomposition ", ranks->decomposition().describe(), " (", omp_get_max_threads(),
              " threads a rank)");

  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  const bus::NodeTopics<Displacement, SurfacePressure> endpoints{
      session.writer<InterfaceMesh>(topics::kFluidMesh, QosKind::latched, {{kCouplerNode}}),
      session.reader<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kCouplerNode}}),
      session.writer<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kCouplerNode}}),
      "the displacement of the fluid points"};
  try {
    const int rc = bus::run_command_loop<Displacement, SurfacePressure>(
        session, link, endpoints, [&] { return std::make_unique<CoupledFluid>(cfg, setup.run_dir, ranks.get()); },
        kFluidNode, cfg.coupler.dt_s, cfg.file);
    if (ranks && rc == 0) {
      std::int64_t stop[4] = {static_cast<std::int64_t>(Op::stop), 0, 0, 0};  // CoupledFluid::serve()
      ranks->broadcast_command(stop, 4);
    }
    if (ranks && rc != 0) ranks->abort(rc);
    return rc;
  } catch (const std::exception& e) {
    if (!ranks) throw;
    // FAILED is on the bus (run_command_loop reported it): let it out, then end every rank.
    link.flush(setup.timeout_s);
    log::error(e.what());
    const auto* f = dynamic_cast<const Failure*>(&e);
    ranks->abort(f ? code(f->kind()) : code(ExitCode::internal));
  }
  return code(ExitCode::internal);  // not reached: FlowRanks::abort does not return
}

}  // namespace aero::fluid
