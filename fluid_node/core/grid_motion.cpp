#include "fluid_node/core/grid_motion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace aero::fluid {
namespace {

inline double h00(double s) { return 1.0 - s * s * (3.0 - 2.0 * s); }
inline double h10(double s) { return s * (1.0 - s) * (1.0 - s); }

inline double dist(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// x(node + e_d) - x(node - e_d) (halved), one-sided at faces and across the slot, periodic wrap.
inline void tangent(const StructuredGrid& g, int d, int i, int j, int k, double* t) {
  std::array<int, 3> q{i, j, k};
  const std::size_t du = static_cast<std::size_t>(d);
  const int s = q[du], nd = g.n[du];
  auto X = [&](int sv, int c) {
    std::array<int, 3> r = q;
    double off = 0.0;
    if (g.periodic[du]) {
      if (sv < 0) {
        sv += nd;
        off = -g.period_offset[du][static_cast<std::size_t>(c)];
      }
      if (sv >= nd) {
        sv -= nd;
        off = g.period_offset[du][static_cast<std::size_t>(c)];
      }
    }
    r[du] = sv;
    return g.xyz[3 * g.index(r[0], r[1], r[2]) + static_cast<std::size_t>(c)] + off;
  };
  int lo = s - 1, hi = s + 1;
  double f = 0.5;
  if (!g.periodic[du]) {
    if (s == 0) {
      lo = 0;
      f = 1.0;
    }
    if (s == nd - 1) {
      hi = nd - 1;
      f = 1.0;
    }
  }
  if (d == 2 && g.cut(i, j)) {
    if (k == g.slot->k_lower) {
      hi = k;
      lo = k - 1;
      f = 1.0;
    }
    if (k == g.slot->k_lower + 1) {
      lo = k;
      hi = k + 1;
      f = 1.0;
    }
  }
  for (int c = 0; c < 3; ++c) t[c] = f * (X(hi, c) - X(lo, c));
}

}  // namespace

namespace {
/// node_volume() with direct strides away from faces and the slot (the common case).
inline double interior_volume(const StructuredGrid& g, int i, int j, int k) {
  const bool inner = i > 0 && i < g.n[0] - 1 && j > 0 && j < g.n[1] - 1 && k > 0 && k < g.n[2] - 1 &&
                     !(g.slot && (k == g.slot->k_lower || k == g.slot->k_lower + 1) && g.cut(i, j));
  if (!inner) return node_volume(g, i, j, k);
  const double* x = g.xyz.data() + 3 * g.index(i, j, k);
  const std::ptrdiff_t s[3] = {3, 3 * static_cast<std::ptrdiff_t>(g.n[0]),
                               3 * static_cast<std::ptrdiff_t>(g.n[0]) * static_cast<std::ptrdiff_t>(g.n[1])};
  double t[3][3];
  for (int d = 0; d < 3; ++d)
    for (int c = 0; c < 3; ++c) t[d][c] = 0.5 * (x[s[d] + c] - x[-s[d] + c]);
  return t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) - t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
         t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
}
}  // namespace

double node_volume(const StructuredGrid& g, int i, int j, int k) {
  double t[3][3];
  for (int d = 0; d < 3; ++d) tangent(g, d, i, j, k, t[d]);
  return t[0][0] * (t[1][1] * t[2][2] - t[1][2] * t[2][1]) - t[0][1] * (t[1][0] * t[2][2] - t[1][2] * t[2][0]) +
         t[0][2] * (t[1][0] * t[2][1] - t[1][1] * t[2][0]);
}

