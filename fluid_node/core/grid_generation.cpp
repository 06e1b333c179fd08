#include "fluid_node/core/grid_generation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace aero::fluid {

std::vector<double> stretch_one_sided(int n, double first) {
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  if (first >= 1.0 / n) {
    for (int m = 0; m <= n; ++m) t[static_cast<std::size_t>(m)] = static_cast<double>(m) / n;
    return t;
  }
  // Solve sinh(beta/n)/sinh(beta) = first by bisection on beta in (0, 200].
  double lo = 1e-9, hi = 200.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double f = std::sinh(mid / n) / std::sinh(mid);
    (f > first ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  for (int m = 0; m <= n; ++m) t[static_cast<std::size_t>(m)] = std::sinh(beta * m / n) / std::sinh(beta);
  t.back() = 1.0;
  return t;
}

std::array<int, 2> delta_wing_indices(const DeltaWingGridSpec& s) {
  const int n_up = (s.n[0] - s.surface.n_chord) / 2;
  const int kl = s.n[2] / 2 - 1;  // lower block 0..kl, upper block kl+1..n-1
  return {n_up, kl};
}

StructuredGrid make_delta_wing_grid(const DeltaWingGridSpec& s) {
  const int nc = s.surface.n_chord, ns = s.surface.n_span;
  std::ostringstream msg;
  if (s.n[0] < nc + 6) msg << "delta grid: " << s.n[0] << " streamwise nodes cannot hold " << nc << " chordwise wing points plus 3 upstream and 3 downstream";
  else if (s.n[1] < ns + 3) msg << "delta grid: " << s.n[1] << " spanwise nodes cannot hold " << ns << " spanwise wing points plus 3 beyond the tip";
  else if (s.n[2] < 9) msg << "delta grid: need at least 9 normal nodes (got " << s.n[2] << ")";
  if (!msg.str().empty()) throw std::invalid_argument(msg.str());

  const double cr = s.planform.root_chord_m;
  const double b = s.planform.semispan_m / cr;
  const auto pts = geometry::wing_surface_points(s.planform, s.surface);  // the ONE shared definition
  const auto [i_le, kl] = delta_wing_indices(s);
  const int n_up = i_le, n_down = s.n[0] - nc - n_up;
  const int i_te = i_le + nc - 1;
  const int j_tip = ns - 1;
  const double x_in = -s.upstream, x_out = 1.0 + s.downstream;

  StructuredGrid g;
  g.n = s.n;
  g.xyz.assign(3 * g.points(), 0.0);
  // Spanwise stations beyond the tip: first spacing equal to the last wing spacing.
  const double dy_tip = (pts[static_cast<std::size_t>(j_tip * nc)].y_m - pts[static_cast<std::size_t>((j_tip - 1) * nc)].y_m) / cr;
  const int n_out = s.n[1] - ns;
  const auto ty = stretch_one_sided(n_out, dy_tip / (s.beyond_tip * b));
  // (x, y) of the plane.
  std::vector<double> px(static_cast<std::size_t>(s.n[0] * s.n[1])), py(px.size());
  for (int j = 0; j < s.n[1]; ++j) {
    const int jw = std::min(j, j_tip);
    const double y = j <= j_tip ? pts[static_cast<std::size_t>(j * nc)].y_m / cr : b + s.beyond_tip * b * ty[static_cast<std::size_t>(j - j_tip)];
    auto xw = [&](int i) { return pts[static_cast<std::size_t>(jw * nc + i)].x_m / cr; };
    for (int i = 0; i < nc; ++i) px[static_cast<std::size_t>(j * s.n[0] + i_le + i)] = xw(i);
    const double xle = xw(0), xte = xw(nc - 1);
    const auto tu = stretch_one_sided(n_up, (xw(1) - xle) / (xle - x_in));
    for (int m = 1; m <= n_up; ++m) px[static_cast<std::size_t>(j * s.n[0] + i_le - m)] = xle - (xle - x_in) * tu[static_cast<std::size_t>(m)];
    const auto td = stretch_one_sided(n_down, (xte - xw(nc - 2)) / (x_out - xte));
    for (int m = 1; m <= n_down; ++m) px[static_cast<std::size_t>(j * s.n[0] + i_te + m)] = xte + (x_out - xte) * td[static_cast<std::size_t>(m)];
    for (int i = 0; i < s.n[0]; ++i) py[static_cast<std::size_t>(j * s.n[0] + i)] = y;
  }
  // z: lower block k = 0..kl, upper block kl+1..n-1, the slot in between.
  std::vector<double> pz(static_cast<std::size_t>(s.n[2]));
  const double h = 0.5 * s.slot_thickness;
  const auto tl = stretch_one_sided(kl, s.wall_spacing / s.normal);
  for (int m = 0; m <= kl; ++m) pz[static_cast<std::size_t>(kl - m)] = -h - s.normal * tl[static_cast<std::size_t>(m)];
  const int nu = s.n[2] - 1 - (kl + 1);
  const auto tu = stretch_one_sided(nu, s.wall_spacing / s.normal);
  for (int m = 0; m <= nu; ++m) pz[static_cast<std::size_t>(kl + 1 + m)] = h + s.normal * tu[static_cast<std::size_t>(m)];
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        double* p = g.xyz.data() + 3 * g.index(i, j, k);
        p[0] = px[static_cast<std::size_t>(j * s.n[0] + i)];
        p[1] = py[static_cast<std::size_t>(j * s.n[0] + i)];
        p[2] = pz[static_cast<std::size_t>(k)];
      }
  g.patches = {
      {BcType::farfield, 0, 0, {0, 0}, {-1, -1}},       // inflow
      {BcType::extrapolation, 0, 1, {0, 0}, {-1, -1}},  // outflow
      {BcType::symmetry, 1, 0, {0, 0}, {-1, -1}},       // root plane y = 0
      {BcType::farfield, 1, 1, {0, 0}, {-1, -1}},       // beyond the tip
      {BcType::farfield, 2, 0, {0, 0}, {-1, -1}},       // below
      {BcType::farfield, 2, 1, {0, 0}, {-1, -1}},       // above
  };
  if (s.with_wing) g.slot = Slot{kl, i_le, i_te, 0, j_tip};
  g.validate();
  return g;
}

