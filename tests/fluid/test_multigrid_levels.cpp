// Multigrid grid levels and transfer operators (fluid_node/core/multigrid_levels.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/metrics.hpp"
#include "fluid_node/core/multigrid_levels.hpp"

namespace aero::fluid {
namespace {

/// The delta wing of configs/ with n nodes and the case's wing-surface points.
StructuredGrid delta_grid(std::array<int, 3> n, int n_chord, int n_span) {
  DeltaWingGridSpec s;
  s.n = n;
  s.surface.n_chord = n_chord;
  s.surface.n_span = n_span;
  return make_delta_wing_grid(s);
}

/// A Cartesian box stretched smoothly and separably: x = X(i), y = Y(j), z = Z(k), far field on
/// every face (with the +x face split into two patches at j = split, to map a partial range).
StructuredGrid stretched_box(std::array<int, 3> n, int split) {
  StructuredGrid g;
  g.n = n;
  g.xyz.resize(3 * g.points());
  auto f = [](int m, int nn, double beta, double len) { return len * std::sinh(beta * m / (nn - 1)) / std::sinh(beta); };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        double* x = g.xyz.data() + 3 * g.index(i, j, k);
        x[0] = f(i, n[0], 1.5, 2.0);
        x[1] = f(j, n[1], 0.8, 1.0);
        x[2] = f(k, n[2], 2.5, 3.0);
      }
  g.patches = {{BcType::farfield, 0, 0, {0, 0}, {-1, -1}},
               {BcType::farfield, 0, 1, {0, 0}, {split, -1}},
               {BcType::extrapolation, 0, 1, {split + 1, 0}, {-1, -1}},
               {BcType::farfield, 1, 0, {0, 0}, {-1, -1}},
               {BcType::farfield, 1, 1, {0, 0}, {-1, -1}},
               {BcType::farfield, 2, 0, {0, 0}, {-1, -1}},
               {BcType::farfield, 2, 1, {0, 0}, {-1, -1}}};
  g.validate();
  return g;
}

/// 1 at the nodes the solver sets by boundary conditions (non-periodic faces, slot walls).
std::vector<double> boundary_indicator(const StructuredGrid& g) {
  std::vector<double> b(g.points(), 0.0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::array<int, 3> q{i, j, k};
        bool face = false;
        for (std::size_t d = 0; d < 3; ++d)
          if (!g.periodic[d] && (q[d] == 0 || q[d] == g.n[d] - 1)) face = true;
        if (g.cut(i, j) && (k == g.slot->k_lower || k == g.slot->k_lower + 1)) face = true;
        b[g.index(i, j, k)] = face ? 1.0 : 0.0;
      }
  return b;
}

std::string dims(const StructuredGrid& g) {
  return std::to_string(g.n[0]) + "x" + std::to_string(g.n[1]) + "x" + std::to_string(g.n[2]);
}

// The level counts of the three delta grids of configs/. Reference: the coarsening rule applied
// by hand to the fixed indices (coarse: i_le = 10, i_te = 30, j_tip = 16, k_lower = 21; medium:
// 20, 50, 28, 39; baseline: 40, 100, 60, 79; delta_wing_indices). every_other never coarsens
// zeta (the lower block 0..k_lower has an odd number of intervals on all three); in xi and eta
// it stops where a segment between the wing's edges turns odd (coarse 21 nodes: 0..5..15..20).
// face_unit_interval coarsens zeta too; xi stops at 12 (coarse) or 36 nodes (medium, baseline),
// where the segment between the leading and trailing edges turns odd (5 or 15 intervals), and
// the last levels coarsen eta and zeta only, until the slot would come within two planes of a
// face (12x3x6 -> zeta 4 nodes).
TEST(MultigridLevels, DeltaWingGridsLevelCounts) {
  struct Case {
    std::array<int, 3> n;
    int nc, ns;
    std::vector<std::string> every_other, face_unit;
  };
  const std::vector<Case> cases = {
      {{41, 31, 45}, 21, 17, {"41x31x45", "21x16x45"}, {"41x31x45", "21x16x24", "12x9x14", "12x5x8", "12x3x6"}},
      {{71, 55, 81}, 31, 29, {"71x55x81", "36x28x81"}, {"71x55x81", "36x28x42", "36x15x22", "36x9x12", "36x5x8", "36x3x6"}},
      {{141, 109, 161}, 61, 61, {"141x109x161", "71x55x161", "36x28x161"}, {"141x109x161", "71x55x82", "36x28x42", "36x15x22", "36x8x12", "36x5x8", "36x3x6"}},
  };
  for (const auto& c : cases) {
    const StructuredGrid g = delta_grid(c.n, c.nc, c.ns);
    for (const auto rule : {CoarseningRule::every_other, CoarseningRule::face_unit_interval}) {
      const auto h = make_grid_hierarchy(g, 0, rule);
      std::vector<std::string> got;
      for (const auto& l : h.levels) got.push_back(dims(l.grid));
      const auto& want = rule == CoarseningRule::every_other ? c.every_other : c.face_unit;
      std::cout << dims(g) << (rule == CoarseningRule::every_other ? " every_other: " : " face_unit_interval: ");
      for (const auto& s : got) std::cout << s << " ";
      std::cout << "\n  stops: " << h.stop_reason;
      EXPECT_EQ(got, want) << dims(g);
      EXPECT_FALSE(h.stop_reason.empty());
    }
  }
}

TEST(MultigridLevels, AskingForMoreLevelsThanTheGridAllowsSaysWhy) {
  const StructuredGrid g = delta_grid({41, 31, 45}, 21, 17);
  try {
    (void)make_grid_hierarchy(g, 3, CoarseningRule::every_other);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("allows 2 level(s), asked for 3"), std::string::npos) << m;
    EXPECT_NE(m.find("zeta (k): the segment 0..21 between fixed indices has 21 intervals (odd)"), std::string::npos) << m;
  }
  EXPECT_EQ(make_grid_hierarchy(g, 2, CoarseningRule::every_other).levels.size(), 2u);
}

