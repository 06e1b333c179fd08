#pragma once
// Single-block structured grid with boundary conditions given per patch.
//
// Nodes (i, j, k), i = 0..n[0]-1 (xi), j (eta), k (zeta); coordinates are non-dimensional
// (root chord), three per node: xyz[3 * (i + n0 (j + n1 k)) + c]. A direction may be periodic
// (node n[d] is node 0 shifted by period_offset[d]); every other face is covered by face patches.
//
// The wing is a Slot: an interior patch between the k-planes k_lower and k_lower + 1 over the
// index rectangle [i0, i1] x [j0, j1] (the planform). Its nodes are walls: the lower plane carries
// the lower surface (fluid below), the upper plane the upper surface (fluid above), and nothing is
// differenced across the slot inside the planform (paper section 2.2; Gordnier 2003). Off the
// planform the two planes are ordinary interior points.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fluid_node/core/array_view.hpp"

namespace aero::fluid {

enum class BcType {
  farfield,       ///< characteristic far field (Riemann invariants, free stream outside)
  extrapolation,  ///< zeroth-order extrapolation from the interior (outflow)
  symmetry,       ///< symmetry plane: no normal velocity, zero normal gradients
  slip_wall,      ///< inviscid wall: zero normal velocity relative to the (moving) surface
};
[[nodiscard]] const char* to_string(BcType t);

/// A boundary patch on a face of the block: direction `dir` (0 xi, 1 eta, 2 zeta), side 0 (index
/// 0) or 1 (index n-1), covering the transverse index ranges [lo, hi] (inclusive) of the two other
/// directions taken in increasing order (for dir = 1: i then k).
struct FacePatch {
  BcType type = BcType::farfield;
  int dir = 0;
  int side = 0;
  std::array<int, 2> lo{0, 0};
  std::array<int, 2> hi{-1, -1};  ///< -1: to the end of the face
};

/// The wing slot between k-planes k_lower and k_lower + 1 over [i0, i1] x [j0, j1].
struct Slot {
  int k_lower = 0;
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  [[nodiscard]] bool covers(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
};

/// One line segment along a direction: nodes lo..hi of the line. In a periodic direction the
/// segment is the whole line and wraps; otherwise lo and hi are boundary nodes (face or slot wall).
struct Segment {
  int lo = 0, hi = -1;
  bool periodic = false;
};

struct StructuredGrid {
  std::array<int, 3> n{0, 0, 0};
  std::vector<double> xyz;  ///< 3 per node [root chords]
  std::array<bool, 3> periodic{false, false, false};
  std::array<std::array<double, 3>, 3> period_offset{};  ///< x(node n[d]) - x(node 0) per periodic d
  std::vector<FacePatch> patches;
  std::optional<Slot> slot;
  /// Faces [dir][side] that are interfaces to a neighbouring block of a decomposed grid
  /// (block_decomposition.hpp): no patch; their nodes are boundary nodes of the implicit
  /// operator whose values come from the owning block. All false for a whole grid.
  std::array<std::array<bool, 2>, 3> interface {};

  [[nodiscard]] std::size_t points() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
  }
  [[nodiscard]] PointView<const double> coords() const { return {xyz.data(), 3, n}; }
  [[nodiscard]] PointView<double> coords() { return {xyz.data(), 3, n}; }
  /// True where the zeta lines are cut by the wing slot (column (i, j) on the planform).
  [[nodiscard]] bool cut(int i, int j) const { return slot && slot->covers(i, j); }

  /// The segments of the line along `dir` through transverse indices (a, b) (the other two
  /// directions in increasing order). Returns the count (1, or 2 for a zeta line through the slot).
  int segments(int dir, int a, int b, std::array<Segment, 2>& out) const;

  /// Throws std::invalid_argument naming the problem when sizes, patches or the slot are
  /// inconsistent, or a node of a non-periodic face that is not an interface is covered by no patch.
  void validate() const;
};

/// Node indices (i, j, k) from direction `dir`, position `s` along the line and transverse (a, b).
inline std::array<int, 3> line_node(int dir, int s, int a, int b) {
  if (dir == 0) return {s, a, b};
  if (dir == 1) return {a, s, b};
  return {a, b, s};
}

}  // namespace aero::fluid
