// Decomposition into overlapping blocks (block_decomposition.hpp), in one process: the owned boxes
// partition the grid, the cut rules hold, and, the property the MPI method rests on (docs/fluid.md,
// "Parallel (MPI)"), a block solver on its extended box computes bitwise the whole grid's metrics,
// right-hand side of Eq. 3 and boundary values at every node it owns, on a deformed grid with grid
// velocities and a non-uniform state. Then converged subiterations on the blocks solve exactly
// the single-block equations, and only the lag of the interface values remains before convergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "fluid_node/core/block_decomposition.hpp"
#include "tests/fluid/bending_motion.hpp"
#include "tests/fluid/delta_case.hpp"
#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid {
namespace {

StructuredGrid coarse_grid() { return make_delta_wing_grid(testing::coarse_delta_spec()); }

void expect_partition(const BlockDecomposition& dec) {
  std::vector<int> owners(static_cast<std::size_t>(dec.n[0]) * dec.n[1] * dec.n[2], 0);
  for (int b = 0; b < dec.blocks(); ++b) {
    const IndexBox o = dec.owned(b), e = dec.extended(b);
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(o.size(d), dec.overlap + 1);
      EXPECT_LE(e.lo[static_cast<std::size_t>(d)], o.lo[static_cast<std::size_t>(d)]);
      EXPECT_GE(e.hi[static_cast<std::size_t>(d)], o.hi[static_cast<std::size_t>(d)]);
    }
    for (int k = o.lo[2]; k <= o.hi[2]; ++k)
      for (int j = o.lo[1]; j <= o.hi[1]; ++j)
        for (int i = o.lo[0]; i <= o.hi[0]; ++i) {
          ++owners[static_cast<std::size_t>(i + dec.n[0] * (j + dec.n[1] * k))];
          EXPECT_EQ(dec.owner(i, j, k), b);
        }
  }
  for (int c : owners) ASSERT_EQ(c, 1) << "every node is owned by exactly one block";
}

TEST(BlockDecomposition, OwnedBoxesPartitionTheGridAndCutsKeepOffTheSlotPlanes) {
  const StructuredGrid g = coarse_grid();
  const int kl = g.slot->k_lower;
  for (int ranks = 1; ranks <= 8; ++ranks) {
    const BlockDecomposition dec = decompose(g, ranks);
    EXPECT_EQ(dec.blocks(), ranks);
    expect_partition(dec);
    for (int c : dec.cuts[2]) EXPECT_TRUE(c <= kl - dec.overlap || c >= kl + 2 + dec.overlap) << "zeta cut " << c;
    for (int d = 0; d < 3; ++d)
      for (int c : dec.cuts[static_cast<std::size_t>(d)]) {
        EXPECT_GE(c, 3);
        EXPECT_LE(c, g.n[static_cast<std::size_t>(d)] - 3);
      }
    // Balanced: on this small grid the overlap is 3 of 31-45 nodes per cut side, so the largest
    // extended block (overlap included) is 1.17-1.44 x the mean owned block at 2-4 blocks.
    if (ranks <= 4) {
      EXPECT_LT(dec.imbalance(), 1.5) << dec.describe();
    }
    std::printf("%d ranks: %s\n", ranks, dec.describe().c_str());
    for (int b = 0; b < ranks; ++b) EXPECT_NO_THROW((void)block_grid(g, dec.extended(b))) << dec.describe();
  }
  // Two ranks: no zeta cut (it would have to stay off the slot and be uneven: 19 / 26 planes).
  EXPECT_EQ(decompose(g, 2).counts()[2], 1) << decompose(g, 2).describe();
}

