#include "fluid_node/core/diagonal_sweep.hpp"

#include "fluid_node/core/euler_kernels.hpp"

namespace aero::fluid {

namespace k = kernels;

/// Line positions ahead of the gather at which the node data are prefetched.
constexpr int kPrefetchAhead = 4;

std::size_t diagonal_sweep_packs(int m) { return 29 * static_cast<std::size_t>(m + 4) + 8; }

namespace {

/// The bundle's lanes are neighbouring nodes (Contiguous) or anywhere (node = base[l] + offset).
template <bool Contiguous>
void diagonal_sweep_lanes(const DiagonalSweepArgs& a, const LineBundle& b, LanePack* work) {
  constexpr int NC = kNumCons;
  auto lane_node = [&b](int l, std::size_t off) {
    if constexpr (Contiguous) return b.base[0] + off + static_cast<std::size_t>(l);
    else return b.base[static_cast<std::size_t>(l)] + off;
  };
  const Segment& seg = b.seg;
  const int m = seg.hi - seg.lo + 1;
  const double gamma = a.gamma, gm1 = gamma - 1.0, k2 = a.k2, k4 = a.k4, ci = a.implicit_dissipation;
  // Every array has rows -2..m+1 (row q at q + 2): the padding rows are zero, so the elimination
  // and back substitution need no branches at the segment ends.
  const int rows = m + 4;
  LanePack* w = work + 7 * 2;         // 7 per node: P0 dU (5), c+, c-
  LanePack* bt = w + 7 * (rows - 2);  // 8 per node: vx, vy, vz, H, a nx, a ny, a nz, a u.n (for T)
  LanePack* l0 = bt + 8 * rows;       // lambda0
  LanePack* am = l0 + rows;           // a |grad xi| / J: lambda+- = lambda0 +- am
  LanePack* hj = am + rows;           // row scale, -1 on identity rows
  LanePack* p = hj + rows;            // pressure
  LanePack* sig = p + rows;           // spectral radius
  LanePack* nu = sig + rows;          // JST sensor (0 at the segment ends)
  LanePack* e2 = nu + rows + 2;       // s eps2 at face q+1/2
  LanePack* e4 = e2 + rows;           // s eps4 at face q+1/2
  LanePack* dP = e4 + rows + 3 * 2;   // 3 per node: eliminated d band of the three systems
  LanePack* eP = dP + 3 * rows;       // 3 per node: eliminated e band
  const LanePack zero{};
  for (int c = 0; c < 7; ++c) w[7 * -2 + c] = w[7 * -1 + c] = w[7 * m + c] = w[7 * (m + 1) + c] = zero;
  for (int c = 0; c < 3; ++c) dP[3 * -2 + c] = dP[3 * -1 + c] = eP[3 * -2 + c] = eP[3 * -1 + c] = zero;
  l0[m] = am[m] = l0[-1] = am[-1] = zero;
  e2[-1] = e4[-1] = e2[m - 1] = e4[m - 1] = zero;

  // Node quantities and T^-1 of the right-hand side.
  int any = 0;
  for (int q = 0; q < m; ++q) {
    const std::size_t off = a.stride * static_cast<std::size_t>(seg.lo + q);
    const bool seg_end = !seg.periodic && (q == 0 || q == m - 1);
    // Gather the lanes' node data (state, right-hand side, metrics, row scale).
    if (q + kPrefetchAhead < m) {
      const std::size_t ahead = off + kPrefetchAhead * a.stride;
      AERO_PREFETCH_LANES(a.U, NC, b, ahead, 0);
      AERO_PREFETCH_LANES(a.R, NC, b, ahead, 1);
      AERO_PREFETCH_LANES(a.m.x, 1, b, ahead, 0);
      AERO_PREFETCH_LANES(a.m.y, 1, b, ahead, 0);
      AERO_PREFETCH_LANES(a.m.z, 1, b, ahead, 0);
      AERO_PREFETCH_LANES(a.m.t, 1, b, ahead, 0);
      AERO_PREFETCH_LANES(a.hJ, 1, b, ahead, 0);
    }
    LanePack g[2 * NC + 5];
    for (int l = 0; l < kLanes; ++l) {
      const std::size_t node = lane_node(l, off);
      const double* u = a.U + NC * node;
      const double* r = a.R + NC * node;
      for (int c = 0; c < NC; ++c) {
        g[c].v[l] = u[c];
        g[NC + c].v[l] = r[c];
      }
    }
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const std::size_t node = lane_node(l, off);
      g[2 * NC].v[l] = a.m.x[node];
      g[2 * NC + 1].v[l] = a.m.y[node];
      g[2 * NC + 2].v[l] = a.m.z[node];
      g[2 * NC + 3].v[l] = a.m.t[node];
      g[2 * NC + 4].v[l] = a.hJ[node];
    }
    int row_any = 0;
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const double mx = g[2 * NC].v[l], my = g[2 * NC + 1].v[l], mz = g[2 * NC + 2].v[l], mt = g[2 * NC + 3].v[l];
      const k::Eigensystem e = k::eigensystem(g[kRho].v[l], g[kMomX].v[l], g[kMomY].v[l], g[kMomZ].v[l], g[kEnergy].v[l],
                                              mx, my, mz, mt, gamma);
      p[q].v[l] = e.p;
      l0[q].v[l] = e.l0;
      am[q].v[l] = e.amag;
      sig[q].v[l] = k::spectral_radius(e.l0, e.a, e.mag);
      bt[8 * q + 0].v[l] = e.vx;
      bt[8 * q + 1].v[l] = e.vy;
      bt[8 * q + 2].v[l] = e.vz;
      bt[8 * q + 3].v[l] = e.H;
      bt[8 * q + 4].v[l] = e.anx;
      bt[8 * q + 5].v[l] = e.any;
      bt[8 * q + 6].v[l] = e.anz;
      bt[8 * q + 7].v[l] = e.aun;
      const double hJ = g[2 * NC + 4].v[l];
      const bool bcn = seg_end || !(hJ > 0.0);
      hj[q].v[l] = bcn ? -1.0 : hJ;
      const k::Characteristic ch =
          k::to_characteristic(e, gm1, g[NC].v[l], g[NC + 1].v[l], g[NC + 2].v[l], g[NC + 3].v[l], g[NC + 4].v[l]);
#pragma GCC unroll 7
      for (int c = 0; c < 7; ++c) w[7 * q + c].v[l] = bcn ? 0.0 : ch.w[c];
      row_any |= bcn ? 0 : 1;
    }
    any |= row_any;
  }
  if (!any) {  // only identity rows: dU = 0
    for (int q = 0; q < m; ++q) {
      const std::size_t off = a.stride * static_cast<std::size_t>(seg.lo + q);
      for (int l = 0; l < b.lanes; ++l) {
        double* r = a.R + NC * lane_node(l, off);
        for (int c = 0; c < NC; ++c) r[c] = 0.0;
      }
    }
    return;
  }

