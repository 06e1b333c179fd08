#pragma once
// A small non-owning view of point data on the structured grid, after AMReX's Array4: a pointer,
// strides, the number of components, and the index box it covers. Node (i, j, k), component c:
//   data[c + ncomp * (i + ni * (j + nj * k))]
// i.e. the components of one point are contiguous ("array of n per point"), then i fastest.
// That layout keeps the five conserved variables of a point in one cache line, which is what the
// line sweeps in eta and zeta (strided access) need.
#include <array>
#include <cstddef>

namespace aero::fluid {

/// Index box [lo, hi] (inclusive) in node indices.
struct Box {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{-1, -1, -1};
  [[nodiscard]] bool contains(int i, int j, int k) const {
    return i >= lo[0] && i <= hi[0] && j >= lo[1] && j <= hi[1] && k >= lo[2] && k <= hi[2];
  }
  [[nodiscard]] int size(int d) const { return hi[static_cast<std::size_t>(d)] - lo[static_cast<std::size_t>(d)] + 1; }
  [[nodiscard]] std::size_t points() const {
    return static_cast<std::size_t>(size(0)) * static_cast<std::size_t>(size(1)) * static_cast<std::size_t>(size(2));
  }
};

/// Non-owning view: `ncomp` values per node of the box [0, n-1]^3.
template <class T>
struct PointView {
  T* data = nullptr;
  int ncomp = 1;
  std::array<int, 3> n{0, 0, 0};

  [[nodiscard]] std::size_t offset(int i, int j, int k) const {
    return static_cast<std::size_t>(ncomp) *
           (static_cast<std::size_t>(i) +
            static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k)));
  }
  /// Stride (in T) between neighbouring nodes along direction d.
  [[nodiscard]] std::size_t stride(int d) const {
    std::size_t s = static_cast<std::size_t>(ncomp);
    for (int e = 0; e < d; ++e) s *= static_cast<std::size_t>(n[static_cast<std::size_t>(e)]);
    return s;
  }
  T* at(int i, int j, int k) const { return data + offset(i, j, k); }
  T& operator()(int i, int j, int k, int c) const { return data[offset(i, j, k) + static_cast<std::size_t>(c)]; }
};

}  // namespace aero::fluid