double max_skew_deg(const StructuredGrid& g, std::array<int, 3>& at) {
  double best = 0.0;
  std::size_t best_p = 0;
#pragma omp parallel
  {
    double lb = 0.0;
    std::size_t lp = 0;
#pragma omp for schedule(static) nowait
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          double t[3][3];
          for (int d = 0; d < 3; ++d) tangent(g, d, i, j, k, t[d]);
          const double n[3] = {t[0][1] * t[1][2] - t[0][2] * t[1][1], t[0][2] * t[1][0] - t[0][0] * t[1][2],
                               t[0][0] * t[1][1] - t[0][1] * t[1][0]};
          const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          const double tz = std::sqrt(t[2][0] * t[2][0] + t[2][1] * t[2][1] + t[2][2] * t[2][2]);
          if (!(nn > 0.0) || !(tz > 0.0)) continue;
          const double c = std::min(1.0, std::abs(n[0] * t[2][0] + n[1] * t[2][1] + n[2] * t[2][2]) / (nn * tz));
          const double a = std::acos(c) * 180.0 / 3.14159265358979323846;
          if (a > lb) {
            lb = a;
            lp = g.index(i, j, k);
          }
        }
#pragma omp critical
    if (lb > best || (lb == best && lp < best_p)) {
      best = lb;
      best_p = lp;
    }
  }
  at = {static_cast<int>(best_p % static_cast<std::size_t>(g.n[0])),
        static_cast<int>((best_p / static_cast<std::size_t>(g.n[0])) % static_cast<std::size_t>(g.n[1])),
        static_cast<int>(best_p / (static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1])))};
  return best;
}

double min_node_volume(const StructuredGrid& g, std::array<int, 3>& at) {
  double best = 1e300;
  std::size_t best_p = 0;
#pragma omp parallel
  {
    double lb = 1e300;
    std::size_t lp = 0;
#pragma omp for schedule(static) nowait
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          const double v = node_volume(g, i, j, k);
          if (v < lb) {
            lb = v;
            lp = g.index(i, j, k);
          }
        }
#pragma omp critical
    if (lb < best || (lb == best && lp < best_p)) {
      best = lb;
      best_p = lp;
    }
  }
  at = {static_cast<int>(best_p % static_cast<std::size_t>(g.n[0])),
        static_cast<int>((best_p / static_cast<std::size_t>(g.n[0])) % static_cast<std::size_t>(g.n[1])),
        static_cast<int>(best_p / (static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1])))};
  return best;
}

