#include "fluid_node/case_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/io/atomic_file.hpp"
#include "common/config/config_error.hpp"
#include "fluid_node/core/flow_diagnostics.hpp"
#include "fluid_node/core/grid_check.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "common/log/log.hpp"
#include "fluid_node/io/plot3d.hpp"
#include "common/vtk/pvd_collection.hpp"
#include "fluid_node/io/vtk_writer.hpp"

namespace aero::fluid {

namespace {

DeltaWingGridSpec delta_spec(const config::CaseConfig& cfg) {
  DeltaWingGridSpec s;
  s.n = cfg.fluid.grid_points;
  s.planform = cfg.case_.planform;
  s.surface = cfg.case_.surface;
  s.upstream = cfg.fluid.upstream_c;
  s.downstream = cfg.fluid.downstream_c;
  s.normal = cfg.fluid.normal_extent_c;
  s.beyond_tip = cfg.fluid.beyond_tip_semispans;
  s.slot_thickness = cfg.fluid.slot_thickness_c;
  s.wall_spacing = cfg.fluid.wall_spacing_c;
  return s;
}

}  // namespace

StructuredGrid make_case_grid(const config::CaseConfig& cfg) {
  const auto spec = delta_spec(cfg);
  StructuredGrid g;
  try {
    g = make_delta_wing_grid(spec);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(cfg.file + ": [fluid] grid_points = [" + std::to_string(spec.n[0]) + ", " +
                              std::to_string(spec.n[1]) + ", " + std::to_string(spec.n[2]) + "] with [case] surface_points_chord = " +
                              std::to_string(spec.surface.n_chord) + ", surface_points_span = " + std::to_string(spec.surface.n_span) +
                              ": " + e.what());
  }
  if (!cfg.fluid.grid_file.empty()) {
    const auto p3 = io::read_plot3d(cfg.fluid.grid_file);
    if (p3.n != g.n)
      throw config::ConfigError(cfg.file + ": [fluid] grid_file '" + cfg.fluid.grid_file + "' has " + std::to_string(p3.n[0]) +
                                " x " + std::to_string(p3.n[1]) + " x " + std::to_string(p3.n[2]) +
                                " nodes but [fluid] grid_points says otherwise: make them agree (the file must have the H-H topology)");
    try {
      check_grid_geometry(g, p3.xyz, cfg.case_.planform);
    } catch (const std::invalid_argument& e) {
      throw config::ConfigError(cfg.file + ": [fluid] grid_file '" + cfg.fluid.grid_file + "': " + e.what());
    }
    g.xyz = p3.xyz;
  }
  return g;
}

SchemeParameters make_scheme_parameters(const config::CaseConfig& cfg) {
  SchemeParameters p;
  p.gamma = cfg.case_.gamma;
  p.k2 = cfg.fluid.dissipation_k2;
  p.k4 = cfg.fluid.dissipation_k4;
  p.implicit_dissipation = cfg.fluid.implicit_dissipation;
  p.phi = cfg.fluid.phi;
  p.pseudo_cfl = cfg.fluid.subiteration_cfl;
  p.extrapolate_first_iterate = cfg.fluid.extrapolate_first_iterate;
  p.update_limit = cfg.fluid.update_limit;
  p.subiteration_method = cfg.fluid.subiteration_method == "gmres" ? SubiterationMethod::gmres : SubiterationMethod::factored;
  p.krylov_dimension = cfg.fluid.krylov_dimension;
  return p;
}

FreeStream case_free_stream(const config::CaseConfig& cfg) {
  return FreeStream{cfg.case_.mach, cfg.case_.alpha_deg * std::numbers::pi / 180.0};
}

FlowScales flow_scales(const config::CaseConfig& cfg) {
  FlowScales s;
  s.length_m = cfg.case_.planform.root_chord_m;
  s.velocity_m_s = cfg.case_.velocity_m_s();
  s.density_kg_m3 = cfg.case_.density_kg_m3();
  s.time_s = s.length_m / s.velocity_m_s;
  s.pressure_pa = s.density_kg_m3 * s.velocity_m_s * s.velocity_m_s;
  return s;
}

ForceReference wing_force_reference(const StructuredGrid& g) {
  ForceReference ref;
  ref.area = slot_planform_area(g);
  ref.length = 1.0;
  ref.moment_point = {0.25, 0.0, 0.0};
  return ref;
}

double surface_load_change(const std::vector<double>& p, const std::vector<double>& p_prev, double q_inf_pa) {
  if (p.size() != p_prev.size()) throw std::invalid_argument("surface_load_change: sizes differ");
  double d2 = 0.0, p2 = 0.0;
  for (std::size_t q = 0; q < p.size(); ++q) {
    d2 += (p[q] - p_prev[q]) * (p[q] - p_prev[q]);
    p2 += p[q] * p[q];
  }
  const double floor = 1e-6 * q_inf_pa * std::sqrt(static_cast<double>(p.size()));
  return std::sqrt(d2) / std::max(std::sqrt(p2), floor);
}

DeformationOptions deformation_options(const config::CaseConfig& cfg) {
  DeformationOptions o;
  o.kind = cfg.fluid.grid_deformation == "turn"      ? DeformationKind::kTurn
           : cfg.fluid.grid_deformation == "diffuse" ? DeformationKind::kDiffuse
                                                     : DeformationKind::kTranslate;
  o.edge_length = cfg.fluid.deformation_edge_length_c;
  o.turn_length = cfg.fluid.deformation_turn_length_c;
  return o;
}

void log_courant_numbers(const EulerSolver& solver, double dt) {
  std::array<CourantStatistics, 3> cs;
  const double all3 = solver.directional_courant_numbers(dt, cs);
  const auto& g = solver.grid();
  auto at = [&](std::size_t p) {
    const std::size_t ni = static_cast<std::size_t>(g.n[0]), nj = static_cast<std::size_t>(g.n[1]);
    return "(" + std::to_string(p % ni) + "," + std::to_string((p / ni) % nj) + "," + std::to_string(p / (ni * nj)) + ")";
  };
  log::info("fluid: directional Courant numbers dt J sigma at dt = ", dt, " c_r/U_inf: largest xi ", cs[0].max, " at ",
            at(cs[0].at), ", eta ", cs[1].max, " at ", at(cs[1].at), ", zeta ", cs[2].max, " at ", at(cs[2].at),
            "; all three above 1 at ", 100.0 * all3, " % of the nodes");
}

SteadyStartResult converge_steady(EulerSolver& solver, const config::FluidSection& f, bool progress) {
  solver.apply_boundary_conditions();
  SteadyStartResult r;
  double r0 = 0.0;
  for (int it = 1; it <= f.steady_max_iterations; ++it) {
    const double res = solver.steady_iteration(f.steady_cfl);
    if (!std::isfinite(res))
      throw std::runtime_error("fluid: the steady residual is not finite at iteration " + std::to_string(it) +
                               ": lower [fluid] steady_cfl");
    if (it == 1) r0 = res;
    r.iterations = it;
    r.residual = res;
    r.drop_orders = res > 0.0 && r0 > 0.0 ? std::log10(r0 / res) : 0.0;
    if (progress && it % 100 == 0)
      log::info("fluid: steady start iteration ", it, " residual ", res, " drop ", r.drop_orders, " orders");
    // A flow that is already steady to round-off (e.g. the free stream of a flat plate at alpha = 0)
    // cannot drop any further: stop at the floor instead of running out the iteration limit.
    r.at_floor = res <= f.steady_residual_floor;
    if (r.drop_orders >= f.steady_residual_drop_orders || r.at_floor) break;
  }
  return r;
}

void surface_pressure_jump_pa(const EulerSolver& solver, const FlowScales& s, std::vector<double>& out) {
  const auto sp = slot_surface_pressure(solver);
  const double q = s.dynamic_pressure_pa();
  out.resize(sp.cp_lower.size());
  for (std::size_t p = 0; p < out.size(); ++p) out[p] = (sp.cp_lower[p] - sp.cp_upper[p]) * q;
}

namespace {

/// The point fields of the flow output (write_flow_vts), sized for `np` nodes.
std::vector<io::VtsField> flow_fields(std::size_t np) {
  return {
      {"density_kg_m3", 1, std::vector<double>(np)},
      {"velocity_m_s", 3, std::vector<double>(3 * np)},
      {"pressure_pa", 1, std::vector<double>(np)},
      {"cp", 1, std::vector<double>(np)},
      {"mach", 1, std::vector<double>(np)},
      {"vorticity_magnitude_per_s", 1, {}},
      {"grid_velocity_m_s", 3, std::vector<double>(3 * np, 0.0)},
  };
}

/// The flow in SI at every node of the solver's grid: coordinates [m] into `xyz`, the fields of
/// flow_fields().
void flow_point_data(const EulerSolver& solver, const config::CaseConfig& cfg, const std::vector<double>* grid_velocity,
                     std::vector<double>& xyz, std::vector<io::VtsField>& fields) {
  const auto& g = solver.grid();
  const double gamma = cfg.case_.gamma;
  const FlowScales s = flow_scales(cfg);
  const std::size_t np = g.points();
  xyz.resize(g.xyz.size());
  for (std::size_t q = 0; q < xyz.size(); ++q) xyz[q] = g.xyz[q] * s.length_m;
  fields = flow_fields(np);
  auto &rho = fields[0], &vel = fields[1], &pr = fields[2], &cp = fields[3], &ma = fields[4], &vort = fields[5],
       &gv = fields[6];
  const double pinf = solver.free_stream_state().state(gamma).p;
  std::vector<double> u(3 * np);  // non-dimensional velocity, for the vorticity
  for (std::size_t q = 0; q < np; ++q) {
    const auto w = to_primitive(solver.state().data() + kNumCons * q, gamma);
    rho.data[q] = w.rho * s.density_kg_m3;
    u[3 * q] = w.u;
    u[3 * q + 1] = w.v;
    u[3 * q + 2] = w.w;
    for (int c = 0; c < 3; ++c) vel.data[3 * q + static_cast<std::size_t>(c)] = u[3 * q + static_cast<std::size_t>(c)] * s.velocity_m_s;
    pr.data[q] = w.p * s.pressure_pa;
    cp.data[q] = (w.p - pinf) / 0.5;
    ma.data[q] = std::sqrt((w.u * w.u + w.v * w.v + w.w * w.w) * w.rho / (gamma * w.p));
  }
  vorticity_magnitude(g, u, vort.data);
  for (double& v : vort.data) v *= s.velocity_m_s / s.length_m;
  if (grid_velocity && grid_velocity->size() == 3 * np)
    for (std::size_t q = 0; q < 3 * np; ++q) gv.data[q] = (*grid_velocity)[q] * s.velocity_m_s;
}

/// The values of the nodes of `sub` (indices of a grid of `n` nodes), ncomp per node.
std::vector<double> sub_box(const std::vector<double>& a, int ncomp, const std::array<int, 3>& n, const IndexBox& sub) {
  std::vector<double> out(static_cast<std::size_t>(ncomp) * sub.points());
  copy_box_to_block(n, a.data(), sub, ncomp, out.data());
  return out;
}

}  // namespace

void write_flow_vts(const std::string& path, const EulerSolver& solver, const config::CaseConfig& cfg,
                    const std::vector<double>* grid_velocity) {
  std::vector<double> xyz;
  std::vector<io::VtsField> fields;
  flow_point_data(solver, cfg, grid_velocity, xyz, fields);
  io::write_vts(path, solver.grid().n, xyz, fields);
}

std::string flow_piece_file(const std::string& stem, int block) { return stem + "_" + std::to_string(block) + ".vts"; }

void write_flow_vts_piece(const std::string& path, const EulerSolver& solver, const config::CaseConfig& cfg,
                          const std::vector<double>* grid_velocity, const BlockDecomposition& dec, int block) {
  const IndexBox ext = dec.extended(block), o = dec.output_piece(block);
  const auto& n = solver.grid().n;
  if (n != std::array<int, 3>{ext.size(0), ext.size(1), ext.size(2)})
    throw std::invalid_argument("write_flow_vts_piece: the solver's grid is not block " + std::to_string(block) + "'s");
  IndexBox piece = o;  // in block indices
  for (std::size_t d = 0; d < 3; ++d) {
    piece.lo[d] -= ext.lo[d];
    piece.hi[d] -= ext.lo[d];
  }
  std::vector<double> xyz;
  std::vector<io::VtsField> fields;
  flow_point_data(solver, cfg, grid_velocity, xyz, fields);
  for (auto& f : fields) f.data = sub_box(f.data, f.ncomp, n, piece);
  io::write_vts(path, io::whole_extent(dec.n), {o.lo[0], o.hi[0], o.lo[1], o.hi[1], o.lo[2], o.hi[2]}, sub_box(xyz, 3, n, piece),
                fields);
}

void write_flow_pvts(const std::string& path, const BlockDecomposition& dec, const std::string& stem) {
  std::vector<io::PvtsPiece> pieces;
  for (int b = 0; b < dec.blocks(); ++b) {
    const IndexBox o = dec.output_piece(b);
    pieces.push_back({{o.lo[0], o.hi[0], o.lo[1], o.hi[1], o.lo[2], o.hi[2]}, flow_piece_file(stem, b)});
  }
  io::write_pvts(path, io::whole_extent(dec.n), flow_fields(0), pieces);
}

void write_flow_collection(const std::string& run_dir, long step, const config::CaseConfig& cfg, const std::string& extension) {
  const std::string text = vtk::collection_text(vtk::scan_series(run_dir, "flow_step_", extension, step, cfg.coupler.dt_s));
  ::aero::io::write_file_atomic(run_dir + "/flow.pvd", text);
}

std::string steady_flow_hash(const config::CaseConfig& cfg) { return cfg.steady_flow_hash_hex(); }

}  // namespace aero::fluid
