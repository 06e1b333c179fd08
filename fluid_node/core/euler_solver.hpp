#pragma once
// The implicit Euler solver of the paper (section 2.2, Eq. 3): approximately factored
// Beam-Warming in delta form, diagonalised after Pulliam & Chaussee (J. Comput. Phys. 39, 1981),
// with Newton-like subiterations (Gordnier & Visbal 1991), second-order central fluxes and JST
// artificial dissipation (Jameson, Schmidt & Turkel, AIAA 81-1259), on a StructuredGrid.
//
// Call order: construct (allocates every buffer once), set_uniform() or state() access, then
//   steady:    steady_iteration(cfl) repeatedly;
//   unsteady:  begin_step(); subiteration(dt, dtau) p times; commit().
// No allocation happens after construction (unless the OpenMP thread count grows), except the
// gmres workspace at the first gmres subiteration (newton_krylov.hpp).
//
// State (non-dimensional, conserved.hpp): U (current iterate U^p), U^n, U^{n-1}, 5 per node.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/block_exchange.hpp"
#include "fluid_node/core/conserved.hpp"
#include "fluid_node/core/diagonal_sweep.hpp"
#include "fluid_node/core/flux_difference.hpp"
#include "fluid_node/core/grid.hpp"
#include "fluid_node/core/line_bundles.hpp"
#include "fluid_node/core/metrics.hpp"
#include "fluid_node/core/newton_krylov.hpp"

namespace aero::fluid {

/// How a subiteration solves Eq. 3 for its update (docs/fluid.md): `factored` applies the
/// diagonalised Beam-Warming operator to -h J R (the paper's Newton-like subiteration); `gmres`
/// takes one inexact Newton step by right-preconditioned GMRES with that operator as the
/// preconditioner (newton_krylov.hpp).
enum class SubiterationMethod { factored,
                                gmres };

/// Coefficients of the scheme; defaults are the usual ones (see docs/fluid.md).
struct SchemeParameters {
  double gamma = 1.4;                 ///< ratio of specific heats [-]
  double k2 = 0.5;                    ///< JST second-difference coefficient kappa_2 [-]
  double k4 = 1.0 / 32.0;             ///< JST fourth-difference coefficient kappa_4 [-]
  double implicit_dissipation = 2.0;  ///< implicit/explicit dissipation ratio on the left-hand side [-]
  double phi = 0.5;                   ///< time scheme of Eq. 3: 0.5 second order, 0 first order [-]
  /// Local pseudo-time Courant number CFL_tau that bounds the subiteration step (dual time
  /// stepping, pseudo_time_step below); 0 = the paper's uniform phi_i dtau [-].
  double pseudo_cfl = 0.0;
  /// First iterate of a step: U^{p=1} = 2 U^n - U^{n-1} (true) or U^n (false, the paper's).
  bool extrapolate_first_iterate = false;
  /// Safety net against a subiteration that runs away: a node's update may lower rho or p by at
  /// most this fraction (it is halved until it does); 0 = no limit [-], [0, 1).
  double update_limit = 0.0;
  SubiterationMethod subiteration_method = SubiterationMethod::factored;
  /// gmres: Krylov vectors per GMRES cycle m (a subiteration costs about m + 1 residual
  /// evaluations and m factored-operator applications) [-], >= 1.
  int krylov_dimension = 5;
  /// gmres: forcing term eta of the inexact Newton step, ||D (R + J dU)|| <= eta ||D R||: a cycle
  /// stops early once it is reached (0: always krylov_dimension vectors) [-], [0, 1).
  double krylov_forcing = 1e-3;
  /// gmres: GMRES cycles (restarts + 1) per subiteration at most [-], >= 1.
  int krylov_cycles = 1;
};

/// Norms of the last subiteration's update Delta U = U^{p+1} - U^p over the updated nodes, in
/// the non-dimensional conserved variables (rho_inf, rho_inf U_inf, rho_inf U_inf^2) [-].
struct UpdateNorm {
  double rms = 0.0;               ///< sqrt(sum over nodes and the 5 components of Delta U^2 / nodes)
  double max = 0.0;               ///< largest |Delta U| (2-norm over the 5 components) of a node
  double step_change_rms = 0.0;   ///< RMS of U^{p+1} - U^n: how far the step has moved (steady: 0-based on U^n too)
  std::size_t limited_nodes = 0;  ///< nodes whose update the safety net (SchemeParameters::update_limit) scaled down
  /// rms / step_change_rms: the size of the last correction relative to the step's change
  /// (0 when the step has not moved at all).
  [[nodiscard]] double relative() const { return step_change_rms > 0.0 ? rms / step_change_rms : 0.0; }
};

/// Directional Courant numbers nu_d = dt J sigma_d of one direction over the updated nodes.
struct CourantStatistics {
  double max = 0.0;
  std::size_t at = 0;         ///< node index of the largest
  std::size_t above_one = 0;  ///< nodes with nu_d > 1
  double fraction_above_one = 0.0;
};

/// The subiteration step h J of one node in the implicit operator [I + h J delta(A)] of Eq. 3.
/// The paper's is hJ = phi_i dtau J (Eq. 4). With a pseudo-time Courant number CFL_tau > 0 it is
/// the dual-time step (Jameson, AIAA 91-1596): adding J^-1 dU/dtau with the local pseudo-time
/// step dtau = CFL_tau / (J sum_d sigma_d) to Eq. 3 and dividing the implicit operator by its
/// diagonal gives
///   1 / (h J) = 1 / (phi_i dtau J) + sum_d sigma_d / CFL_tau,
/// so no directional Courant number h J sigma_d exceeds CFL_tau while the right-hand side, and
/// with it the converged answer, is unchanged. `hj_paper` = phi_i dtau J, `sum_sigma` = the sum
/// of the three spectral radii |U| + a |grad xi| / J (metrics divided by J).
inline double pseudo_time_step(double hj_paper, double sum_sigma, double cfl_tau) {
  if (!(cfl_tau > 0.0)) return hj_paper;
  return 1.0 / (1.0 / hj_paper + sum_sigma / cfl_tau);
}

/// Free stream: Mach number and angle of attack [rad]; primitive state from free_stream().
struct FreeStream {
  double mach = 0.5;
  double alpha_rad = 0.0;
  [[nodiscard]] Primitive state(double gamma) const { return free_stream(mach, alpha_rad, gamma); }
};

/// Thrown when density or pressure becomes non-positive; what() names the node and the values.
class PositivityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EulerSolver {
 public:
  EulerSolver(StructuredGrid grid, SchemeParameters par, FreeStream fs);