AlgebraicGridMotion::AlgebraicGridMotion(const StructuredGrid& ref, WingPlane plane, double root_chord_m,
                                         DeformationOptions options)
    : n_(ref.n), plane_(plane), opt_(options), cr_(root_chord_m), x0_(ref.xyz) {
  if (!(root_chord_m > 0.0)) throw std::invalid_argument("grid motion: root chord must be positive [m]");
  if (opt_.kind != DeformationKind::kTranslate && (!(opt_.edge_length >= 0.0) || !(opt_.turn_length >= 0.0)))
    throw std::invalid_argument("grid motion: the edge and turn lengths must be >= 0 [root chords]");
  if (opt_.kind == DeformationKind::kDiffuse && !(opt_.diffusion_width >= 0.0 && opt_.diffusion_width <= 100.0))
    throw std::invalid_argument("grid motion: the diffusion width must be in [0, 100] [-]");
  const int n0 = n_[0], n1 = n_[1], n2 = n_[2], kl = plane.k_lower;
  if (plane.i0 < 1 || plane.i1 > n0 - 2 || plane.i1 - plane.i0 < 1 || plane.j0 < 0 || plane.j1 > n1 - 1 ||
      plane.j1 - plane.j0 < 1 || kl < 1 || kl + 2 > n2 - 1)
    throw std::invalid_argument("grid motion: the wing plane does not fit strictly inside the grid");
  nc_ = plane.i1 - plane.i0 + 1;
  ns_ = plane.j1 - plane.j0 + 1;
  for (const auto& p : ref.patches)
    if (p.type == BcType::symmetry && p.dir == 1) (p.side == 0 ? symmetry_root_ : symmetry_side_) = true;
  auto X = [&](int i, int j, int k) { return x0_.data() + 3 * ref.index(i, j, k); };
  auto P = [&](int i, int j) { return i + n0 * j; };
  // Wing-plane extensions along i (for j on the planform), then along j (all i).
  auto add_line = [&](std::vector<Extension>& out, auto node_of, int edge, int inner, int last, bool along_i) {
    // node_of(s) -> (i, j) of position s on the line; nodes from edge (exclusive) to last.
    const int step = last > edge ? 1 : -1;
    double L = 0.0;
    for (int s = edge; s != last; s += step) {
      const auto a = node_of(s), b = node_of(s + step);
      L += dist(X(a[0], a[1], kl), X(b[0], b[1], kl));
    }
    const auto e = node_of(edge), in = node_of(inner);
    const double he = dist(X(e[0], e[1], kl), X(in[0], in[1], kl));
    double arc = 0.0;
    const double le = opt_.edge_length;
    for (int s = edge + step;; s += step) {
      const auto a = node_of(s - step), b = node_of(s);
      arc += dist(X(a[0], a[1], kl), X(b[0], b[1], kl));
      const double sv = std::min(1.0, arc / L);
      // d = a d_e + b (d_e - d_inner), (d_e - d_inner) / he the outward slope at the edge.
      double bcoef;
      if (opt_.kind == DeformationKind::kTranslate)
        bcoef = h10(sv) * L / he;  // Hermite: h10(s) L (dd/ds)_e
      else
        bcoef = le > 0.0 ? h00(sv) * le * (1.0 - std::exp(-arc / le)) / he : 0.0;  // bounded slope
      // Rotation: decays over l_r; kDiffuse ahead of the leading edge and into the wake with the
      // displacement's own factor h00(s) (see the header).
      const double rw = (along_i && opt_.kind == DeformationKind::kDiffuse) ? h00(sv)
                        : opt_.turn_length > 0.0                            ? h00(std::min(1.0, arc / opt_.turn_length))
                                                                            : 0.0;
      out.push_back({P(b[0], b[1]), P(e[0], e[1]), P(in[0], in[1]), h00(sv), bcoef, rw});
      if (s == last) break;
    }
  };
  for (int j = plane.j0; j <= plane.j1; ++j) {
    auto on_i = [&](int s) { return std::array<int, 2>{s, j}; };
    add_line(ext_i_, on_i, plane.i0, plane.i0 + 1, 0, true);
    add_line(ext_i_, on_i, plane.i1, plane.i1 - 1, n0 - 1, true);
  }
  for (int i = 0; i < n0; ++i) {
    auto on_j = [&](int s) { return std::array<int, 2>{i, s}; };
    // A full-span plane (quasi-2D plate, j1 = n1 - 1) has nothing beyond the tip.
    if (plane.j1 < n1 - 1) add_line(ext_j_, on_j, plane.j1, plane.j1 - 1, n1 - 1, false);
    if (plane.j0 > 0) add_line(ext_j_, on_j, plane.j0, plane.j0 + 1, 0, false);
  }
  // Arc-length fraction of each node along its zeta line (0 on the slot planes, 1 at the boundary).
  sz_.assign(ref.points(), 0.0);
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i)
      for (int side = 0; side < 2; ++side) {
        const int k0 = side == 0 ? kl : kl + 1, k_end = side == 0 ? 0 : n2 - 1, step = side == 0 ? -1 : 1;
        double L = 0.0;
        for (int k = k0; k != k_end; k += step) L += dist(X(i, j, k), X(i, j, k + step));
        double arc = 0.0;
        sz_[ref.index(i, j, k0)] = 0.0;
        for (int k = k0 + step;; k += step) {
          arc += dist(X(i, j, k - step), X(i, j, k));
          sz_[ref.index(i, j, k)] = std::min(1.0, arc / L);
          if (k == k_end) break;
        }
      }
  if (opt_.kind != DeformationKind::kTranslate) {
    rot_.assign(9 * static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1), 0.0);
    omega_.assign(3 * static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1), 0.0);
  }
  jinv0_.assign(ref.points(), 0.0);
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) jinv0_[ref.index(i, j, k)] = node_volume(ref, i, j, k);
  dplane_.assign(3 * static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1), 0.0);
  if (opt_.kind == DeformationKind::kDiffuse) prepare_diffusion(ref);
}

DeformationCheck AlgebraicGridMotion::deform(const std::vector<double>& dm, StructuredGrid& out) {
  const DeformationCheck d = deform_unchecked(dm, out);
  DeformationCheck c = check(out);
  c.max_surface_displacement = d.max_surface_displacement;
  return c;
}

