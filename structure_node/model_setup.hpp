#pragma once
// The structure node's model from the case file, shared by every mode (standalone, free
// vibration, bus) and by the tests that compare against the node in process:
//   build_model      [structure] mesh + material + element options -> the linear shell model
//                    (logs the element quality, writes RUN_DIR/structure_mesh.vtu)
//   model_name       --model, else [structure] model
//   newton_options   [structure] newton_* and follower_load_stiffness
//   rayleigh         [structure] rayleigh_* or damping_ratios at damping_frequencies_hz
//   write_mode_shapes  the lowest vibration modes to RUN_DIR/structure_modes.vtu (ParaView)
#include <string>

#include "common/cli/node_main.hpp"
#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/modal_analysis.hpp"
#include "structure_node/core/newmark.hpp"
#include "structure_node/core/newton_statics.hpp"

namespace aero::structure {

/// The structural mesh of [structure] mesh (Gmsh meshes also saved as RUN_DIR/structure_mesh.msh).
ShellMesh build_mesh(const config::CaseConfig& cfg, const std::string& run_dir);

/// The clamped linear shell model of the case; logs the mesh quality and writes
/// RUN_DIR/structure_mesh.vtu (element quality as cell data).
LinearShellModel build_model(const config::CaseConfig& cfg, const std::string& run_dir);

/// linear | corotational | von-karman: --model when given (UsageError if not one of them), else
/// [structure] model.
std::string model_name(const cli::NodeArgs& args, const config::CaseConfig& cfg);

NewtonOptions newton_options(const config::StructureSection& s);

/// The n lowest vibration modes of the undeformed linear model (the same for every structural
/// model; mass-normalised, phi^T M phi = I), each logged with its frequency and written to
/// RUN_DIR/structure_modes.vtu as point fields mode_<k>_displacement [m] and mode_<k>_rotation
/// [rad] (ParaView: Warp By Vector with one of them). Returns the modes.
Modes write_mode_shapes(const LinearShellModel& model, int n, const std::string& run_dir);

/// [structure] time_integration (and spectral_radius_infinity). Logs what it chose.
TimeIntegration time_integration(const config::StructureSection& s);

/// Rayleigh damping C = alpha M + beta K0.
struct RayleighDamping {
  double alpha_per_s = 0.0;  ///< [1/s]
  double beta_s = 0.0;       ///< [s]
};
/// From damping_ratios at damping_frequencies_hz when given (Chopra Eq. 11.4.9 with
/// omega = 2 pi f), else rayleigh_alpha_per_s / rayleigh_beta_s. Logs what it chose.
RayleighDamping rayleigh(const config::StructureSection& s);

}  // namespace aero::structure