StructuredGrid make_naca0012_ogrid(const AirfoilOGridSpec& s) {
  if (s.n_around < 16 || s.n_normal < 8 || s.n_span < 3)
    throw std::invalid_argument("airfoil grid: need at least 16 x 8 x 3 nodes");
  const double pi = std::numbers::pi;
  auto half_thickness = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
  };
  const int ni = s.n_around;
  std::vector<double> sx(static_cast<std::size_t>(ni)), sz(sx.size()), nx(sx.size()), nz(sx.size());
  // Clockwise from the trailing edge (lower surface first) so that (xi, eta, zeta) is right-handed.
  for (int i = 0; i < ni; ++i) {
    const double th = 2.0 * pi * i / ni;
    // Blend uniform-in-x with cosine spacing: x = 1/2 (1 + cos th) clusters at both edges.
    const double xc = 0.5 * (1.0 + std::cos(th));
    const double xu = std::abs(1.0 - th / pi);  // uniform in x: 1 at TE, 0 at LE
    const double x = s.le_clustering * xc + (1.0 - s.le_clustering) * xu;
    sx[static_cast<std::size_t>(i)] = x;
    sz[static_cast<std::size_t>(i)] = (th < pi ? -1.0 : 1.0) * half_thickness(x);
  }
  // Outward normals from the neighbouring points (periodic).
  for (int i = 0; i < ni; ++i) {
    const int ip = (i + 1) % ni, im = (i + ni - 1) % ni;
    const double tx = sx[static_cast<std::size_t>(ip)] - sx[static_cast<std::size_t>(im)];
    const double tz = sz[static_cast<std::size_t>(ip)] - sz[static_cast<std::size_t>(im)];
    const double l = std::hypot(tx, tz);
    // Clockwise traversal: outward normal is (tz, -tx) rotated: for lower surface going toward LE
    // (tx < 0) the outward normal points to -z.
    nx[static_cast<std::size_t>(i)] = -tz / l;
    nz[static_cast<std::size_t>(i)] = tx / l;
  }
  const auto tk = stretch_one_sided(s.n_normal - 1, s.wall_spacing / s.farfield_radius);
  StructuredGrid g;
  g.n = {ni, s.n_span, s.n_normal};
  g.xyz.assign(3 * g.points(), 0.0);
  for (int k = 0; k < s.n_normal; ++k) {
    const double t = tk[static_cast<std::size_t>(k)];
    const double w = std::sqrt(t);  // normal-direction lines near the wall, radial far away
    for (int i = 0; i < ni; ++i) {
      const double th = 2.0 * pi * i / ni;
      const double fx = 0.5 + s.farfield_radius * std::cos(th), fz = -s.farfield_radius * std::sin(th);
      const double x0 = sx[static_cast<std::size_t>(i)], z0 = sz[static_cast<std::size_t>(i)];
      const double dist = std::hypot(fx - x0, fz - z0);
      const double xn = x0 + t * dist * nx[static_cast<std::size_t>(i)], zn = z0 + t * dist * nz[static_cast<std::size_t>(i)];
      const double xr = x0 + t * (fx - x0), zr = z0 + t * (fz - z0);
      for (int j = 0; j < s.n_span; ++j) {
        double* p = g.xyz.data() + 3 * g.index(i, j, k);
        p[0] = (1.0 - w) * xn + w * xr;
        p[1] = s.span_width * j / (s.n_span - 1);
        p[2] = (1.0 - w) * zn + w * zr;
      }
    }
  }
  g.periodic = {true, false, false};
  g.patches = {
      {BcType::symmetry, 1, 0, {0, 0}, {-1, -1}},
      {BcType::symmetry, 1, 1, {0, 0}, {-1, -1}},
      {BcType::slip_wall, 2, 0, {0, 0}, {-1, -1}},
      {BcType::farfield, 2, 1, {0, 0}, {-1, -1}},
  };
  g.validate();
  return g;
}