  [[nodiscard]] const StructuredGrid& grid() const { return grid_; }
  [[nodiscard]] const Metrics& metrics() const { return metrics_; }
  [[nodiscard]] const SchemeParameters& parameters() const { return par_; }
  /// Writable parameters, read at every call (e.g. switching subiteration_method between steps).
  [[nodiscard]] SchemeParameters& mutable_parameters() { return par_; }
  [[nodiscard]] const FreeStream& free_stream_state() const { return fs_; }
  void set_free_stream(FreeStream fs) { fs_ = fs; }

  /// Sets U = U^n = U^{n-1} to a uniform state.
  void set_uniform(const Primitive& q);
  /// The current iterate U^p (5 per node, node index grid().index(i,j,k)). After editing it,
  /// call set_time_levels_from_state() to start time stepping from it.
  [[nodiscard]] std::vector<double>& state() { return U_; }
  [[nodiscard]] const std::vector<double>& state() const { return U_; }
  void set_time_levels_from_state();
  /// The committed levels U^n and U^{n-1} (5 per node), and whether U^{n-1} is a real level
  /// (false right after a start: the next step is backward Euler).
  [[nodiscard]] const std::vector<double>& level_n() const { return Un_; }
  [[nodiscard]] const std::vector<double>& level_nm1() const { return Unm1_; }
  [[nodiscard]] bool has_previous_level() const { return have_previous_level_; }
  /// Restores committed levels (checkpoint restart, repeating a step): U^n, U^{n-1}, U = U^n.
  /// Throws std::invalid_argument on a size mismatch.
  void restore_levels(const std::vector<double>& un, const std::vector<double>& unm1, bool have_previous);

