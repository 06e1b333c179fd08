#pragma once
// Scatter of 24 x 24 element matrices into a sparse matrix of the free DOFs whose pattern is
// built once (full symmetric storage, column-major, compressed). Assembling is then: zero the
// values, add each element through its precomputed value slots; no search, no allocation.
#include <array>
#include <vector>

#include <Eigen/SparseCore>

#include "structure_node/core/dof_map.hpp"
#include "structure_node/core/element_types.hpp"

namespace aero::structure {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseAssembler {
 public:
  SparseAssembler(const std::vector<std::array<int, 4>>& quads, const DofMap& dofs);

  /// A matrix with the pattern and zero values.
  [[nodiscard]] SparseMatrix make_matrix() const { return pattern_; }
  /// Sets every stored value of A (which has this pattern) to zero.
  static void zero(SparseMatrix& A) { std::fill(A.valuePtr(), A.valuePtr() + A.nonZeros(), 0.0); }
  /// A += scatter of the global-frame element matrix Ke of element e (fixed DOFs dropped).
  void add(SparseMatrix& A, int e, const Mat24& Ke) const;
  /// b += scatter of the global-frame element vector fe (fixed DOFs dropped).
  void add(Eigen::VectorXd& b, int e, const Vec24& fe) const;
  /// Equation numbers of element e's 24 DOFs (-1 where fixed).
  [[nodiscard]] const std::array<int, 24>& equations(int e) const { return eqs_[e]; }

 private:
  SparseMatrix pattern_;
  std::vector<std::array<int, 24>> eqs_;
  std::vector<int> slots_;  ///< 576 per element, column-major over (i, j); -1 where fixed
};

}  // namespace aero::structure
