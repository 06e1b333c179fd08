#pragma once
// Newton-Krylov subiterations of the paper's Eq. 3 (SchemeParameters::subiteration_method =
// gmres): each subiteration is one inexact Newton step on the unsteady residual R(U) = 0 of the
// interior nodes, its linear system solved by right-preconditioned restarted GMRES (Saad &
// Schultz, SIAM J. Sci. Stat. Comput. 7, 1986) with the diagonalised Beam-Warming factors as the
// preconditioner and matrix-free Jacobian-vector products (Knoll & Keyes, J. Comput. Phys. 193,
// 2004). docs/fluid.md, "Newton-Krylov subiterations".
//
// The system. The unknowns are U on the nodes that boundary conditions do not set; the equations
// are R there, with the boundary nodes BC(U) a function of the interior. The equations are
// row-scaled by the factored scheme's row scale D = diag(h J) (pseudo_time_step: the dual-time
// step with CFL_tau), which puts every equation in units of the update (D R is the factored
// scheme's explicit update, and D dR/dU ~ I + h J delta A), so GMRES minimises
//   || D (R + J_R dU) ||_2 ,
// with J_R = dR/dU. The preconditioner is the product of the three factors L = prod_d [I + h J
// delta_d A_d - c h J D_d] of implicit_side(): M^-1 = L^-1, so that the factored subiteration's
// update is exactly dU_f = L^-1 (-D R) = M^-1 b, the first preconditioned Krylov direction (a
// GMRES subiteration with one Krylov vector is the factored one with an optimal step length).
//
// Jacobian-vector product, one-sided:  J_R z ~ [R(BC(U + eps z)) - R(U)] / eps, the boundary
// conditions applied to the perturbed state so the product includes their dependence (z is zero
// on boundary nodes). eps from Knoll & Keyes 2004, section 2.2 (their first choice, with b =
// 1e-6 about the square root of the double round-off):
//   eps = b (1 + sum_i |U_i| / n) / ||z||_2 ,
// i.e. the perturbation eps z has a 2-norm of b (1 + mean |U_i|): a relative change of about
// b / sqrt(n) per component for a spread-out z and at most b (1 + mean|U|) at any one.
//
// Cost of a subiteration with k Krylov vectors (one cycle): k + 1 residual evaluations, k
// preconditioner applications (implicit_side), O(k^2) vector operations. Memory: 2 k + 4 state-
// size vectors (U, R, the update, k + 1 Arnoldi and k preconditioned vectors), allocated at the
// first call and reused (no allocation afterwards unless the OpenMP thread count grows).
#include <cstddef>
#include <vector>

namespace aero::fluid {

class EulerSolver;

/// What the last Newton-Krylov subiteration did.
struct KrylovStatistics {
  int krylov_vectors = 0;                 ///< Jacobian-vector products (Arnoldi steps), all cycles
  int cycles = 0;                         ///< GMRES cycles (restarts + 1)
  int residual_evaluations = 0;           ///< compute_residual calls: 1 + krylov_vectors
  int preconditioner_applications = 0;    ///< implicit_side calls
  double linear_relative_residual = 0.0;  ///< ||D (R + J_R dU)|| / ||D R|| reached (GMRES estimate)
  double scaled_residual_norm = 0.0;      ///< ||D R||_2 before the update [-]
};

class NewtonKrylov {
 public:
  /// One inexact Newton step of Eq. 3 on `s` (physical step dt, subiteration step dtau, the
  /// step's phi), with the solver's SchemeParameters (krylov_dimension, krylov_forcing,
  /// krylov_cycles). Leaves Delta U in s.residual(), applies it with s.update(true), the boundary
  /// conditions and the positivity check, as EulerSolver::subiteration does. Returns the RMS of
  /// J R_rho over the updated nodes before the update (implicit_side's value).
  double subiteration(EulerSolver& s, double dt, double dtau, double phi);

  [[nodiscard]] const KrylovStatistics& statistics() const { return stats_; }
  [[nodiscard]] std::size_t bytes_allocated() const;

 private:
  void ensure(std::size_t n, int m);
  /// One GMRES cycle from the Krylov vector v_[0] = r / beta with z_[0] = M^-1 v_[0] given;
  /// adds the cycle's update to x_. Returns the estimated ||D (R + J_R x)||.
  double cycle(EulerSolver& s, double dt, double dtau, double phi, double beta, double target);
  /// D [R(BC(U0 + eps z)) - R0] / eps into w; U is U0 again afterwards.
  void jacobian_product(EulerSolver& s, double dt, double phi, const std::vector<double>& z, std::vector<double>& w);
  /// v *= scale, then out = M^-1 v = L^-1 v (implicit_side on -D^-1 v; U must be U0).
  void precondition(EulerSolver& s, double dtau, double phi, std::vector<double>& v, double scale, std::vector<double>& out);
  /// Sum over i of a_i b_i, reproducible for a given thread count (fixed partition and order).
  double dot(const std::vector<double>& a, const std::vector<double>& b);

  std::vector<double> u0_, r0_, x_;
  std::vector<std::vector<double>> v_, z_;        ///< Arnoldi basis (m + 1) and preconditioned vectors (m)
  std::vector<double> h_, hr_, cs_, sn_, g_, y_;  ///< Hessenberg (unrotated and rotated), Givens, rhs, solution
  std::vector<double> partial_;                   ///< per-thread partial sums of the reductions
  int m_ = 0;
  int k_ = 0;  ///< Krylov vectors of the last cycle
  double mean_abs_u_ = 0.0;
  KrylovStatistics stats_;
};

}  // namespace aero::fluid
