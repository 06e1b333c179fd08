// Algebraic grid deformation (Melville et al. 1997, grid_motion.hpp): exactness on the wing,
// fixed outer boundaries, slot planes together, wall clustering kept, fold detection.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/grid_motion.hpp"

namespace aero::fluid {
namespace {

/// The first normal spacing above and below the wing's mid-slot point changes by less than 1 %
/// from grid g to the deformed grid out.
void expect_first_wall_spacing_kept(const StructuredGrid& g, const StructuredGrid& out, const Slot& s) {
  const int ic = (s.i0 + s.i1) / 2, jc = (s.j0 + s.j1) / 2;
  for (int side = 0; side < 2; ++side) {
    const int k0 = side == 0 ? s.k_lower : s.k_lower + 1, k1 = side == 0 ? s.k_lower - 1 : s.k_lower + 2;
    const double ref = std::abs(g.xyz[3 * g.index(ic, jc, k0) + 2] - g.xyz[3 * g.index(ic, jc, k1) + 2]);
    const double now = std::abs(out.xyz[3 * g.index(ic, jc, k0) + 2] - out.xyz[3 * g.index(ic, jc, k1) + 2]);
    EXPECT_NEAR(now / ref, 1.0, 0.01) << (side == 0 ? "below" : "above") << " the wing";
  }
}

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
  expect_first_wall_spacing_kept(g, out, s);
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

DeformationOptions turn_options() {
  DeformationOptions o;
  o.kind = DeformationKind::kTurn;
  o.edge_length = 0.05;
  o.turn_length = 0.3;
  return o;
}

/// Surface displacement of a rigid rotation by `theta` about the spanwise axis through x = xa
/// (root chords), [m]: the exact field of a pitching flat plate.
std::vector<double> rigid_pitch(const StructuredGrid& g, const AlgebraicGridMotion& mo, double theta, double xa) {
  const Slot s = *g.slot;
  std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
  for (int j = s.j0; j <= s.j1; ++j)
    for (int i = s.i0; i <= s.i1; ++i) {
      const double x = g.xyz[3 * g.index(i, j, s.k_lower)] - xa;
      const std::size_t q = 3 * static_cast<std::size_t>((i - s.i0) + mo.n_chord() * (j - s.j0));
      d[q + 0] = (x * std::cos(theta) - x) * kRootChordM;
      d[q + 2] = -x * std::sin(theta) * kRootChordM;
    }
  return d;
}

TEST(GridMotionTurn, ZeroDisplacementAndRigidPlungeAreAsWithTranslation) {
  const auto g = make_delta_wing_grid(small_spec());
  AlgebraicGridMotion turn(g, *g.slot, kRootChordM, turn_options()), tr(g, *g.slot, kRootChordM);
  StructuredGrid a = g, b = g;
  turn.deform(std::vector<double>(3 * static_cast<std::size_t>(turn.surface_points()), 0.0), a);
  EXPECT_EQ(a.xyz, g.xyz);
  // A rigid plunge has the reference normal everywhere: no turn; and no slope at the edges.
  std::vector<double> d(3 * static_cast<std::size_t>(turn.surface_points()), 0.0);
  for (int p = 0; p < turn.surface_points(); ++p) d[3 * static_cast<std::size_t>(p) + 2] = 0.05 * kRootChordM;
  turn.deform(d, a);
  tr.deform(d, b);
  // On the planform the plane stays flat (no turn); off it the extension decays and tilts.
  const Slot s = *g.slot;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = s.j0; j < s.j1; ++j)
      for (int i = s.i0 + 1; i < s.i1; ++i)
        for (int c = 0; c < 3; ++c) {
          const std::size_t q = 3 * g.index(i, j, k) + static_cast<std::size_t>(c);
          ASSERT_NEAR(a.xyz[q], b.xyz[q], 1e-14) << i << "," << j << "," << k;
        }
}

TEST(GridMotionTurn, GridLinesLeaveARotatedWingAlongItsNormal) {
  // Rigid pitch by 30 deg (a tip slope of the size the large-amplitude LCO reaches): with kTurn
  // the zeta line through the mid-chord leaves the wing along the rotated normal, so the first
  // cell keeps its shape; with kTranslate it stays vertical and the cell shears by 30 deg.
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  const double theta = 30.0 * 3.14159265358979323846 / 180.0;
  AlgebraicGridMotion turn(g, s, kRootChordM, turn_options()), tr(g, s, kRootChordM);
  const auto d = rigid_pitch(g, turn, theta, 0.5);
  StructuredGrid a = g, b = g;
  turn.deform(d, a);
  tr.deform(d, b);
  const int i = (s.i0 + s.i1) / 2, j = (s.j0 + s.j1) / 2, k0 = s.k_lower + 1, k1 = s.k_lower + 2;
  auto line = [&](const StructuredGrid& G) {
    std::array<double, 3> t;
    for (int c = 0; c < 3; ++c) t[static_cast<std::size_t>(c)] = G.xyz[3 * G.index(i, j, k1) + static_cast<std::size_t>(c)] - G.xyz[3 * G.index(i, j, k0) + static_cast<std::size_t>(c)];
    const double m = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    for (auto& v : t) v /= m;
    return t;
  };
  // Rotated normal of the upper face: (sin theta, 0, cos theta) for dz = -x sin(theta).
  const auto ta = line(a), tb = line(b);
  EXPECT_NEAR(ta[0], std::sin(theta), 1e-3);
  EXPECT_NEAR(ta[2], std::cos(theta), 1e-3);
  EXPECT_NEAR(tb[0], 0.0, 1e-3);  // vertical up to the O(s^2) decay of the blend
  std::array<int, 3> at;
  EXPECT_LT(max_skew_deg(g, at), 1e-9);  // the undeformed H-H grid: zeta lines normal to the plane
  // Near the wing the turned grid keeps the cells orthogonal; the translated one is sheared by theta.
  auto skew_near_wing = [&](const StructuredGrid& G) {
    double t[3][3];
    auto X = [&](int ii, int jj, int kk, int c) { return G.xyz[3 * G.index(ii, jj, kk) + static_cast<std::size_t>(c)]; };
    for (int c = 0; c < 3; ++c) {
      t[0][c] = X(i + 1, j, k1, c) - X(i - 1, j, k1, c);
      t[1][c] = X(i, j + 1, k1, c) - X(i, j - 1, k1, c);
      t[2][c] = X(i, j, k1 + 1, c) - X(i, j, k1 - 1, c);
    }
    const double n[3] = {t[0][1] * t[1][2] - t[0][2] * t[1][1], t[0][2] * t[1][0] - t[0][0] * t[1][2], t[0][0] * t[1][1] - t[0][1] * t[1][0]};
    const double c = std::abs(n[0] * t[2][0] + n[1] * t[2][1] + n[2] * t[2][2]) /
                     (std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * std::sqrt(t[2][0] * t[2][0] + t[2][1] * t[2][1] + t[2][2] * t[2][2]));
    return std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979323846;
  };
  EXPECT_LT(skew_near_wing(a), 2.0);
  EXPECT_NEAR(skew_near_wing(b), 30.0, 1.0);
}

TEST(GridMotionTurn, ExtensionBeyondTheTipDoesNotOvershoot) {
  // Bending w = c y^2 (tip slope 2 w_tip / b): the Hermite extension lifts the planes beyond the
  // tip above the tip deflection; the bounded extension exceeds it by at most slope x l_e.
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  const double b = g.xyz[3 * g.index(s.i1, s.j1, s.k_lower) + 1];  // semispan [root chords]
  const double wtip = 0.2;                                         // [root chords]
  auto field = [&](const AlgebraicGridMotion& mo) {
    std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
    for (int j = s.j0; j <= s.j1; ++j)
      for (int i = s.i0; i <= s.i1; ++i) {
        const double y = g.xyz[3 * g.index(i, j, s.k_lower) + 1];
        d[3 * static_cast<std::size_t>((i - s.i0) + mo.n_chord() * (j - s.j0)) + 2] = wtip * (y / b) * (y / b) * kRootChordM;
      }
    return d;
  };
  AlgebraicGridMotion turn(g, s, kRootChordM, turn_options()), tr(g, s, kRootChordM);
  StructuredGrid a = g, c = g;
  turn.deform(field(turn), a);
  tr.deform(field(tr), c);
  double max_turn = 0.0, max_hermite = 0.0;
  const int i = (s.i0 + s.i1) / 2;
  for (int j = s.j1 + 1; j < g.n[1]; ++j) {
    max_turn = std::max(max_turn, turn.plane_displacement()[3 * static_cast<std::size_t>(i + g.n[0] * j) + 2]);
    max_hermite = std::max(max_hermite, tr.plane_displacement()[3 * static_cast<std::size_t>(i + g.n[0] * j) + 2]);
  }
  EXPECT_GT(max_hermite, 1.2 * wtip);  // the defect of the Hermite slope term
  const double slope = 2.0 * wtip / b;
  EXPECT_LE(max_turn, wtip + slope * turn_options().edge_length * 1.05);
  // Still C1 at the tip: the first node beyond it continues the slope to O(h^2).
  const double y1 = g.xyz[3 * g.index(i, s.j1, s.k_lower) + 1], y2 = g.xyz[3 * g.index(i, s.j1 + 1, s.k_lower) + 1];
  const double h = y2 - y1;
  const double next = turn.plane_displacement()[3 * static_cast<std::size_t>(i + g.n[0] * (s.j1 + 1)) + 2];
  EXPECT_NEAR(next, wtip + slope * h, 0.5 * slope * h);
}

}  // namespace
}  // namespace aero::fluid

