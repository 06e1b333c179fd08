#include "metrics.hpp"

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

// Fill ghost layers of the extended coordinate array direction by direction.
void fill_ghosts(const StructuredGrid& g, const Ext& x, std::vector<double>& c) {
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
            for (int cc = 0; cc < 3; ++cc) {
              double lo_v, hi_v;
              if (g.periodic[static_cast<std::size_t>(d)]) {
                const double off = g.period_offset[static_cast<std::size_t>(d)][static_cast<std::size_t>(cc)];
                lo_v = c[3 * at(nd - gl) + static_cast<std::size_t>(cc)] - off;
                hi_v = c[3 * at(gl - 1) + static_cast<std::size_t>(cc)] + off;
              } else {
                const double a0 = c[3 * at(0) + static_cast<std::size_t>(cc)], a1 = c[3 * at(1) + static_cast<std::size_t>(cc)];
                const double b0 = c[3 * at(nd - 1) + static_cast<std::size_t>(cc)], b1 = c[3 * at(nd - 2) + static_cast<std::size_t>(cc)];
                lo_v = a0 - gl * (a1 - a0);
                hi_v = b0 + gl * (b0 - b1);
              }
              c[3 * at(-gl) + static_cast<std::size_t>(cc)] = lo_v;
              c[3 * at(nd - 1 + gl) + static_cast<std::size_t>(cc)] = hi_v;
            }
        }
  }
}

}  // namespace