StructuredGrid make_plate_slot_grid(const PlateSlotGridSpec& s) {
  if (s.n_upstream < 3 || s.n_downstream < 3 || s.n_chord < 5 || s.n_span < 3 || s.n_normal < 10 || s.n_normal % 2 != 0)
    throw std::invalid_argument("plate grid: need n_upstream, n_downstream >= 3, n_chord >= 5, n_span >= 3 and an even n_normal >= 10");
  if (!(s.upstream > 0 && s.downstream > 0 && s.normal > 0 && s.span_width > 0 && s.slot_thickness > 0 && s.wall_spacing > 0))
    throw std::invalid_argument("plate grid: extents, slot thickness and wall spacing must be positive");
  const int nc = s.n_chord, i_le = s.n_upstream, i_te = i_le + nc - 1;
  StructuredGrid g;
  g.n = {s.n_upstream + nc + s.n_downstream, s.n_span, s.n_normal};
  // x: plate nodes blend uniform and cosine spacing (as the wing's chord_clustering).
  std::vector<double> px(static_cast<std::size_t>(g.n[0]));
  for (int m = 0; m < nc; ++m) {
    const double t = static_cast<double>(m) / (nc - 1);
    px[static_cast<std::size_t>(i_le + m)] = s.chord_clustering * 0.5 * (1.0 - std::cos(std::numbers::pi * t)) + (1.0 - s.chord_clustering) * t;
  }
  const double h_le = px[static_cast<std::size_t>(i_le + 1)], h_te = 1.0 - px[static_cast<std::size_t>(i_te - 1)];
  const auto tu = stretch_one_sided(s.n_upstream, h_le / s.upstream);
  for (int m = 1; m <= s.n_upstream; ++m) px[static_cast<std::size_t>(i_le - m)] = -s.upstream * tu[static_cast<std::size_t>(m)];
  const auto td = stretch_one_sided(s.n_downstream, h_te / s.downstream);
  for (int m = 1; m <= s.n_downstream; ++m) px[static_cast<std::size_t>(i_te + m)] = 1.0 + s.downstream * td[static_cast<std::size_t>(m)];
  // z: as the delta wing grid, the slot between k_lower and k_lower + 1.
  const int kl = s.n_normal / 2 - 1;
  std::vector<double> pz(static_cast<std::size_t>(s.n_normal));
  const double h = 0.5 * s.slot_thickness;
  const auto tz = stretch_one_sided(kl, s.wall_spacing / s.normal);
  for (int m = 0; m <= kl; ++m) {
    pz[static_cast<std::size_t>(kl - m)] = -h - s.normal * tz[static_cast<std::size_t>(m)];
    pz[static_cast<std::size_t>(kl + 1 + m)] = h + s.normal * tz[static_cast<std::size_t>(m)];
  }
  g.xyz.assign(3 * g.points(), 0.0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        double* p = g.xyz.data() + 3 * g.index(i, j, k);
        p[0] = px[static_cast<std::size_t>(i)];
        p[1] = s.span_width * j / (g.n[1] - 1);
        p[2] = pz[static_cast<std::size_t>(k)];
      }
  g.patches = {
      {BcType::farfield, 0, 0, {0, 0}, {-1, -1}},       // inflow
      {BcType::extrapolation, 0, 1, {0, 0}, {-1, -1}},  // outflow
      {BcType::symmetry, 1, 0, {0, 0}, {-1, -1}},       // spanwise faces: quasi-2D
      {BcType::symmetry, 1, 1, {0, 0}, {-1, -1}},
      {BcType::farfield, 2, 0, {0, 0}, {-1, -1}},  // below
      {BcType::farfield, 2, 1, {0, 0}, {-1, -1}},  // above
  };
  g.slot = Slot{kl, i_le, i_te, 0, g.n[1] - 1};
  g.validate();
  return g;
}

StructuredGrid make_periodic_box(std::array<int, 3> n, std::array<double, 3> length, double perturbation) {
  StructuredGrid g;
  g.n = n;
  g.xyz.assign(3 * g.points(), 0.0);
  const double tp = 2.0 * std::numbers::pi;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const double a = static_cast<double>(i) / n[0], bb = static_cast<double>(j) / n[1], c = static_cast<double>(k) / n[2];
        double* p = g.xyz.data() + 3 * g.index(i, j, k);
        const double s = perturbation * std::sin(tp * a) * std::sin(tp * bb) * std::sin(tp * c + 0.3);
        p[0] = length[0] * (a + s);
        p[1] = length[1] * (bb + perturbation * std::sin(tp * a + 0.7) * std::sin(tp * c));
        p[2] = length[2] * (c + 0.5 * s);
      }
  g.periodic = {true, true, true};
  for (int d = 0; d < 3; ++d) g.period_offset[static_cast<std::size_t>(d)][static_cast<std::size_t>(d)] = length[static_cast<std::size_t>(d)];
  g.validate();
  return g;
}

}  // namespace aero::fluid
