#pragma once
#include <string>
#include <vector>

#include "common/config/config_reader.hpp"
#include "common/config/key_table.hpp"
#include "common/units.hpp"

namespace aero::config {

/// [structure]: the structure node's settings (docs/structure.md). Defaults are the cropped delta
/// wing's cold-rolled steel plate of docs/references.md, given there in imperial units and
/// converted here with common/units.hpp. The values below are the defaults; every key is declared
/// once, with its range, unit, documentation and restart rule, in structure_keys()
/// (structure_section.cpp), the source of its table in docs/configuration.md.
struct StructureSection {
  // --- model, material, mesh
  std::string model = "corotational";
  double youngs_modulus_pa = 30.0e6 * units::pa_per_psi;  // 30e6 lbf/in^2
  double poisson_ratio = 0.25;
  double thickness_m = 0.035 * units::m_per_in;                                                              // 0.035 in
  double density_kg_m3 = 0.283 * units::kg_per_lbm / (units::m_per_in * units::m_per_in * units::m_per_in);  // 0.283 lbm/in^3
  double drilling_stiffness_factor = 1.0e-3;
  std::string mass_matrix = "consistent";
  std::string mesh = "matched";
  int mesh_target_elements = 262;
  std::string mesh_file;
  // --- nonlinear solution (Newton)
  bool follower_load_stiffness = false;
  double newton_force_tolerance = 1.0e-8;
  double newton_energy_tolerance = 1.0e-14;
  int newton_max_iterations = 25;
  bool newton_reuse_factorization = true;
  double newton_refresh_ratio = 0.5;
  bool subiteration_warm_start = true;
  double static_load_increment = 0.1;
  // --- dynamics (Newmark average acceleration)
  std::string time_integration = "newmark";
  double spectral_radius_infinity = 0.9;
  double rayleigh_alpha_per_s = 0.0;
  double rayleigh_beta_s = 0.0;
  std::vector<double> damping_ratios;          ///< empty: not given (then rayleigh_*)
  std::vector<double> damping_frequencies_hz;  ///< empty: not given
  std::string initial_condition = "rest";
  double initial_velocity_m_s = 0.0;
  // --- output
  int vtk_interval = 0;
};

/// The keys of [structure], each declared once (config/key_table.hpp).
const KeyTable<StructureSection>& structure_keys();

StructureSection read_structure_section(SectionReader& r);

}  // namespace aero::config