DeformationCheck AlgebraicGridMotion::deform_unchecked(const std::vector<double>& dm, StructuredGrid& out) {
  if (dm.size() != 3 * static_cast<std::size_t>(surface_points())) {
    std::ostringstream m;
    m << "grid motion: " << dm.size() << " displacement values for " << surface_points()
      << " wing-surface points (3 per point expected)";
    throw std::invalid_argument(m.str());
  }
  if (out.n != n_ || out.xyz.size() != x0_.size())
    throw std::invalid_argument("grid motion: the target grid has other dimensions than the reference");
  const int n0 = n_[0], n1 = n_[1], n2 = n_[2];
  const double icr = 1.0 / cr_;
  DeformationCheck chk;
  // 1. Wing plane.
  for (int j = plane_.j0; j <= plane_.j1; ++j)
    for (int i = plane_.i0; i <= plane_.i1; ++i) {
      const std::size_t s = 3 * static_cast<std::size_t>((i - plane_.i0) + nc_ * (j - plane_.j0));
      double* d = dplane_.data() + 3 * static_cast<std::size_t>(i + n0 * j);
      for (int c = 0; c < 3; ++c) d[c] = dm[s + static_cast<std::size_t>(c)] * icr;
      chk.max_surface_displacement = std::max(chk.max_surface_displacement, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    }
  auto apply = [&](const std::vector<Extension>& ext) {
    for (const auto& e : ext) {
      double* d = dplane_.data() + 3 * static_cast<std::size_t>(e.node);
      const double* de = dplane_.data() + 3 * static_cast<std::size_t>(e.edge);
      const double* di = dplane_.data() + 3 * static_cast<std::size_t>(e.inner);
      for (int c = 0; c < 3; ++c) d[c] = e.a * de[c] + e.b * (de[c] - di[c]);
    }
  };
  apply(ext_i_);
  apply(ext_j_);
  if (symmetry_root_)
    for (int i = 0; i < n0; ++i) dplane_[3 * static_cast<std::size_t>(i) + 1] = 0.0;
  if (symmetry_side_)  // the far spanwise face is a symmetry plane too (quasi-2D): nodes stay in it
    for (int i = 0; i < n0; ++i) dplane_[3 * static_cast<std::size_t>(i + n0 * (n1 - 1)) + 1] = 0.0;
  // 2. Blend along the zeta lines (and, kTurn, turn the offsets from the plane with its normal).
  const bool turn = opt_.kind != DeformationKind::kTranslate && opt_.turn_length > 0.0;
  if (turn) plane_rotations();
  if (opt_.kind == DeformationKind::kDiffuse) {
    diffuse_blend(out);
    return chk;
  }
  const int kl = plane_.k_lower;
  const double ilr = turn ? 1.0 / opt_.turn_length : 0.0;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const std::size_t p = out.index(i, j, k);
        const double w = h00(sz_[p]);
        const std::size_t q = static_cast<std::size_t>(i + n0 * j);
        const double* d = dplane_.data() + 3 * q;
        const double* x0 = x0_.data() + 3 * p;
        double* x = out.xyz.data() + 3 * p;
        for (int c = 0; c < 3; ++c) x[c] = x0[c] + w * d[c];
        if (!turn) continue;
        const double* x0p = x0_.data() + 3 * out.index(i, j, k <= kl ? kl : kl + 1);
        const double o[3] = {x0[0] - x0p[0], x0[1] - x0p[1], x0[2] - x0p[2]};
        const double wr = h00(std::min(1.0, std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) * ilr));
        if (wr == 0.0) continue;
        const double* r = rot_.data() + 9 * q;  // R - I
        for (int c = 0; c < 3; ++c) x[c] += wr * (r[3 * c] * o[0] + r[3 * c + 1] * o[1] + r[3 * c + 2] * o[2]);
      }
  return chk;
}

