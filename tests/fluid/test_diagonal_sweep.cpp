// The diagonal factor along one direction (fluid_node/core/diagonal_sweep.cpp) against an
// independent solve: per line, the three scalar systems of Pulliam & Chaussee (1981) assembled row
// by row from the documented bands (docs/fluid.md, "Implicit side") and solved by dense LU with
// partial pivoting, on a non-uniform state with boundary rows, cut zeta lines at the wing
// slot and periodic lines. This checks the fused, branch-free elimination with its padding rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fluid_node/core/diagonal_sweep.hpp"
#include "fluid_node/core/euler_kernels.hpp"
#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/line_bundles.hpp"
#include "fluid_node/core/metrics.hpp"

namespace aero::fluid {
namespace {

namespace k = kernels;

/// Dense n x n matrix (row-major) and Gaussian elimination with partial pivoting: x = A^-1 b for
/// the columns of b (n x nb, row-major). A and b are overwritten.
void dense_solve(int n, std::vector<double>& A, std::vector<double>& b, int nb) {
  auto a = [&](int r, int c) -> double& { return A[static_cast<std::size_t>(r * n + c)]; };
  auto y = [&](int r, int c) -> double& { return b[static_cast<std::size_t>(r * nb + c)]; };
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int r = col + 1; r < n; ++r)
      if (std::abs(a(r, col)) > std::abs(a(piv, col))) piv = r;
    for (int c = 0; c < n; ++c) std::swap(a(col, c), a(piv, c));
    for (int c = 0; c < nb; ++c) std::swap(y(col, c), y(piv, c));
    for (int r = col + 1; r < n; ++r) {
      const double f = a(r, col) / a(col, col);
      for (int c = col; c < n; ++c) a(r, c) -= f * a(col, c);
      for (int c = 0; c < nb; ++c) y(r, c) -= f * y(col, c);
    }
  }
  for (int r = n - 1; r >= 0; --r)
    for (int c = 0; c < nb; ++c) {
      double s = y(r, c);
      for (int k = r + 1; k < n; ++k) s -= a(r, k) * y(k, c);
      y(r, c) = s / a(r, r);
    }
}

struct Case {
  StructuredGrid g;
  Metrics met;
  std::vector<double> U, hJ, R;
};

