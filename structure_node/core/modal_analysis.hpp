#pragma once
// Free vibration modes: the lowest eigenpairs of K phi = omega^2 M phi by shift-invert Lanczos
// (Spectra SymGEigsShiftSolver, implicitly restarted Lanczos on (K - sigma M)^-1 M in the
// M inner product), with (K - sigma M) factorized once by CHOLMOD.
#include <vector>

#include <Eigen/Core>

#include "structure_node/core/sparse_assembler.hpp"

namespace aero::structure {

struct Modes {
  Eigen::VectorXd omega2;                                    ///< eigenvalues omega^2 [rad^2/s^2], ascending
  Eigen::MatrixXd phi;                                       ///< mode shapes over the free DOFs, columns, phi^T M phi = I
  [[nodiscard]] std::vector<double> frequencies_hz() const;  ///< sqrt(max(omega^2, 0)) / (2 pi)
};

/// The `n` eigenpairs nearest above `shift` [rad^2/s^2] (use shift < 0 so that K - sigma M is
/// positive definite also for free structures). Throws std::runtime_error when Lanczos does not
/// converge.
Modes lowest_modes(const SparseMatrix& K, const SparseMatrix& M, int n, double shift);

}  // namespace aero::structure