namespace {

/// Thomas factorization of the tridiagonal rows (a_m, b_m, c_m) of one line, stored at the
/// line's nodes (3 per node, node m at fac + 3 * node[m]): a_m / p_m, 1 / p_m, c_m / p_m with the
/// pivots p_0 = b_0, p_m = b_m - a_m c_{m-1} / p_{m-1}. c_m / p_m is the Thomas algorithm's
/// modified superdiagonal (c'_m), `c_over_p` below.
void factor_line(const double* a, const double* b, const double* c, int n, const std::size_t* node, double* fac) {
  double c_over_p = 0.0;  // of the row before
  for (int m = 0; m < n; ++m) {
    const double piv = 1.0 / (b[m] - (m > 0 ? a[m] * c_over_p : 0.0));
    double* f = fac + 3 * node[m];
    f[0] = m > 0 ? a[m] * piv : 0.0;
    f[1] = piv;
    f[2] = c[m] * piv;
    c_over_p = f[2];
  }
}

/// Solves the factored line system in place for the 3 components of D (node stride sd, factor
/// stride sf = 3 x the node stride in the grid).
inline void solve_line(double* D, std::ptrdiff_t sd, const double* fac, std::ptrdiff_t sf, int n) {
  double p0 = D[0] * fac[1], p1 = D[1] * fac[1], p2 = D[2] * fac[1];
  D[0] = p0;
  D[1] = p1;
  D[2] = p2;
  for (int m = 1; m < n; ++m) {
    const double* f = fac + m * sf;
    double* d = D + m * sd;
    p0 = d[0] * f[1] - f[0] * p0;
    p1 = d[1] * f[1] - f[0] * p1;
    p2 = d[2] * f[1] - f[0] * p2;
    d[0] = p0;
    d[1] = p1;
    d[2] = p2;
  }
  for (int m = n - 2; m >= 0; --m) {
    const double c_over_p = fac[m * sf + 2];
    double* d = D + m * sd;
    d[0] -= c_over_p * d[sd + 0];
    d[1] -= c_over_p * d[sd + 1];
    d[2] -= c_over_p * d[sd + 2];
  }
}

}  // namespace

void AlgebraicGridMotion::prepare_diffusion(const StructuredGrid& ref) {
  const int n0 = n_[0], n1 = n_[1], n2 = n_[2], kl = plane_.k_lower;
  const std::size_t np = ref.points();
  auto X = [&](std::size_t p) { return x0_.data() + 3 * p; };
  // Distance z from the wing plane along each zeta line, the turn increments and the diffusion
  // steps t = a^2 (z_k^2 - z_{k-1}^2) / 2.
  std::vector<double> t(np, 0.0);
  dturn_.assign(3 * np, 0.0);
  const double lr = opt_.turn_length, a2 = opt_.diffusion_width * opt_.diffusion_width;
  auto G = [&](double z) {  // l_r phi(z / l_r), phi' = h00
    if (!(lr > 0.0)) return 0.0;
    const double u = std::min(1.0, z / lr);
    return lr * (u - u * u * u + 0.5 * u * u * u * u);
  };
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i)
      for (int side = 0; side < 2; ++side) {
        const int k0 = side == 0 ? kl : kl + 1, k_end = side == 0 ? 0 : n2 - 1, step = side == 0 ? -1 : 1;
        const double* xp = X(ref.index(i, j, k0));
        double z = 0.0, g_prev[3] = {0.0, 0.0, 0.0};
        for (int k = k0 + step;; k += step) {
          const std::size_t p = ref.index(i, j, k);
          const double zn = z + dist(X(ref.index(i, j, k - step)), X(p));
          t[p] = 0.5 * a2 * (zn * zn - z * z);
          const double o[3] = {X(p)[0] - xp[0], X(p)[1] - xp[1], X(p)[2] - xp[2]};
          const double r = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
          const double g = r > 0.0 ? G(zn) / r : 0.0;
          for (int c = 0; c < 3; ++c) {
            dturn_[3 * p + static_cast<std::size_t>(c)] = g * o[c] - g_prev[c];
            g_prev[c] = g * o[c];
          }
          z = zn;
          if (k == k_end) break;
        }
      }
  // Line factorizations of (I - t L) on each off-plane level, both ends held: the inflow, outflow
  // and far span faces (zero), and the root plane, whose nodes are smoothed along i only (their
  // y displacement stays 0 on a symmetry plane; a mirror condition for x and z with y held would
  // need a second factorization and, tried with y reset to 0 instead, folded the root cells).
  fac_i_.assign(3 * np, 0.0);
  fac_j_.assign(3 * np, 0.0);
  const int nmax = std::max(n0, n1);
  std::vector<double> a(static_cast<std::size_t>(nmax)), b(a), c(a);
  std::vector<std::size_t> node(static_cast<std::size_t>(nmax));
  auto rows = [&](int n) {
    // (L D)_m = 2 / (h- + h+) ((D_{m+1} - D_m) / h+ - (D_m - D_{m-1}) / h-); end rows held.
    for (int m = 0; m < n; ++m) {
      const std::size_t um = static_cast<std::size_t>(m);
      const double tm = t[node[um]];
      a[um] = c[um] = 0.0;
      b[um] = 1.0;
      if (m == 0 || m == n - 1) continue;
      const double hm = dist(X(node[um - 1]), X(node[um])), hp = dist(X(node[um]), X(node[um + 1]));
      const double f = 2.0 * tm / (hm + hp);
      a[um] = -f / hm;
      c[um] = -f / hp;
      b[um] = 1.0 - a[um] - c[um];
    }
  };
  for (int k = 0; k < n2; ++k) {
    if (k == kl || k == kl + 1 || k == 0 || k == n2 - 1) continue;  // slot planes and outer faces: not smoothed
    for (int j = 0; j < n1; ++j) {
      for (int i = 0; i < n0; ++i) node[static_cast<std::size_t>(i)] = ref.index(i, j, k);
      rows(n0);
      factor_line(a.data(), b.data(), c.data(), n0, node.data(), fac_i_.data());
    }
    for (int i = 0; i < n0; ++i) {
      for (int j = 0; j < n1; ++j) node[static_cast<std::size_t>(j)] = ref.index(i, j, k);
      rows(n1);
      factor_line(a.data(), b.data(), c.data(), n1, node.data(), fac_j_.data());
    }
  }
  dlevel_.assign(3 * static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1), 0.0);
}

