#pragma once
// Sparse direct solvers of the free-DOF systems: SuiteSparse through Eigen.
//   SpdSolver: CHOLMOD supernodal Cholesky (symmetric positive definite: K, K - sigma M, sigma < 0).
//   UnsymmetricSolver: UMFPACK LU (for the unsymmetric tangents of follower loads, part 2).
// Call order: analyze(pattern) once, then factorize(A) for every A with that pattern, solve(b).
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include "structure_node/core/sparse_assembler.hpp"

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

/// One factored tangent of a Newton iteration: CHOLMOD when the tangent is symmetric and positive
/// definite, UMFPACK otherwise (unsymmetric consistent tangent, or a symmetric tangent that is not
/// positive definite: compressive membrane forces, past a limit point). Each solver's symbolic
/// analysis is done on its first factorization and kept (the pattern never changes).
class TangentFactorization {
 public:
  /// Factors K; symmetric: try CHOLMOD first. Returns false when UMFPACK fails too (singular).
  bool factorize(const SparseMatrix& K, bool symmetric) {
    held_ = false;
    if (symmetric) {
      if (!spd_) {
        spd_ = std::make_unique<SpdSolver>();
        spd_->analyze(K);
      }
      try {
        spd_->factorize(K);
        cholesky_ = held_ = true;
        return true;
      } catch (const std::runtime_error&) {
        spd_.reset();  // CHOLMOD keeps the failed state: analyse afresh next time
      }
    }
    if (!lu_) {
      lu_ = std::make_unique<UnsymmetricSolver>();
      lu_->analyzePattern(K);
    }
    lu_->factorize(K);
    cholesky_ = false;
    held_ = lu_->info() == Eigen::Success;
    return held_;
  }
  /// x = K^-1 b with the last successful factorization (requires held()).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    if (cholesky_) spd_->solve_into(b, x);
    else x = lu_->solve(b);
  }
  [[nodiscard]] bool held() const { return held_; }
  void drop() { held_ = false; }

 private:
  std::unique_ptr<SpdSolver> spd_;
  std::unique_ptr<UnsymmetricSolver> lu_;
  bool cholesky_ = false, held_ = false;
};

}  // namespace aero::structure