  /// Makes this solver one block of a decomposed grid (block_decomposition.hpp): its grid is the
  /// extended block, `placement` says which nodes it owns and where they lie in the whole grid,
  /// and `exchange` (kept, not owned; it must outlive the solver) fills the ghost layers after every
  /// boundary-condition pass and sums the norms over the blocks. Residual and update norms then
  /// count the owned nodes, over all blocks; the positivity check names the global node and the
  /// rank. The nodes it does not own (the ghost layers) are boundary nodes of the implicit
  /// operator (Delta U = 0, their values the owners', lagged by one subiteration); the line passes
  /// run only along the lines through owned nodes and the update only at owned nodes: the owned
  /// nodes' results are bitwise those of the passes over every line of the extended block.
  /// Without this call the solver is the whole grid (the single-block code, unchanged).
  /// `lines` = BlockLines::all keeps every line of the extended block (the passes before this
  /// saving: the reference of the test that it changes no owned node, and of the benchmark).
  /// Throws std::invalid_argument when the placement does not fit the grid.
  enum class BlockLines { owned,
                          all };
  void set_block(const BlockPlacement& placement, BlockExchange* exchange, BlockLines lines = BlockLines::owned);
  [[nodiscard]] const BlockPlacement& placement() const { return placement_; }
  /// The exchange of set_block(), or nullptr for a whole grid.
  [[nodiscard]] BlockExchange* block_exchange() const { return exchange_; }

  /// Recomputes the metrics (e.g. after the grid coordinates changed). `grid_velocity`: 3 per node
  /// [root chords per unit time], empty for a fixed grid.
  void update_metrics(const std::vector<double>& grid_velocity = {});
  [[nodiscard]] StructuredGrid& mutable_grid() { return grid_; }

  /// One steady iteration (phi = 0, one subiteration, local time step dtau = CFL / sum of spectral
  /// radii). Returns the RMS of the density residual J R_rho over the updated nodes (before update).
  double steady_iteration(double cfl);

  /// Starts time level n+1 from the committed levels: U^p = U^n, or 2 U^n - U^{n-1} with
  /// SchemeParameters::extrapolate_first_iterate once U^{n-1} is a real level.
  void begin_step();
  /// One Newton-like subiteration of Eq. 3 with physical step dt and subiteration step dtau
  /// (non-dimensional), by SchemeParameters::subiteration_method. Returns the RMS of the density
  /// residual J R_rho of Eq. 3 (before update).
  double subiteration(double dt, double dtau);
  /// The phi of Eq. 3 that the next subiteration uses: the scheme's, or 0 (backward Euler) on the
  /// first step after a start.
  [[nodiscard]] double step_phi() const { return have_previous_level_ ? par_.phi : 0.0; }
  /// Commits level n+1: U^{n-1} = U^n, U^n = U. The first step after set_uniform() or
  /// set_time_levels_from_state() uses phi = 0 (backward Euler): with U^{n-1} = U^n the three-level
  /// formula would advance by 2/3 dt only and make the run first-order accurate.
  void commit();

  // The pieces of a subiteration (public for the benchmark and tests).
  /// R = time terms of Eq. 3 with phi (if dt > 0) - U GCL + delta F + delta G + delta H - D
  /// (J^-1 scaled residual).
  void compute_residual(double dt, double phi);
  /// Right-hand side -h J R and the row scale h J (steady, cfl > 0: cfl / sum sigma; unsteady
  /// phi^i dtau J with phi^i = 1 / (1 + phi)). Returns the RMS of J R_rho over the updated nodes.
  double scale_residual(double cfl_or_zero, double dtau, double phi);
  /// One implicit sweep along direction d (0 xi, 1 eta, 2 zeta) on the right-hand side in place
  /// (diagonal_sweep.hpp).
  void implicit_sweep(int d);
  /// scale_residual, then the three sweeps (xi, eta, zeta): Delta U in residual(). The row scale
  /// and the xi and eta factors run plane by plane while the plane is in cache. Returns the RMS
  /// of J R_rho, as scale_residual.
  double implicit_side(double cfl_or_zero, double dtau, double phi);
  /// U += Delta U on the nodes not set by boundary conditions; with `limited_update` the safety
  /// net of SchemeParameters::update_limit applies (subiterations; steady iterations do not use it).
  void update(bool limited_update = false);
  /// The boundary conditions of the face patches and the wing slot; on a block, then the
  /// interface values from the neighbouring blocks (BlockExchange::exchange, collective).
  void apply_boundary_conditions();
  /// Throws PositivityError naming the first node with rho <= 0 or p <= 0 and its values (on a
  /// block: the first in the global node order over all blocks, with its rank; collective).
  void check_positivity() const;

