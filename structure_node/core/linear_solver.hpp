#pragma once
// Sparse direct solvers of the free-DOF systems: SuiteSparse through Eigen.
//   SpdSolver: CHOLMOD supernodal Cholesky (symmetric positive definite: K, K - sigma M, sigma < 0).
//   UnsymmetricSolver: UMFPACK LU (for the unsymmetric tangents of follower loads, part 2).
// Call order: analyze(pattern) once, then factorize(A) for every A with that pattern, solve(b).
#include <stdexcept>
#include <string>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include "sparse_assembler.hpp"

namespace aero::structure {

class SpdSolver {
 public:
  void analyze(const SparseMatrix& A) {
    llt_.analyzePattern(A);
    check("analysis");
  }
  /// Numeric factorization; throws std::runtime_error when A is not positive definite.
  void factorize(const SparseMatrix& A) {
    llt_.factorize(A);
    check("factorization (is the structure sufficiently supported, the matrix positive definite?)");
  }
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return llt_.solve(b); }
  template <class In, class Out>
  void solve_into(const In& b, Out& x) const { x = llt_.solve(b); }

 private:
  void check(const char* what) const {
    if (llt_.info() != Eigen::Success) throw std::runtime_error(std::string("CHOLMOD ") + what + " failed");
  }
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt_;
};

using UnsymmetricSolver = Eigen::UmfPackLU<SparseMatrix>;

}  // namespace aero::structure
