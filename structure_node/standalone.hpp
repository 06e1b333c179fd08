#pragma once
// Standalone modes of structure_node (no DDS):
//   --modal N [--json FILE]                     the N lowest vibration modes: frequencies to the
//        JSON {"frequencies_hz": [...], "nodes": N, "elements": E}, mode shapes to
//        RUN_DIR/structure_modes.vtu
//   --static-pressure P1,P2,... [--json FILE]   uniform pressure jumps [Pa] pushing the wing in +z:
//        {"load_steps": [{"pressure_pa": P, "tip_te_displacement_m": [ux, uy, uz]}, ...]},
//        displacement fields to RUN_DIR/structure_static.vtu
//        (nonlinear models: one load path through the pressures, of one sign and increasing
//        magnitude, the pressure following the deformed surface)
//   --free-vibration [--steps N] [--dt S] [--json FILE]   Newmark free vibration from
//        [structure] initial_condition: RUN_DIR/free_vibration.csv (free_vibration.hpp)
//   --model linear|corotational|von-karman      overrides [structure] model (the modes are those of
//        the undeformed structure, the same for every model)
// Both also write RUN_DIR/structure_mesh.vtu with the element quality as cell data (and, for
// mesh = "gmsh", the mesh as RUN_DIR/structure_mesh.msh).
#include <vector>

#include "common/cli/node_main.hpp"

namespace aero::structure {
/// The node-specific flags of the standalone modes (no DDS).
const std::vector<cli::FlagSpec>& standalone_flags();
/// True when the command line asks for a standalone mode rather than the bus.
bool wants_standalone(const cli::NodeArgs& args);
/// Runs the standalone mode asked for. Returns the exit code.
int run_standalone(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::structure