namespace aero::fluid {
namespace {

DeformationOptions diffuse_options() {
  DeformationOptions o;
  o.kind = DeformationKind::kDiffuse;  // defaults: l_e = 0.05, l_r = 0.3, a = 0.75
  return o;
}

/// The fold-scan bending (after the large-amplitude regime of the 5.46 psi coupled runs):
/// inextensible bending about the root with a slope growing linearly along the arc length,
/// theta(y) = theta_t y / b with theta_t = 2 a / b (a the small-angle tip deflection [m], b the
/// semispan), i.e. a circular arc: true tip deflection b (1 - cos theta_t) / theta_t, inward tip
/// motion b (1 - sin(theta_t) / theta_t). a = 150 mm: theta_t = 75 deg, 130 mm up, 60 mm in;
/// a = 200 mm: theta_t = 100 deg, 154 mm up, 100 mm in.
std::vector<double> arc_bending(const StructuredGrid& g, const AlgebraicGridMotion& mo, double a_m) {
  const Slot s = *g.slot;
  const double b = g.xyz[3 * g.index(s.i0, s.j1, s.k_lower) + 1] * kRootChordM;  // semispan [m]
  const double theta_t = 2.0 * a_m / b;
  std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
  for (int j = s.j0; j <= s.j1; ++j)
    for (int i = s.i0; i <= s.i1; ++i) {
      const double y = g.xyz[3 * g.index(i, j, s.k_lower) + 1] * kRootChordM;
      const double th = theta_t * y / b;
      const std::size_t q = 3 * static_cast<std::size_t>((i - s.i0) + mo.n_chord() * (j - s.j0));
      // Arc of curvature theta_t / b from the root: (sin th, 1 - cos th) / kappa.
      d[q + 1] = th > 0.0 ? y * std::sin(th) / th - y : 0.0;
      d[q + 2] = th > 0.0 ? y * (1.0 - std::cos(th)) / th : 0.0;
    }
  return d;
}

TEST(GridMotionDiffuse, ZeroDisplacementReproducesTheReferenceGrid) {
  const auto g = make_delta_wing_grid(small_spec());
  AlgebraicGridMotion mo(g, *g.slot, kRootChordM, diffuse_options());
  StructuredGrid out = g;
  const auto chk = mo.deform(std::vector<double>(3 * static_cast<std::size_t>(mo.surface_points()), 0.0), out);
  EXPECT_EQ(out.xyz, g.xyz);
  EXPECT_DOUBLE_EQ(chk.min_jinv_ratio, 1.0);
}

TEST(GridMotionDiffuse, RigidPlungeMovesTheWingRegionRigidlyAndKeepsBoundariesFixed) {
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  AlgebraicGridMotion mo(g, s, kRootChordM, diffuse_options()), tr(g, s, kRootChordM);
  const double h = 0.05;  // [root chords]
  std::vector<double> d(3 * static_cast<std::size_t>(mo.surface_points()), 0.0);
  for (int p = 0; p < mo.surface_points(); ++p) d[3 * static_cast<std::size_t>(p) + 2] = h * kRootChordM;
  StructuredGrid out = g, ref_tr = g;
  const auto chk = mo.deform(d, out);
  tr.deform(d, ref_tr);
  EXPECT_GT(chk.min_jinv_ratio, 0.9);
  // Departure from the translate variant's field h00(s) h e_z (a rigid translation of the
  // near-wall cells): within 0.05 c_r of the wing over the whole planform, and within 0.3 c_r over
  // the planform nodes at least 5 nodes from its edges.
  double worst_wall = 0.0, worst_inner = 0.0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t p = 3 * g.index(i, j, k);
        const bool boundary = i == 0 || i == g.n[0] - 1 || j == g.n[1] - 1 || k == 0 || k == g.n[2] - 1;
        if (boundary) {
          for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(out.xyz[p + static_cast<std::size_t>(c)], g.xyz[p + static_cast<std::size_t>(c)]) << i << "," << j << "," << k;
          }
        }
        if (j == 0) {
          ASSERT_EQ(out.xyz[p + 1], g.xyz[p + 1]) << "root node left the symmetry plane";
        }
        if ((k == s.k_lower || k == s.k_lower + 1) && s.covers(i, j)) {
          ASSERT_NEAR(out.xyz[p + 2] - g.xyz[p + 2], h, 1e-15);
          ASSERT_EQ(out.xyz[p], g.xyz[p]);
        }
        if (!s.covers(i, j)) continue;
        const bool inner = i >= s.i0 + 5 && i <= s.i1 - 5 && j <= s.j1 - 5;
        const double z = std::abs(g.xyz[p + 2]);
        for (int c = 0; c < 3; ++c) {
          const double e = std::abs(out.xyz[p + static_cast<std::size_t>(c)] - ref_tr.xyz[p + static_cast<std::size_t>(c)]);
          if (z < 0.05) worst_wall = std::max(worst_wall, e);
          if (z < 0.3 && inner) worst_inner = std::max(worst_inner, e);
        }
      }
  std::printf("rigid plunge: departure from h00(s) h: %.2e h within 0.05 c_r, %.2e h within 0.3 c_r inside\n", worst_wall / h, worst_inner / h);
  // Measured 1.0e-3 h and 1.2e-2 h: the smoothing keeps constants exactly, and the departure is
  // the decaying extension beyond the edges, which enters over the smoothing width 0.75 z (0.22 c_r
  // at 0.3 c_r, about 5 node spacings of this planform).
  EXPECT_LT(worst_wall, 2e-3 * h);
  EXPECT_LT(worst_inner, 2e-2 * h);
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const std::size_t lo = 3 * g.index(i, j, s.k_lower), up = 3 * g.index(i, j, s.k_lower + 1);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR((out.xyz[up + static_cast<std::size_t>(c)] - out.xyz[lo + static_cast<std::size_t>(c)]) - (g.xyz[up + static_cast<std::size_t>(c)] - g.xyz[lo + static_cast<std::size_t>(c)]), 0.0, 1e-15);
    }
  // The first wall spacing is kept within 1%.
  expect_first_wall_spacing_kept(g, out, s);
}