  /// Norms of the update of the last steady iteration or subiteration.
  [[nodiscard]] const UpdateNorm& last_update_norm() const { return update_norm_; }
  /// Directional Courant numbers dt J sigma_d (the physical step dt, non-dimensional) of the
  /// current state and metrics, per direction; returns the fraction of the updated nodes where
  /// all three exceed 1.
  double directional_courant_numbers(double dt, std::array<CourantStatistics, 3>& out) const;

  /// The residual array (5 per node) after compute_residual / the sweeps.
  [[nodiscard]] const std::vector<double>& residual() const { return R_; }
  /// The same array, writable: implicit_side() works on it in place (the Newton-Krylov
  /// preconditioner puts its own right-hand side there, or swaps in a vector of the same size).
  [[nodiscard]] std::vector<double>& mutable_residual() { return R_; }
  /// The row scale h J of the last scale_residual / implicit_side (1 per node, 0 on boundary nodes).
  [[nodiscard]] const std::vector<double>& row_scale() const { return hJ_; }
  /// What the last gmres subiteration did (SubiterationMethod::gmres).
  [[nodiscard]] const KrylovStatistics& krylov_statistics() const { return krylov_.statistics(); }
  /// Bytes held by the solver's buffers (grid, metrics, state, scratch) [bytes].
  [[nodiscard]] std::size_t bytes_allocated() const;
  /// Marks nodes set by boundary conditions (face nodes, wing slot walls).
  [[nodiscard]] const std::vector<unsigned char>& bc_mask() const { return bc_; }
  /// The line segments of direction d in bundles (line_bundles.hpp), as the line passes use them.
  [[nodiscard]] const LineBundles& line_bundles(int d) const { return lines_[static_cast<std::size_t>(d)]; }

 private:
  void ensure_scratch();
  /// Calls kernel(bundle, scratch) for every bundle of direction d (OpenMP across bundles, static
  /// schedule; each thread has its own scratch).
  template <class BundleKernel>
  void for_each_bundle(int d, BundleKernel&& kernel);
  /// Calls kernel(k, scratch) for every k-plane (OpenMP across planes, static schedule).
  template <class PlaneKernel>
  void for_each_plane(PlaneKernel&& kernel);
  /// Calls kernel(bundle) for the bundles of direction d (0 or 1) that lie in the k-plane k.
  template <class BundleKernel>
  void for_bundles_of_plane(int d, int k, BundleKernel&& kernel) const;
  [[nodiscard]] FluxDifferenceArgs flux_args(int d, double dt, double phi);
  [[nodiscard]] DiagonalSweepArgs sweep_args(int d);
  /// The row scale of the nodes p0..p1-1 (scale_residual); adds their (J R_rho)^2 and count.
  /// sqrt(sum / count) of the owned nodes, summed over the blocks.
  [[nodiscard]] double residual_rms(double sum, std::size_t count) const;
  void check_block_positivity() const;
  void scale_nodes(std::size_t p0, std::size_t p1, double cfl, double dtau, double phi, double& sum, std::size_t& count);

  StructuredGrid grid_;
  SchemeParameters par_;
  FreeStream fs_;
  Metrics metrics_;
  MetricWorkspace metric_ws_;
  std::vector<double> U_, Un_, Unm1_, R_, hJ_;
  std::vector<unsigned char> bc_;
  /// 1 where the node is owned (counted in the norms): every node of a whole grid.
  std::vector<unsigned char> owned_;
  BlockPlacement placement_;
  BlockExchange* exchange_ = nullptr;
  std::array<LineBundles, 3> lines_;
  std::vector<std::vector<LanePack>> scratch_;  ///< per thread, for the line passes
  bool have_previous_level_ = false;            ///< U^{n-1} valid; the first step after a start is phi = 0
  UpdateNorm update_norm_;
  NewtonKrylov krylov_;  ///< workspace of the gmres subiterations (allocated at their first call)
};

}  // namespace aero::fluid
