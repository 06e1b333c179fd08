#pragma once
// structure_node --free-vibration: the Newmark integrator (core/newmark.hpp) from the command
// line, with no loads. The structure starts from [structure] initial_condition (it must move:
// first_bending_mode with initial_velocity_m_s != 0), with [structure] Rayleigh damping, and runs
// --steps N (default [coupler] steps) steps of --dt S seconds (default [coupler] dt_s), with the
// model of --model / [structure] model. Writes RUN_DIR/free_vibration.csv (atomically, at the end):
//   step, time_s, tip_ux_m, tip_uy_m, tip_uz_m, kinetic_j, strain_j, total_j, newton_iterations
// (tip: the trailing-edge tip node; energies 1/2 v^T M v and the model's strain energy [J]) and
// logs the period of the tip's u_z (mean spacing of its upward zero crossings) against the modal
// period. With --json FILE: {"steps", "dt_s", "mode_frequency_hz", "period_s", "modal_period_s",
// "max_energy_drift"} (period_s 0 when fewer than two crossings).
#include "common/cli/node_main.hpp"

namespace aero::structure {
int run_free_vibration(const cli::NodeArgs& args, const config::CaseConfig& cfg);
}  // namespace aero::structure
