#pragma once
#include <array>
#include <string>

#include "common/config/config_reader.hpp"
#include "common/config/key_table.hpp"

namespace aero::config {

/// [fluid]: the fluid node's settings (docs/fluid.md). Lengths are in root chords (suffix _c),
/// the solver being non-dimensional inside; times in units of c_r / U_inf. The values below are
/// the defaults; every key is declared once, with its range, unit, documentation and its restart
/// and steady-flow rules, in fluid_keys() (fluid_section.cpp), the source of its table in
/// docs/configuration.md.
struct FluidSection {
  // --- grid (generated H-H grid, or a PLOT3D file)
  std::array<int, 3> grid_points{141, 109, 161};
  std::string grid_file;
  double upstream_c = 2.0;
  double downstream_c = 2.0;
  double normal_extent_c = 2.0;
  double beyond_tip_semispans = 2.8;
  double slot_thickness_c = 5e-5;
  double wall_spacing_c = 5e-5;
  // --- spatial scheme (JST dissipation) and the implicit operator
  double dissipation_k2 = 0.5;
  double dissipation_k4 = 1.0 / 32.0;
  double implicit_dissipation = 2.0;
  // --- time scheme and subiterations (paper Eq. 3)
  double phi = 0.5;
  int subiterations = 20;
  double dt_subiteration_ratio = 1.0;
  double subiteration_cfl = 20.0;
  bool extrapolate_first_iterate = false;
  double update_limit = 0.0;
  double subiteration_tolerance = 3.0e-3;
  std::string subiteration_method = "factored";
  int krylov_dimension = 5;
  // --- steady runs (local time stepping)
  double steady_cfl = 14.0;
  int steady_max_iterations = 3000;
  double steady_residual_drop_orders = 10.0;
  double steady_residual_floor = 1.0e-12;
  int threads = 0;
  std::string decomposition = "auto";
  bool write_vtk = true;
  // --- coupled bus mode ([coupler] mode = "coupled", fluid_node/coupled_bus.cpp)
  int subiterations_per_exchange = 4;
  std::string steady_start_file;
  int vtk_interval = 0;
  // --- grid deformation (fluid_node/core/grid_motion.hpp)
  std::string grid_deformation = "translate";
  double deformation_edge_length_c = 0.05;
  double deformation_turn_length_c = 0.3;
  // --- forced motion (fluid_node --forced-motion): prescribed wing-surface motion after a steady start
  std::string forced_motion = "plunge";
  std::string forced_history = "sine";
  double forced_amplitude = 0.0;
  double forced_frequency_hz = 10.0;
  double forced_pitch_axis_c = 0.25;
  std::string forced_mode_file;
  double forced_periods = 3.0;
  int forced_steps_per_period = 64;
};

/// The keys of [fluid], each declared once (config/key_table.hpp).
const KeyTable<FluidSection>& fluid_keys();

FluidSection read_fluid_section(SectionReader& r);

}  // namespace aero::config
