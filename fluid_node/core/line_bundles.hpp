#pragma once
// The grid lines of one direction grouped into bundles of kLanes line segments that share the
// same segment [lo, hi]: every line pass (flux differences, implicit sweeps) works on a bundle at
// once, with the point-wise kernels vectorised across its lanes (SIMD across lines) and the
// bundle's working set in per-thread scratch in L1/L2.
//
// Segments are those of StructuredGrid::segments: a line is one segment, except a zeta line
// through the wing slot, which is two (lower block 0..k_lower, upper block k_lower+1..n-1), so
// nothing is differenced across the slot. A bundle never mixes segment kinds; its lanes are
// neighbouring lines of the same kind in one row (the first transverse index consecutive, the
// second fixed), so for eta and zeta lines neighbouring lanes are neighbouring nodes in memory,
// and the xi and eta bundles of a k-plane lie in that plane. A bundle with fewer than kLanes real
// lanes repeats its first lane in the others (computed, never written back).
//
// Each node lies in exactly one segment of each direction, so the bundles of a direction write
// disjoint nodes and can run in any order and on any thread. A domain decomposition builds the
// bundles of its block's lines and calls the same passes; a block keeps only the lines through
// its owned nodes (`within`: the lines whose transverse indices lie in the box), since the other
// lines of its extended box carry no owned node's right-hand side or correction.
#include <array>
#include <cstddef>
#include <vector>

#include "fluid_node/core/block_decomposition.hpp"
#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

/// Lines per bundle: 8 doubles = one 64-byte cache line = one AVX-512 register.
inline constexpr int kLanes = 8;

/// Put before a loop over the lanes of a bundle: the lanes are independent lines. (GCC's ivdep,
/// not `omp simd`: the latter turns the kernels' small return structs into per-lane arrays in
/// memory and leaves their selects as branches, which defeats the vectoriser.)
#if defined(__clang__)
#define AERO_LANE_LOOP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define AERO_LANE_LOOP _Pragma("GCC ivdep")
#else
#define AERO_LANE_LOOP
#endif

/// kLanes doubles, one per lane, aligned so that a lane loop is one aligned vector operation.
struct alignas(64) LanePack {
  double v[kLanes];
};

/// Prefetch hint for the data of every lane at line offset `off` (ncomp doubles per node): the
/// lines of a bundle in eta and zeta are far apart in memory (a node stride of n_i or n_i n_j
/// nodes), where the hardware prefetchers do not follow.
#define AERO_PREFETCH_LANES(array, ncomp, bundle, off, rw)                                                     \
  do {                                                                                                         \
    for (int pl_ = 0; pl_ < kLanes; ++pl_)                                                                     \
      __builtin_prefetch((array) + (ncomp) * ((bundle).base[static_cast<std::size_t>(pl_)] + (off)), (rw), 3); \
  } while (0)

struct LineBundle {
  Segment seg;                             ///< the segment of every lane (nodes lo..hi of the line)
  int lanes = 0;                           ///< real lanes, 1..kLanes
  std::array<std::size_t, kLanes> base{};  ///< node index of line position 0 of each lane
  /// base[l] = base[0] + l for all kLanes lanes (eta and zeta lines away from row ends and
  /// planform edges): the lanes' nodes are neighbours, so per-node arrays load as vectors.
  bool contiguous = false;
};

/// The bundles of the lines along one direction.
struct LineBundles {
  int dir = 0;
  std::size_t stride = 1;  ///< node-index distance between neighbours along the line
  int max_segment = 0;     ///< most nodes of one segment
  std::vector<LineBundle> bundles;
  /// bundles[row_begin[b] .. row_begin[b + 1]) are the lines with second transverse index b (the
  /// k-plane b for xi and eta lines, the j-row b for zeta lines); nb + 1 entries.
  std::vector<int> row_begin;
  /// work_before[i] = nodes of the segments of bundles 0..i-1 (nb + 1 entries): for splitting the
  /// bundles among threads by work (the cut zeta lines' bundles are half as long).
  std::vector<std::size_t> work_before;
};

/// The bundles of the lines along `dir`; with `within`, only the lines whose two transverse indices
/// lie in that box (its range along `dir` is not used): row_begin still has a row for every
/// transverse index, empty outside the box.
[[nodiscard]] LineBundles make_line_bundles(const StructuredGrid& grid, int dir, const IndexBox* within = nullptr);

}  // namespace aero::fluid
