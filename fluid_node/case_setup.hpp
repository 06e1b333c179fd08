#pragma once
// The fluid node's case setup, shared by the standalone modes (standalone.cpp) and the coupled
// bus mode (coupled_bus.cpp): the grid, scheme and free stream from the case file, the scales
// between the solver's non-dimensional variables and SI, the steady start, the surface pressure
// jump in Pa, the flow .vts file, and the hashes that say whether a saved flow fits the case.
//
// Non-dimensionalisation (docs/fluid.md): lengths by the root chord c_r, velocities by U_inf,
// density by rho_inf, so time by t_scale = c_r / U_inf and pressure by rho_inf U_inf^2:
//   t [s] = t_nd c_r / U_inf,   p [Pa] = p_nd rho_inf U_inf^2,   q_inf = rho_inf U_inf^2 / 2.
#include <string>
#include <vector>

#include "common/config/case_config.hpp"
#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_motion.hpp"

namespace aero::fluid {

/// The fluid grid of the case: the H-H delta wing grid from [case] and [fluid], or the PLOT3D file
/// [fluid] grid_file with the same topology (patches and wing slot from the surface distribution).
StructuredGrid make_case_grid(const config::CaseConfig& cfg);
/// Scheme coefficients from [case] and [fluid].
SchemeParameters make_scheme_parameters(const config::CaseConfig& cfg);
/// The free stream of [case] (Mach, alpha in radians).
FreeStream case_free_stream(const config::CaseConfig& cfg);

/// Scales from the solver's non-dimensional variables to SI.
struct FlowScales {
  double length_m = 1.0;       ///< c_r [m]
  double velocity_m_s = 1.0;   ///< U_inf [m/s]
  double density_kg_m3 = 1.0;  ///< rho_inf [kg/m^3]
  double time_s = 1.0;         ///< c_r / U_inf [s]
  double pressure_pa = 1.0;    ///< rho_inf U_inf^2 [Pa]
  [[nodiscard]] double dynamic_pressure_pa() const { return 0.5 * pressure_pa; }
};
FlowScales flow_scales(const config::CaseConfig& cfg);

/// Force reference of the wing: its slot planform area, moment about x = c_r / 4.
ForceReference wing_force_reference(const StructuredGrid& g);

struct SteadyStartResult {
  int iterations = 0;
  double residual = 0.0;     ///< last density residual
  double drop_orders = 0.0;  ///< log10(first / last residual)
  bool at_floor = false;     ///< stopped at [fluid] steady_residual_floor (steady to round-off)
};
/// Converges `solver` from its current state with local time stepping ([fluid] steady_cfl) until
/// the residual fell [fluid] steady_residual_drop_orders, or reached steady_residual_floor, or after
/// steady_max_iterations; a
/// progress line every 100 iterations when `progress` is set. Throws std::runtime_error on a
/// non-finite residual (naming the iteration).
/// The within-step convergence measure of the fluid: |p - p_prev|_2 / max(|p|_2, 1e-6 q_inf sqrt(N))
/// of the wing-surface pressure jump (p_lower - p_upper [Pa], N points) after a subiteration
/// against the one before it. The floor makes loads below a millionth of q_inf count as settled.
double surface_load_change(const std::vector<double>& p, const std::vector<double>& p_prev, double q_inf_pa);

/// The grid deformation of the case's [fluid] grid_deformation keys.
DeformationOptions deformation_options(const config::CaseConfig& cfg);

/// Logs the largest directional Courant numbers dt J sigma_d of the solver's state at the
/// physical step dt (non-dimensional) and where they are; the subiteration settings depend on them
/// (docs/fluid.md, "Subiterations at the coupled time step").
void log_courant_numbers(const EulerSolver& solver, double dt);

SteadyStartResult converge_steady(EulerSolver& solver, const config::FluidSection& f, bool progress);

/// Pressure jump p_lower - p_upper [Pa] at each wing-surface point (wing_surface_points order),
/// (Cp_lower - Cp_upper) q_inf.
void surface_pressure_jump_pa(const EulerSolver& solver, const FlowScales& s, std::vector<double>& out);

/// The flow in SI on the grid [m], as VTK .vts (atomic): density_kg_m3, velocity_m_s,
/// pressure_pa, cp, mach, vorticity_magnitude_per_s (|curl u|, flow_diagnostics.hpp) and
/// grid_velocity_m_s (`grid_velocity`, 3 per node in c_r / (c_r / U_inf), e.g.
/// DeformingFlow::grid_velocity(); zero when null: a fixed grid).
void write_flow_vts(const std::string& path, const EulerSolver& solver, const config::CaseConfig& cfg,
                    const std::vector<double>* grid_velocity = nullptr);

/// Several ranks (docs/fluid.md "Parallel (MPI)", VTK output): the flow output of block `block`
/// of `dec`, whose extended box is the grid of `solver`: the nodes of dec.output_piece(block)
/// (owned, and the face shared with the next block) as a .vts piece in the whole grid's extent,
/// with the values write_flow_vts gives those nodes of the whole grid. Atomic.
void write_flow_vts_piece(const std::string& path, const EulerSolver& solver, const config::CaseConfig& cfg,
                          const std::vector<double>* grid_velocity, const BlockDecomposition& dec, int block);
/// The file of block `block`'s piece of the output "<stem>.pvts": "<stem>_<block>.vts".
[[nodiscard]] std::string flow_piece_file(const std::string& stem, int block);
/// The .pvts (atomic) joining the pieces flow_piece_file(stem, b) of every block of `dec`, in its
/// folder.
void write_flow_pvts(const std::string& path, const BlockDecomposition& dec, const std::string& stem);

/// RUN_DIR/flow.pvd: the collection of RUN_DIR/flow_step_<n><extension> (".vts", or ".pvts" on
/// several ranks) up to `step` with the time n [coupler] dt_s of each (ParaView opens the series
/// as one animation).
void write_flow_collection(const std::string& run_dir, long step, const config::CaseConfig& cfg,
                           const std::string& extension = ".vts");

/// 16 hex digits identifying the settings that define the non-dimensional steady flow
/// (CaseConfig::steady_flow_hash: the [case] and [fluid] keys declared SteadyFlow::defines, the
/// "steady flow" column of docs/configuration.md; not the dimensional free stream, the unsteady
/// scheme, the subiterations, the grid deformation, outputs, threads, forced motion or the
/// steady-start file itself). Two cases with the same hash have the same non-dimensional steady
/// flow, whatever their dynamic pressure or structure.
std::string steady_flow_hash(const config::CaseConfig& cfg);

}  // namespace aero::fluid
