#pragma once
// Thin-plate-spline interpolation in two dimensions (Harder & Desmarais, "Interpolation using
// surface splines", J. Aircraft 9(2), 1972; for data transfer between fluid and structure
// meshes: Beckert & Wendland, "Multivariate interpolation for fluid-structure-interaction
// problems using radial basis functions", Aerosp. Sci. Technol. 5(2), 2001).
//
// Interpolant of values f_j given at n centres x_j (in-plane coordinates, see planar_frame.hpp):
//   s(x) = sum_j alpha_j phi(|x - x_j|) + beta_0 + beta_1 xi + beta_2 eta,
//   phi(r) = r^2 log r                                                (Harder & Desmarais eq. 13)
// with the n + 3 conditions s(x_i) = f_i and sum_j alpha_j p(x_j) = 0 for p in {1, xi, eta}:
//   [ Phi  P ] [alpha]   [f]       Phi_ij = phi(|x_i - x_j|),  P = [1 xi eta]  (n x 3)
//   [ P^T  0 ] [beta ] = [0]                                      (Beckert & Wendland eq. 5)
// a symmetric saddle-point system: indefinite, so plain Cholesky does not apply to it. It is
// solved by the null-space method. With P = Q R = [Q1 Q2] [R; 0] (Householder QR), the
// constraint P^T alpha = 0 says alpha = Q2 gamma, and
//   C gamma = Q2^T f,   C = Q2^T Phi Q2  ((n-3) x (n-3)),      R beta = Q1^T (f - Phi alpha).
// C is symmetric positive definite because r^2 log r is conditionally positive definite of
// order 2 in R^2 and the centres are distinct and not collinear (Micchelli, Constr. Approx. 2,
// 1986; Wendland, "Scattered Data Approximation", 2005, ch. 8), so C is factored once by a dense
// Cholesky (LLT): n^3/3 flops, n^2 doubles (3600 centres: 1.6e10 flops, 100 MB).
//
// Writing A = Q2 C^-1 Q2^T (n x n, symmetric) and K = R^-1 Q1^T Phi (3 x n):
//   alpha = A f,   beta = R^-1 Q1^T f - K alpha,
// and the interpolation matrix from the centres to m target points (s(targets) = H f) is
//   H = (Phi_t - P_t K) A + P_t R^-1 Q1^T         (m x n; Phi_t = phi(|t_i - x_j|), P_t = [1 t])
// which reproduces every linear field exactly (A P = 0) and every constant (H 1 = 1).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>

namespace aero::coupler {

/// phi(r) = r^2 log r written in r^2 = |x - x_j|^2: phi = r^2 log(r^2) / 2, phi(0) = 0.
inline double thin_plate_kernel_r2(double r2) { return r2 > 0.0 ? 0.5 * r2 * std::log(r2) : 0.0; }

/// Throws std::invalid_argument naming the first pair of points (their indices in `points`) closer
/// than tol in these 2-D coordinates: one interface surface has one point per (xi, eta).
void check_distinct_in_plane(const Eigen::MatrixX2d& points, double tol);

/// Coefficients of the interpolants of k fields: alpha (n x k), beta (3 x k), column c for field c.
struct TpsCoefficients {
  Eigen::MatrixXd alpha;
  Eigen::MatrixXd beta;
};

/// The factored thin-plate-spline system on fixed centres. Built once (cost above); then every
/// fit, evaluation, interpolation matrix or transpose product reuses the factorization.
/// Coordinates are the scaled in-plane (xi, eta) [-] of PlanarFrame::to_plane.
class ThinPlateSpline {
 public:
  /// Throws std::invalid_argument when there are fewer than 3 centres, a coordinate is not
  /// finite, two centres coincide (distance < 1e-8 in the given coordinates, i.e. 1e-8 of the
  /// point-set radius for the scaled in-plane coordinates; the message names
  /// both), the centres are collinear, or the factorization fails.
  explicit ThinPlateSpline(Eigen::MatrixX2d centres);

  [[nodiscard]] Eigen::Index size() const { return centres_.rows(); }
  [[nodiscard]] const Eigen::MatrixX2d& centres() const { return centres_; }

  /// Coefficients of the interpolants of the columns of values (n x k).
  [[nodiscard]] TpsCoefficients fit(const Eigen::MatrixXd& values) const;

  /// s(points) for every field: (m x k), points (m x 2). Cost O(m n k), no n x m storage.
  [[nodiscard]] Eigen::MatrixXd evaluate(const TpsCoefficients& c,
                                         const Eigen::MatrixX2d& points) const;

  /// The transpose of the interpolation matrix, H^T (n x m), for the given target points.
  /// Cost: 2 n^2 m flops (two triangular solves with m right-hand sides); storage n m doubles.
  [[nodiscard]] Eigen::MatrixXd interpolation_matrix_transpose(const Eigen::MatrixX2d& points) const;

  /// H^T g for g (m x k) given at the target points, without forming H: O(m n k + n^2 k).
  /// This is the conservative transfer of forces from the targets to the centres.
  [[nodiscard]] Eigen::MatrixXd apply_transpose(const Eigen::MatrixX2d& points,
                                                const Eigen::MatrixXd& g) const;

 private:
  /// X <- A X = Q2 C^-1 Q2^T X, in place, X (n x k).
  void apply_a(Eigen::MatrixXd& X) const;
  [[nodiscard]] Eigen::Matrix<double, 3, Eigen::Dynamic> polynomial_rows(
      const Eigen::MatrixX2d& points) const;  ///< P_t^T (3 x m)

  Eigen::MatrixX2d centres_;
  Eigen::HouseholderQR<Eigen::MatrixX3d> qr_;   ///< P = Q R
  Eigen::Matrix3d r_inverse_;                   ///< R^-1 (upper triangular)
  Eigen::MatrixX3d q1_;                         ///< Q1 (n x 3), explicit
  Eigen::Matrix<double, 3, Eigen::Dynamic> k_;  ///< K = R^-1 Q1^T Phi (3 x n)
  Eigen::LLT<Eigen::MatrixXd> llt_;             ///< C = L L^T
};

}  // namespace aero::coupler