  // JST sensor inside the segment and the frozen dissipation coefficients of the faces q+1/2.
  for (int q = 0; q < m; ++q) {
    const bool inner = q > 0 && q < m - 1;
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const double s = k::jst_sensor(p[q - 1].v[l], p[q].v[l], p[q + 1].v[l]);  // rows -1 and m: padding
      nu[q].v[l] = inner ? s : 0.0;
    }
  }
  for (int q = 0; q + 1 < m; ++q) {
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const k::JstFace jf = k::jst_face(sig[q].v[l], sig[q + 1].v[l], nu[q].v[l], nu[q + 1].v[l], k2, k4);
      e2[q].v[l] = jf.e2;
      e4[q].v[l] = jf.e4;
    }
  }

  // Forward elimination of the three pentadiagonal systems (Gaussian elimination without
  // pivoting: the operators are diagonally dominant), row by row. Row q of system `mat`:
  //   a x_{q-2} + b x_{q-1} + c x_q + d x_{q+1} + e x_{q+2} = rhs,
  //   a = hc E4m, b = -hc (E2m + 3 E4m + E4p) - h lambda_{q-1} / 2, c = 1 + hc (E2m + 3 E4m + E2p + 3 E4p),
  //   d = -hc (E4m + E2p + 3 E4p) + h lambda_{q+1} / 2, e = hc E4p,
  // hc = c_imp h, (E2m, E4m) and (E2p, E4p) the coefficients of the faces q-1/2 and q+1/2; the
  // bands that would reach beyond the segment are dropped; an identity row is c = 1.
  for (int q = 0; q < m; ++q) {
    const bool has_m1 = q >= 1, has_m2 = q >= 2, has_p1 = q + 1 < m, has_p2 = q + 2 < m;
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const double h = hj[q].v[l];
      const bool ident = h < 0.0;
      const double hc = h * ci;
      const double E2m = e2[q - 1].v[l], E4m = e4[q - 1].v[l], E2p = e2[q].v[l], E4p = e4[q].v[l];
      const double Cm = E2m + 3.0 * E4m, Cp = E2p + 3.0 * E4p;
      const double A = ident || !has_m2 ? 0.0 : hc * E4m;
      const double E = ident || !has_p2 ? 0.0 : hc * E4p;
      const double C0 = ident ? 1.0 : 1.0 + hc * (Cm + Cp);
      const double Bd = hc * (-Cm - E4p), Dd = hc * (-E4m - Cp);
      const double lm0 = l0[q - 1].v[l], lmA = am[q - 1].v[l], lp0 = l0[q + 1].v[l], lpA = am[q + 1].v[l];
#pragma GCC unroll 3
      for (int mat = 0; mat < 3; ++mat) {
        const double lam_m = mat == 0 ? lm0 : (mat == 1 ? lm0 + lmA : lm0 - lmA);
        const double lam_p = mat == 0 ? lp0 : (mat == 1 ? lp0 + lpA : lp0 - lpA);
        double B = ident || !has_m1 ? 0.0 : Bd - 0.5 * h * lam_m;
        double D = ident || !has_p1 ? 0.0 : Dd + 0.5 * h * lam_p;
        // Row q - 2 (a zero padding row for q < 2), then row q - 1.
        const double fa = A;
        B -= fa * dP[3 * (q - 2) + mat].v[l];
        double C = C0 - fa * eP[3 * (q - 2) + mat].v[l];
        const double fb = B;
        C -= fb * dP[3 * (q - 1) + mat].v[l];
        D -= fb * eP[3 * (q - 1) + mat].v[l];
        const double inv = 1.0 / C;
        dP[3 * q + mat].v[l] = D * inv;
        eP[3 * q + mat].v[l] = E * inv;
        const int r0 = mat == 0 ? 0 : 4 + mat, nr = mat == 0 ? 5 : 1;
#pragma GCC unroll 5
        for (int s = 0; s < nr; ++s) {
          double x = w[7 * q + r0 + s].v[l];
          x -= fa * w[7 * (q - 2) + r0 + s].v[l];
          x -= fb * w[7 * (q - 1) + r0 + s].v[l];
          w[7 * q + r0 + s].v[l] = x * inv;
        }
      }
    }
  }

  // Back substitution (rows m, m+1 are zero padding), T at the node, scatter.
  for (int q = m - 1; q >= 0; --q) {
    LanePack d[NC];
    const LanePack* t = bt + 8 * q;
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      double wq[7];
#pragma GCC unroll 7
      for (int c = 0; c < 7; ++c) {
        const int mat = c < 5 ? 0 : c - 4;
        double x = w[7 * q + c].v[l];
        x -= dP[3 * q + mat].v[l] * w[7 * (q + 1) + c].v[l];
        x -= eP[3 * q + mat].v[l] * w[7 * (q + 2) + c].v[l];
        w[7 * q + c].v[l] = x;
        wq[c] = x;
      }
      const k::Conservative du = k::from_characteristic(wq, t[0].v[l], t[1].v[l], t[2].v[l], t[3].v[l], t[4].v[l],
                                                        t[5].v[l], t[6].v[l], t[7].v[l]);
#pragma GCC unroll 5
      for (int c = 0; c < NC; ++c) d[c].v[l] = du.c[c];
    }
    const std::size_t off = a.stride * static_cast<std::size_t>(seg.lo + q);
    for (int l = 0; l < b.lanes; ++l) {
      double* r = a.R + NC * lane_node(l, off);
      for (int c = 0; c < NC; ++c) r[c] = d[c].v[l];
    }
  }
}

}  // namespace

void diagonal_sweep(const DiagonalSweepArgs& a, const LineBundle& b, LanePack* work) {
  if (b.contiguous) diagonal_sweep_lanes<true>(a, b, work);
  else diagonal_sweep_lanes<false>(a, b, work);
}

}  // namespace aero::fluid
