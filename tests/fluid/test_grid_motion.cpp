// Algebraic grid deformation (Melville et al. 1997, grid_motion.hpp): exactness on the wing,
// fixed outer boundaries, slot planes together, wall clustering kept, fold detection.
#include <gtest/gtest.h>

#include <cmath>

#include "grid_generation.hpp"
#include "grid_motion.hpp"

namespace aero::fluid {
namespace {

DeltaWingGridSpec small_spec() {
  DeltaWingGridSpec s;
  s.n = {41, 31, 45};
  s.surface.n_chord = 21;
  s.surface.n_span = 17;
  s.wall_spacing = 2e-3;
  return s;
}

constexpr double kRootChordM = 0.381;  // any length scale [m]: displacements are divided by it

TEST(GridMotion, ZeroDisplacementReproducesTheReferenceGrid) {
  const auto g = make_delta_wing_grid(small_spec());
  AlgebraicGridMotion mo(g, *g.slot, kRootChordM);
  StructuredGrid out = g;
  const auto chk = mo.deform(std::vector<double>(3 * static_cast<std::size_t>(mo.surface_points()), 0.0), out);
  EXPECT_EQ(out.xyz, g.xyz);
  EXPECT_DOUBLE_EQ(chk.min_jinv_ratio, 1.0);
  EXPECT_GT(chk.min_jinv, 0.0);
}

TEST(GridMotion, RigidPlungeMovesTheWingExactlyAndKeepsBoundariesFixed) {
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  AlgebraicGridMotion mo(g, s, kRootChordM);
  const double h = 0.05;  // plunge of 5% root chord
  std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
  for (int p = 0; p < mo.surface_points(); ++p) d[3 * static_cast<std::size_t>(p) + 2] = h * kRootChordM;
  StructuredGrid out = g;
  const auto chk = mo.deform(d, out);
  EXPECT_NEAR(chk.max_surface_displacement, h, 1e-15);
  EXPECT_GT(chk.min_jinv_ratio, 0.5);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t p = 3 * g.index(i, j, k);
        const double dz = out.xyz[p + 2] - g.xyz[p + 2];
        const bool boundary = i == 0 || i == g.n[0] - 1 || j == g.n[1] - 1 || k == 0 || k == g.n[2] - 1;
        if (boundary) {
          EXPECT_EQ(dz, 0.0) << "outer boundary node moved at " << i << "," << j << "," << k;
        }
        if ((k == s.k_lower || k == s.k_lower + 1) && s.covers(i, j)) {
          EXPECT_NEAR(dz, h, 1e-15);
        }
        if (j == 0) {
          EXPECT_EQ(out.xyz[p + 1], g.xyz[p + 1]) << "root node left the symmetry plane";
        }
      }
  // The two slot planes stay together everywhere (on and off the planform, into the wake).
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const std::size_t lo = 3 * g.index(i, j, s.k_lower), up = 3 * g.index(i, j, s.k_lower + 1);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR((out.xyz[up + c] - out.xyz[lo + c]) - (g.xyz[up + c] - g.xyz[lo + c]), 0.0, 1e-15);
    }
  // Clustering at the wall: the first normal spacing changes by less than 1% (cubic blend, zero
  // slope at the wall), while the far cells absorb the motion.
  const int ic = (s.i0 + s.i1) / 2, jc = (s.j0 + s.j1) / 2;
  for (int side = 0; side < 2; ++side) {
    const int k0 = side == 0 ? s.k_lower : s.k_lower + 1, k1 = side == 0 ? s.k_lower - 1 : s.k_lower + 2;
    const double ref = std::abs(g.xyz[3 * g.index(ic, jc, k0) + 2] - g.xyz[3 * g.index(ic, jc, k1) + 2]);
    const double now = std::abs(out.xyz[3 * g.index(ic, jc, k0) + 2] - out.xyz[3 * g.index(ic, jc, k1) + 2]);
    EXPECT_NEAR(now / ref, 1.0, 0.01);
  }
}

TEST(GridMotion, ExtensionIsContinuousAcrossThePlanformEdges) {
  // A pitch-like field dz = theta (x - 0.5): the first node off the leading edge, trailing edge
  // and tip continues the surface field to first order in the spacing (C1 Hermite extension).
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  AlgebraicGridMotion mo(g, s, kRootChordM);
  const double theta = 0.02;
  std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
  for (int j = s.j0; j <= s.j1; ++j)
    for (int i = s.i0; i <= s.i1; ++i) {
      const double x = g.xyz[3 * g.index(i, j, s.k_lower)];
      d[3 * static_cast<std::size_t>((i - s.i0) + mo.n_chord() * (j - s.j0)) + 2] = theta * (x - 0.5) * kRootChordM;
    }
  StructuredGrid out = g;
  mo.deform(d, out);
  const auto& dp = mo.plane_displacement();
  auto dz = [&](int i, int j) { return dp[3 * static_cast<std::size_t>(i + g.n[0] * j) + 2]; };
  auto x = [&](int i, int j) { return g.xyz[3 * g.index(i, j, s.k_lower)]; };
  for (int j = s.j0; j <= s.j1; j += 4) {
    // Leading edge: linear continuation theta (x - 0.5) up to O(h^2) of the first spacing.
    const double h_le = x(s.i0, j) - x(s.i0 - 1, j);
    EXPECT_NEAR(dz(s.i0 - 1, j), theta * (x(s.i0 - 1, j) - 0.5), 3.0 * theta * h_le * h_le / (x(s.i0, j) + 2.0) + 1e-3 * theta * h_le);
    const double h_te = x(s.i1 + 1, j) - x(s.i1, j);
    EXPECT_NEAR(dz(s.i1 + 1, j), theta * (x(s.i1 + 1, j) - 0.5), 3.0 * theta * h_te * h_te + 1e-3 * theta * h_te);
  }
  // Far boundaries: zero.
  EXPECT_EQ(dz(0, 3), 0.0);
  EXPECT_EQ(dz(g.n[0] - 1, 3), 0.0);
  EXPECT_EQ(dz(s.i0 + 2, g.n[1] - 1), 0.0);
}

TEST(GridMotion, FoldingDisplacementThrowsWithNodeAndDisplacement) {
  const auto g = make_delta_wing_grid(small_spec());
  AlgebraicGridMotion mo(g, *g.slot, kRootChordM);
  // One surface point pushed down by 3 root chords: folds the lower block.
  std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
  d[3 * static_cast<std::size_t>(5 + mo.n_chord() * 4) + 2] = -3.0 * kRootChordM;
  StructuredGrid out = g;
  try {
    mo.deform(d, out);
    FAIL() << "a folding deformation was accepted";
  } catch (const GridFoldError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("folds the grid at node ("), std::string::npos) << m;
    EXPECT_NE(m.find("node displacement"), std::string::npos) << m;
    EXPECT_NE(m.find(" m"), std::string::npos) << m;
  }
  EXPECT_THROW(mo.deform(std::vector<double>(7, 0.0), out), std::invalid_argument);
}

}  // namespace
}  // namespace aero::fluid