TEST(MultigridLevels, SlotAndPatchRangesMapToTheCoincidingCoarseNodes) {
  const StructuredGrid g = delta_grid({41, 31, 45}, 21, 17);
  const auto h = make_grid_hierarchy(g, 0, CoarseningRule::face_unit_interval);
  ASSERT_GE(h.levels.size(), 3u);
  for (std::size_t l = 1; l < h.levels.size(); ++l) {
    const StructuredGrid &c = h.levels[l].grid, &f = h.levels[l - 1].grid;
    const auto& m = h.levels[l].from_finer;
    ASSERT_TRUE(c.slot.has_value());
    EXPECT_EQ(m[0].fine[static_cast<std::size_t>(c.slot->i0)], f.slot->i0);
    EXPECT_EQ(m[0].fine[static_cast<std::size_t>(c.slot->i1)], f.slot->i1);
    EXPECT_EQ(m[1].fine[static_cast<std::size_t>(c.slot->j0)], f.slot->j0);
    EXPECT_EQ(m[1].fine[static_cast<std::size_t>(c.slot->j1)], f.slot->j1);
    EXPECT_EQ(m[2].fine[static_cast<std::size_t>(c.slot->k_lower)], f.slot->k_lower);
    EXPECT_EQ(m[2].fine[static_cast<std::size_t>(c.slot->k_lower) + 1], f.slot->k_lower + 1);
    // The coordinates are the fine ones (injection).
    for (int k = 0; k < c.n[2]; ++k)
      for (int j = 0; j < c.n[1]; ++j)
        for (int i = 0; i < c.n[0]; ++i)
          for (int x = 0; x < 3; ++x)
            ASSERT_EQ(c.xyz[3 * c.index(i, j, k) + static_cast<std::size_t>(x)],
                      f.xyz[3 * f.index(m[0].fine[static_cast<std::size_t>(i)], m[1].fine[static_cast<std::size_t>(j)],
                                        m[2].fine[static_cast<std::size_t>(k)]) +
                            static_cast<std::size_t>(x)]);
  }
  // Level 1 by hand: the wing's 21 x 17 points become 11 x 9 (i 10..30 -> 5..15, j 0..16 -> 0..8);
  // zeta keeps the unit interval at the lower face: 0, 1, 3, ..., 21 | 22, 24, ..., 44 -> k_lower 11.
  const Slot& s1 = *h.levels[1].grid.slot;
  EXPECT_EQ(std::vector<int>({s1.i0, s1.i1, s1.j0, s1.j1, s1.k_lower}), std::vector<int>({5, 15, 0, 8, 11}));
  EXPECT_EQ(h.levels[1].from_finer[2].fine[1], 1);
  EXPECT_EQ(h.levels[1].from_finer[2].fine[2], 3);

  // A partial patch: the +x face split into j = 0..8 and 9..17 (fixed indices 0, 8, 9, 17 in j)
  // maps to the coarse ranges 0..4 and 5..9 (coarse j: 0, 2, 4, 6, 8, 9, 11, 13, 15, 17).
  const StructuredGrid b = stretched_box({17, 18, 9}, 8);
  const auto hb = make_grid_hierarchy(b, 2, CoarseningRule::every_other);
  const StructuredGrid& cb = hb.levels[1].grid;
  EXPECT_EQ(cb.n, (std::array<int, 3>{9, 10, 5}));
  ASSERT_EQ(cb.patches.size(), b.patches.size());
  EXPECT_EQ(cb.patches[1].lo, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(cb.patches[1].hi, (std::array<int, 2>{4, -1}));
  EXPECT_EQ(cb.patches[2].lo, (std::array<int, 2>{5, 0}));
  EXPECT_EQ(cb.patches[2].hi, (std::array<int, 2>{-1, -1}));
  // Split at an odd index instead (0..7 | 8..17: segments of 7 and 9 intervals): no coarsening
  // in eta, and the reason names the segment.
  std::string why;
  const DirectionMap odd = coarsen_direction(stretched_box({17, 18, 9}, 7), 1, CoarseningRule::every_other, why);
  EXPECT_FALSE(odd.coarsened());
  EXPECT_EQ(why, "eta (j): the segment 0..7 between fixed indices has 7 intervals (odd)");
}

// I_p is trilinear interpolation in the fine index: exact for every field linear in (i, j, k),
// also across the unit intervals of face_unit_interval.
TEST(MultigridTransfer, ProlongationExactForFieldsLinearInTheIndices) {
  const StructuredGrid g = delta_grid({41, 31, 45}, 21, 17);
  const auto h = make_grid_hierarchy(g, 0, CoarseningRule::face_unit_interval);
  for (std::size_t l = 1; l < h.levels.size(); ++l) {
    const auto& m = h.levels[l].from_finer;
    const GridTransfer t(m);
    const StructuredGrid &c = h.levels[l].grid, &f = h.levels[l - 1].grid;
    auto field = [](double i, double j, double k, int comp) { return 0.3 + comp + 1.25 * i - 0.5 * j + 0.125 * k * (comp + 1); };
    std::vector<double> uc(2 * c.points()), uf(2 * f.points(), 1.0);
    for (int k = 0; k < c.n[2]; ++k)
      for (int j = 0; j < c.n[1]; ++j)
        for (int i = 0; i < c.n[0]; ++i)
          for (int comp = 0; comp < 2; ++comp)
            uc[2 * c.index(i, j, k) + static_cast<std::size_t>(comp)] =
                field(m[0].fine[static_cast<std::size_t>(i)], m[1].fine[static_cast<std::size_t>(j)], m[2].fine[static_cast<std::size_t>(k)], comp);
    t.prolong_add(uc.data(), uf.data(), 2);  // adds to 1
    double worst = 0.0;
    for (int k = 0; k < f.n[2]; ++k)
      for (int j = 0; j < f.n[1]; ++j)
        for (int i = 0; i < f.n[0]; ++i)
          for (int comp = 0; comp < 2; ++comp)
            worst = std::max(worst, std::abs(uf[2 * f.index(i, j, k) + static_cast<std::size_t>(comp)] - 1.0 - field(i, j, k, comp)));
    EXPECT_LT(worst, 1e-12) << "level " << l;
  }
}

// I_r = I_p^T: restricting a constant c gives c times the coarse node's dual cell in fine index
// units, prod_d (f[m+1] - f[m-1]) / 2 (8 c inside a uniformly halved region, 1.5 per direction
// next to a unit interval); a field linear in the indices restricts to that volume times its
// value at the coarse node where the stencil is symmetric. At a face the stencil is truncated
// (weights 1 and 1/2: 1.5 per direction). I_p^T exactly: <I_r a, b> = <a, I_p b>.
TEST(MultigridTransfer, RestrictionOfConstantAndLinearFieldsAndTranspose) {
  const StructuredGrid g = delta_grid({41, 31, 45}, 21, 17);
  const auto h = make_grid_hierarchy(g, 0, CoarseningRule::face_unit_interval);
  for (std::size_t l = 1; l < h.levels.size(); ++l) {
    const auto& m = h.levels[l].from_finer;
    const GridTransfer t(m);
    const StructuredGrid &c = h.levels[l].grid, &f = h.levels[l - 1].grid;
    std::vector<double> one(f.points(), 1.0), lin(f.points()), rc(c.points()), rl(c.points());
    for (int k = 0; k < f.n[2]; ++k)
      for (int j = 0; j < f.n[1]; ++j)
        for (int i = 0; i < f.n[0]; ++i) lin[f.index(i, j, k)] = 2.0 + 0.5 * i - 0.25 * j + 0.75 * k;
    t.restrict_sum(one.data(), rc.data(), 1);
    t.restrict_sum(lin.data(), rl.data(), 1);
    auto half_width = [&](int d, int q) {
      const auto& fm = m[static_cast<std::size_t>(d)].fine;
      const int nq = static_cast<int>(fm.size());
      if (nq == m[static_cast<std::size_t>(d)].fine_n) return std::pair{1.0, true};  // not coarsened
      if (q == 0) return std::pair{fm[1] - fm[0] == 2 ? 1.5 : 1.0, false};
      if (q == nq - 1) return std::pair{fm[static_cast<std::size_t>(q)] - fm[static_cast<std::size_t>(q) - 1] == 2 ? 1.5 : 1.0, false};
      const int left = fm[static_cast<std::size_t>(q)] - fm[static_cast<std::size_t>(q) - 1];
      const int right = fm[static_cast<std::size_t>(q) + 1] - fm[static_cast<std::size_t>(q)];
      return std::pair{0.5 * (left + right), left == right};
    };
    for (int k = 0; k < c.n[2]; ++k)
      for (int j = 0; j < c.n[1]; ++j)
        for (int i = 0; i < c.n[0]; ++i) {
          const auto [wi, si] = half_width(0, i);
          const auto [wj, sj] = half_width(1, j);
          const auto [wk, sk] = half_width(2, k);
          const std::size_t p = c.index(i, j, k);
          ASSERT_NEAR(rc[p], wi * wj * wk, 1e-13) << "level " << l << " node " << i << "," << j << "," << k;
          if (si && sj && sk) {
            const double v = 2.0 + 0.5 * m[0].fine[static_cast<std::size_t>(i)] - 0.25 * m[1].fine[static_cast<std::size_t>(j)] +
                             0.75 * m[2].fine[static_cast<std::size_t>(k)];
            ASSERT_NEAR(rl[p], wi * wj * wk * v, 1e-12) << "level " << l << " node " << i << "," << j << "," << k;
          }
        }
    // Transpose: <I_r a, b>_c = <a, I_p b>_f for two arbitrary fields.
    std::vector<double> a(f.points()), b(c.points()), pb(f.points(), 0.0), ra(c.points());
    for (std::size_t p = 0; p < a.size(); ++p) a[p] = std::sin(0.37 * static_cast<double>(p));
    for (std::size_t p = 0; p < b.size(); ++p) b[p] = std::cos(0.21 * static_cast<double>(p));
    t.restrict_sum(a.data(), ra.data(), 1);
    t.prolong_add(b.data(), pb.data(), 1);
    double lhs = 0.0, rhs = 0.0;
    for (std::size_t p = 0; p < b.size(); ++p) lhs += ra[p] * b[p];
    for (std::size_t p = 0; p < a.size(); ++p) rhs += a[p] * pb[p];
    EXPECT_NEAR(lhs, rhs, 1e-10 * std::abs(rhs)) << "level " << l;
  }
}

// A fine boundary node (face or slot wall) feeds only coarse boundary nodes, so no boundary
// residual reaches a coarse interior node.
TEST(MultigridTransfer, FineBoundaryNodesFeedOnlyCoarseBoundaryNodes) {
  const StructuredGrid g = delta_grid({41, 31, 45}, 21, 17);
  const auto h = make_grid_hierarchy(g, 0, CoarseningRule::face_unit_interval);
  for (std::size_t l = 1; l < h.levels.size(); ++l) {
    const GridTransfer t(h.levels[l].from_finer);
    const auto bf = boundary_indicator(h.levels[l - 1].grid), bc = boundary_indicator(h.levels[l].grid);
    std::vector<double> r(bc.size());
    t.restrict_sum(bf.data(), r.data(), 1);
    for (std::size_t p = 0; p < r.size(); ++p)
      if (bc[p] == 0.0) {
        ASSERT_EQ(r[p], 0.0) << "level " << l << " coarse interior node " << p;
      }
  }
}

// The coarse grid is a grid of its own: on the separably stretched box its metrics are those of
// the coarse coordinates, 1/J = x_xi y_eta z_zeta with central differences over the coarse
// neighbours (exact for a separable Cartesian grid, Thomas & Lombard's form), i.e. about 8 times
// the fine 1/J at the same point.
TEST(MultigridLevels, CoarseMetricsOfAStretchedGrid) {
  const StructuredGrid b = stretched_box({17, 18, 9}, 8);
  const auto h = make_grid_hierarchy(b, 2, CoarseningRule::every_other);
  const StructuredGrid& c = h.levels[1].grid;
  Metrics mc;
  MetricWorkspace ws;
  compute_metrics(c, {}, mc, ws);
  auto coord = [&](int d, int q) {
    return c.xyz[3 * c.index(d == 0 ? q : 1, d == 1 ? q : 1, d == 2 ? q : 1) + static_cast<std::size_t>(d)];
  };
  for (int k = 1; k < c.n[2] - 1; ++k)
    for (int j = 1; j < c.n[1] - 1; ++j)
      for (int i = 1; i < c.n[0] - 1; ++i) {
        const double xi = 0.5 * (coord(0, i + 1) - coord(0, i - 1)), ye = 0.5 * (coord(1, j + 1) - coord(1, j - 1)),
                     zz = 0.5 * (coord(2, k + 1) - coord(2, k - 1));
        const NodeMetrics q = mc.at(c.index(i, j, k));
        ASSERT_NEAR(q[kJinv], xi * ye * zz, 1e-14 * xi * ye * zz) << i << "," << j << "," << k;
        ASSERT_NEAR(q[kXiX], ye * zz, 1e-14 * ye * zz);
        ASSERT_NEAR(q[kEtaY], xi * zz, 1e-14 * xi * zz);
        ASSERT_NEAR(q[kZetaZ], xi * ye, 1e-14 * xi * ye);
        ASSERT_NEAR(q[kXiY], 0.0, 1e-15);
      }
}

}  // namespace
}  // namespace aero::fluid
