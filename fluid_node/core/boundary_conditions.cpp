// Boundary conditions, applied explicitly to the boundary nodes after every update (the implicit
// operators hold Delta U = 0 there). Normals come from the metrics of the face's direction.
#include <cmath>

#include "fluid_node/core/euler_solver.hpp"

namespace aero::fluid {
namespace {

struct Normal {
  double x, y, z;  ///< outward unit normal (out of the fluid) [-]
  double vn;       ///< normal speed of the boundary surface (grid motion) [-]
};

/// Outward unit normal of a node on a boundary of direction d; sign +1 when the fluid lies at
/// lower index (high face / lower slot plane), -1 when it lies at higher index.
inline Normal outward(const NodeMetrics& m, int d, double sign) {
  const double mx = m[3 * d], my = m[3 * d + 1], mz = m[3 * d + 2];
  const double im = 1.0 / std::sqrt(mx * mx + my * my + mz * mz);
  // xi_t/J = -x_t . xi_hat, so the surface's normal speed along n is -sign xi_t/J / |xi_hat|.
  return {sign * mx * im, sign * my * im, sign * mz * im, -sign * m[kXiT + d] * im};
}

/// Characteristic far field (Riemann invariants R+- = u_n +- 2a/(gamma-1) normal to the boundary;
/// entropy and tangential velocity from upstream), e.g. Blazek, "Computational Fluid Dynamics",
/// section 8.4; relative to the boundary's normal speed.
inline void farfield(const Primitive& qi, const Primitive& qf, const Normal& n, double gamma, double* out) {
  const double g1 = gamma - 1.0;
  const double ai = std::sqrt(gamma * qi.p / qi.rho), af = std::sqrt(gamma * qf.p / qf.rho);
  const double uni = qi.u * n.x + qi.v * n.y + qi.w * n.z - n.vn;
  const double unf = qf.u * n.x + qf.v * n.y + qf.w * n.z - n.vn;
  Primitive q;
  if (unf <= -af) {  // supersonic inflow
    q = qf;
  } else if (uni >= ai) {  // supersonic outflow
    q = qi;
  } else {
    const double rp = uni + 2.0 * ai / g1, rm = unf - 2.0 * af / g1;
    const double un = 0.5 * (rp + rm), a = 0.25 * g1 * (rp - rm);
    const Primitive& up = un > 0.0 ? qi : qf;  // upstream side supplies entropy and tangential velocity
    const double s = up.p / std::pow(up.rho, gamma);
    const double un_up = up.u * n.x + up.v * n.y + up.w * n.z - n.vn;
    q.rho = std::pow(a * a / (gamma * s), 1.0 / g1);
    q.p = q.rho * a * a / gamma;
    q.u = up.u + (un - un_up) * n.x;
    q.v = up.v + (un - un_up) * n.y;
    q.w = up.w + (un - un_up) * n.z;
  }
  to_conserved(q, gamma, out);
}

/// Removes the velocity normal to the surface relative to its normal speed.
inline void tangential(Primitive& q, const Normal& n) {
  const double un = q.u * n.x + q.v * n.y + q.w * n.z - n.vn;
  q.u -= un * n.x;
  q.v -= un * n.y;
  q.w -= un * n.z;
}

}  // namespace

void EulerSolver::apply_boundary_conditions() {
  const double gamma = par_.gamma;
  const Primitive qf = fs_.state(gamma);
  const auto& g = grid_;
  for (const auto& patch : g.patches) {
    const int d = patch.dir;
    const int ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
    const int nd = g.n[static_cast<std::size_t>(d)];
    const int ha = patch.hi[0] < 0 ? g.n[static_cast<std::size_t>(ta)] - 1 : patch.hi[0];
    const int hb = patch.hi[1] < 0 ? g.n[static_cast<std::size_t>(tb)] - 1 : patch.hi[1];
    const int s0 = patch.side == 0 ? 0 : nd - 1;
    const int s1 = patch.side == 0 ? 1 : nd - 2;
    const int s2 = patch.side == 0 ? 2 : nd - 3;
    const double sign = patch.side == 0 ? -1.0 : 1.0;
#pragma omp parallel for schedule(static) collapse(2)
    for (int b = patch.lo[1]; b <= hb; ++b)
      for (int a = patch.lo[0]; a <= ha; ++a) {
        const auto n0 = line_node(d, s0, a, b), n1 = line_node(d, s1, a, b), n2 = line_node(d, s2, a, b);
        const std::size_t p0 = g.index(n0[0], n0[1], n0[2]), p1 = g.index(n1[0], n1[1], n1[2]),
                          p2 = g.index(n2[0], n2[1], n2[2]);
        double* u0 = U_.data() + kNumCons * p0;
        const double* u1 = U_.data() + kNumCons * p1;
        const Normal nrm = outward(metrics_.at(p0), d, sign);
        switch (patch.type) {
          case BcType::farfield:
            farfield(to_primitive(u1, gamma), qf, nrm, gamma, u0);
            break;
          case BcType::extrapolation:
            for (int c = 0; c < kNumCons; ++c) u0[c] = u1[c];
            break;
          case BcType::symmetry: {
            // Zero normal gradient to second order, (4 f1 - f2) / 3, then no normal velocity. With
            // three nodes across (nd = 3: a quasi-2D block), f2 would be the opposite face's
            // boundary value of the previous pass, which makes the two faces differ while the
            // iterate changes; there f1 alone (zero gradient) keeps the planes identical.
            const Primitive q1 = to_primitive(u1, gamma), q2 = to_primitive(U_.data() + kNumCons * p2, gamma);
            Primitive q{(4 * q1.rho - q2.rho) / 3, (4 * q1.u - q2.u) / 3, (4 * q1.v - q2.v) / 3,
                        (4 * q1.w - q2.w) / 3, (4 * q1.p - q2.p) / 3};
            if (nd <= 3 || !(q.rho > 0.0) || !(q.p > 0.0)) q = q1;
            tangential(q, nrm);
            to_conserved(q, gamma, u0);
            break;
          }
          case BcType::slip_wall: {
            // Zeroth-order extrapolation of density, pressure and tangential velocity.
            Primitive q = to_primitive(u1, gamma);
            tangential(q, nrm);
            to_conserved(q, gamma, u0);
            break;
          }
        }
      }
  }
  if (g.slot) {
    const Slot& s = *g.slot;
    const int kl = s.k_lower;
#pragma omp parallel for schedule(static) collapse(2)
    for (int j = s.j0; j <= s.j1; ++j)
      for (int i = s.i0; i <= s.i1; ++i) {
        // Lower surface: fluid below (k < kl), outward normal along +zeta; upper: fluid above.
        for (int side = 0; side < 2; ++side) {
          const int k0 = side == 0 ? kl : kl + 1, k1 = side == 0 ? kl - 1 : kl + 2;
          const std::size_t p0 = g.index(i, j, k0), p1 = g.index(i, j, k1);
          const Normal nrm = outward(metrics_.at(p0), 2, side == 0 ? 1.0 : -1.0);
          Primitive q = to_primitive(U_.data() + kNumCons * p1, gamma);
          tangential(q, nrm);
          to_conserved(q, gamma, U_.data() + kNumCons * p0);
        }
      }
  }
  // The ghost layers of a block: the owners' values (lagged by one subiteration in the implicit
  // operators, where these nodes hold Delta U = 0 like every boundary node).
  if (exchange_) exchange_->exchange(U_.data(), kNumCons);
}

}  // namespace aero::fluid
