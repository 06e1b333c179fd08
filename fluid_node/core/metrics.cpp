#include "fluid_node/core/metrics.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aero::fluid {
namespace {

constexpr int G = 2;  // ghost layers of the extended coordinate array

struct Ext {
  std::array<int, 3> n;  // real sizes
  std::array<int, 3> e;  // extended sizes
  [[nodiscard]] std::size_t idx(int i, int j, int k) const {
    return static_cast<std::size_t>(i + G) +
           static_cast<std::size_t>(e[0]) * (static_cast<std::size_t>(j + G) + static_cast<std::size_t>(e[1]) * static_cast<std::size_t>(k + G));
  }
};

// Fill ghost layers of the extended coordinate array (component cc of node q at c[cc * ne + q])
// direction by direction.
void fill_ghosts(const StructuredGrid& g, const Ext& x, std::size_t ne, std::vector<double>& c) {
  for (int d = 0; d < 3; ++d) {
    const int nd = g.n[static_cast<std::size_t>(d)];
    // Transverse ranges: already-extended for earlier directions, real for later ones.
    std::array<int, 3> lo{}, hi{};
    for (int e = 0; e < 3; ++e) {
      lo[static_cast<std::size_t>(e)] = e < d ? -G : 0;
      hi[static_cast<std::size_t>(e)] = e < d ? g.n[static_cast<std::size_t>(e)] - 1 + G : g.n[static_cast<std::size_t>(e)] - 1;
    }
    lo[static_cast<std::size_t>(d)] = 0;
    hi[static_cast<std::size_t>(d)] = 0;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          auto at = [&](int s) {
            std::array<int, 3> q{i, j, k};
            q[static_cast<std::size_t>(d)] = s;
            return x.idx(q[0], q[1], q[2]);
          };
          for (int gl = 1; gl <= G; ++gl)
            for (std::size_t cc = 0; cc < 3; ++cc) {
              double lo_v, hi_v;
              if (g.periodic[static_cast<std::size_t>(d)]) {
                const double off = g.period_offset[static_cast<std::size_t>(d)][cc];
                lo_v = c[cc * ne + at(nd - gl)] - off;
                hi_v = c[cc * ne + at(gl - 1)] + off;
              } else {
                const double a0 = c[cc * ne + at(0)], a1 = c[cc * ne + at(1)];
                const double b0 = c[cc * ne + at(nd - 1)], b1 = c[cc * ne + at(nd - 2)];
                lo_v = a0 - gl * (a1 - a0);
                hi_v = b0 + gl * (b0 - b1);
              }
              c[cc * ne + at(-gl)] = lo_v;
              c[cc * ne + at(nd - 1 + gl)] = hi_v;
            }
        }
  }
}

}  // namespace

void compute_metrics(const StructuredGrid& g, const std::vector<double>& gv, Metrics& out, MetricWorkspace& ws) {
  const Ext x{g.n, {g.n[0] + 2 * G, g.n[1] + 2 * G, g.n[2] + 2 * G}};
  const std::size_t ne = static_cast<std::size_t>(x.e[0]) * static_cast<std::size_t>(x.e[1]) * static_cast<std::size_t>(x.e[2]);
  ws.ext.resize(3 * ne);
  ws.p1.clear();  // no product scratch: the passes form the products on the fly
  ws.p2.clear();
  // Every spatial metric and 1/J is overwritten below; only the time terms need zeroing.
  const std::size_t np = g.points();
  out.points = np;
  out.by_component.resize(static_cast<std::size_t>(kNumMetric) * np);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j) {
      const std::size_t e0 = x.idx(0, j, k);
      const double* src = g.xyz.data() + 3 * g.index(0, j, k);
      for (int i = 0; i < g.n[0]; ++i)
        for (std::size_t c = 0; c < 3; ++c) ws.ext[c * ne + e0 + static_cast<std::size_t>(i)] = src[3 * i + static_cast<int>(c)];
      const std::size_t p0 = g.index(0, j, k);
      for (int c = kXiT; c < kNumMetric; ++c) {
        double* m = out.component(c) + p0;
        for (int i = 0; i < g.n[0]; ++i) m[i] = 0.0;
      }
    }
  fill_ghosts(g, x, ne, ws.ext);

  const int kl = g.slot ? g.slot->k_lower : -100;
  // Strides of the extended arrays; central difference 0.5 (f[q + s] - f[q - s]) everywhere (the
  // area vectors use the uncut operator: an operator that changed between cut and uncut columns
  // would not commute with the xi and eta differences and would break the free-stream identity at
  // the nodes next to the planform edges). Only 1/J is one-sided on the faces of the wing slot
  // (those nodes are wall nodes, whose own flux balance is never used).
  const std::array<std::ptrdiff_t, 3> st{1, x.e[0], static_cast<std::ptrdiff_t>(x.e[0]) * x.e[1]};
  const double* X = ws.ext.data();
  const int n0 = g.n[0], n1 = g.n[1], n2 = g.n[2];

  // Thomas & Lombard: metric of direction d, component c:
  //   xi^d_hat_c = delta_f((x_c1)_e x_c2) - delta_e((x_c1)_f x_c2),  (d,e,f), (c,c1,c2) cyclic.
  // The products are formed on the fly at the four neighbours that the outer difference needs
  // (the same arithmetic as storing them first, so bitwise the same values, but only the
  // coordinates are read and only the metrics written: the pass is no longer bandwidth-bound).
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j) {
      const std::ptrdiff_t q0 = static_cast<std::ptrdiff_t>(x.idx(0, j, k));
      double* mo = out.by_component.data() + g.index(0, j, k);
      for (int d = 0; d < 3; ++d) {
        const std::ptrdiff_t se = st[static_cast<std::size_t>((d + 1) % 3)], sf = st[static_cast<std::size_t>((d + 2) % 3)];
        for (int c = 0; c < 3; ++c) {
          const double* X1 = X + static_cast<std::size_t>((c + 1) % 3) * ne + q0;  // x_c1 of the row
          const double* X2 = X + static_cast<std::size_t>((c + 2) % 3) * ne + q0;  // x_c2
          // p1(r) = (x_c1)_e x_c2 at r, p2(r) = (x_c1)_f x_c2 at r (r relative to the row start).
          auto p1 = [&](std::ptrdiff_t r) { return 0.5 * (X1[r + se] - X1[r - se]) * X2[r]; };
          auto p2 = [&](std::ptrdiff_t r) { return 0.5 * (X1[r + sf] - X1[r - sf]) * X2[r]; };
          double* o = mo + static_cast<std::size_t>(3 * d + c) * np;
          for (int i = 0; i < n0; ++i) o[i] = 0.5 * (p1(i + sf) - p1(i - sf)) - 0.5 * (p2(i + se) - p2(i - se));
        }
      }
    }
  // 1/J = x_xi . (x_eta x x_zeta) with the same central differences (one-sided across the slot).
  std::size_t bad = g.points();
