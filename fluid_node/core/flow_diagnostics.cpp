#include "fluid_node/core/flow_diagnostics.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aero::fluid {

namespace {

/// The two nodes of the difference along `dir` at (i, j, k), their distance in index units, and
/// the coordinate shift of a periodic image (added to the x of `hi`, subtracted from `lo`).
struct Stencil {
  std::size_t lo = 0, hi = 0;
  double span = 2.0;
  std::array<double, 3> shift_hi{0, 0, 0}, shift_lo{0, 0, 0};
};

Stencil stencil(const StructuredGrid& g, int dir, int i, int j, int k) {
  std::array<int, 3> a{i, j, k}, b{i, j, k};
  const int n = g.n[static_cast<std::size_t>(dir)];
  const int s = a[static_cast<std::size_t>(dir)];
  Stencil st;
  int lo = s - 1, hi = s + 1;
  if (g.periodic[static_cast<std::size_t>(dir)]) {
    if (lo < 0) {
      lo += n;
      for (int c = 0; c < 3; ++c) st.shift_lo[static_cast<std::size_t>(c)] = g.period_offset[static_cast<std::size_t>(dir)][static_cast<std::size_t>(c)];
    }
    if (hi >= n) {
      hi -= n;
      for (int c = 0; c < 3; ++c) st.shift_hi[static_cast<std::size_t>(c)] = g.period_offset[static_cast<std::size_t>(dir)][static_cast<std::size_t>(c)];
    }
  } else {
    // Not across the wing slot: the lower plane's upper neighbour and the upper plane's lower
    // neighbour are on the other side of the wing.
    if (dir == 2 && g.cut(i, j)) {
      if (s == g.slot->k_lower) hi = s;
      if (s == g.slot->k_lower + 1) lo = s;
    }
    if (lo < 0) lo = s;
    if (hi >= n) hi = s;
    st.span = hi - lo;
  }
  a[static_cast<std::size_t>(dir)] = lo;
  b[static_cast<std::size_t>(dir)] = hi;
  st.lo = g.index(a[0], a[1], a[2]);
  st.hi = g.index(b[0], b[1], b[2]);
  return st;
}

}  // namespace

void vorticity_magnitude(const StructuredGrid& g, const std::vector<double>& vel, std::vector<double>& out) {
  const std::size_t np = g.points();
  if (vel.size() != 3 * np || g.xyz.size() != 3 * np)
    throw std::invalid_argument("vorticity: " + std::to_string(vel.size()) + " velocity values for " + std::to_string(np) +
                                " nodes");
  out.assign(np, 0.0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        double X[3][3], U[3][3];  // X[c][d] = dx_c/dxi_d, U[c][d] = du_c/dxi_d
        for (int d = 0; d < 3; ++d) {
          const Stencil st = stencil(g, d, i, j, k);
          if (st.span == 0.0) throw std::invalid_argument("vorticity: a grid line of one node");
          for (int c = 0; c < 3; ++c) {
            const auto cc = static_cast<std::size_t>(c);
            X[c][d] = (g.xyz[3 * st.hi + cc] + st.shift_hi[cc] - g.xyz[3 * st.lo + cc] + st.shift_lo[cc]) / st.span;
            U[c][d] = (vel[3 * st.hi + cc] - vel[3 * st.lo + cc]) / st.span;
          }
        }
        // (dx/dxi)^-1 by cofactors: inv[d][c] = dxi_d/dx_c.
        const double det = X[0][0] * (X[1][1] * X[2][2] - X[1][2] * X[2][1]) -
                           X[0][1] * (X[1][0] * X[2][2] - X[1][2] * X[2][0]) +
                           X[0][2] * (X[1][0] * X[2][1] - X[1][1] * X[2][0]);
        if (!(std::abs(det) > 0.0))
          throw std::invalid_argument("vorticity: degenerate grid cell at node (" + std::to_string(i) + ", " +
                                      std::to_string(j) + ", " + std::to_string(k) + ")");
        double inv[3][3];
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            // cofactor of X[c][r] / det (adjugate transpose)
            const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            inv[r][c] = (X[r1][c1] * X[r2][c2] - X[r1][c2] * X[r2][c1]) / det;
          }
        double G[3][3];  // G[a][b] = du_a/dx_b
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) G[a][b] = U[a][0] * inv[0][b] + U[a][1] * inv[1][b] + U[a][2] * inv[2][b];
        const double wx = G[2][1] - G[1][2], wy = G[0][2] - G[2][0], wz = G[1][0] - G[0][1];
        out[g.index(i, j, k)] = std::sqrt(wx * wx + wy * wy + wz * wz);
      }
}

}  // namespace aero::fluid
