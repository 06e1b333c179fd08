#include "fluid_node/standalone.hpp"

#include "fluid_node/case_setup.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "fluid_node/io/checkpoint.hpp"
#include "common/config/config_error.hpp"
#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/forced_motion.hpp"
#include <fstream>
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/json_file.hpp"
#include "common/log/log.hpp"
#include "fluid_node/io/plot3d.hpp"
#include "fluid_node/io/vtk_writer.hpp"

namespace aero::fluid {

const std::vector<cli::FlagSpec>& standalone_flags() {
  static const std::vector<cli::FlagSpec> flags{
      {"steady", false, "compute the steady flow (local time stepping) and stop"},
      {"alpha-deg", true, "angle of attack [deg] (default: [case] alpha_deg)"},
      {"mach", true, "free-stream Mach number (default: [case] mach)"},
      {"json", true, "write {cl, cd, cm, iterations, residual_drop_orders} to this file"},
      {"forced-motion", false, "steady start, then the prescribed wing motion of [fluid] forced_*; force history in the run folder"},
      {"restart", true, "--forced-motion: continue from this fluid_checkpoint.bin of an earlier run of the case (raise forced_periods)"},
  };
  return flags;
}

bool wants_standalone(const cli::NodeArgs& args) {
  return args.has("steady") || args.has("forced-motion") || args.has("restart");
}

namespace {

int run_steady(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  const auto& f = cfg.fluid;
  const auto& c = cfg.case_;
  if (f.threads > 0) omp_set_num_threads(f.threads);
  const double mach = args.has("mach") ? args.number("mach", config::Range{0.05, 10.0, false, true}) : c.mach;
  const double alpha_deg = args.has("alpha-deg") ? args.number("alpha-deg", config::Range::closed(-30.0, 30.0)) : c.alpha_deg;
  const std::string run_dir = args.ensure_run_dir(cfg);
  config::write_resolved_config(cfg, run_dir + "/fluid_resolved.toml");

  EulerSolver solver(make_case_grid(cfg), make_scheme_parameters(cfg), FreeStream{mach, alpha_deg * std::numbers::pi / 180.0});
  const auto& g = solver.grid();
  log::info("fluid: grid ", g.n[0], " x ", g.n[1], " x ", g.n[2], " (", g.points(), " nodes), M = ", mach, ", alpha = ",
            alpha_deg, " deg, ", omp_get_max_threads(), " threads, ", solver.bytes_allocated() / g.points(), " bytes/node");
  ForceReference ref;
  ref.area = slot_planform_area(g);
  ref.length = 1.0;
  ref.moment_point = {0.25, 0.0, 0.0};
  solver.apply_boundary_conditions();

  std::ostringstream hist;
  hist << "iteration,residual,drop_orders,cl,cd,cm\n"
       << std::setprecision(8);
  double r0 = 0.0, drop = 0.0, r_last = 0.0;
  int it = 0;
  ForceCoefficients fc;
  const auto t0 = std::chrono::steady_clock::now();
  for (it = 1; it <= f.steady_max_iterations; ++it) {
    const double r = solver.steady_iteration(f.steady_cfl);
    if (!std::isfinite(r)) throw std::runtime_error("fluid: the steady residual is not finite at iteration " + std::to_string(it));
    if (it == 1) r0 = r;
    r_last = r;
    drop = r > 0.0 && r0 > 0.0 ? std::log10(r0 / r) : 0.0;
    fc = integrate_forces(solver, ref);
    hist << it << ',' << r << ',' << drop << ',' << fc.cl << ',' << fc.cd << ',' << fc.cm << '\n';
    if (it % 100 == 0) log::info("fluid: iteration ", it, " residual ", r, " drop ", drop, " orders, CL ", fc.cl);
    if (drop >= f.steady_residual_drop_orders || r <= f.steady_residual_floor) break;  // floor: steady to round-off
  }
  it = std::min(it, f.steady_max_iterations);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log::info("fluid: steady run ", it, " iterations, residual drop ", drop, " orders, CL ", fc.cl, " CD ", fc.cd, " CM ", fc.cm,
            " (", secs, " s, ", 1e6 * secs / (it * static_cast<double>(g.points())), " us/node/iteration)");
  if (drop < f.steady_residual_drop_orders && !(r_last <= f.steady_residual_floor))
    log::warn("fluid: the residual fell only ", drop, " orders in ", it, " iterations (asked for ", f.steady_residual_drop_orders,
              "): raise [fluid] steady_max_iterations");
  ::aero::io::write_file_atomic(run_dir + "/residual_history.csv", [&](std::ostream& o) { o << hist.str(); });

  // Dimensional output at the boundary of the node: p [Pa] = p_nd rho_inf U_inf^2.
  const double q_pa = flow_scales(cfg).dynamic_pressure_pa();
  if (g.slot) {
    const auto sp = slot_surface_pressure(solver);
    const auto pts = geometry::wing_surface_points(c.planform, c.surface);
    ::aero::io::write_file_atomic(run_dir + "/surface_pressure.csv", [&](std::ostream& o) {
      o << "i_chord,j_span,x_m,y_m,cp_lower,cp_upper,dp_lower_minus_upper_pa\n"
        << std::setprecision(10);
      for (std::size_t q = 0; q < pts.size(); ++q)
        o << pts[q].i_chord << ',' << pts[q].j_span << ',' << pts[q].x_m << ',' << pts[q].y_m << ',' << sp.cp_lower[q] << ','
          << sp.cp_upper[q] << ',' << (sp.cp_lower[q] - sp.cp_upper[q]) * q_pa << '\n';
    });
  }
  if (f.write_vtk) write_flow_vts(run_dir + "/flow.vts", solver, cfg);
  if (args.has("json"))
    ::aero::io::write_json_atomic(args.value("json"), {{"cl", fc.cl}, {"cd", fc.cd}, {"cm", fc.cm}, {"iterations", it}, {"residual_drop_orders", drop}, {"mach", mach}, {"alpha_deg", alpha_deg}});
  log::info("fluid: results in ", run_dir);
  return 0;
}

/// Mode shape from CSV rows i_chord,j_span,dx_m,dy_m,dz_m (header line first), 3 per point.
std::vector<double> read_mode_shape(const config::CaseConfig& cfg) {
  const auto& path = cfg.fluid.forced_mode_file;
  const int nc = cfg.case_.surface.n_chord, ns = cfg.case_.surface.n_span;
  if (path.empty()) throw config::ConfigError(cfg.file + ": [fluid] forced_motion = \"mode\" needs [fluid] forced_mode_file");
  std::ifstream in(path);
  if (!in) throw config::ConfigError(cfg.file + ": [fluid] forced_mode_file '" + path + "' cannot be opened");
  std::vector<double> phi(3 * static_cast<std::size_t>(nc * ns), 0.0);
  std::vector<char> seen(static_cast<std::size_t>(nc * ns), 0);
  std::string line;
  std::getline(in, line);
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::istringstream ls(line);
    int i = -1, j = -1;
    double d[3];
    char c;
    if (!(ls >> i >> c >> j >> c >> d[0] >> c >> d[1] >> c >> d[2]) || i < 0 || i >= nc || j < 0 || j >= ns)
      throw config::ConfigError(path + ": line " + std::to_string(row) + " is not 'i_chord,j_span,dx_m,dy_m,dz_m' with 0 <= i < " +
                                std::to_string(nc) + ", 0 <= j < " + std::to_string(ns));
    const std::size_t p = static_cast<std::size_t>(i + nc * j);
    for (int k = 0; k < 3; ++k) phi[3 * p + static_cast<std::size_t>(k)] = d[k];
    seen[p] = 1;
  }
  for (std::size_t p = 0; p < seen.size(); ++p)
    if (!seen[p])
      throw config::ConfigError(path + ": no row for wing-surface point i_chord = " + std::to_string(p % static_cast<std::size_t>(nc)) +
                                ", j_span = " + std::to_string(p / static_cast<std::size_t>(nc)) + " (all " + std::to_string(nc * ns) + " needed)");
  return phi;
}

int run_forced_motion(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  const auto& f = cfg.fluid;
  const auto& c = cfg.case_;
  if (f.threads > 0) omp_set_num_threads(f.threads);
  ForcedMotion fm;
  fm.kind = f.forced_motion == "pitch" ? ForcedKind::pitch : (f.forced_motion == "mode" ? ForcedKind::mode : ForcedKind::plunge);
  fm.history = f.forced_history == "smooth_start" ? TimeHistory::smooth_start : TimeHistory::sine;
  fm.amplitude = fm.kind == ForcedKind::pitch ? f.forced_amplitude * std::numbers::pi / 180.0 : f.forced_amplitude;
  fm.axis_x_c = f.forced_pitch_axis_c;
  if (fm.kind == ForcedKind::mode) fm.mode_shape = read_mode_shape(cfg);
  const std::string run_dir = args.ensure_run_dir(cfg);
  config::write_resolved_config(cfg, run_dir + "/fluid_resolved.toml");

  const FlowScales sc = flow_scales(cfg);
  const double cr = sc.length_m, t_scale = sc.time_s;  // [m], [s] per unit non-dimensional time
  fm.omega = 2.0 * std::numbers::pi * f.forced_frequency_hz * t_scale;
  const double dt = 2.0 * std::numbers::pi / fm.omega / f.forced_steps_per_period;
  const int steps = static_cast<int>(std::lround(f.forced_periods * f.forced_steps_per_period));

  EulerSolver solver(make_case_grid(cfg), make_scheme_parameters(cfg), FreeStream{c.mach, c.alpha_deg * std::numbers::pi / 180.0});
  const StructuredGrid g0 = solver.grid();
  if (!g0.slot) throw std::runtime_error("fluid: forced motion needs the wing slot in the grid");
  ForceReference ref;
  ref.area = slot_planform_area(g0);
  ref.moment_point = {0.25, 0.0, 0.0};
  // A forced-motion checkpoint fits a case with the same restart hash (CaseConfig::restart_hash,
  // the rule of the coupled restarts): every key but those declared "may change", forced_periods
  // (the run's length) among them.
  const std::string forced_hash = cfg.restart_hash_hex();
  std::optional<CommittedState> restart;
  if (args.has("restart")) {
    const std::string path = args.value("restart");
    io::CheckpointInfo ci;
    restart = io::read_checkpoint(path, g0.n, &ci);  // throws naming the file
    if (ci.config_hash != forced_hash)
      throw Failure(ExitCode::input, "fluid: --restart '" + path + "': written by a run of another case (hash '" + ci.config_hash +
                                         "', this case '" + forced_hash + "'): use the case file of that run; only the keys that "
                                                                          "docs/configuration.md marks 'may change' "
                                                                          "(forced_periods among them) may differ");
    if (restart->dt != dt)
      throw Failure(ExitCode::input, "fluid: --restart '" + path + "': written with another time step");
    if (restart->step >= steps)
      throw Failure(ExitCode::input, "fluid: --restart '" + path + "' holds step " + std::to_string(restart->step) +
                                         ", forced_periods x forced_steps_per_period = " + std::to_string(steps) +
                                         " steps: raise [fluid] forced_periods to continue");
  } else {
    // Steady start at the case's angle of attack (paper section 3).
    const SteadyStartResult st = converge_steady(solver, f, true);
    log::info("fluid: steady start ", st.iterations, " iterations, residual drop ", st.drop_orders, " orders, CL ",
              integrate_forces(solver, ref).cl);
    solver.set_time_levels_from_state();
  }
  log::info("fluid: forced ", f.forced_motion, " amplitude ", f.forced_amplitude, " at ", f.forced_frequency_hz, " Hz (k = ",
            0.5 * fm.omega, " on the root chord), ", steps, " steps of ", dt * t_scale, " s, ", f.subiterations, " subiterations");
  log_courant_numbers(solver, dt);
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g0, *g0.slot, cr, deformation_options(cfg)), dt);
  const int first = restart ? static_cast<int>(restart->step) : 0;
  if (restart) {
    flow.restore(*restart);
    log::info("fluid: restarted from ", args.value("restart"), " at step ", first, " (t = ", flow.time() * t_scale, " s)");
  }
  const auto pts = geometry::wing_surface_points(c.planform, c.surface);
  std::vector<double> d;
  std::ostringstream hist;
  // Mode motion: the generalized aerodynamic force of the mode (forces.hpp) [N m per unit modal amplitude].
  const bool gaf = fm.kind == ForcedKind::mode;
  const double gaf_scale = sc.pressure_pa * cr * cr;  // non-dimensional force -> N (rho U^2 c_r^2)
  hist << "step,time_s,q,cl,cd,cm,subiteration_residual,min_volume_ratio,subiterations,load_change"
       << (gaf ? ",generalized_force_nm" : "") << '\n'
       << std::setprecision(10);
  // Every subiteration: its update norms (euler_solver.hpp UpdateNorm) and the lift, to judge
  // the within-step convergence.
  std::ostringstream subs;
  subs << "step,subiteration,density_residual,update_rms,update_max,step_change_rms,update_relative,load_change,cl\n"
       << std::setprecision(8);
  std::vector<double> load, load_prev;
  long total_subiterations = 0;
  // Grid quality at the largest deflection of the run (smallest volume ratio, largest skew).
  double worst_ratio = 1e300, worst_skew = 0.0, worst_q = 0.0;
  std::array<int, 3> ratio_at{0, 0, 0}, skew_at{0, 0, 0};
  long limited_steps = 0;
  try {
    for (int n = first; n < steps; ++n) {
      const double t = (n + 1) * dt;
      flow.begin_step();
      fm.displacement(t, pts, cr, d);
      const auto chk = flow.move_grid(d);
      if (chk.min_jinv_ratio < worst_ratio) {
        worst_ratio = chk.min_jinv_ratio;
        ratio_at = chk.at;
      }
      if (std::abs(fm.q(t)) >= std::abs(worst_q)) {
        worst_q = fm.q(t);
        std::array<int, 3> at;
        const double sk = max_skew_deg(flow.solver().grid(), at);
        if (sk > worst_skew) {
          worst_skew = sk;
          skew_at = at;
        }
      }
      double res = 0.0;
      int used = 0;
      bool limited = false;
      double change = 0.0;
      surface_pressure_jump_pa(flow.solver(), sc, load_prev);
      for (int p = 1; p <= f.subiterations; ++p) {
        res = flow.subiteration(dt * f.dt_subiteration_ratio);
        used = p;
        const UpdateNorm& un = flow.solver().last_update_norm();
        limited = limited || un.limited_nodes > 0;
        surface_pressure_jump_pa(flow.solver(), sc, load);
        change = surface_load_change(load, load_prev, sc.dynamic_pressure_pa());
        std::swap(load, load_prev);
        subs << n + 1 << ',' << p << ',' << res << ',' << un.rms << ',' << un.max << ',' << un.step_change_rms << ','
             << un.relative() << ',' << change << ',' << integrate_forces(flow.solver(), ref).cl << '\n';
        // Stop once the surface load has converged (the coupled mode's measure, coupled_bus.cpp).
        if (f.subiteration_tolerance > 0.0 && change <= f.subiteration_tolerance) break;
      }
      total_subiterations += used;
      if (limited) {
        ++limited_steps;
        log::warn("fluid: step ", n + 1, ": the update limit ([fluid] update_limit) scaled down updates");
      }
      flow.commit();
      const auto fc = integrate_forces(flow.solver(), ref);
      hist << n + 1 << ',' << t * t_scale << ',' << fm.q(t) << ',' << fc.cl << ',' << fc.cd << ',' << fc.cm << ',' << res << ','
           << chk.min_jinv_ratio << ',' << used << ',' << change;
      if (gaf) hist << ',' << generalized_force(flow.solver(), fm.mode_shape) * gaf_scale;
      hist << '\n';
      if ((n + 1) % 50 == 0) log::info("fluid: step ", n + 1, " t = ", t * t_scale, " s, CL ", fc.cl, ", residual ", res);
    }
  } catch (...) {
    // Keep what the failed run computed, under names that say it did not finish.
    ::aero::io::write_file_atomic(run_dir + "/force_history.partial.csv", [&](std::ostream& o) { o << hist.str(); });
    ::aero::io::write_file_atomic(run_dir + "/subiterations.partial.csv", [&](std::ostream& o) { o << subs.str(); });
    log::warn("fluid: the run failed; its history up to the failure is in force_history.partial.csv");
    throw;
  }
  ::aero::io::write_file_atomic(run_dir + "/force_history.csv", [&](std::ostream& o) { o << hist.str(); });
  ::aero::io::write_file_atomic(run_dir + "/subiterations.csv", [&](std::ostream& o) { o << subs.str(); });
  if (steps > first)
    log::info("fluid: ", total_subiterations, " subiterations in ", steps - first, " steps (",
              static_cast<double>(total_subiterations) / (steps - first), " a step), ", limited_steps,
              " steps with limited updates; grid quality: smallest volume ratio ", worst_ratio, " at (", ratio_at[0], ",",
              ratio_at[1], ",", ratio_at[2], "), largest skew ", worst_skew, " deg at (", skew_at[0], ",", skew_at[1], ",",
              skew_at[2], ") at q = ", worst_q);
  io::CheckpointInfo info;
  info.mach = c.mach;
  info.alpha_deg = c.alpha_deg;
  info.config_hash = forced_hash;
  info.steady_flow_hash = steady_flow_hash(cfg);
  io::write_checkpoint(run_dir + "/fluid_checkpoint.bin", g0.n, flow.committed(), info);
  if (args.has("json")) {
    const auto fc = integrate_forces(flow.solver(), ref);
    ::aero::io::write_json_atomic(args.value("json"), {{"cl", fc.cl}, {"cd", fc.cd}, {"cm", fc.cm}, {"steps", steps}, {"dt_s", dt * t_scale}, {"reduced_frequency", 0.5 * fm.omega}});
  }
  log::info("fluid: force history in ", run_dir, "/force_history.csv");
  return 0;
}

}  // namespace

int run_standalone(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (args.has("restart") && !args.has("forced-motion"))
    throw cli::UsageError("--restart FILE continues a --forced-motion run: give --forced-motion too (the bus mode restarts "
                          "through the coupler's RESTART)");
  if (args.has("forced-motion")) return run_forced_motion(args, cfg);
  if (args.has("steady")) return run_steady(args, cfg);
  throw cli::UsageError("fluid_node: no standalone mode asked for (use --steady or --forced-motion)");
}

}  // namespace aero::fluid
