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
#include "fluid_node/coupled_bus.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "fluid_node/case_setup.hpp"
#include "fluid_node/io/checkpoint.hpp"
#include "common/io/line_file.hpp"
#include "common/io/step_lines.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/grid_motion.hpp"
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

/// The fluid node's coupled-mode state and one handler per command (node_command_loop.hpp has
/// checked the command's order and dt before each call).
class CoupledFluid final : public bus::CoupledNode<Displacement, SurfacePressure> {
 public:
  CoupledFluid(const config::CaseConfig& cfg, std::string run_dir)
      : cfg_(cfg),
        run_dir_(std::move(run_dir)),
        sc_(flow_scales(cfg)),
        dt_(cfg.coupler.dt_s / sc_.time_s),
        dtau_(dt_ * cfg.fluid.dt_subiteration_ratio),
        solver_(make_case_grid(cfg), make_scheme_parameters(cfg), case_free_stream(cfg)),
        g0_(solver_.grid()),
        points_(geometry::wing_surface_points(cfg.case_.planform, cfg.case_.surface)),
        ref_(wing_force_reference(g0_)) {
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
    if (!f.steady_start_file.empty()) {
      read_steady_start(f.steady_start_file);
    } else {
      log::info("fluid: steady start at M = ", cfg_.case_.mach, ", alpha = ", cfg_.case_.alpha_deg, " deg on ", g0_.n[0],
                " x ", g0_.n[1], " x ", g0_.n[2], " nodes (", omp_get_max_threads(), " threads)");
      const SteadyStartResult st = converge_steady(solver_, f, true);
      log::info("fluid: steady start ", st.iterations, " iterations, residual drop ", st.drop_orders, " orders, CL ",
                integrate_forces(solver_, ref_).cl);
      if (st.drop_orders < f.steady_residual_drop_orders && !st.at_floor)
        log::warn("fluid: the steady residual fell only ", st.drop_orders, " orders (asked for ",
                  f.steady_residual_drop_orders, "): raise [fluid] steady_max_iterations");
      solver_.set_time_levels_from_state();
      const CommittedState s{solver_.level_n(), solver_.level_nm1(), g0_.xyz, g0_.xyz, false, 0, 0.0, 0.0};
      const std::string path = run_dir_ + "/steady_flow.bin";
      io::write_checkpoint(path, g0_.n, s, info(), io::StateFile::steady_flow);
      log::info("fluid: steady flow saved to ", path, " (reusable as [fluid] steady_start_file for any dynamic pressure)");
    }
    start_flow(0);
  }

  void restart(std::int32_t k) override {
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
    if (ci.config_hash != h)
      throw StepFailure(where(k, 0) + "RESTART: '" + path + "' was written for a case with restart hash '" +
                            ci.config_hash + "', this case has '" + h +
                            "': restart with the case file of that run (only the keys docs/configuration.md marks "
                            "\"may change\" on a restart may differ)",
                        ExitCode::input);
    if (s.step != k)
      throw StepFailure(where(k, 0) + "RESTART: '" + path + "' holds step " + std::to_string(s.step) + ", not " +
                            std::to_string(k),
                        ExitCode::input);
    if (s.dt != dt_)
      throw StepFailure(where(k, 0) + "RESTART: '" + path + "' was written with another time step", ExitCode::input);
    start_flow(k);
    flow_->restore(s);
    log::info("fluid: restarted from ", path, " (step ", k, ", t = ", flow_->time() * sc_.time_s, " s)");
  }

