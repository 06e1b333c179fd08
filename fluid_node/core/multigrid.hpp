#pragma once
// Multigrid in pseudo-time: full approximation storage (FAS) cycles with the solver's own
// implicit factored iteration as the smoother on every level (Jameson, "Solution of the Euler
// equations for two-dimensional transonic flow by a multigrid method", Appl. Math. Comput. 13,
// 1983; Caughey, "Diagonal implicit multigrid algorithm for the Euler equations", AIAA J. 26,
// 1988, for a diagonal ADI smoother of this kind). docs/fluid.md, "Multigrid".
//
// Levels l = 0 (the fine solver, not owned) .. L-1, the coarse grids of multigrid_levels.hpp,
// each an EulerSolver of its own (metrics, boundary nodes, line bundles), allocated once here.
// With R_l the J^-1-scaled residual of level l (EulerSolver::compute_residual), the coarse
// problem of FAS is
//   R_{l+1}(U_{l+1}) + P_{l+1} = 0,   P_{l+1} = I_r (R_l(U_l) + P_l) - R_{l+1}(I U_l),   P_0 = 0,
// so that at U_{l+1} = I U_l the coarse level sees the fine residual, and a converged fine
// solution (R_0 = 0) is a fixed point of the cycle: the coarse levels only change the rate. After
// the coarse level, the correction  U_l += I_p (U_{l+1} - I U_l)  and the boundary conditions of
// level l. A smoothing step on level l is the solver's factored iteration with P_l added to its
// residual: U_l += -[factors]^-1 h J (R_l + P_l), boundary conditions, positivity check.
//
// One block only (throws for a solver with set_block()); no allocation after construction.
#include <memory>
#include <vector>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/multigrid_levels.hpp"

namespace aero::fluid {

struct MultigridParameters {
  /// Levels including the fine one; 0 = as many as the grid allows (make_grid_hierarchy). 3 is the
  /// best measured on the coarse wing: the deeper levels of the delta grids slow the cycle down.
  int levels = 3;
  CoarseningRule rule = CoarseningRule::face_unit_interval;
  int pre_smoothing = 1;       ///< smoothing steps on a level before it passes to the coarser one
  int post_smoothing = 1;      ///< after the coarse correction (0: Jameson's saw-tooth cycle)
  int coarsest_smoothing = 2;  ///< smoothing steps on the coarsest level
  int cycle_index = 1;         ///< 1: V-cycle, 2: W-cycle (visits of the coarser level per visit)
  /// Pseudo-time Courant number CFL_tau of the coarse levels' subiterations (SchemeParameters::
  /// pseudo_cfl; 0: the fine solver's) [-].
  double coarse_pseudo_cfl = 0.0;
};

class FasMultigrid {
 public:
  /// Builds the coarse levels of `fine`'s grid (its scheme parameters and free stream); `fine`
  /// must outlive this object. Throws std::invalid_argument for a block of a decomposed grid or
  /// more levels than the grid allows (the message says why it stops).
  FasMultigrid(EulerSolver& fine, MultigridParameters par);

  [[nodiscard]] int levels() const { return static_cast<int>(coarse_.size()) + 1; }
  [[nodiscard]] const EulerSolver& level(int l) const { return l == 0 ? fine_ : *coarse_[static_cast<std::size_t>(l) - 1]; }
  [[nodiscard]] const MultigridParameters& parameters() const { return par_; }

  /// One steady FAS cycle with local time steps dtau = CFL / sum sigma on every level. Returns
  /// the RMS of the fine density residual J R_rho before the cycle's first smoothing step.
  double steady_cycle(double cfl);

  /// Dual time stepping (Eq. 3; Jameson, AIAA 91-1596): the coarse levels' U^n and U^{n-1}, the
  /// injected fine ones. Call at the start of every physical step, after the fine solver's
  /// begin_step() (or set_time_levels_from_state / restore_levels).
  void begin_step();
  /// After the fine grid moved (its coordinates and metrics updated, `fine_grid_velocity` 3 per
  /// node [root chords per unit time], empty for a fixed grid): the coarse coordinates and grid
  /// velocities by injection and their metrics (time metrics and GCL from the coarse operators).
  void move_grids(const std::vector<double>& fine_grid_velocity);
  /// One FAS cycle of the subiteration of Eq. 3 (physical step dt, subiteration step dtau,
  /// non-dimensional; the fine solver's step_phi() and pseudo-time bound on every level). Returns
  /// the RMS of the fine J R_rho before the cycle's first smoothing step.
  double subiteration_cycle(double dt, double dtau);

  /// Work of one cycle in fine-grid smoothing steps: sum over the smoothing steps of the level's
  /// node count over the fine grid's (residual evaluations and transfers not counted) [-].
  [[nodiscard]] double work_units_per_cycle() const;

  /// Bytes held by the coarse levels and the transfer buffers [bytes].
  [[nodiscard]] std::size_t bytes_allocated() const;

 private:
  EulerSolver& solver(int l) { return l == 0 ? fine_ : *coarse_[static_cast<std::size_t>(l) - 1]; }
  /// What a smoothing step solves: steady (cfl > 0, dt = 0) or Eq. 3 (cfl = 0, dt, dtau, phi).
  struct Pseudo {
    double cfl = 0.0, dt = 0.0, dtau = 0.0, phi = 0.0;
  };
  void cycle(int l, const Pseudo& ps, bool first, double& fine_residual);
  /// One smoothing step of level l; returns the RMS of J (R + P)_rho before the update.
  double smooth(int l, const Pseudo& ps);
  /// r += P_l on a coarse level l > 0 (the FAS forcing); nothing on the finest.
  void add_forcing(int l, std::vector<double>& r) const;

  EulerSolver& fine_;
  MultigridParameters par_;
  std::vector<std::unique_ptr<EulerSolver>> coarse_;  ///< levels 1..L-1
  std::vector<GridTransfer> transfer_;                ///< [l - 1]: between levels l - 1 and l
  std::vector<std::vector<double>> forcing_;          ///< P_l (5 per node; level 0 empty)
  std::vector<std::vector<double>> injected_;         ///< I U_{l-1} at the restriction, then the correction
  std::vector<std::vector<double>> un_, unm1_, gv_;   ///< a level's U^n, U^{n-1} and grid velocity (level 0 empty)
};

}  // namespace aero::fluid