TEST(BlockDecomposition, GivenCountsAndBadChoicesAreReported) {
  const StructuredGrid g = coarse_grid();
  const BlockDecomposition dec = decompose(g, 4, parse_decomposition("1x2x2"));
  EXPECT_EQ(dec.counts(), (std::array<int, 3>{1, 2, 2}));
  EXPECT_FALSE(dec.automatic);
  expect_partition(dec);
  EXPECT_NE(dec.describe().find("1x2x2 (from [fluid] decomposition): 4 blocks"), std::string::npos) << dec.describe();
  EXPECT_EQ(parse_decomposition("auto"), (std::array<int, 3>{0, 0, 0}));
  for (const char* bad : {"", "2x2", "2x2x", "0x1x2", "axbxc", "1x2x2x", "-1x1x2", "2 x1x1"})
    EXPECT_THROW((void)parse_decomposition(bad), std::invalid_argument) << bad;
  try {
    (void)decompose(g, 4, {1, 1, 2});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("product must be the rank count"), std::string::npos) << e.what();
  }
  try {
    (void)decompose(g, 64, {1, 1, 64});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be split into 64 blocks as 1x1x64"), std::string::npos) << e.what();
  }
  for (const int overlap : {kMinBlockOverlap - 1, kMaxBlockOverlap + 1}) {
    try {
      (void)decompose(g, 2, {0, 0, 0}, overlap);
      FAIL() << overlap;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("an overlap of " + std::to_string(overlap) + " layers; it must be 2 to 3"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(decompose(g, 2, {2, 1, 1}, 3).extended(0).hi[0] - decompose(g, 2, {2, 1, 1}, 3).owned(0).hi[0], 3);
}

TEST(BlockDecomposition, BlockGridKeepsFacePatchesOnlyOnTheWholeGridsFaces) {
  const StructuredGrid g = coarse_grid();
  const BlockDecomposition dec = decompose(g, 2, {1, 2, 1});
  const StructuredGrid root = block_grid(g, dec.extended(0)), tip = block_grid(g, dec.extended(1));
  EXPECT_TRUE(root.interface[1][1]);
  EXPECT_FALSE(root.interface[1][0]);
  EXPECT_TRUE(tip.interface[1][0]);
  ASSERT_TRUE(root.slot && tip.slot) << "the span cut at j = " << dec.cuts[1][0] << " runs through the planform";
  EXPECT_EQ(root.slot->j0, 0);
  EXPECT_EQ(root.slot->j1, std::min(g.slot->j1, dec.extended(0).hi[1]));
  EXPECT_EQ(tip.slot->j0, 0) << "the planform reaches the tip block's cut face";
  EXPECT_EQ(tip.slot->j1, g.slot->j1 - dec.extended(1).lo[1]);
  for (const auto& p : root.patches) EXPECT_FALSE(p.dir == 1 && p.side == 1) << "no patch on the cut face";
}

/// A smooth non-uniform state, a deformed grid and grid velocities: nothing in the comparison is
/// uniform or zero.
struct MovingCase {
  StructuredGrid grid;
  std::vector<double> gv, u, un, unm1;
};

MovingCase moving_case() {
  MovingCase c;
  c.grid = coarse_grid();
  const std::size_t np = c.grid.points();
  c.gv.resize(3 * np);
  for (std::size_t p = 0; p < np; ++p) {
    double* x = c.grid.xyz.data() + 3 * p;
    const double s = std::sin(1.3 * x[0] + 0.7 * x[1]) * std::exp(-x[2] * x[2]);
    x[2] += 0.002 * s;
    c.gv[3 * p] = 0.01 * std::cos(x[1]);
    c.gv[3 * p + 1] = 0.003 * s;
    c.gv[3 * p + 2] = 0.05 * s;
  }
  const Primitive f = free_stream(0.87, 0.02, 1.4);
  c.u.resize(kNumCons * np);
  c.un.resize(kNumCons * np);
  c.unm1.resize(kNumCons * np);
  for (std::size_t p = 0; p < np; ++p) {
    const double* x = c.grid.xyz.data() + 3 * p;
    const double w = std::sin(2.1 * x[0] - 1.1 * x[1] + 0.9 * x[2]);
    const Primitive q{f.rho * (1 + 0.05 * w), f.u + 0.04 * w, f.v - 0.01 * w, f.w + 0.03 * w, f.p * (1 + 0.07 * w)};
    to_conserved(q, 1.4, c.u.data() + kNumCons * p);
    Primitive qn = q, qm = q;
    qn.rho *= 1.001;
    qm.p *= 0.998;
    to_conserved(qn, 1.4, c.un.data() + kNumCons * p);
    to_conserved(qm, 1.4, c.unm1.data() + kNumCons * p);
  }
  return c;
}

EulerSolver solver_on(const StructuredGrid& grid, const std::vector<double>& gv, const std::vector<double>& u,
                      const std::vector<double>& un, const std::vector<double>& unm1) {
  EulerSolver s(grid, SchemeParameters{}, FreeStream{0.87, 0.02});
  s.update_metrics(gv);
  s.restore_levels(un, unm1, true);
  s.state() = u;
  return s;
}

template <class Box>
std::vector<double> slice(const std::vector<double>& whole, const std::array<int, 3>& n, const Box& box, int nc) {
  std::vector<double> out(static_cast<std::size_t>(nc) * box.points());
  copy_box_to_block(n, whole.data(), box, nc, out.data());
  return out;
}

/// A solver on the grid `bg` of extended box `e` with the moving case's fields on that box.
EulerSolver block_solver_on(const MovingCase& c, const IndexBox& e, const StructuredGrid& bg) {
  return solver_on(bg, slice(c.gv, c.grid.n, e, 3), slice(c.u, c.grid.n, e, kNumCons), slice(c.un, c.grid.n, e, kNumCons),
                   slice(c.unm1, c.grid.n, e, kNumCons));
}

TEST(BlockDecomposition, OwnedNodesGetTheWholeGridsMetricsResidualAndBoundaryValuesBitwise) {
  const MovingCase c = moving_case();
  EulerSolver whole = solver_on(c.grid, c.gv, c.u, c.un, c.unm1);
  const double dt = 0.31;
  whole.compute_residual(dt, 0.5);
  EulerSolver whole_bc = solver_on(c.grid, c.gv, c.u, c.un, c.unm1);
  whole_bc.apply_boundary_conditions();
  // Cuts in all three directions, through the planform in i and j; the least overlap the
  // right-hand side needs (2 layers: JST reaches 2 nodes, the metrics of a neighbour read the
  // coordinates 1 node further) and 3.
  for (const int overlap : {kMinBlockOverlap, kMaxBlockOverlap})
    for (const std::array<int, 3> counts : {std::array<int, 3>{2, 2, 2}, std::array<int, 3>{3, 1, 1}, std::array<int, 3>{1, 3, 1},
                                            std::array<int, 3>{1, 1, 3}}) {
      const BlockDecomposition dec = decompose(c.grid, counts[0] * counts[1] * counts[2], counts, overlap);
      for (int b = 0; b < dec.blocks(); ++b) {
        const IndexBox e = dec.extended(b), o = dec.owned(b);
        const StructuredGrid bg = block_grid(c.grid, e);
        EulerSolver blk = block_solver_on(c, e, bg);
        EulerSolver blk_bc = blk;
        // The residual with the block's own line passes (only the lines through owned nodes).
        blk.set_block(block_placement(dec, b), nullptr);
        blk.compute_residual(dt, 0.5);
        blk_bc.apply_boundary_conditions();
        std::size_t mismatches = 0, checked = 0;
        for (int k = o.lo[2]; k <= o.hi[2]; ++k)
          for (int j = o.lo[1]; j <= o.hi[1]; ++j)
            for (int i = o.lo[0]; i <= o.hi[0]; ++i) {
              const std::size_t pg = c.grid.index(i, j, k), pb = bg.index(i - e.lo[0], j - e.lo[1], k - e.lo[2]);
              for (int m = 0; m < kNumMetric; ++m) mismatches += whole.metrics().at(pg)[m] != blk.metrics().at(pb)[m];
              mismatches +=
                  std::memcmp(whole.residual().data() + kNumCons * pg, blk.residual().data() + kNumCons * pb, kNumCons * sizeof(double)) != 0;
              mismatches +=
                  std::memcmp(whole_bc.state().data() + kNumCons * pg, blk_bc.state().data() + kNumCons * pb, kNumCons * sizeof(double)) != 0;
              ++checked;
            }
        EXPECT_EQ(mismatches, 0u) << dec.describe() << ", block " << b << ": " << checked << " owned nodes compared";
      }
    }
}

TEST(BlockDecomposition, BlockLinePassesSkipOnlyRedundantWork) {
  // One subiteration on each block of a 2x2x2 decomposition, with the line passes only along the
  // lines through owned nodes (set_block's default) and along every line of the extended box
  // (BlockLines::all): the owned nodes end bitwise equal (a line through no owned node holds only
  // boundary rows of the implicit operator), the first run's line passes cover line_work() nodes
  // a direction on average, and that is less than the extended box.
  const MovingCase c = moving_case();
  const BlockDecomposition dec = decompose(c.grid, 8, {2, 2, 2});
  for (int b = 0; b < dec.blocks(); ++b) {
    const IndexBox e = dec.extended(b), o = dec.owned(b);
    const StructuredGrid bg = block_grid(c.grid, e);
    EulerSolver few = block_solver_on(c, e, bg);
    EulerSolver all = few;
    few.set_block(block_placement(dec, b), nullptr);
    all.set_block(block_placement(dec, b), nullptr, EulerSolver::BlockLines::all);
    few.subiteration(0.31, 0.05);
    all.subiteration(0.31, 0.05);
    std::size_t mismatches = 0;
    for (int k = o.lo[2]; k <= o.hi[2]; ++k)
      for (int j = o.lo[1]; j <= o.hi[1]; ++j)
        for (int i = o.lo[0]; i <= o.hi[0]; ++i) {
          const std::size_t p = bg.index(i - e.lo[0], j - e.lo[1], k - e.lo[2]);
          mismatches += std::memcmp(few.state().data() + kNumCons * p, all.state().data() + kNumCons * p, kNumCons * sizeof(double)) != 0;
        }
    EXPECT_EQ(mismatches, 0u) << "block " << b;
    EXPECT_GT(all.last_update_norm().rms, 0.0);
    std::size_t nodes = 0;
    for (int d = 0; d < 3; ++d)
      for (const LineBundle& lb : few.line_bundles(d).bundles) nodes += static_cast<std::size_t>(lb.lanes * (lb.seg.hi - lb.seg.lo + 1));
    EXPECT_DOUBLE_EQ(static_cast<double>(nodes) / 3.0, dec.line_work(b)) << "block " << b;
    EXPECT_LT(static_cast<double>(nodes) / 3.0, 0.9 * static_cast<double>(e.points())) << "block " << b;
    EXPECT_GT(static_cast<double>(nodes) / 3.0, static_cast<double>(o.points())) << "block " << b;
  }
}

}  // namespace
}  // namespace aero::fluid
