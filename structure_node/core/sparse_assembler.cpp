#include "structure_node/core/sparse_assembler.hpp"

#include <algorithm>

namespace aero::structure {

SparseAssembler::SparseAssembler(const std::vector<std::array<int, 4>>& quads, const DofMap& dofs) {
  const int ne = static_cast<int>(quads.size());
  eqs_.resize(ne);
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(static_cast<std::size_t>(ne) * 576);
  for (int e = 0; e < ne; ++e) {
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 6; ++d) eqs_[e][6 * a + d] = dofs.equation(quads[e][a], d);
    for (int j = 0; j < 24; ++j)
      for (int i = 0; i < 24; ++i)
        if (eqs_[e][i] >= 0 && eqs_[e][j] >= 0) trip.emplace_back(eqs_[e][i], eqs_[e][j], 0.0);
  }
  pattern_.resize(dofs.n_free(), dofs.n_free());
  pattern_.setFromTriplets(trip.begin(), trip.end());
  pattern_.makeCompressed();
  zero(pattern_);

  slots_.assign(static_cast<std::size_t>(ne) * 576, -1);
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  for (int e = 0; e < ne; ++e)
    for (int j = 0; j < 24; ++j) {
      const int c = eqs_[e][j];
      if (c < 0) continue;
      for (int i = 0; i < 24; ++i) {
        const int r = eqs_[e][i];
        if (r < 0) continue;
        const int* p = std::lower_bound(inner + outer[c], inner + outer[c + 1], r);
        slots_[static_cast<std::size_t>(e) * 576 + j * 24 + i] = static_cast<int>(p - inner);
      }
    }
}

void SparseAssembler::add(SparseMatrix& A, int e, const Mat24& Ke) const {
  double* v = A.valuePtr();
  const int* s = &slots_[static_cast<std::size_t>(e) * 576];
  const double* k = Ke.data();  // column-major, matches the slot order
  for (int n = 0; n < 576; ++n)
    if (s[n] >= 0) v[s[n]] += k[n];
}

void SparseAssembler::add(Eigen::VectorXd& b, int e, const Vec24& fe) const {
  for (int i = 0; i < 24; ++i)
    if (eqs_[e][i] >= 0) b(eqs_[e][i]) += fe(i);
}

}  // namespace aero::structure