void compute_metrics(const StructuredGrid& g, const std::vector<double>& gv, Metrics& out, MetricWorkspace& ws) {
  const Ext x{g.n, {g.n[0] + 2 * G, g.n[1] + 2 * G, g.n[2] + 2 * G}};
  const std::size_t ne = static_cast<std::size_t>(x.e[0]) * static_cast<std::size_t>(x.e[1]) * static_cast<std::size_t>(x.e[2]);
  ws.ext.resize(3 * ne);
  ws.p1.resize(ne);
  ws.p2.resize(ne);
  out.m.assign(static_cast<std::size_t>(kNumMetric) * g.points(), 0.0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        for (int c = 0; c < 3; ++c) ws.ext[3 * x.idx(i, j, k) + static_cast<std::size_t>(c)] = g.xyz[3 * g.index(i, j, k) + static_cast<std::size_t>(c)];
  fill_ghosts(g, x, ws.ext);

  const int kl = g.slot ? g.slot->k_lower : -100;
  // Central difference of f along d at (i,j,k); with `cut`, one-sided on the faces of the wing slot.
  // The area vectors use the uncut operator everywhere: an operator that changed between cut and
  // uncut columns would not commute with the xi and eta differences and would break the
  // free-stream identity at the nodes next to the planform edges. Only 1/J is one-sided (the
  // nodes on the slot faces are wall nodes, whose own flux balance is never used).
  auto diff = [&](const double* f, std::size_t stride_f, std::size_t comp, int d, int i, int j, int k, bool cut = false) {
    std::array<int, 3> q{i, j, k};
    auto val = [&](int s) {
      std::array<int, 3> r = q;
      r[static_cast<std::size_t>(d)] = s;
      return f[stride_f * x.idx(r[0], r[1], r[2]) + comp];
    };
    const int s = q[static_cast<std::size_t>(d)];
    if (cut && d == 2 && g.cut(i, j)) {
      if (k == kl) return val(s) - val(s - 1);
      if (k == kl + 1) return val(s + 1) - val(s);
    }
    return 0.5 * (val(s + 1) - val(s - 1));
  };

  // Thomas & Lombard: metric of direction d, component c:
  //   xi^d_hat_c = delta_f((x_c1)_e x_c2) - delta_e((x_c1)_f x_c2),  (d,e,f), (c,c1,c2) cyclic.
  for (int d = 0; d < 3; ++d) {
    const int e = (d + 1) % 3, f = (d + 2) % 3;
    for (int c = 0; c < 3; ++c) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      // Products on the range extended by one layer.
      for (int k = -1; k <= g.n[2]; ++k)
        for (int j = -1; j <= g.n[1]; ++j)
          for (int i = -1; i <= g.n[0]; ++i) {
            const double xc2 = ws.ext[3 * x.idx(i, j, k) + static_cast<std::size_t>(c2)];
            ws.p1[x.idx(i, j, k)] = diff(ws.ext.data(), 3, static_cast<std::size_t>(c1), e, i, j, k) * xc2;
            ws.p2[x.idx(i, j, k)] = diff(ws.ext.data(), 3, static_cast<std::size_t>(c1), f, i, j, k) * xc2;
          }
      for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j)
          for (int i = 0; i < g.n[0]; ++i)
            out.m[kNumMetric * g.index(i, j, k) + static_cast<std::size_t>(3 * d + c)] =
                diff(ws.p1.data(), 1, 0, f, i, j, k) - diff(ws.p2.data(), 1, 0, e, i, j, k);
    }
  }
  // 1/J = x_xi . (x_eta x x_zeta) with the same central differences.
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        double t[3][3];
        for (int d = 0; d < 3; ++d)
          for (int c = 0; c < 3; ++c) t[d][c] = diff(ws.ext.data(), 3, static_cast<std::size_t>(c), d, i, j, k, true);
        const double jinv = t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) -
                            t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
                            t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
        if (!(jinv > 0.0)) {
          std::ostringstream m;
          m << "metrics: non-positive cell volume 1/J = " << jinv << " at node (" << i << "," << j << "," << k
            << "), x = (" << g.xyz[3 * g.index(i, j, k)] << "," << g.xyz[3 * g.index(i, j, k) + 1] << ","
            << g.xyz[3 * g.index(i, j, k) + 2] << "): the grid is folded or left-handed there";
          throw std::runtime_error(m.str());
        }
        out.m[kNumMetric * g.index(i, j, k) + kJinv] = jinv;
      }
  // Time metrics xi^d_t/J = -x_t . xi^d_hat, and the GCL term with the flux difference operators.
  if (!gv.empty()) {
    for (std::size_t p = 0; p < g.points(); ++p) {
      double* m = out.m.data() + kNumMetric * p;
      for (int d = 0; d < 3; ++d)
        m[kXiT + d] = -(gv[3 * p] * m[3 * d] + gv[3 * p + 1] * m[3 * d + 1] + gv[3 * p + 2] * m[3 * d + 2]);
    }
    for (int d = 0; d < 3; ++d) {
      // Copy xi^d_t/J into p1 with ghost values (periodic wrap or linear extrapolation).
      for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j)
          for (int i = 0; i < g.n[0]; ++i) ws.p1[x.idx(i, j, k)] = out.m[kNumMetric * g.index(i, j, k) + static_cast<std::size_t>(kXiT + d)];
      const int nd = g.n[static_cast<std::size_t>(d)];
      for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j)
          for (int i = 0; i < g.n[0]; ++i) {
            std::array<int, 3> q{i, j, k};
            if (q[static_cast<std::size_t>(d)] != 0) continue;
            auto at = [&](int s) { std::array<int, 3> r = q; r[static_cast<std::size_t>(d)] = s; return x.idx(r[0], r[1], r[2]); };
            if (g.periodic[static_cast<std::size_t>(d)]) {
              ws.p1[at(-1)] = ws.p1[at(nd - 1)];
              ws.p1[at(nd)] = ws.p1[at(0)];
            } else {
              ws.p1[at(-1)] = 2 * ws.p1[at(0)] - ws.p1[at(1)];
              ws.p1[at(nd)] = 2 * ws.p1[at(nd - 1)] - ws.p1[at(nd - 2)];
            }
          }
      for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j)
          for (int i = 0; i < g.n[0]; ++i) out.m[kNumMetric * g.index(i, j, k) + kGcl] += diff(ws.p1.data(), 1, 0, d, i, j, k);
    }
  }
}

}  // namespace aero::fluid