void AlgebraicGridMotion::diffuse_blend(StructuredGrid& out) {
  const int n0 = n_[0], n1 = n_[1], n2 = n_[2], kl = plane_.k_lower;
  const bool turn = opt_.turn_length > 0.0, smooth = opt_.diffusion_width > 0.0;
  double* D = dlevel_.data();
  const double* x0 = x0_.data();
  double* x = out.xyz.data();
  const std::size_t plane_n = static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1);
  const std::ptrdiff_t sj = 3 * static_cast<std::ptrdiff_t>(n0);
  constexpr int kChunk = 8;  // j lines solved together
  const int nchunks = (n0 + kChunk - 1) / kChunk;
#pragma omp parallel
  for (int block = 0; block < 2; ++block) {
    const int k0 = block == 0 ? kl : kl + 1, k_end = block == 0 ? 0 : n2 - 1, step = block == 0 ? -1 : 1;
    // The slot plane: the plane field (no smoothing, no turn), and D starts from it.
#pragma omp for schedule(static)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const std::size_t q = 3 * static_cast<std::size_t>(i + n0 * j), p = 3 * out.index(i, j, k0);
        for (std::size_t c = 0; c < 3; ++c) {
          D[q + c] = dplane_[q + c];
          x[p + c] = x0[p + c] + dplane_[q + c];
        }
      }
    for (int k = k0 + step; k != k_end; k += step) {
      const std::size_t pk = out.index(0, 0, k);
      // The turn increment of this level (not on the held faces), then the i lines.
#pragma omp for schedule(static)
      for (int j = 0; j < n1; ++j) {
        double* Dj = D + 3 * static_cast<std::size_t>(n0) * static_cast<std::size_t>(j);
        const std::size_t pj = pk + static_cast<std::size_t>(n0) * static_cast<std::size_t>(j);
        const bool held_row = (j == 0 && !symmetry_root_) || (j == n1 - 1 && !symmetry_side_);
        if (turn && !held_row)
          for (int i = 1; i < n0 - 1; ++i) {
            const double* r = rot_.data() + 9 * (static_cast<std::size_t>(i) + static_cast<std::size_t>(n0) * static_cast<std::size_t>(j));
            const double* g = dturn_.data() + 3 * (pj + static_cast<std::size_t>(i));
            double* d = Dj + 3 * i;
            for (int c = 0; c < 3; ++c) d[c] += r[3 * c] * g[0] + r[3 * c + 1] * g[1] + r[3 * c + 2] * g[2];
          }
        if (smooth) solve_line(Dj, 3, fac_i_.data() + 3 * pj, 3, n0);
      }
      // The j lines, a chunk of neighbouring lines at a time (contiguous in i), and the nodes of
      // this level.
#pragma omp for schedule(static)
      for (int chunk = 0; chunk < nchunks; ++chunk) {
        const int ia = chunk * kChunk, ib = std::min(n0, (chunk + 1) * kChunk);
        const double* f = fac_j_.data() + 3 * pk;
        if (smooth) {
          for (int i = ia; i < ib; ++i)
            for (int c = 0; c < 3; ++c) D[3 * i + c] *= f[3 * i + 1];
          for (int j = 1; j < n1; ++j) {
            const std::ptrdiff_t r = j * sj;
            for (int i = ia; i < ib; ++i) {
              const double* fv = f + r + 3 * i;
              double* d = D + r + 3 * i;
              for (int c = 0; c < 3; ++c) d[c] = d[c] * fv[1] - fv[0] * d[c - sj];
            }
          }
          for (int j = n1 - 2; j >= 0; --j) {
            const std::ptrdiff_t r = j * sj;
            for (int i = ia; i < ib; ++i) {
              const double c_over_p = f[r + 3 * i + 2];
              double* d = D + r + 3 * i;
              for (int c = 0; c < 3; ++c) d[c] -= c_over_p * d[c + sj];
            }
          }
        }
        for (int j = 0; j < n1; ++j)
          for (int i = ia; i < ib; ++i) {
            const std::size_t p = out.index(i, j, k);
            const double w = h00(sz_[p]);
            const double* d = D + j * sj + 3 * i;
            for (int c = 0; c < 3; ++c) x[3 * p + static_cast<std::size_t>(c)] = x0[3 * p + static_cast<std::size_t>(c)] + w * d[c];
          }
      }
    }
    // The outer face: fixed.