TEST(GridMotionDiffuse, GridLinesLeaveARotatedWingAlongItsNormal) {
  // Rigid pitch by 30 deg about mid-chord: the zeta line leaves the wing along the rotated normal
  // (as with kTurn), and a linear field passes the lateral smoothing unchanged.
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  const double theta = 30.0 * 3.14159265358979323846 / 180.0;
  AlgebraicGridMotion mo(g, s, kRootChordM, diffuse_options());
  StructuredGrid a = g;
  mo.deform(rigid_pitch(g, mo, theta, 0.5), a);
  const int i = (s.i0 + s.i1) / 2, j = (s.j0 + s.j1) / 2, k0 = s.k_lower + 1, k1 = s.k_lower + 2;
  double t[3];
  for (int c = 0; c < 3; ++c) t[c] = a.xyz[3 * a.index(i, j, k1) + static_cast<std::size_t>(c)] - a.xyz[3 * a.index(i, j, k0) + static_cast<std::size_t>(c)];
  const double m = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  EXPECT_NEAR(t[0] / m, std::sin(theta), 2e-3);
  EXPECT_NEAR(t[2] / m, std::cos(theta), 2e-3);
}

TEST(GridMotionDiffuse, ArcBendingStaysValidWhereTranslateAndTurnFold) {
  // The fold scan of the large-amplitude regime (coarse grid 41x31x45, 21x17 wing points, wall
  // spacing 2e-3 c_r; arc_bending above). Measured (fold amplitude a in 10 mm steps / smallest
  // volume ratio and largest skew at a = 150 mm):
  //   translate: folds at 180 mm (node (27,16,36), above the tip) / 0.232, 74.3 deg
  //   turn l_r = 0.3: folds at 140 mm (node (5,15,8), below the wing ahead of the leading edge near
  //     the tip: the node where the coupled 5.46 psi run folded) / folded
  //   diffuse: folds at 220 mm / 0.433, 59.4 deg; 0.265 at 180 mm, 0.194 at 190 mm, 0.123 at
  //     200 mm (worst node (5,19,15), just below the plane beyond the tip ahead of the leading
  //     edge: the turn there decays over l_r while the plane flattens within l_e).
  // Asserted with a margin: diffuse valid with ratio > 0.25 at 180 mm (theta_t = 90 deg) and > 0
  // at 200 mm (theta_t = 100 deg), where the other two fold.
  const auto g = make_delta_wing_grid(small_spec());
  const Slot s = *g.slot;
  AlgebraicGridMotion df(g, s, kRootChordM, diffuse_options()), tr(g, s, kRootChordM), tu(g, s, kRootChordM, turn_options());
  StructuredGrid out = g;
  const auto c150 = df.deform(arc_bending(g, df, 0.150), out);
  std::array<int, 3> at;
  EXPECT_GT(c150.min_jinv_ratio, 0.4);
  EXPECT_LT(max_skew_deg(out, at), 62.0);
  EXPECT_GT(df.deform(arc_bending(g, df, 0.180), out).min_jinv_ratio, 0.25);
  EXPECT_GT(df.deform(arc_bending(g, df, 0.200), out).min_jinv_ratio, 0.1);
  EXPECT_THROW(tr.deform(arc_bending(g, tr, 0.200), out), GridFoldError);
  EXPECT_THROW(tu.deform(arc_bending(g, tu, 0.150), out), GridFoldError);
}

}  // namespace
}  // namespace aero::fluid
