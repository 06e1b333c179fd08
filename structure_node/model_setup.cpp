#include "structure_node/model_setup.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/error/failure.hpp"
#include "structure_node/io/gmsh_wing_mesher.hpp"
#include "common/log/log.hpp"
#include "structure_node/core/mesh_quality.hpp"
#include "structure_node/io/msh_reader.hpp"
#include "structure_node/core/newmark.hpp"
#include "structure_node/io/vtu_writer.hpp"

namespace aero::structure {

namespace {

void log_quality(const ShellMesh& m) {
  const MeshQuality q = mesh_quality(m);
  auto line = [](const char* name, const QualityStat& s) {
    log::info("  ", name, ": min ", s.min, ", mean ", s.mean, ", max ", s.max, " (worst element ", s.worst, ")");
  };
  log::info("element quality of ", m.n_elements(), " quads:");
  line("aspect ratio [-]      ", q.aspect_ratio);
  line("skew [deg]            ", q.skew_deg);
  line("warping [-]           ", q.warping);
  line("Jacobian ratio [-]    ", q.jacobian_ratio);
}

std::vector<io::VtuField> quality_fields(const ShellMesh& m) {
  io::VtuField ar{"aspect_ratio", 1, {}}, sk{"skew_deg", 1, {}}, wp{"warping", 1, {}}, jr{"jacobian_ratio", 1, {}};
  for (int e = 0; e < m.n_elements(); ++e) {
    const ElementQuality q = element_quality(m.element_nodes(e));
    ar.values.push_back(q.aspect_ratio);
    sk.values.push_back(q.skew_deg);
    wp.values.push_back(q.warping);
    jr.values.push_back(q.jacobian_ratio);
  }
  return {ar, sk, wp, jr};
}

/// A mesh read from a file must be of the [case] wing: every node on the planform (between the
/// edges, root to tip, in z = 0) and nodes out to the tip, within a tenth of a percent of the root
/// chord (as the fluid grid file's check, fluid_node/core/grid_check.hpp: far below the surface
/// spacing of any committed mesh, far above the rounding of a file written in float).
void check_on_planform(const ShellMesh& m, const geometry::CroppedDeltaPlanform& pf, const std::string& file) {
  const double tol = 1e-3 * pf.root_chord_m;
  double y_max = -1e300;
  for (int v = 0; v < m.n_nodes(); ++v) {
    const Eigen::Vector3d& x = m.nodes_m[static_cast<std::size_t>(v)];
    y_max = std::max(y_max, x.y());
    const bool inside = std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(x.z()) && x.y() >= -tol &&
                        x.y() <= pf.semispan_m + tol && x.x() >= pf.x_le(x.y()) - tol && x.x() <= pf.x_te(x.y()) + tol &&
                        std::abs(x.z()) <= tol;
    if (!inside) {
      std::ostringstream o;
      o << "mesh file " << file << ": node " << v << " at (" << x.x() << ", " << x.y() << ", " << x.z()
        << ") m is off the [case] planform (root chord " << pf.root_chord_m << " m, semispan " << pf.semispan_m
        << " m, root leading edge at the origin, the wing in z = 0; tolerance " << tol
        << " m): give a mesh of this wing, in metres";
      throw Failure(ExitCode::input, o.str());
    }
  }
  if (y_max < pf.semispan_m - tol) {
    std::ostringstream o;
    o << "mesh file " << file << ": the mesh reaches y = " << y_max << " m, short of the tip at " << pf.semispan_m
      << " m: give a mesh of the whole wing";
    throw Failure(ExitCode::input, o.str());
  }
}

}  // namespace

ShellMesh build_mesh(const config::CaseConfig& cfg, const std::string& run_dir) {
  const auto& s = cfg.structure;
  const auto& pf = cfg.case_.planform;
  if (s.mesh == "matched") {
    ShellMesh m = matched_wing_mesh(pf, cfg.case_.surface);
    log::info("structural mesh: matched to the wing-surface points, ", m.n_chord, " x ", m.n_span, " nodes, ",
              m.n_elements(), " quads");
    return m;
  }
  if (s.mesh == "gmsh") {
    io::GmshMeshReport r;
    log::info("structural mesh: Gmsh meshing the wing for ", s.mesh_target_elements,
              " elements (up to 12 tries to reach the count)");
    ShellMesh m = io::gmsh_wing_mesh(pf, s.mesh_target_elements, &r);
    log::info("structural mesh: Gmsh unstructured quads, ", r.elements, " elements (requested ", r.requested,
              ", size ", r.size_m, " m after ", r.attempts, " tries), ", m.n_nodes(), " nodes");
    io::write_msh(run_dir + "/structure_mesh.msh", m);
    log::info("Gmsh mesh saved as ", run_dir, "/structure_mesh.msh");
    return m;
  }
  std::filesystem::path p(s.mesh_file);
  if (p.is_relative()) p = std::filesystem::path(cfg.file).parent_path() / p;
  ShellMesh m = io::read_msh(p.string());
  check_on_planform(m, pf, p.string());
  m.clamped_nodes = nodes_on_root(m, 1e-9 * pf.root_chord_m);
  if (m.clamped_nodes.empty())
    throw Failure(ExitCode::input, "mesh file " + p.string() + " has no nodes on the root y = 0, so nothing is clamped");
  log::info("structural mesh: ", p.string(), ", ", m.n_elements(), " quads, ", m.n_nodes(), " nodes, ",
            m.clamped_nodes.size(), " clamped on the root");
  return m;
}

LinearShellModel build_model(const config::CaseConfig& cfg, const std::string& run_dir) {
  const auto& s = cfg.structure;
  ShellMesh mesh = build_mesh(cfg, run_dir);
  log_quality(mesh);
  io::write_vtu(run_dir + "/structure_mesh.vtu", mesh, {}, quality_fields(mesh));
  const ShellMaterial mat{s.youngs_modulus_pa, s.poisson_ratio, s.thickness_m, s.density_kg_m3};
  ShellElementOptions opt;
  opt.drilling_factor = s.drilling_stiffness_factor;
  opt.mass = s.mass_matrix == "lumped" ? MassKind::lumped : MassKind::consistent;
  LinearShellModel model = LinearShellModel::clamped(std::move(mesh), mat, opt);
  log::info("shell model: E = ", mat.youngs_modulus_pa, " Pa, nu = ", mat.poisson_ratio, ", t = ", mat.thickness_m,
            " m, rho = ", mat.density_kg_m3, " kg/m^3, drilling factor ", opt.drilling_factor, ", ", s.mass_matrix,
            " mass; ", model.dofs().n_free(), " free DOFs, total mass ", model.total_mass_kg(), " kg");
  return model;
}

Modes write_mode_shapes(const LinearShellModel& model, int n, const std::string& run_dir) {
  SparseMatrix K = model.make_matrix(), M = model.make_matrix();
  model.assemble_stiffness(K);
  model.assemble_mass(M);
  // Shift below zero: K - sigma M is positive definite; the wing's modes are all above it.
  Modes modes = lowest_modes(K, M, n, -1.0);
  const std::vector<double> f = modes.frequencies_hz();
  std::vector<io::VtuField> fields;
  for (int k = 0; k < n; ++k) {
    const auto f2 = io::displacement_fields("mode_" + std::to_string(k + 1) + "_", model.dofs().expand(modes.phi.col(k)));
    fields.insert(fields.end(), f2.begin(), f2.end());
    log::info("mode ", k + 1, ": ", f[static_cast<std::size_t>(k)], " Hz");
  }
  io::write_vtu(run_dir + "/structure_modes.vtu", model.mesh(), fields);
  log::info(n, " mode shapes of the undeformed structure (mass-normalised) written to ", run_dir,
            "/structure_modes.vtu");
  return modes;
}

std::string model_name(const cli::NodeArgs& args, const config::CaseConfig& cfg) {
  if (!args.has("model")) return cfg.structure.model;
  const std::string m = args.value("model");
  if (m != "linear" && m != "corotational" && m != "von-karman")
    throw cli::UsageError("--model " + m + ": give linear, corotational or von-karman");
  return m;
}

NewtonOptions newton_options(const config::StructureSection& s) {
  NewtonOptions o;
  o.force_tol = s.newton_force_tolerance;
  o.energy_tol = s.newton_energy_tolerance;
  o.max_iterations = s.newton_max_iterations;
  o.tangent = s.follower_load_stiffness ? TangentKind::consistent : TangentKind::symmetric;
  o.reuse_factorization = s.newton_reuse_factorization;
  o.refresh_ratio = s.newton_refresh_ratio;
  o.warm_start = s.subiteration_warm_start;
  return o;
}

TimeIntegration time_integration(const config::StructureSection& s) {
  if (s.time_integration == "generalized-alpha") {
    const TimeIntegration t = TimeIntegration::generalized_alpha(s.spectral_radius_infinity);
    log::info("time integration: generalized-alpha, rho_inf = ", s.spectral_radius_infinity, " (alpha_m = ", t.alpha_m,
              ", alpha_f = ", t.alpha_f, ", beta = ", t.beta, ", gamma = ", t.gamma, ")");
    return t;
  }
  log::info("time integration: average-acceleration Newmark");
  return TimeIntegration::average_acceleration();
}

RayleighDamping rayleigh(const config::StructureSection& s) {
  RayleighDamping d;
  if (s.damping_ratios.size() == 2 && s.damping_frequencies_hz.size() == 2) {
    const double two_pi = 2.0 * std::acos(-1.0);
    rayleigh_from_ratios(s.damping_ratios[0], two_pi * s.damping_frequencies_hz[0], s.damping_ratios[1],
                         two_pi * s.damping_frequencies_hz[1], d.alpha_per_s, d.beta_s);
    log::info("Rayleigh damping: ratios ", s.damping_ratios[0], ", ", s.damping_ratios[1], " at ",
              s.damping_frequencies_hz[0], ", ", s.damping_frequencies_hz[1], " Hz -> alpha = ", d.alpha_per_s,
              " 1/s, beta = ", d.beta_s, " s");
  } else {
    d.alpha_per_s = s.rayleigh_alpha_per_s;
    d.beta_s = s.rayleigh_beta_s;
    log::info("Rayleigh damping: alpha = ", d.alpha_per_s, " 1/s, beta = ", d.beta_s, " s",
              d.alpha_per_s == 0.0 && d.beta_s == 0.0 ? " (undamped)" : "");
  }
  return d;
}

}  // namespace aero::structure