#pragma omp for schedule(static)
    for (std::size_t q = 0; q < plane_n; ++q) {
      const std::size_t p = 3 * (out.index(0, 0, k_end) + q);
      for (std::size_t c = 0; c < 3; ++c) x[p + c] = x0[p + c];
    }
  }
}

void AlgebraicGridMotion::plane_rotations() {
  // 1. On the planform: the rotation vector (axis x angle) that takes the reference normal of the
  //    wing surface to the deformed one, the normals from central differences of the surface
  //    positions (one-sided at the wing's edges: only wing nodes enter).
  const int n0 = n_[0], n1 = n_[1], kl = plane_.k_lower;
  auto pos = [&](int i, int j, int c, bool deformed) {
    const std::size_t q = static_cast<std::size_t>(i + n0 * j);
    const std::size_t p = static_cast<std::size_t>(i) + static_cast<std::size_t>(n0) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n1) * static_cast<std::size_t>(kl));
    return x0_[3 * p + static_cast<std::size_t>(c)] + (deformed ? dplane_[3 * q + static_cast<std::size_t>(c)] : 0.0);
  };
  auto normal = [&](int i, int j, bool deformed, double* n) {
    const int ia = std::max(plane_.i0, i - 1), ib = std::min(plane_.i1, i + 1);
    const int ja = std::max(plane_.j0, j - 1), jb = std::min(plane_.j1, j + 1);
    double ti[3], tj[3];
    for (int c = 0; c < 3; ++c) {
      ti[c] = pos(ib, j, c, deformed) - pos(ia, j, c, deformed);
      tj[c] = pos(i, jb, c, deformed) - pos(i, ja, c, deformed);
    }
    n[0] = ti[1] * tj[2] - ti[2] * tj[1];
    n[1] = ti[2] * tj[0] - ti[0] * tj[2];
    n[2] = ti[0] * tj[1] - ti[1] * tj[0];
    const double m = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; ++c) n[c] /= m;
  };
  for (int j = plane_.j0; j <= plane_.j1; ++j)
    for (int i = plane_.i0; i <= plane_.i1; ++i) {
      double a[3], b[3];
      normal(i, j, false, a);
      normal(i, j, true, b);
      const double v[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      const double sn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double angle = std::atan2(sn, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
      double* w = omega_.data() + 3 * static_cast<std::size_t>(i + n0 * j);
      for (int c = 0; c < 3; ++c) w[c] = sn > 0.0 ? v[c] / sn * angle : 0.0;
    }
  // 2. Beyond the edges: decay along the extension lines (i lines, then j lines).
  auto extend = [&](const std::vector<Extension>& ext) {
    for (const auto& e : ext) {
      double* w = omega_.data() + 3 * static_cast<std::size_t>(e.node);
      const double* we = omega_.data() + 3 * static_cast<std::size_t>(e.edge);
      for (int c = 0; c < 3; ++c) w[c] = e.r * we[c];
    }
  };
  extend(ext_i_);
  extend(ext_j_);
  // 3. R - I from the rotation vector (Rodrigues: R = I + sin(t) K + (1 - cos t) K^2, K = [k]x).
#pragma omp parallel for schedule(static)
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i) {
      const double* w = omega_.data() + 3 * static_cast<std::size_t>(i + n0 * j);
      double* r = rot_.data() + 9 * static_cast<std::size_t>(i + n0 * j);
      const double t = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      for (int c = 0; c < 9; ++c) r[c] = 0.0;
      if (t > 0.0) {
        const double k[3] = {w[0] / t, w[1] / t, w[2] / t};
        const double K[9] = {0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0};
        const double st = std::sin(t), ct = 1.0 - std::cos(t);
        for (int row = 0; row < 3; ++row)
          for (int col = 0; col < 3; ++col) {
            double k2 = 0.0;
            for (int m = 0; m < 3; ++m) k2 += K[3 * row + m] * K[3 * m + col];
            r[3 * row + col] = st * K[3 * row + col] + ct * k2;
          }
      }
      // Symmetry planes keep their nodes in the plane: no y component from the turn there.
      if ((symmetry_root_ && j == 0) || (symmetry_side_ && j == n1 - 1))
        for (int col = 0; col < 3; ++col) r[3 + col] = 0.0;
    }
}

