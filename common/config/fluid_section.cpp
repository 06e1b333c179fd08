#include "common/config/fluid_section.hpp"

namespace aero::config {

const KeyTable<FluidSection>& fluid_keys() {
  using S = FluidSection;
  constexpr Restart may_change = Restart::may_change;
  constexpr SteadyFlow steady = SteadyFlow::defines;
  static const KeyTable<S> t = [] {
    KeyTable<S> k("fluid");
    const Range extent{0.0, 100.0, true, false};  // (0, 100]
    // --- grid
    k.integers("grid_points", &S::grid_points, Range::closed(5, 4000), "-",
               "grid nodes i (streamwise x), j (spanwise y), k (normal z) of the generated H-H grid", steady);
    k.string("grid_file", &S::grid_file,
             "PLOT3D whole-format single-block grid in root chords (H-H topology) instead of the generated one; "
             "`\"\"`: generate it",
             steady);
    k.real("upstream_c", &S::upstream_c, extent, "root chords", "inflow boundary ahead of the apex", steady);
    k.real("downstream_c", &S::downstream_c, extent, "root chords", "outflow boundary behind the root trailing edge",
           steady);
    k.real("normal_extent_c", &S::normal_extent_c, extent, "root chords",
           "distance of the upper and lower boundaries from the wing", steady);
    k.real("beyond_tip_semispans", &S::beyond_tip_semispans, extent, "semispans", "span extent beyond the tip", steady);
    k.real("slot_thickness_c", &S::slot_thickness_c, Range{0.0, 0.01, true, false}, "root chords",
           "thickness dz of the wing slot (paper: 0.00005)", steady);
    k.real("wall_spacing_c", &S::wall_spacing_c, Range{0.0, 0.1, true, false}, "root chords",
           "first normal grid spacing at the wing plane", steady);
    // --- spatial scheme
    k.real("dissipation_k2", &S::dissipation_k2, Range::closed(0.0, 4.0), "-", "JST second-difference coefficient",
           steady);
    k.real("dissipation_k4", &S::dissipation_k4, Range::closed(0.0, 0.25), "-", "JST fourth-difference coefficient",
           steady);
    k.real("implicit_dissipation", &S::implicit_dissipation, Range::closed(0.0, 10.0), "-",
           "ratio of the implicit to the explicit dissipation", steady);
    // --- time scheme and subiterations (the steady flow depends on none of them)
    k.real("phi", &S::phi, Range::closed(0.0, 1.0), "-", "time scheme of paper Eq. 3: 0.5 second order, 0 first order");
    k.integer("subiterations", &S::subiterations, Range::closed(1, 100), "-",
              "forced motion: Newton-like subiterations per time step, at most (fewer with `subiteration_tolerance`)");
    k.real("dt_subiteration_ratio", &S::dt_subiteration_ratio, Range{0.0, 100.0, true, false}, "-",
           "pseudo-time step of the subiterations over the physical time step, dtau / dt (the paper chooses dtau "
           "independently)");
    k.real("subiteration_cfl", &S::subiteration_cfl, Range::closed(0.0, 1e6), "-",
           "pseudo-time Courant number CFL_tau of the dual-time bound of the subiteration step (`pseudo_time_step`, "
           "docs/fluid.md \"Subiterations at the coupled time step\"); 0: the paper's uniform phi_i dtau");
    k.boolean("extrapolate_first_iterate", &S::extrapolate_first_iterate,
              "first iterate of a step 2 U^n - U^{n-1} (linear extrapolation in time) instead of U^n");
    k.real("update_limit", &S::update_limit, Range{0.0, 1.0, false, true}, "-",
           "safety net: a subiteration may lower rho or p at a node by at most this fraction (the update is halved "
           "until it does, and the step is counted and warned about); 0: off");
    k.real("subiteration_tolerance", &S::subiteration_tolerance, Range{0.0, 1.0, false, true}, "-",
           "stop a step's (forced motion) or an exchange's (coupled) subiterations once the surface-load change of the "
           "last one, \\|p - p_prev\\| / \\|p\\| of the pressure jump over the wing, is at or below this; the coupler "
           "then also requires it to commit a step; 0: fixed counts");
    k.choice("subiteration_method", &S::subiteration_method, {"factored", "gmres"},
             "how a subiteration solves Eq. 3: `factored`, the paper's Newton-like subiteration (the factored operator "
             "on -h J R); `gmres`, one inexact Newton step by right-preconditioned GMRES with that operator as the "
             "preconditioner (docs/fluid.md \"Newton-Krylov subiterations\"; a subiteration costs about "
             "krylov_dimension + 1 residual evaluations)");
    k.integer("krylov_dimension", &S::krylov_dimension, Range::closed(1, 50), "-",
              "gmres: Krylov vectors m per subiteration (m + 1 residual evaluations and m factored-operator "
              "applications; memory 2m + 4 extra state arrays)");
    // --- steady runs
    k.real("steady_cfl", &S::steady_cfl, Range{0.0, 1000.0, true, false}, "-",
           "local-time-step Courant number of steady runs (14: 24-28 % fewer iterations than 10 on the coarse wing; "
           "20 is slower)",
           steady);
    k.integer("steady_max_iterations", &S::steady_max_iterations, Range::closed(1, 1000000), "-",
              "iteration limit of steady runs", steady);
    k.real("steady_residual_drop_orders", &S::steady_residual_drop_orders, Range{0.0, 16.0, true, false}, "orders",
           "steady runs stop after this drop of the density residual", steady);
    k.real("steady_residual_floor", &S::steady_residual_floor, Range::closed(0.0, 1e-3), "-",
           "... or once the density residual is this small (a flow steady to round-off, e.g. the free stream of the "
           "flat plate at alpha = 0, cannot drop so many orders)",
           steady);
    k.integer("threads", &S::threads, Range::closed(0, 1024), "-",
              "OpenMP threads; 0: the OpenMP default. A restart keeps the count: the `factored` subiterations give "
              "the same bits on any count, `gmres` does not (its sums are formed per thread; ctest -R ThreadCount)");
    k.string("decomposition", &S::decomposition,
             "blocks of the fluid grid over the MPI ranks of `mpirun -np N fluid_node` (docs/fluid.md \"Parallel "
             "(MPI)\"): `\"auto\"` (balanced, cuts off the wing slot's planes and preferably outside the planform) or "
             "`\"PxQxR\"`, the blocks along i, j, k (P Q R = N); a count, not a length [-]; one rank: ignored",
             may_change);
    k.boolean("write_vtk", &S::write_vtk, "write `flow.vts` and the surface files to the run folder", may_change);
    // --- coupled bus mode
    k.integer("subiterations_per_exchange", &S::subiterations_per_exchange, Range::closed(1, 100), "-",
              "coupled mode: fluid Newton-like subiterations per global subiteration, at most (fewer once the surface "
              "load changes by at most `subiteration_tolerance`; the paper's is one), each with the pseudo-time step "
              "dtau = `dt_subiteration_ratio` x [coupler] `dt_s`");
    k.string("steady_start_file", &S::steady_start_file,
             "coupled mode: the steady flow `RUN_DIR/steady_flow.bin` of an earlier run, used instead of computing "
             "it; it must carry this case's steady-flow hash (the keys marked in the `steady flow` column of [case] "
             "and [fluid]: checked, a clear error otherwise). The non-dimensional steady flow does not depend on the "
             "dynamic pressure: one file serves every dynamic pressure of a sweep. `\"\"`: compute it (and write "
             "`steady_flow.bin`)",
             may_change);
    k.integer("vtk_interval", &S::vtk_interval, Range::closed(0, 1000000), "steps",
              "coupled mode: write the flow `RUN_DIR/flow_step_<n, 6 digits>.vts` (SI) every this many committed "
              "steps, collected with their times in `RUN_DIR/flow.pvd`; 0: never",
              may_change);
    // --- grid deformation
    k.choice("grid_deformation", &S::grid_deformation, {"translate", "turn", "diffuse"},
             "grid motion (docs/fluid.md \"Deforming grid\"): `translate` (Melville: Hermite extension, grid lines "
             "translated), `turn` (grid lines turn with the wing normal), `diffuse` (a turn that never returns, plus "
             "lateral diffusion with distance: stays valid to the largest amplitudes)");
    k.real("deformation_edge_length_c", &S::deformation_edge_length_c, Range::closed(0.0, 10.0), "root chords",
           "turn, diffuse: slope continuation length beyond the wing edges");
    k.real("deformation_turn_length_c", &S::deformation_turn_length_c, Range::closed(0.0, 10.0), "root chords",
           "turn, diffuse: distance from the wing plane over which grid lines turn with the wing normal");
    // --- forced motion
    k.choice("forced_motion", &S::forced_motion, {"plunge", "pitch", "mode"},
             "prescribed motion of `fluid_node --forced-motion` (after a steady start)");
    k.choice("forced_history", &S::forced_history, {"sine", "smooth_start"},
             "`sine`: A sin(w t); `smooth_start`: A (1 - cos w t)^2 / 4 (zero velocity and acceleration at t = 0)");
    k.real("forced_amplitude", &S::forced_amplitude, Range::closed(-1e3, 1e3), "",
           "amplitude A: plunge [m], pitch [deg], mode [modal amplitude, -]");
    k.real("forced_frequency_hz", &S::forced_frequency_hz, Range{0.0, 1e5, true, false}, "Hz", "motion frequency");
    k.real("forced_pitch_axis_c", &S::forced_pitch_axis_c, Range::closed(-10.0, 10.0), "root chords",
           "x position of the pitch axis");
    k.string("forced_mode_file", &S::forced_mode_file,
             "mode: CSV `i_chord,j_span,dx_m,dy_m,dz_m` (a header line, then every wing-surface point) [m per unit "
             "modal amplitude]");
    k.real("forced_periods", &S::forced_periods, Range{0.0, 1000.0, true, false}, "-",
           "simulated periods (a `--forced-motion --restart` may raise it: the run's length)", may_change);
    k.integer("forced_steps_per_period", &S::forced_steps_per_period, Range::closed(4, 100000), "-",
              "physical time steps per period");
    return k;
  }();
  return t;
}

FluidSection read_fluid_section(SectionReader& r) {
  FluidSection f;
  fluid_keys().read(r, f);
  return f;
}

}  // namespace aero::config
