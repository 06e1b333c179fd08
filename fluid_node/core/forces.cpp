#include "fluid_node/core/forces.hpp"

#include <cmath>
#include <stdexcept>

namespace aero::fluid {
namespace {

struct Vec {
  double x, y, z;
};
inline Vec sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec cross(const Vec& a, const Vec& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// Adds the pressure force of one wall surface of nodes (a, b) -> node index; `into` is the unit
// direction into the body at the quad's first corner (metric of the surface direction times sign).
template <class NodeFn>
void add_surface(const EulerSolver& s, int na, int nb, NodeFn node, int dir, double sign, double pinf,
                 const ForceReference& ref, std::array<double, 3>& F, double& My) {
  const auto& g = s.grid();
  const auto& U = s.state();
  const double gamma = s.parameters().gamma;
  for (int b = 0; b + 1 < nb; ++b)
    for (int a = 0; a + 1 < na; ++a) {
      const std::size_t p00 = node(a, b), p10 = node(a + 1, b), p11 = node(a + 1, b + 1), p01 = node(a, b + 1);
      const double* x00 = g.xyz.data() + 3 * p00;
      const double* x10 = g.xyz.data() + 3 * p10;
      const double* x11 = g.xyz.data() + 3 * p11;
      const double* x01 = g.xyz.data() + 3 * p01;
      Vec A = cross(sub(x11, x00), sub(x01, x10));
      A = {0.5 * A.x, 0.5 * A.y, 0.5 * A.z};
      const NodeMetrics m = s.metrics().at(p00);
      const double dotn = sign * (A.x * m[3 * dir] + A.y * m[3 * dir + 1] + A.z * m[3 * dir + 2]);
      if (dotn < 0.0) A = {-A.x, -A.y, -A.z};
      const double pbar = 0.25 * (pressure(U.data() + kNumCons * p00, gamma) + pressure(U.data() + kNumCons * p10, gamma) +
                                  pressure(U.data() + kNumCons * p11, gamma) + pressure(U.data() + kNumCons * p01, gamma)) -
                          pinf;
      const Vec f{pbar * A.x, pbar * A.y, pbar * A.z};
      F[0] += f.x;
      F[1] += f.y;
      F[2] += f.z;
      const double cx = 0.25 * (x00[0] + x10[0] + x11[0] + x01[0]) - ref.moment_point[0];
      const double cz = 0.25 * (x00[2] + x10[2] + x11[2] + x01[2]) - ref.moment_point[2];
      My += cz * f.x - cx * f.z;
    }
}

}  // namespace

std::vector<IndexBox> force_surface_boxes(const StructuredGrid& g) {
  std::vector<IndexBox> out;
  for (const auto& patch : g.patches) {
    if (patch.type != BcType::slip_wall) continue;
    const auto d = static_cast<std::size_t>(patch.dir);
    const std::size_t ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
    IndexBox b;
    b.lo[d] = b.hi[d] = patch.side == 0 ? 0 : g.n[d] - 1;
    b.lo[ta] = patch.lo[0];
    b.hi[ta] = patch.hi[0] < 0 ? g.n[ta] - 1 : patch.hi[0];
    b.lo[tb] = patch.lo[1];
    b.hi[tb] = patch.hi[1] < 0 ? g.n[tb] - 1 : patch.hi[1];
    out.push_back(b);
  }
  if (g.slot) {
    const Slot& sl = *g.slot;
    out.push_back({{sl.i0, sl.j0, sl.k_lower}, {sl.i1, sl.j1, sl.k_lower + 1}});
  }
  return out;
}

ForceCoefficients integrate_forces(const EulerSolver& s, const ForceReference& ref) {
  const auto& g = s.grid();
  const double gamma = s.parameters().gamma;
  const double pinf = s.free_stream_state().state(gamma).p;
  std::array<double, 3> F{0, 0, 0};
  double My = 0.0;
  for (const auto& patch : g.patches) {
    if (patch.type != BcType::slip_wall) continue;
    const int d = patch.dir;
    const int ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
    const int ha = patch.hi[0] < 0 ? g.n[static_cast<std::size_t>(ta)] - 1 : patch.hi[0];
    const int hb = patch.hi[1] < 0 ? g.n[static_cast<std::size_t>(tb)] - 1 : patch.hi[1];
    const int s0 = patch.side == 0 ? 0 : g.n[static_cast<std::size_t>(d)] - 1;
    const bool wrap = g.periodic[static_cast<std::size_t>(ta)] && patch.lo[0] == 0 && ha == g.n[static_cast<std::size_t>(ta)] - 1;
    const int na = ha - patch.lo[0] + 1 + (wrap ? 1 : 0), nb = hb - patch.lo[1] + 1;
    auto node = [&](int a, int b) {
      int aa = patch.lo[0] + a;
      if (aa > ha) aa -= g.n[static_cast<std::size_t>(ta)];
      const auto q = line_node(d, s0, aa, patch.lo[1] + b);
      return g.index(q[0], q[1], q[2]);
    };
    // Into the body: against the fluid side (side 0: fluid at higher index).
    add_surface(s, na, nb, node, d, patch.side == 0 ? -1.0 : 1.0, pinf, ref, F, My);
  }
  if (g.slot) {
    const Slot& sl = *g.slot;
    for (int side = 0; side < 2; ++side) {
      const int k = side == 0 ? sl.k_lower : sl.k_lower + 1;
      auto node = [&](int a, int b) { return g.index(sl.i0 + a, sl.j0 + b, k); };
      add_surface(s, sl.i1 - sl.i0 + 1, sl.j1 - sl.j0 + 1, node, 2, side == 0 ? 1.0 : -1.0, pinf, ref, F, My);
    }
  }
  const double q = 0.5;  // q_inf / (rho_inf U_inf^2)
  const double qs = q * ref.area;
  const double al = s.free_stream_state().alpha_rad;
  ForceCoefficients c;
  c.cf = {F[0] / qs, F[1] / qs, F[2] / qs};
  c.cl = c.cf[2] * std::cos(al) - c.cf[0] * std::sin(al);
  c.cd = c.cf[0] * std::cos(al) + c.cf[2] * std::sin(al);
  c.cm = My / (qs * ref.length);
  return c;
}

std::vector<double> SlotSurfacePressure::jump() const {
  std::vector<double> j(cp_lower.size());
  for (std::size_t p = 0; p < j.size(); ++p) j[p] = cp_lower[p] - cp_upper[p];
  return j;
}

SlotSurfacePressure slot_surface_pressure(const EulerSolver& s) {
  const auto& g = s.grid();
  if (!g.slot) throw std::invalid_argument("slot_surface_pressure: the grid has no wing slot");
  const Slot& sl = *g.slot;
  const double gamma = s.parameters().gamma;
  const double pinf = s.free_stream_state().state(gamma).p;
  SlotSurfacePressure out;
  out.n_chord = sl.i1 - sl.i0 + 1;
  out.n_span = sl.j1 - sl.j0 + 1;
  for (int j = sl.j0; j <= sl.j1; ++j)
    for (int i = sl.i0; i <= sl.i1; ++i) {
      out.cp_lower.push_back((pressure(s.state().data() + kNumCons * g.index(i, j, sl.k_lower), gamma) - pinf) / 0.5);
      out.cp_upper.push_back((pressure(s.state().data() + kNumCons * g.index(i, j, sl.k_lower + 1), gamma) - pinf) / 0.5);
    }
  return out;
}

double generalized_force(const EulerSolver& s, const std::vector<double>& phi) {
  const auto& g = s.grid();
  if (!g.slot) throw std::invalid_argument("generalized_force: the grid has no wing slot");
  const Slot& sl = *g.slot;
  const int nc = sl.i1 - sl.i0 + 1, ns = sl.j1 - sl.j0 + 1;
  if (phi.size() != 3 * static_cast<std::size_t>(nc * ns))
    throw std::invalid_argument("generalized_force: " + std::to_string(phi.size()) + " shape values for " +
                                std::to_string(nc * ns) + " wing-surface points (3 per point expected)");
  const double gamma = s.parameters().gamma;
  const double pinf = s.free_stream_state().state(gamma).p;
  const auto& U = s.state();
  double Q = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int k = side == 0 ? sl.k_lower : sl.k_lower + 1;
    const double sign = side == 0 ? 1.0 : -1.0;  // into the body: +zeta below the slot, -zeta above
    for (int b = 0; b + 1 < ns; ++b)
      for (int a = 0; a + 1 < nc; ++a) {
        const int ca[4] = {a, a + 1, a + 1, a}, cb[4] = {b, b, b + 1, b + 1};
        std::size_t p[4];
        for (int c = 0; c < 4; ++c) p[c] = g.index(sl.i0 + ca[c], sl.j0 + cb[c], k);
        const double* x00 = g.xyz.data() + 3 * p[0];
        const double* x10 = g.xyz.data() + 3 * p[1];
        const double* x11 = g.xyz.data() + 3 * p[2];
        const double* x01 = g.xyz.data() + 3 * p[3];
        Vec A = cross(sub(x11, x00), sub(x01, x10));
        A = {0.5 * A.x, 0.5 * A.y, 0.5 * A.z};
        const NodeMetrics m = s.metrics().at(p[0]);
        if (sign * (A.x * m[6] + A.y * m[7] + A.z * m[8]) < 0.0) A = {-A.x, -A.y, -A.z};
        double pbar = -pinf, ph[3] = {0.0, 0.0, 0.0};
        for (int c = 0; c < 4; ++c) {
          pbar += 0.25 * pressure(U.data() + kNumCons * p[c], gamma);
          const std::size_t q = 3 * static_cast<std::size_t>(ca[c] + nc * cb[c]);
          for (int e = 0; e < 3; ++e) ph[e] += 0.25 * phi[q + static_cast<std::size_t>(e)];
        }
        Q += pbar * (A.x * ph[0] + A.y * ph[1] + A.z * ph[2]);
      }
  }
  return Q;
}

double slot_planform_area(const StructuredGrid& g) {
  if (!g.slot) return 0.0;
  const Slot& sl = *g.slot;
  double area = 0.0;
  for (int j = sl.j0; j < sl.j1; ++j)
    for (int i = sl.i0; i < sl.i1; ++i) {
      const double* a = g.xyz.data() + 3 * g.index(i, j, sl.k_lower);
      const double* b = g.xyz.data() + 3 * g.index(i + 1, j, sl.k_lower);
      const double* c = g.xyz.data() + 3 * g.index(i + 1, j + 1, sl.k_lower);
      const double* d = g.xyz.data() + 3 * g.index(i, j + 1, sl.k_lower);
      area += 0.5 * std::abs((c[0] - a[0]) * (d[1] - b[1]) - (c[1] - a[1]) * (d[0] - b[0]));
    }
  return area;
}

}  // namespace aero::fluid