DeformationCheck AlgebraicGridMotion::check(const StructuredGrid& out) const {
  const int n0 = n_[0], n1 = n_[1], n2 = n_[2];
  DeformationCheck chk;
  for (std::size_t p = 0; p < dplane_.size() / 3; ++p) {
    const int i = static_cast<int>(p % static_cast<std::size_t>(n0)), j = static_cast<int>(p / static_cast<std::size_t>(n0));
    if (!plane_.covers(i, j)) continue;
    const double* d = dplane_.data() + 3 * p;
    chk.max_surface_displacement = std::max(chk.max_surface_displacement, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  }
  // Smallest volume and volume ratio.
  double best = 1e300, bestv = 1e300;
  std::size_t best_p = 0;
#pragma omp parallel
  {
    double lr = 1e300, lv = 1e300;
    std::size_t lp = 0;
#pragma omp for schedule(static) nowait
    for (int k = 0; k < n2; ++k)
      for (int j = 0; j < n1; ++j)
        for (int i = 0; i < n0; ++i) {
          const std::size_t p = out.index(i, j, k);
          const double v = interior_volume(out, i, j, k), r = v / jinv0_[p];
          lv = std::min(lv, v);
          if (r < lr || (r == lr && p < lp)) {
            lr = r;
            lp = p;
          }
        }
#pragma omp critical
    {
      bestv = std::min(bestv, lv);
      if (lr < best || (lr == best && lp < best_p)) {
        best = lr;
        best_p = lp;
      }
    }
  }
  chk.min_jinv = bestv;
  chk.min_jinv_ratio = best;
  chk.at = {static_cast<int>(best_p % static_cast<std::size_t>(n0)), static_cast<int>((best_p / static_cast<std::size_t>(n0)) % static_cast<std::size_t>(n1)),
            static_cast<int>(best_p / (static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1)))};
  if (!(best > 0.0)) {
    const auto [i, j, k] = chk.at;
    const double* x = out.xyz.data() + 3 * best_p;
    const double* x0 = x0_.data() + 3 * best_p;
    std::ostringstream m;
    m << "grid motion: the deformation folds the grid at node (" << i << "," << j << "," << k << "), x = (" << x[0]
      << "," << x[1] << "," << x[2] << ") [root chords]: volume ratio " << best << " (1/J = " << bestv
      << "), node displacement = (" << (x[0] - x0[0]) * cr_ << "," << (x[1] - x0[1]) * cr_ << "," << (x[2] - x0[2]) * cr_
      << ") m, largest wing-surface displacement " << chk.max_surface_displacement * cr_
      << " m; reduce the displacement or use a finer grid";
    throw GridFoldError(m.str());
  }
  return chk;
}

}  // namespace aero::fluid