  /// One global subiteration; fills the pressure jump [Pa] of `out`. Answers the surface-load
  /// change of the last flow subiteration and the flow subiterations used. The grid motion
  /// (grid_s) and the flow subiterations (flow_s) are timed into `timer`.
  bus::SubiterationAnswer subiterate(const Command& c, bus::SubiterationKind kind, const Displacement& d,
                                     SurfacePressure& out, timing::NodeTimer& timer) override {
    const std::int32_t step = c.header.step, sub = c.header.subiteration;
    std::vector<double>& pressure = out.pressure_jump_pa;
    pressure.resize(points_.size());
    check_displacement(d, step, sub);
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
      chk = flow_->move_grid(d.translation_m);
    } catch (const GridFoldError& e) {
      throw StepFailure(where(step, sub) + "the displacement folds the fluid grid: " + e.what() +
                            " (a smaller [coupler] dt_s or stronger relaxation keeps the subiterates smaller)",
                        ExitCode::numerical);
    }
    timer.stage("grid_s", timing::seconds_since(t0));
    t0 = timing::Clock::now();
    // Up to subiterations_per_exchange Newton-like subiterations, fewer once the surface load has
    // converged: the change of the pressure jump over the wing in the last subiteration, relative
    // to the jump itself (surface_load_change), at or below [fluid] subiteration_tolerance. That
    // change is the residual the coupler tests (ConvergenceCriterion::fluid_tolerance), the
    // measure of what the fluid passes on.
    const double tol = cfg_.fluid.subiteration_tolerance;
    double rel = 0.0;
    used_ = 0;
    surface_pressure_jump_pa(flow_->solver(), sc_, previous_);
    for (int q = 1; q <= cfg_.fluid.subiterations_per_exchange; ++q) {
      double res = 0.0;
      try {
        res = flow_->subiteration(dtau_);
      } catch (const PositivityError& e) {
        throw StepFailure(where(step, sub) + "fluid subiteration " + std::to_string(q) + ": " + first_bad_node() + " (" +
                              e.what() + "); lower [coupler] dt_s or [fluid] subiteration_cfl",
                          ExitCode::numerical);
      }
      ++subiterations_done_;
      ++used_;
      check_finite(res, step, sub, q);
      if (flow_->solver().last_update_norm().limited_nodes > 0) limited_ = true;
      surface_pressure_jump_pa(flow_->solver(), sc_, pressure);
      rel = surface_load_change(pressure, previous_, sc_.dynamic_pressure_pa());
      std::swap(pressure, previous_);
      if (tol > 0.0 && rel <= tol) break;
    }
    std::swap(pressure, previous_);  // the jump of the last subiteration
    timer.stage("flow_s", timing::seconds_since(t0));
    residual_ = rel;
    min_ratio_ = chk.min_jinv_ratio;
    return {rel, used_};
  }

  void commit(std::int32_t) override {
    flow_->commit();
    if (limited_) {
      ++limited_steps_;
      log::warn("fluid: step ", flow_->step(), ": the update limit ([fluid] update_limit) scaled down the updates of some "
                                               "nodes: the subiterations were running away (",
                limited_steps_, " such steps so far)");
    }
    const ForceCoefficients fc = integrate_forces(flow_->solver(), ref_);
    if (!history_) history_.emplace(run_dir_ + "/fluid_history.csv", history_from_);
    history_->row(flow_->step(), flow_->time() * sc_.time_s, fc, residual_, min_ratio_);
    const int vi = cfg_.fluid.vtk_interval;
    if (vi > 0 && flow_->step() % vi == 0) {
      char name[64];
      std::snprintf(name, sizeof name, "/flow_step_%06lld.vts", static_cast<long long>(flow_->step()));
      write_flow_vts(run_dir_ + name, flow_->solver(), cfg_, &flow_->grid_velocity());
      write_flow_collection(run_dir_, flow_->step(), cfg_);
    }
    if (flow_->step() % 10 == 0)
      log::info("fluid: step ", flow_->step(), " t = ", flow_->time() * sc_.time_s, " s, CL ", fc.cl, ", residual ",
                residual_, ", min volume ratio ", min_ratio_);
  }

  void checkpoint(std::int32_t step) override {
    fs::create_directories(run_dir_ + "/checkpoints");
    const std::string path = checkpoint_path(step);
    io::write_checkpoint(path, g0_.n, flow_->committed(), info());
    flush();
    log::info("fluid: checkpoint of step ", step, " in ", path);
  }

  std::string summary() override {
    return "fluid: " + std::to_string(committed_step()) + " steps committed, " + std::to_string(subiterations_done_) +
           " fluid subiterations, " + std::to_string(limited_steps_) + " steps with limited updates";
  }

  void flush() override {
    if (history_) history_->flush();
  }

 private:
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

  void read_steady_start(const std::string& path) {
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
    solver_.state() = s.un;
    solver_.set_time_levels_from_state();
    log::info("fluid: steady flow read from ", path, ", CL ", integrate_forces(solver_, ref_).cl);
  }

  void start_flow(std::int64_t restart_step) {
    log_courant_numbers(solver_, dt_);
    flow_.emplace(std::move(solver_), AlgebraicGridMotion(g0_, *g0_.slot, sc_.length_m, deformation_options(cfg_)), dt_);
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
  EulerSolver solver_;  // until INIT/RESTART moves it into flow_
  StructuredGrid g0_;   // the undeformed (reference) grid
  std::vector<geometry::SurfacePoint> points_;
  ForceReference ref_;
  std::optional<DeformingGridFlow> flow_;
  std::optional<History> history_;
  std::int64_t history_from_ = 0;  // the restart step whose history the first COMMIT keeps
  std::vector<double> u_before_;   // the iterate before the current global subiteration (p > 1)
  std::vector<double> previous_;   // pressure jump of the previous fluid subiteration [Pa]
  bool limited_ = false;           // the update limit acted in this step
  long limited_steps_ = 0;
  double residual_ = 0.0, min_ratio_ = 0.0;
  long subiterations_done_ = 0;
  int used_ = 0;
};

}  // namespace

int run_coupled(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  const bus::BusSetup setup = bus::bus_setup(args, cfg, kFluidNode, kCoupledMode);
  if (cfg.fluid.threads > 0) omp_set_num_threads(cfg.fluid.threads);

  Session session(setup.session);
  NodeLink link(session, setup.timeout_s);
  const bus::NodeTopics<Displacement, SurfacePressure> endpoints{
      session.writer<InterfaceMesh>(topics::kFluidMesh, QosKind::latched, {{kCouplerNode}}),
      session.reader<Displacement>(topics::kFluidDisplacement, QosKind::bulk, {{kCouplerNode}}),
      session.writer<SurfacePressure>(topics::kFluidPressure, QosKind::bulk, {{kCouplerNode}}),
      "the displacement of the fluid points"};
  return bus::run_command_loop<Displacement, SurfacePressure>(
      session, link, endpoints, [&] { return std::make_unique<CoupledFluid>(cfg, setup.run_dir); }, kFluidNode,
      cfg.coupler.dt_s, cfg.file);
}

}  // namespace aero::fluid
