#include "structure_node/core/modal_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include "structure_node/core/linear_solver.hpp"

namespace aero::structure {

namespace {

/// y = (K - sigma M)^-1 x with one CHOLMOD factorization (the operator Spectra's shift-invert
/// mode asks for: Scalar, rows(), cols(), set_shift(), perform_op()).
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}
  [[nodiscard]] Eigen::Index rows() const { return K_.rows(); }
  [[nodiscard]] Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    // K and M share one assembly pattern: K - sigma M value by value, no sparse addition.
    SparseMatrix A = K_;
    if (A.nonZeros() == M_.nonZeros() && std::equal(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), M_.innerIndexPtr()))
      Eigen::Map<Eigen::VectorXd>(A.valuePtr(), A.nonZeros()) -=
          sigma * Eigen::Map<const Eigen::VectorXd>(M_.valuePtr(), M_.nonZeros());
    else
      A = K_ - sigma * M_;
    solver_.analyze(A);
    solver_.factorize(A);
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, K_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, K_.rows());
    y = solver_.solve(x);
  }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  SpdSolver solver_;
};

}  // namespace

std::vector<double> Modes::frequencies_hz() const {
  std::vector<double> f(omega2.size());
  for (Eigen::Index k = 0; k < omega2.size(); ++k) f[k] = std::sqrt(std::max(omega2(k), 0.0)) / (2.0 * M_PI);
  return f;
}

Modes lowest_modes(const SparseMatrix& K, const SparseMatrix& M, int n, double shift) {
  const Eigen::Index N = K.rows();
  if (n < 1 || n >= N) throw std::invalid_argument("lowest_modes: requested " + std::to_string(n) + " modes of a " +
                                                   std::to_string(N) + "-DOF system");
  CholmodShiftInvert op(K, M);
  Spectra::SparseSymMatProd<double> Bop(M);
  const Eigen::Index ncv = std::min<Eigen::Index>(N, std::max(2 * n + 1, n + 20));
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, Bop, n, ncv, shift);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("lowest_modes: shift-invert Lanczos did not converge for " + std::to_string(n) + " modes");
  const Eigen::VectorXd lam = solver.eigenvalues();
  const Eigen::MatrixXd vec = solver.eigenvectors();
  std::vector<int> order(lam.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lam(a) < lam(b); });
  Modes m;
  m.omega2.resize(lam.size());
  m.phi.resize(N, lam.size());
  for (Eigen::Index k = 0; k < lam.size(); ++k) {
    m.omega2(k) = lam(order[k]);
    Eigen::VectorXd v = vec.col(order[k]);
    v /= std::sqrt(v.dot(M * v));  // mass normalisation
    m.phi.col(k) = v;
  }
  return m;
}

}  // namespace aero::structure