// A smooth non-uniform state, h J = 2 / sum of spectral radii (0 on the boundary rows: faces and
// slot walls) and a deterministic right-hand side.
Case make_case(StructuredGrid g) {
  Case c{std::move(g), {}, {}, {}, {}};
  MetricWorkspace ws;
  compute_metrics(c.g, {}, c.met, ws);
  const std::size_t np = c.g.points();
  c.U.resize(kNumCons * np);
  c.hJ.resize(np);
  c.R.resize(kNumCons * np);
  const double gamma = 1.4;
  unsigned s = 12345u;
  auto rnd = [&s] {
    s = 1664525u * s + 1013904223u;
    return static_cast<double>(s >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;
  };
  for (std::size_t p = 0; p < np; ++p) {
    const double* x = c.g.xyz.data() + 3 * p;
    const Primitive q{1.0 + 0.1 * std::sin(x[0] + 2 * x[2]), 0.8 + 0.1 * std::cos(x[1]), 0.05 * std::sin(x[0]),
                      0.1 * std::cos(x[0] - x[2]), 1.0 / (gamma * 0.7 * 0.7) * (1.0 + 0.05 * std::sin(3 * x[0] + x[1]))};
    to_conserved(q, gamma, c.U.data() + kNumCons * p);
    for (int e = 0; e < kNumCons; ++e) c.R[kNumCons * p + static_cast<std::size_t>(e)] = rnd();
  }
  for (int kk = 0; kk < c.g.n[2]; ++kk)
    for (int j = 0; j < c.g.n[1]; ++j)
      for (int i = 0; i < c.g.n[0]; ++i) {
        const std::size_t p = c.g.index(i, j, kk);
        const std::array<int, 3> ijk{i, j, kk};
        bool bc = c.g.cut(i, j) && (kk == c.g.slot->k_lower || kk == c.g.slot->k_lower + 1);
        for (int d = 0; d < 3; ++d)
          if (!c.g.periodic[static_cast<std::size_t>(d)] &&
              (ijk[static_cast<std::size_t>(d)] == 0 || ijk[static_cast<std::size_t>(d)] == c.g.n[static_cast<std::size_t>(d)] - 1))
            bc = true;
        double ssum = 0.0;
        for (int d = 0; d < 3; ++d) {
          const auto m = c.met.direction(d);
          ssum += k::spectral_radius(c.U.data() + kNumCons * p, m.x[p], m.y[p], m.z[p], m.t[p], gamma);
        }
        c.hJ[p] = bc ? 0.0 : 2.0 / ssum;
      }
  return c;
}

// The reference: every segment of direction d solved line by line.
std::vector<double> reference_sweep(const Case& c, int d, double k2, double k4, double ci) {
  const double gamma = 1.4;
  std::vector<double> out(c.R.size(), 0.0);
  const auto m = c.met.direction(d);
  const LineBundles lb = make_line_bundles(c.g, d);
  for (const auto& b : lb.bundles)
    for (int l = 0; l < b.lanes; ++l) {
      const int n = b.seg.hi - b.seg.lo + 1;
      auto node = [&](int q) { return b.base[static_cast<std::size_t>(l)] + lb.stride * static_cast<std::size_t>(b.seg.lo + q); };
      std::vector<k::Eigensystem> e(static_cast<std::size_t>(n));
      std::vector<double> sig(static_cast<std::size_t>(n)), nu(static_cast<std::size_t>(n), 0.0);
      std::vector<bool> ident(static_cast<std::size_t>(n));
      for (int q = 0; q < n; ++q) {
        const std::size_t p = node(q);
        const double* u = c.U.data() + kNumCons * p;
        e[static_cast<std::size_t>(q)] = k::eigensystem(u[0], u[1], u[2], u[3], u[4], m.x[p], m.y[p], m.z[p], m.t[p], gamma);
        sig[static_cast<std::size_t>(q)] = std::abs(e[static_cast<std::size_t>(q)].l0) + e[static_cast<std::size_t>(q)].amag;
        ident[static_cast<std::size_t>(q)] = c.hJ[p] == 0.0 || (!b.seg.periodic && (q == 0 || q == n - 1));
      }
      for (int q = 1; q + 1 < n; ++q)
        nu[static_cast<std::size_t>(q)] = k::jst_sensor(e[static_cast<std::size_t>(q - 1)].p, e[static_cast<std::size_t>(q)].p,
                                                        e[static_cast<std::size_t>(q + 1)].p);
      // Dissipation stencil of each row from its two faces.
      std::vector<std::array<double, 5>> dis(static_cast<std::size_t>(n), {0, 0, 0, 0, 0});  // cols q-2 .. q+2
      for (int f = 0; f + 1 < n; ++f) {
        const k::JstFace jf = k::jst_face(sig[static_cast<std::size_t>(f)], sig[static_cast<std::size_t>(f + 1)],
                                          nu[static_cast<std::size_t>(f)], nu[static_cast<std::size_t>(f + 1)], k2, k4);
        auto& r0 = dis[static_cast<std::size_t>(f)];
        auto& r1 = dis[static_cast<std::size_t>(f + 1)];
        // d_{f+1/2} = e2 (x_{f+1} - x_f) - e4 (x_{f+2} - 3 x_{f+1} + 3 x_f - x_{f-1}) enters the
        // operator -(d_{q+1/2} - d_{q-1/2}) of row q: row f gets -d_{f+1/2}, row f + 1 gets +d_{f+1/2}.
        r0[1] += -jf.e4;
        r0[2] += jf.e2 + 3 * jf.e4;
        r0[3] += -jf.e2 - 3 * jf.e4;
        r0[4] += jf.e4;
        r1[0] += jf.e4;
        r1[1] += -jf.e2 - 3 * jf.e4;
        r1[2] += jf.e2 + 3 * jf.e4;
        r1[3] += -jf.e4;
      }
      // Right-hand sides in characteristic amplitudes.
      std::vector<double> rhs(static_cast<std::size_t>(7 * n));
      for (int q = 0; q < n; ++q) {
        const double* r = c.R.data() + kNumCons * node(q);
        const k::Characteristic ch = k::to_characteristic(e[static_cast<std::size_t>(q)], gamma - 1.0, r[0], r[1], r[2], r[3], r[4]);
        for (int s = 0; s < 7; ++s) rhs[static_cast<std::size_t>(7 * q + s)] = ident[static_cast<std::size_t>(q)] ? 0.0 : ch.w[s];
      }
      std::vector<double> x(static_cast<std::size_t>(7 * n));
      for (int mat = 0; mat < 3; ++mat) {
        std::vector<double> A(static_cast<std::size_t>(n * n), 0.0);
        for (int q = 0; q < n; ++q) {
          if (ident[static_cast<std::size_t>(q)]) {
            A[static_cast<std::size_t>(q * n + q)] = 1.0;
            continue;
          }
          const double h = c.hJ[node(q)], hc = ci * h;
          auto lam = [&](int r) {
            const auto& er = e[static_cast<std::size_t>(r)];
            return mat == 0 ? er.l0 : (mat == 1 ? er.l0 + er.amag : er.l0 - er.amag);
          };
          for (int o = -2; o <= 2; ++o) {
            const int col = q + o;
            if (col < 0 || col >= n) continue;  // beyond the segment: dropped (lagged when periodic)
            double a = hc * dis[static_cast<std::size_t>(q)][static_cast<std::size_t>(o + 2)];
            if (o == 0) a += 1.0;
            if (o == -1) a -= 0.5 * h * lam(col);
            if (o == 1) a += 0.5 * h * lam(col);
            A[static_cast<std::size_t>(q * n + col)] = a;
          }
        }
        const int c0 = mat == 0 ? 0 : 4 + mat, nc = mat == 0 ? 5 : 1;
        std::vector<double> b(static_cast<std::size_t>(n * nc));
        for (int q = 0; q < n; ++q)
          for (int s = 0; s < nc; ++s) b[static_cast<std::size_t>(q * nc + s)] = rhs[static_cast<std::size_t>(7 * q + c0 + s)];
        dense_solve(n, A, b, nc);
        for (int q = 0; q < n; ++q)
          for (int s = 0; s < nc; ++s) x[static_cast<std::size_t>(7 * q + c0 + s)] = b[static_cast<std::size_t>(q * nc + s)];
      }
      for (int q = 0; q < n; ++q) {
        const auto& eq = e[static_cast<std::size_t>(q)];
        double w[7];
        for (int s = 0; s < 7; ++s) w[s] = x[static_cast<std::size_t>(7 * q + s)];
        const k::Conservative du = k::from_characteristic(w, eq.vx, eq.vy, eq.vz, eq.H, eq.anx, eq.any, eq.anz, eq.aun);
        for (int s = 0; s < kNumCons; ++s) out[kNumCons * node(q) + static_cast<std::size_t>(s)] = du.c[s];
      }
    }
  return out;
}

void expect_sweep_matches_reference(const StructuredGrid& grid) {
  const double k2 = 0.5, k4 = 1.0 / 32.0, ci = 2.0;
  const Case c = make_case(grid);
  for (int d = 0; d < 3; ++d) {
    const std::vector<double> ref = reference_sweep(c, d, k2, k4, ci);
    std::vector<double> R = c.R;
    DiagonalSweepArgs a;
    const LineBundles lb = make_line_bundles(c.g, d);
    a.stride = lb.stride;
    a.U = c.U.data();
    a.m = c.met.direction(d);
    a.hJ = c.hJ.data();
    a.k2 = k2;
    a.k4 = k4;
    a.implicit_dissipation = ci;
    a.R = R.data();
    std::vector<LanePack> work(diagonal_sweep_packs(lb.max_segment));
    for (const auto& b : lb.bundles) diagonal_sweep(a, b, work.data());
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < R.size(); ++i) {
      worst = std::max(worst, std::abs(R[i] - ref[i]));
      scale = std::max(scale, std::abs(ref[i]));
    }
    EXPECT_GT(scale, 1e-3) << "direction " << d;
    EXPECT_LT(worst, 1e-12 * scale) << "direction " << d << ": largest difference " << worst << " of " << scale;
  }
}

