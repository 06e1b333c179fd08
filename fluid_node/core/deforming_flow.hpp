#pragma once
// Time-accurate flow on a deforming grid: the committed state of time level n and the working
// state of level n+1 (paper section 2.2, Eqs. 3-5).
//
// Committed (what defines step n+1 completely): U^n, U^{n-1}, grid coordinates x^n, x^{n-1},
// whether U^{n-1} is a real level (the first step after a start is backward Euler), the step
// count and time. Node volumes 1/J at n and n-1 are kept for diagnostics; the metrics of level
// n+1 are a function of x^{n+1}, x^n and x^{n-1} and are recomputed by move_grid().
// Working: x^{n+1}, the grid velocity x_t^{n+1}, the metrics of n+1 and the iterate U^p.
//
// Grid velocity: the same phi-weighted backward difference as the conserved variables in Eq. 3,
//   x_t^{n+1} = [(1 + phi) x^{n+1} - (1 + 2 phi) x^n + phi x^{n-1}] / dt,
// ("the temporal metric derivatives are discretized in a manner consistent with the temporal
// derivative of the conserved variables", section 2.2). The time metrics xi_t/J = -x_t . xi_hat
// and their divergence (the GCL term of Eq. 3, which replaces -(J^-1)_t by Eq. 5) are formed in
// metrics.cpp with the flux difference operators, so a uniform stream is an exact discrete
// solution of Eq. 3 on any deforming grid.
//
// Step protocol (also the coupler's): begin_step(); then, per subiteration, move_grid(d) and
// subiteration(dtau); finally commit(). begin_step() restores U^p = U^n, so a step can be
// repeated from the committed state any number of times: identical displacements give bitwise
// identical results.
#include <cstdint>
#include <optional>
#include <vector>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/grid_motion.hpp"

namespace aero::fluid {

/// Everything a restart needs (non-dimensional: flow 5 per node, coordinates 3 per node [root chords]).
struct CommittedState {
  std::vector<double> un, unm1, xn, xnm1;
  bool have_previous = false;
  std::int64_t step = 0;
  double time = 0.0;  ///< non-dimensional time t U_inf / c_r of level n
  double dt = 0.0;    ///< non-dimensional physical step
};

class DeformingGridFlow {
 public:
  /// `dt`: non-dimensional physical time step. The solver's current grid is the reference and
  /// x^n = x^{n-1}; its state is U^n = U^{n-1}.
  DeformingGridFlow(EulerSolver solver, AlgebraicGridMotion motion, double dt);
  /// One block of a decomposed grid (docs/fluid.md, "Parallel (MPI)"): `solver` is the block's
  /// (EulerSolver::set_block done), `box` its extended box in the whole grid, and `motion` deforms
  /// the whole grid: every block computes the whole deformation (the same on every rank) and takes
  /// its box, so the coordinates of the overlap are those of the owners. The deformation check and
  /// the volume statistics of move_grid() are then over the whole grid (collective).
  DeformingGridFlow(EulerSolver solver, AlgebraicGridMotion motion, double dt, const IndexBox& box);

  [[nodiscard]] EulerSolver& solver() { return solver_; }
  [[nodiscard]] const EulerSolver& solver() const { return solver_; }
  [[nodiscard]] const AlgebraicGridMotion& motion() const { return motion_; }
  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::int64_t step() const { return step_; }

  /// Starts (or restarts) level n+1 from the committed state: U^p = U^n.
  void begin_step();
  /// Moves the working grid to x^{n+1} for this wing-surface displacement (3 per surface point
  /// [m], relative to the reference grid), forms x_t^{n+1} and the metrics of n+1. Throws
  /// GridFoldError (grid folded; the working grid is restored to x^n) or std::runtime_error.
  DeformationCheck move_grid(const std::vector<double>& surface_displacement_m);
  /// One Newton-like subiteration of Eq. 3 (dtau non-dimensional). Requires move_grid() since
  /// begin_step(). Returns the density residual.
  double subiteration(double dtau);
  /// Commits level n+1: U^{n-1} = U^n, U^n = U^p, x^{n-1} = x^n, x^n = x^{n+1}, t += dt.
  void commit();

  [[nodiscard]] const std::vector<double>& grid_velocity() const { return gv_; }
  /// The coordinates of the whole grid after the last move_grid() (a block: the whole
  /// deformation it computed; the whole grid: its coordinates) [root chords].
  [[nodiscard]] const std::vector<double>& whole_coordinates() const { return box_ ? whole_.xyz : solver_.grid().xyz; }
  [[nodiscard]] const std::vector<double>& coordinates_n() const { return xn_; }
  [[nodiscard]] const std::vector<double>& coordinates_nm1() const { return xnm1_; }
  [[nodiscard]] const std::vector<double>& jinv_n() const { return jinv_n_; }
  [[nodiscard]] const std::vector<double>& jinv_nm1() const { return jinv_nm1_; }

  /// Copy of the committed state (for a checkpoint).
  [[nodiscard]] CommittedState committed() const;
  /// Restores a committed state (restart); throws std::invalid_argument on a size mismatch.
  /// The working grid is set to x^n; call begin_step() and move_grid() next.
  void restore(const CommittedState& s);

 private:
  EulerSolver solver_;
  AlgebraicGridMotion motion_;
  double dt_;
  double time_ = 0.0;
  std::int64_t step_ = 0;
  std::vector<double> xn_, xnm1_, gv_, jinv_n_, jinv_nm1_;
  bool moved_ = false;
  std::optional<IndexBox> box_;  ///< a block's extended box; empty for the whole grid
  StructuredGrid whole_;         ///< a block's scratch for the deformed whole grid (coordinates only)
  /// move_grid on a block: the metric update and the volume statistics over all blocks.
  void block_metrics(DeformationCheck& chk);
};

}  // namespace aero::fluid
