#pragma once
// Grid levels and transfer operators of the multigrid in pseudo-time (FAS, Brandt 1977; Jameson,
// Appl. Math. Comput. 13, 1983, and AIAA 91-1596 for the dual-time form; docs/fluid.md,
// "Multigrid").
//
// A coarse grid keeps a subset of the fine grid's nodes, chosen direction by direction: coarse
// node m of direction d is fine node fine[m] (increasing), so the coarse coordinates are the fine
// ones (injection) and the coarse grid is a StructuredGrid of its own (own metrics, boundary
// nodes, line bundles). The nodes a coarse grid must keep are the direction's *fixed indices*:
// the two faces, the ends of every boundary patch's range in that direction, and the wing slot's
// edges (i0, i1; j0, j1) and its two planes (k_lower, k_lower + 1). Between two neighbouring fixed
// indices a and b (a segment) the coarse grid keeps every other node, a, a + 2, ..., b: that needs
// b - a even. A segment of one interval (the slot's two planes) is kept as it is.
//
// CoarseningRule::face_unit_interval also accepts a segment with an odd number of intervals when
// it ends on a face of the block: it keeps one fine interval next to that face (0, 1, 3, ..., b or
// a, ..., b - 1, b). The delta-wing grids need it in zeta: their lower block 0..k_lower has
// k_lower = n/2 - 1 intervals, odd for the odd n of configs/ (45, 81, 161), so the strict rule
// can never coarsen zeta there.
//
// Transfer operators (node-centred, tensor products of one-dimensional ones in index space):
//   prolongation I_p: trilinear interpolation in the fine index, exact for any field linear in
//                     (i, j, k) (a fine node between coarse nodes m and m+1 takes 1/2 of each);
//   restriction  I_r: its transpose, I_r = I_p^T (weights 1, 1/2, 1/4, 1/8 in 3D), applied to the
//                     J^-1-scaled residuals R of the solver: the sum of the fine residuals over the
//                     coarse node's dual cell in index space, i.e. 8 x full weighting in the
//                     interior (a residual that is a constant times the cell volume restricts to
//                     the same constant times the coarse cell volume on a uniform grid);
//   state        I:   injection (the coarse node is a fine node).
// Boundary treatment: the stencils are truncated at the faces (a face node feeds only its own
// coarse face node), and a fine boundary node (face or slot wall) feeds coarse boundary nodes only,
// because the fixed indices are coarse nodes (tested): the coarse levels hold Delta U = 0 and
// re-apply the boundary conditions there, so no boundary residual enters a coarse interior node.
//
// One block only: a grid with interfaces (a block of a decomposed grid) is refused; see
// docs/fluid.md, "Multigrid", for what a decomposed grid would need.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

enum class CoarseningRule {
  every_other,         ///< every segment between fixed indices halves (an even number of intervals)
  face_unit_interval,  ///< as every_other; an odd segment ending on a face keeps one interval there
};

/// The node map of one direction between a grid and the next coarser one.
struct DirectionMap {
  int fine_n = 0;         ///< nodes of the fine direction
  bool periodic = false;  ///< periodic direction (coarse node n_c is coarse node 0 + the period)
  std::vector<int> fine;  ///< coarse node m is fine node fine[m] (all of them if not coarsened)
  /// Prolongation: fine node i = (1 - w[i]) coarse lo[i] + w[i] coarse hi[i] (w = 0 or 1/2).
  std::vector<int> lo, hi;
  std::vector<double> w;
  [[nodiscard]] int coarse_n() const { return static_cast<int>(fine.size()); }
  [[nodiscard]] bool coarsened() const { return coarse_n() < fine_n; }
};

/// The fixed indices of direction d (sorted, unique): the faces, the patch range ends and the slot
/// edges and planes; empty for a periodic direction without patch range ends inside.
[[nodiscard]] std::vector<int> fixed_indices(const StructuredGrid& g, int d);

/// The map of direction d under `rule`; a map that keeps every node (coarsened() false) when the
/// direction cannot be coarsened, with the reason in `why`.
[[nodiscard]] DirectionMap coarsen_direction(const StructuredGrid& g, int d, CoarseningRule rule, std::string& why);

/// The identity map of direction d (every node kept).
[[nodiscard]] DirectionMap identity_map(const StructuredGrid& g, int d);

/// The coarse grid of `maps`: coordinates injected, patch ranges and slot mapped to coarse
/// indices, validated. Throws std::invalid_argument when a patch end or slot edge is not a coarse
/// node, or when the grid has interfaces.
[[nodiscard]] StructuredGrid coarsen_grid(const StructuredGrid& fine, const std::array<DirectionMap, 3>& maps);

/// One level of a hierarchy: its grid and the maps from the next finer level (level 0: identity).
struct GridLevel {
  StructuredGrid grid;
  std::array<DirectionMap, 3> from_finer;
};

struct GridHierarchy {
  std::vector<GridLevel> levels;  ///< levels[0] is the fine grid
  /// Why no further level could be made: one line per direction.
  std::string stop_reason;
};

/// Coarsens `fine` level by level, each level in every direction that the rule allows and that
/// keeps a valid grid (at least 3 nodes a direction, the slot inside the block), until no direction
/// can be coarsened or `levels` levels exist. levels = 0: as many as the grid allows; levels > 0
/// more than the grid allows: std::invalid_argument saying how many it allows and why it stops.
[[nodiscard]] GridHierarchy make_grid_hierarchy(const StructuredGrid& fine, int levels, CoarseningRule rule);

/// Transfer operators between a grid (fine) and the next coarser one (coarse) of the maps, on
/// fields of `ncomp` values a node (node layout of StructuredGrid::index). The restriction
/// stencils are built once here; apply* do not allocate and run in parallel (OpenMP over coarse
/// k-planes or fine k-planes).
class GridTransfer {
 public:
  GridTransfer() = default;
  GridTransfer(const std::array<DirectionMap, 3>& maps);

  [[nodiscard]] std::array<int, 3> fine_n() const { return fine_n_; }
  [[nodiscard]] std::array<int, 3> coarse_n() const { return coarse_n_; }

  /// coarse = I (fine): the values of the coinciding fine nodes (state injection).
  void inject(const double* fine, double* coarse, int ncomp) const;
  /// coarse = I_r (fine) = I_p^T fine: the weighted sum over each coarse node's dual cell.
  void restrict_sum(const double* fine, double* coarse, int ncomp) const;
  /// fine += I_p (coarse): trilinear interpolation in index space, added to every fine node.
  void prolong_add(const double* coarse, double* fine, int ncomp) const;

 private:
  /// Restriction stencil of one direction: for coarse node m, entries [begin[m], begin[m+1]) of
  /// (fine index, weight).
  struct Stencil1d {
    std::vector<int> begin, index;
    std::vector<double> weight;
  };
  std::array<DirectionMap, 3> maps_;
  std::array<Stencil1d, 3> stencil_;
  std::array<int, 3> fine_n_{0, 0, 0}, coarse_n_{0, 0, 0};
};

}  // namespace aero::fluid
