#include "common/config/structure_section.hpp"

namespace aero::config {

namespace {

// Rayleigh damping from two damping ratios at two frequencies: both arrays or neither.
void read_damping_ratios(SectionReader& r, StructureSection& s) {
  if (!r.has("damping_ratios") && !r.has("damping_frequencies_hz")) return;
  if (!r.has("damping_ratios") || !r.has("damping_frequencies_hz"))
    throw ConfigError(r.where("damping_ratios") +
                      ": give both damping_ratios = [zeta1, zeta2] and damping_frequencies_hz = [f1, f2], or neither");
  s.damping_ratios = r.get_double_array("damping_ratios", {}, Range::closed(0.0, 1.0), 2);
  s.damping_frequencies_hz = r.get_double_array("damping_frequencies_hz", {}, Range::positive(), 2);
  if (s.damping_frequencies_hz[0] == s.damping_frequencies_hz[1])
    throw ConfigError(r.where("damping_frequencies_hz") + ": give two different frequencies [Hz]");
}

}  // namespace

const KeyTable<StructureSection>& structure_keys() {
  using S = StructureSection;
  static const KeyTable<S> t = [] {
    KeyTable<S> k("structure");
    // --- model, material, mesh
    k.choice("model", &S::model, {"corotational", "von-karman", "linear"},
             "structural model (docs/structure.md \"Models\"; `--model` overrides)");
    k.real("youngs_modulus_pa", &S::youngs_modulus_pa, Range::positive(), "Pa", "Young's modulus E (30e6 lbf/in^2)");
    k.real("poisson_ratio", &S::poisson_ratio, Range::open(-1.0, 0.5), "-", "Poisson's ratio nu");
    k.real("thickness_m", &S::thickness_m, Range::positive(), "m", "plate thickness t (0.035 in)");
    k.real("density_kg_m3", &S::density_kg_m3, Range::positive(), "kg/m^3", "density rho (0.283 lbm/in^3)");
    k.real("drilling_stiffness_factor", &S::drilling_stiffness_factor, Range{0.0, 1.0, true, false}, "-",
           "drilling penalty factor alpha in gamma = alpha G t of the Hughes-Brezzi term (small)");
    k.choice("mass_matrix", &S::mass_matrix, {"consistent", "lumped"},
             "`consistent` (with rotary inertia) or `lumped` (diagonal) mass matrix");
    k.choice("mesh", &S::mesh, {"matched", "gmsh", "file"},
             "structural mesh: `matched` (nodes = the [case] wing-surface points, index j n_chord + i, root j = 0 "
             "clamped), `gmsh` (unstructured quads of about `mesh_target_elements` elements), `file` (`mesh_file`)");
    // At most 100000 quads, 28 times the paper's 3600 (up to 12 Gmsh tries are made for a count;
    // 10^6 ran for minutes).
    k.integer("mesh_target_elements", &S::mesh_target_elements, Range::closed(4, 1e5), "-",
              "`mesh = \"gmsh\"`: requested element count (the paper used 262 and 1260)");
    k.string("mesh_file", &S::mesh_file,
             "`mesh = \"file\"`: Gmsh MSH 4.1 ASCII file of quads in z = 0, root on y = 0; a relative path is taken "
             "relative to the case file's folder");
    // --- nonlinear solution
    k.boolean("follower_load_stiffness", &S::follower_load_stiffness,
              "follower pressure: include the (unsymmetric) load stiffness in the Newton tangent; the solves then use "
              "UMFPACK instead of CHOLMOD");
    k.real("newton_force_tolerance", &S::newton_force_tolerance, Range::positive(), "-",
           "Newton: relative force-residual tolerance \\|r\\| / \\|f_ext\\|");
    k.real("newton_energy_tolerance", &S::newton_energy_tolerance, Range::positive(), "-",
           "Newton: relative energy-norm tolerance \\|dq.r\\| / \\|dq_0.r_0\\|");
    k.integer("newton_max_iterations", &S::newton_max_iterations, Range::closed(1, 1000), "-",
              "Newton: iterations before the load step is cut (statics) or the time step fails (dynamics)");
    k.boolean("newton_reuse_factorization", &S::newton_reuse_factorization,
              "modified Newton: keep the factored tangent across iterations, subiterations and steps, refresh it when "
              "the residual falls too slowly (docs/structure.md \"Modified Newton\"); false: full Newton, a "
              "factorization every iteration");
    k.real("newton_refresh_ratio", &S::newton_refresh_ratio, Range::open(0.0, 1.0), "-",
           "modified Newton: from the second increment of a solve on, an increment of the kept tangent that would "
           "leave \\|r\\| above this fraction of the \\|r\\| before it (force test not yet met) is taken back and "
           "the tangent refreshed at the iterate before it; a fresh tangent's such increment refreshes it at the new "
           "iterate");
    k.boolean("subiteration_warm_start", &S::subiteration_warm_start,
              "coupled mode: start Newton in each global subiteration after the first of a step from the previous "
              "subiteration's answer; false: from the committed state (with full Newton, identical loads then give "
              "bitwise identical answers)");
    k.real("static_load_increment", &S::static_load_increment, Range{0.0, 1.0, true, false}, "-",
           "statics: largest load-factor increment of a load step, as a fraction of the largest load (halved on "
           "failure)");
    // --- dynamics
    k.choice("time_integration", &S::time_integration, {"newmark", "generalized-alpha"},
             "`newmark`: average-acceleration Newmark (the paper's; no numerical dissipation), `generalized-alpha`: "
             "Chung & Hulbert's second-order scheme that damps what dt omega resolves poorly "
             "(`spectral_radius_infinity`); docs/structure.md \"Time integration\"",
             // Before the key, the structure integrated with average-acceleration Newmark: the default.
             Restart::fixed_default_as_before);
    k.real("spectral_radius_infinity", &S::spectral_radius_infinity, Range::closed(0.0, 1.0), "-",
           "`generalized-alpha`: spectral radius rho_inf of the amplification at dt omega -> infinity (1: none "
           "damped, 0: the most); only with time_integration = \"generalized-alpha\" (with `newmark` another value "
           "than the default is refused)",
           // Before the key there was no generalized-alpha; Newmark takes only the default.
           Restart::fixed_default_as_before);
    k.real("rayleigh_alpha_per_s", &S::rayleigh_alpha_per_s, Range::closed(0.0, 1e9), "1/s",
           "Rayleigh damping C = alpha M + beta K_0: alpha (used when `damping_ratios` is not given)");
    k.real("rayleigh_beta_s", &S::rayleigh_beta_s, Range::closed(0.0, 1e9), "s",
           "Rayleigh damping: beta (used when `damping_ratios` is not given)");
    k.custom({"damping_ratios", "number[2]", "not given", "[0, 1] each", "-",
              "two damping ratios zeta_1, zeta_2 at the two `damping_frequencies_hz`: alpha and beta from "
              "zeta_i = alpha / (2 omega_i) + beta omega_i / 2 (instead of `rayleigh_*`); give both keys or neither"},
             read_damping_ratios);
    k.custom({"damping_frequencies_hz", "number[2]", "not given", "> 0 each, different", "Hz",
              "the two frequencies of `damping_ratios`"},
             [](SectionReader&, S&) {});  // read with damping_ratios
    k.choice("initial_condition", &S::initial_condition, {"rest", "first_bending_mode"},
             "`rest`, or `first_bending_mode`: a velocity in the shape of the lowest mode of the linear model, scaled "
             "so that the largest nodal transverse velocity is `initial_velocity_m_s`");
    k.real("initial_velocity_m_s", &S::initial_velocity_m_s, Range::closed(-1e6, 1e6), "m/s",
           "`first_bending_mode`: the largest nodal transverse velocity of the initial field, +z at that node when "
           "positive, -z when negative (the mirrored release: the wing and the stream are symmetric about the "
           "wing plane, so it gives the mirrored motion, or the mirror image of a cycle that breaks the symmetry)");
    // --- output
    k.integer("vtk_interval", &S::vtk_interval, Range::closed(0, 1000000), "steps",
              "coupled mode: write the deformed wing `RUN_DIR/structure_step_<n, 6 digits>.vtu` every this many "
              "committed steps, collected in `RUN_DIR/wing.pvd`; 0: never",
              Restart::may_change);
    return k;
  }();
  return t;
}

StructureSection read_structure_section(SectionReader& r) {
  StructureSection s;
  structure_keys().read(r, s);
  // Rules between keys.
  // (A resolved case file, e.g. a restart's, holds every key with its value: the default is let pass.)
  if (s.time_integration == "newmark" && s.spectral_radius_infinity != StructureSection{}.spectral_radius_infinity)
    throw ConfigError(r.where("spectral_radius_infinity") +
                      ": spectral_radius_infinity belongs to time_integration = \"generalized-alpha\"; set that too, "
                      "or remove the key (average-acceleration Newmark has no numerical dissipation)");
  if (s.mesh == "file" && s.mesh_file.empty())
    throw ConfigError(r.where("mesh_file") + ": mesh = \"file\" needs mesh_file = \"PATH.msh\" (a Gmsh MSH 4.1 ASCII file)");
  return s;
}

}  // namespace aero::config
