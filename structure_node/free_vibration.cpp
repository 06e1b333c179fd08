#include "structure_node/free_vibration.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/io/atomic_file.hpp"
#include "common/io/json_file.hpp"
#include "structure_node/initial_condition.hpp"
#include "common/log/log.hpp"
#include "structure_node/model_setup.hpp"
#include "structure_node/core/newmark.hpp"

namespace aero::structure {

namespace {
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

int run_free_vibration(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  const std::string model_kind = model_name(args, cfg);
  const int steps = args.has("steps") ? args.integer("steps") : cfg.coupler.steps;
  const double dt = args.has("dt") ? args.number("dt", config::Range::positive()) : cfg.coupler.dt_s;
  if (steps < 1) throw cli::UsageError("--free-vibration: give --steps N >= 1 (or [coupler] steps)");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw cli::UsageError("--free-vibration: give --dt S > 0 [s] (or [coupler] dt_s)");
  const auto& s = cfg.structure;
  if (s.initial_condition == "rest" || s.initial_velocity_m_s == 0.0)
    throw cli::UsageError("--free-vibration from rest: nothing moves; set [structure] initial_condition = "
                          "\"first_bending_mode\" and initial_velocity_m_s != 0 (e.g. --set "
                          "structure.initial_condition='\"first_bending_mode\"' --set structure.initial_velocity_m_s=0.1)");
  const std::string run_dir = args.ensure_run_dir(cfg);
  config::write_resolved_config(cfg, run_dir + "/structure_resolved.toml");
  const LinearShellModel base = build_model(cfg, run_dir);
  const NonlinearShellModel model(base, model_kind_from_name(model_kind));
  SparseMatrix M = base.make_matrix();
  base.assemble_mass(M);
  const RayleighDamping damping = rayleigh(s);
  const InitialCondition ic = initial_condition(s, base, M);
  NewmarkIntegrator newmark(model, M, damping.alpha_per_s, damping.beta_s, newton_options(s), time_integration(s));
  const int tip = tip_trailing_edge_node(base.mesh(), cfg.case_.planform);
  const double modal_period = 1.0 / ic.mode_frequency_hz;
  log::info("free vibration, ", model_kind, " model: ", steps, " steps of ", dt, " s (", modal_period / dt,
            " steps a modal period of ", modal_period, " s), trailing-edge tip node ", tip);

  DynamicState d = newmark.initial(ic.velocity()), next;
  const double e0 = newmark.kinetic_energy(d) + newmark.strain_energy(d);
  std::ostringstream csv;
  csv << "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,kinetic_j,strain_j,total_j,newton_iterations\n";
  auto row = [&](const DynamicState& x, int iterations, double ek, double es) {
    const Eigen::Vector3d u = x.s.q.segment<3>(6 * tip);
    csv << x.step << ',' << num(x.time_s) << ',' << num(u.x()) << ',' << num(u.y()) << ',' << num(u.z()) << ','
        << num(ek) << ',' << num(es) << ',' << num(ek + es) << ',' << iterations << '\n';
  };
  row(d, 0, newmark.kinetic_energy(d), newmark.strain_energy(d));
  double drift = 0.0, w_prev = 0.0, first = -1.0, last = -1.0;
  int crossings = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int n = 0; n < steps; ++n) {
    const NewtonReport r = newmark.step(d, dt, {}, next);
    if (!r.converged || !next.s.q.allFinite())
      throw std::runtime_error("free vibration, step " + std::to_string(n + 1) + ": Newton failed: " +
                               (r.converged ? std::string("non-finite displacements") : r.failure) +
                               "; try a smaller --dt or a smaller [structure] initial_velocity_m_s");
    d = next;
    const double ek = newmark.kinetic_energy(d), es = newmark.strain_energy(d);
    row(d, r.iterations, ek, es);
    if (e0 > 0.0) drift = std::max(drift, std::abs((ek + es) / e0 - 1.0));
    const double w = d.s.q(6 * tip + 2);
    if (n > 0 && w_prev < 0.0 && w >= 0.0) {  // upward zero crossing, linear interpolation
      const double tc = d.time_s - dt * w / (w - w_prev);
      if (first < 0.0) first = tc;
      last = tc;
      ++crossings;
    }
    w_prev = w;
    if ((n + 1) % 50 == 0) log::info("step ", n + 1, "  t = ", d.time_s, " s  tip u_z = ", w, " m");
    else log::debug("step ", n + 1, "  t = ", d.time_s, " s  tip u_z = ", w, " m, ", r.iterations, " Newton iterations");
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double period = crossings >= 2 ? (last - first) / (crossings - 1) : 0.0;
  ::aero::io::write_file_atomic(run_dir + "/free_vibration.csv", csv.str());
  log::info("free vibration: ", steps, " steps in ", wall, " s; written to ", run_dir, "/free_vibration.csv");
  log::info("energy: initial ", e0, " J, largest relative drift ", drift,
            damping.alpha_per_s != 0.0 || damping.beta_s != 0.0 ? " (damped)" : "");
  if (crossings >= 2)
    log::info("tip u_z period ", period, " s from ", crossings, " upward zero crossings vs modal ", modal_period,
              " s (", 100.0 * (period / modal_period - 1.0), " %)");
  else
    log::warn("fewer than two upward zero crossings of the tip u_z: run longer for a period");
  if (args.has("json")) {
    ::aero::io::Json j;
    j["steps"] = steps;
    j["dt_s"] = dt;
    j["mode_frequency_hz"] = ic.mode_frequency_hz;
    j["period_s"] = period;
    j["modal_period_s"] = modal_period;
    j["max_energy_drift"] = drift;
    ::aero::io::write_json_atomic(args.value("json"), j);
  }
  return 0;
}

}  // namespace aero::structure
