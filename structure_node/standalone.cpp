#include "structure_node/standalone.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/io/atomic_file.hpp"
#include "common/io/json_file.hpp"
#include "structure_node/free_vibration.hpp"
#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/linear_statics.hpp"
#include "common/log/log.hpp"
#include "structure_node/core/modal_analysis.hpp"
#include "structure_node/model_setup.hpp"
#include "structure_node/core/newton_statics.hpp"
#include "structure_node/io/vtu_writer.hpp"

namespace aero::structure {

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// The model of the case, with the resolved configuration written to the run folder.
LinearShellModel build_standalone_model(const config::CaseConfig& cfg, const std::string& run_dir) {
  config::write_resolved_config(cfg, run_dir + "/structure_resolved.toml");
  log::info("resolved configuration of ", cfg.file, " (hash ", cfg.hash_hex(), ") written to ", run_dir,
            "/structure_resolved.toml");
  return build_model(cfg, run_dir);
}

int run_modal(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  const int n = args.integer("modal");
  if (n < 1) throw cli::UsageError("--modal " + std::to_string(n) + ": give the number of modes, at least 1");
  const std::string run_dir = args.ensure_run_dir(cfg);
  const LinearShellModel model = build_standalone_model(cfg, run_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const Modes modes = write_mode_shapes(model, n, run_dir);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<double> f = modes.frequencies_hz();
  ::aero::io::Json json;
  json["frequencies_hz"] = std::vector<double>(f.begin(), f.begin() + n);
  json["nodes"] = model.mesh().n_nodes();
  json["elements"] = model.mesh().n_elements();
  log::info(n, " modes of the undeformed structure (the same for every model) in ", dt, " s");
  if (args.has("json")) ::aero::io::write_json_atomic(args.value("json"), json);
  else std::fputs(::aero::io::json_text(json).c_str(), stdout);
  return 0;
}

int run_static(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  const std::string model_kind = model_name(args, cfg);
  std::vector<double> p = args.doubles("static-pressure");
  const std::string run_dir = args.ensure_run_dir(cfg);
  const LinearShellModel model = build_standalone_model(cfg, run_dir);
  const int tip = tip_trailing_edge_node(model.mesh(), cfg.case_.planform);
  const Eigen::Vector3d xt = model.mesh().nodes_m[tip];
  log::info("trailing-edge tip node ", tip, " at (", xt.x(), ", ", xt.y(), ", ", xt.z(), ") m");
  Eigen::MatrixXd u(6 * model.mesh().n_nodes(), static_cast<Eigen::Index>(p.size()));
  const auto t0 = std::chrono::steady_clock::now();
  if (model_kind == "linear") {
    Eigen::MatrixXd f(model.dofs().n_free(), static_cast<Eigen::Index>(p.size()));
    for (std::size_t k = 0; k < p.size(); ++k) f.col(k) = model.pressure_load(p[k]);
    u = solve_linear_static(model, f);
  } else {
    // One load path from zero through the requested pressures in increasing |p| (the pressure
    // follows the deformed surface), load factors relative to the largest.
    const NonlinearShellModel nl(model, model_kind_from_name(model_kind));
    double pmax = 0.0;
    for (double v : p) pmax = std::max(pmax, std::abs(v));
    for (std::size_t k = 1; k < p.size(); ++k)
      if (std::abs(p[k]) < std::abs(p[k - 1]) || (p[k] > 0) != (p[0] > 0))
        throw cli::UsageError("--static-pressure with a nonlinear model: give the pressures of one sign in "
                              "increasing magnitude (they are points on one load path)");
    if (pmax == 0.0) throw cli::UsageError("--static-pressure: give at least one nonzero pressure");
    LoadCase load;
    load.pressure_pa = p.back() > 0 ? pmax : -pmax;
    std::vector<double> lf;
    for (double v : p) lf.push_back(std::abs(v) / pmax);
    LoadStepping stepping;
    stepping.max_increment = cfg.structure.static_load_increment;
    std::vector<StaticStep> steps;
    try {
      steps = solve_static_path(nl, load, lf, newton_options(cfg.structure), stepping);
    } catch (const StaticFailure& e) {
      throw std::runtime_error(std::string(e.what()) + " (pressure " + num(e.last_converged * load.pressure_pa) +
                               " Pa); try a smaller [structure] static_load_increment");
    }
    for (std::size_t k = 0; k < p.size(); ++k) {
      u.col(static_cast<Eigen::Index>(k)) = steps[k].state.q;
      log::info(model_kind, ", p = ", p[k], " Pa: converged, ", steps[k].iterations, " Newton iterations in total");
    }
  }
  log::info("static solution in ", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), " s");
  ::aero::io::Json json;
  ::aero::io::Json& load_steps = json["load_steps"] = ::aero::io::Json::array();
  std::vector<io::VtuField> fields;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d d = u.col(k).segment<3>(6 * tip);
    load_steps.push_back({{"pressure_pa", p[k]}, {"tip_te_displacement_m", {d.x(), d.y(), d.z()}}});
    log::info(model_kind, ", p = ", p[k], " Pa: tip trailing-edge displacement (", d.x(), ", ", d.y(), ", ", d.z(),
              ") m");
    const auto f2 = io::displacement_fields("load_" + std::to_string(k + 1) + "_", u.col(k));
    fields.insert(fields.end(), f2.begin(), f2.end());
  }
  io::write_vtu(run_dir + "/structure_static.vtu", model.mesh(), fields);
  if (args.has("json")) ::aero::io::write_json_atomic(args.value("json"), json);
  else std::fputs(::aero::io::json_text(json).c_str(), stdout);
  return 0;
}

}  // namespace

const std::vector<cli::FlagSpec>& standalone_flags() {
  static const std::vector<cli::FlagSpec> flags = {
      {"modal", true, "N: compute the N lowest vibration modes (standalone, no DDS)"},
      {"static-pressure", true, "P1,P2,...: static response to uniform pressure jumps [Pa] (+z; following the surface for the nonlinear models)"},
      {"model", true, "linear | corotational | von-karman: overrides [structure] model"},
      {"free-vibration", false, "Newmark free vibration from [structure] initial_condition: RUN_DIR/free_vibration.csv (standalone, no DDS)"},
      {"steps", true, "N: --free-vibration steps (default [coupler] steps)"},
      {"dt", true, "S: --free-vibration time step [s] (default [coupler] dt_s)"},
      {"json", true, "FILE: write the standalone results as JSON (atomically)"},
  };
  return flags;
}

bool wants_standalone(const cli::NodeArgs& args) {
  return args.has("modal") || args.has("static-pressure") || args.has("free-vibration");
}

int run_standalone(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (args.has("modal") + args.has("static-pressure") + args.has("free-vibration") > 1)
    throw cli::UsageError("give one of --modal, --static-pressure, --free-vibration");
  if ((args.has("steps") || args.has("dt")) && !args.has("free-vibration"))
    throw cli::UsageError("--steps and --dt belong to --free-vibration");
  if (args.has("free-vibration")) return run_free_vibration(args, cfg);
  return args.has("modal") ? run_modal(args, cfg) : run_static(args, cfg);
}

}  // namespace aero::structure