TEST(DiagonalSweep, DeltaWingGridMatchesAnIndependentLineSolve) {
  DeltaWingGridSpec spec;
  spec.n = {27, 19, 21};
  spec.surface.n_chord = 11;
  spec.surface.n_span = 9;
  expect_sweep_matches_reference(make_delta_wing_grid(spec));
}

TEST(DiagonalSweep, PeriodicBoxMatchesAnIndependentLineSolve) {
  expect_sweep_matches_reference(make_periodic_box({13, 10, 9}, {1.0, 1.0, 1.0}, 0.1));
}

// T T^-1 = I on any conservative change (the projector form of the transforms).
TEST(DiagonalSweep, CharacteristicTransformsAreInverse) {
  const double gamma = 1.4;
  const k::Eigensystem e = k::eigensystem(1.1, 0.9, -0.2, 0.3, 2.5, 0.7, -0.4, 0.2, 0.05, gamma);
  const double r[5] = {0.3, -1.2, 0.7, 0.1, 2.0};
  const k::Characteristic ch = k::to_characteristic(e, gamma - 1.0, r[0], r[1], r[2], r[3], r[4]);
  const k::Conservative back = k::from_characteristic(ch.w, e.vx, e.vy, e.vz, e.H, e.anx, e.any, e.anz, e.aun);
  for (int c = 0; c < kNumCons; ++c) EXPECT_NEAR(back.c[c], r[c], 1e-14);
}

}  // namespace
}  // namespace aero::fluid