#pragma omp parallel for schedule(static) reduction(min \
                                                    : bad)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j) {
      for (int i = 0; i < n0; ++i) {
        const std::ptrdiff_t q = static_cast<std::ptrdiff_t>(x.idx(i, j, k));
        double t[3][3];
        for (int d = 0; d < 3; ++d) {
          const std::ptrdiff_t sd = st[static_cast<std::size_t>(d)];
          std::ptrdiff_t hi = q + sd, lo = q - sd;
          double fac = 0.5;
          if (d == 2 && (k == kl || k == kl + 1) && g.cut(i, j)) {
            if (k == kl) hi = q;
            else lo = q;
            fac = 1.0;
          }
          for (std::size_t c = 0; c < 3; ++c) {
            const double* Xc = X + c * ne;
            t[d][c] = fac == 1.0 ? Xc[hi] - Xc[lo] : 0.5 * (Xc[hi] - Xc[lo]);
          }
        }
        const double jinv = t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) -
                            t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
                            t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
        const std::size_t p = g.index(i, j, k);
        out.component(kJinv)[p] = jinv;
        if (!(jinv > 0.0)) bad = std::min(bad, p);
      }
    }
  if (bad != g.points()) {
    const int i = static_cast<int>(bad % static_cast<std::size_t>(n0));
    const int j = static_cast<int>((bad / static_cast<std::size_t>(n0)) % static_cast<std::size_t>(n1));
    const int k = static_cast<int>(bad / (static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1)));
    std::ostringstream m;
    m << "metrics: non-positive cell volume 1/J = " << out.component(kJinv)[bad] << " at node (" << i << "," << j << "," << k
      << "), x = (" << g.xyz[3 * bad] << "," << g.xyz[3 * bad + 1] << "," << g.xyz[3 * bad + 2]
      << "): the grid is folded or left-handed there";
    throw std::runtime_error(m.str());
  }
  // Time metrics xi^d_t/J = -x_t . xi^d_hat, and the GCL term with the flux difference operators.
  if (!gv.empty()) {
    for (int d = 0; d < 3; ++d) {
      const double* mx = out.component(3 * d);
      const double* my = out.component(3 * d + 1);
      const double* mz = out.component(3 * d + 2);
      double* mt = out.component(kXiT + d);
#pragma omp parallel for schedule(static)
      for (std::size_t p = 0; p < np; ++p) mt[p] = -(gv[3 * p] * mx[p] + gv[3 * p + 1] * my[p] + gv[3 * p + 2] * mz[p]);
    }
    // GCL term: central differences of xi^d_t/J along d; beyond a face the value is extrapolated
    // linearly (2 f_0 - f_1), in a periodic direction wrapped.
    const std::array<std::size_t, 3> sn{1, static_cast<std::size_t>(n0), static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1)};
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n2; ++k)
      for (int j = 0; j < n1; ++j)
        for (int i = 0; i < n0; ++i) {
          const std::array<int, 3> qv{i, j, k};
          const std::size_t p = g.index(i, j, k);
          double gcl = 0.0;
          for (int d = 0; d < 3; ++d) {
            const std::size_t du = static_cast<std::size_t>(d);
            const int s = qv[du], nd = g.n[du];
            const std::size_t sd = sn[du];
            const double* m = out.component(kXiT + d) + p;
            double hi, lo;
            if (s > 0 && s < nd - 1) {
              hi = m[sd];
              lo = *(m - sd);
            } else if (g.periodic[du]) {
              hi = s < nd - 1 ? m[sd] : *(m - sd * static_cast<std::size_t>(nd - 1));
              lo = s > 0 ? *(m - sd) : m[sd * static_cast<std::size_t>(nd - 1)];
            } else if (s == 0) {
              hi = m[sd];
              lo = 2 * m[0] - m[sd];
            } else {
              hi = 2 * m[0] - *(m - sd);
              lo = *(m - sd);
            }
            gcl += 0.5 * (hi - lo);
          }
          out.component(kGcl)[p] = gcl;
        }
  }
}

}  // namespace aero::fluid
