// Line bundles (fluid_node/core/line_bundles.hpp): the line passes touch every node exactly once
// per direction, never difference across the wing slot, and keep the segments of the grid.
#include <gtest/gtest.h>

#include <vector>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/line_bundles.hpp"

namespace aero::fluid {
namespace {

// Every node lies in exactly one real lane segment of each direction; the lanes of a bundle are
// segments of the grid's lines (StructuredGrid::segments) with the bundle's [lo, hi]; padding
// lanes repeat the first lane.
void check_cover(const StructuredGrid& g) {
  for (int d = 0; d < 3; ++d) {
    const LineBundles lb = make_line_bundles(g, d);
    std::vector<int> hits(g.points(), 0);
    for (const LineBundle& b : lb.bundles) {
      ASSERT_GE(b.lanes, 1);
      ASSERT_LE(b.lanes, kLanes);
      for (int l = b.lanes; l < kLanes; ++l) EXPECT_EQ(b.base[static_cast<std::size_t>(l)], b.base[0]);
      for (int l = 0; l < b.lanes; ++l) {
        const std::size_t base = b.base[static_cast<std::size_t>(l)];
        ASSERT_EQ(base % (lb.stride * static_cast<std::size_t>(g.n[static_cast<std::size_t>(d)])) / lb.stride, 0u)
            << "a lane starts at line position 0";
        for (int s = b.seg.lo; s <= b.seg.hi; ++s) ++hits[base + lb.stride * static_cast<std::size_t>(s)];
      }
      if (d == 2 && g.slot) {
        // A segment never contains both slot planes of a cut column.
        for (int l = 0; l < b.lanes; ++l) {
          const std::size_t base = b.base[static_cast<std::size_t>(l)];
          const int i = static_cast<int>(base % static_cast<std::size_t>(g.n[0])),
                    j = static_cast<int>(base / static_cast<std::size_t>(g.n[0]));
          if (g.cut(i, j)) {
            EXPECT_FALSE(b.seg.lo <= g.slot->k_lower && b.seg.hi >= g.slot->k_lower + 1);
          }
        }
      }
    }
    for (std::size_t p = 0; p < hits.size(); ++p) ASSERT_EQ(hits[p], 1) << "direction " << d << " node " << p;
    // row_begin: the bundles of row b hold lines with second transverse index b (the k-plane for
    // xi and eta lines, the j-row for zeta lines); contiguous bundles are 8 neighbouring nodes.
    const int tb = d == 2 ? 1 : 2;
    const std::size_t row = d == 2 ? static_cast<std::size_t>(g.n[0]) : static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]);
    ASSERT_EQ(lb.row_begin.size(), static_cast<std::size_t>(g.n[static_cast<std::size_t>(tb)]) + 1);
    EXPECT_EQ(lb.row_begin.back(), static_cast<int>(lb.bundles.size()));
    for (int r = 0; r < g.n[static_cast<std::size_t>(tb)]; ++r)
      for (int i = lb.row_begin[static_cast<std::size_t>(r)]; i < lb.row_begin[static_cast<std::size_t>(r) + 1]; ++i) {
        const LineBundle& b = lb.bundles[static_cast<std::size_t>(i)];
        for (int l = 0; l < b.lanes; ++l) EXPECT_EQ(b.base[static_cast<std::size_t>(l)] / row, static_cast<std::size_t>(r));
        if (b.contiguous) {
          for (int l = 0; l < kLanes; ++l) EXPECT_EQ(b.base[static_cast<std::size_t>(l)], b.base[0] + static_cast<std::size_t>(l));
        }
      }
  }
}

TEST(LineBundles, DeltaWingGridEveryNodeOncePerDirectionAndNoSegmentCrossesTheSlot) {
  DeltaWingGridSpec spec;
  spec.n = {27, 19, 21};
  spec.surface.n_chord = 11;
  spec.surface.n_span = 9;
  const auto g = make_delta_wing_grid(spec);
  check_cover(g);
  // The zeta lines through the planform are two segments: bundles of three kinds.
  const LineBundles z = make_line_bundles(g, 2);
  int lower = 0, upper = 0;
  for (const auto& b : z.bundles) {
    if (b.seg.hi == g.slot->k_lower) lower += b.lanes;
    if (b.seg.lo == g.slot->k_lower + 1) upper += b.lanes;
  }
  const int cut = (g.slot->i1 - g.slot->i0 + 1) * (g.slot->j1 - g.slot->j0 + 1);
  EXPECT_EQ(lower, cut);
  EXPECT_EQ(upper, cut);
}

TEST(LineBundles, PeriodicBoxSegmentsWrap) {
  const auto g = make_periodic_box({10, 7, 5}, {1.0, 1.0, 1.0}, 0.1);
  check_cover(g);
  for (int d = 0; d < 3; ++d)
    for (const auto& b : make_line_bundles(g, d).bundles) EXPECT_EQ(b.seg.periodic, g.periodic[static_cast<std::size_t>(d)]);
}

}  // namespace
}  // namespace aero::fluid
