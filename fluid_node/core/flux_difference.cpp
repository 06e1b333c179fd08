#include "fluid_node/core/flux_difference.hpp"

namespace aero::fluid {

namespace k = kernels;

std::size_t flux_difference_packs(int m) { return (3 * kNumCons + 3) * static_cast<std::size_t>(m + 4); }

namespace {

/// The bundle's lanes are neighbouring nodes (Contiguous) or anywhere (node = base[l] + offset).
template <bool Contiguous>
void flux_difference_lanes(const FluxDifferenceArgs& a, const LineBundle& b, LanePack* work) {
  constexpr int NC = kNumCons;
  auto lane_node = [&b](int l, std::size_t off) {
    if constexpr (Contiguous) return b.base[0] + off + static_cast<std::size_t>(l);
    else return b.base[static_cast<std::size_t>(l)] + off;
  };
  const Segment& seg = b.seg;
  const int m = seg.hi - seg.lo + 1, n = m + 4;  // buffer position q = s - lo + 2
  LanePack* u = work;                            // 5 per position
  LanePack* f = u + NC * n;                      // 5: flux F_hat
  LanePack* dis = f + NC * n;                    // 5: dissipative flux at face q+1/2
  LanePack* p = dis + NC * n;                    // pressure
  LanePack* sig = p + n;                         // spectral radius
  LanePack* nu = sig + n;                        // JST sensor
  const double gamma = a.gamma, k2 = a.k2, k4 = a.k4;
  auto line_index = [&](int q) {
    int s = seg.lo - 2 + q;
    if (seg.periodic) s = (s % a.nd + a.nd) % a.nd;
    return s;
  };

  // Gather the state (periodic wrap, or the segment's nodes), then the two linear ghosts.
  for (int q = 0; q < n; ++q) {
    const int s = line_index(q);
    if (!seg.periodic && (s < seg.lo || s > seg.hi)) continue;
    const std::size_t off = a.stride * static_cast<std::size_t>(s);
    AERO_PREFETCH_LANES(a.R, NC, b, off, 1);
    AERO_PREFETCH_LANES(a.m.x, 1, b, off, 0);
    AERO_PREFETCH_LANES(a.m.y, 1, b, off, 0);
    AERO_PREFETCH_LANES(a.m.z, 1, b, off, 0);
    AERO_PREFETCH_LANES(a.m.t, 1, b, off, 0);
    if (s + 4 <= seg.hi) AERO_PREFETCH_LANES(a.U, NC, b, off + 4 * a.stride, 0);
    for (int l = 0; l < kLanes; ++l) {
      const double* src = a.U + NC * lane_node(l, off);
      for (int c = 0; c < NC; ++c) u[NC * q + c].v[l] = src[c];
    }
  }
  if (!seg.periodic)
#pragma GCC unroll 5
    for (int c = 0; c < NC; ++c) {
      AERO_LANE_LOOP
      for (int l = 0; l < kLanes; ++l) {
        u[NC * 1 + c].v[l] = 2.0 * u[NC * 2 + c].v[l] - u[NC * 3 + c].v[l];
        u[NC * 0 + c].v[l] = 2.0 * u[NC * 1 + c].v[l] - u[NC * 2 + c].v[l];
        u[NC * (m + 2) + c].v[l] = 2.0 * u[NC * (m + 1) + c].v[l] - u[NC * m + c].v[l];
        u[NC * (m + 3) + c].v[l] = 2.0 * u[NC * (m + 2) + c].v[l] - u[NC * (m + 1) + c].v[l];
      }
    }

  // Flux, spectral radius and pressure on the nodes qa..qb that the differences use; the pressure
  // alone on the outer ghosts (for the sensor).
  const int qa = seg.periodic ? 1 : 2, qb = seg.periodic ? m + 2 : m + 1;
  for (int q = qa; q <= qb; ++q) {
    const LanePack* uq = u + NC * q;
    const std::size_t off = a.stride * static_cast<std::size_t>(line_index(q));
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const double rho = uq[kRho].v[l], mx_ = uq[kMomX].v[l], my_ = uq[kMomY].v[l], mz_ = uq[kMomZ].v[l],
                   re = uq[kEnergy].v[l];
      const k::PointState s = k::point_state(rho, mx_, my_, mz_, re, gamma);
      const std::size_t node = lane_node(l, off);
      const double mx = a.m.x[node], my = a.m.y[node], mz = a.m.z[node], mt = a.m.t[node];
      const double uc = k::contravariant_velocity(mx, my, mz, mt, s.vx, s.vy, s.vz);
      const k::Flux fl = k::euler_flux(rho, mx_, my_, mz_, re, s.p, uc, mx, my, mz, mt);
#pragma GCC unroll 5
      for (int c = 0; c < NC; ++c) f[NC * q + c].v[l] = fl.c[c];
      p[q].v[l] = s.p;
      sig[q].v[l] = k::spectral_radius(uc, k::sound_speed(s.p, s.rho_inv, gamma), k::metric_magnitude(mx, my, mz));
    }
  }
  for (int q = 0; q < n; ++q) {
    if (q >= qa && q <= qb) continue;
    const LanePack* uq = u + NC * q;
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l)
      p[q].v[l] = pressure(1.0 / uq[kRho].v[l], uq[kMomX].v[l], uq[kMomY].v[l], uq[kMomZ].v[l], uq[kEnergy].v[l], gamma);
  }
  for (int q = qa; q <= qb; ++q) {
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) nu[q].v[l] = k::jst_sensor(p[q - 1].v[l], p[q].v[l], p[q + 1].v[l]);
  }
  // Dissipative fluxes at the faces q+1/2, q = qa..qb-1.
  for (int q = qa; q < qb; ++q) {
    AERO_LANE_LOOP
    for (int l = 0; l < kLanes; ++l) {
      const k::JstFace jf = k::jst_face(sig[q].v[l], sig[q + 1].v[l], nu[q].v[l], nu[q + 1].v[l], k2, k4);
#pragma GCC unroll 5
      for (int c = 0; c < NC; ++c)
        dis[NC * q + c].v[l] =
            k::jst_flux(jf, u[NC * (q - 1) + c].v[l], u[NC * q + c].v[l], u[NC * (q + 1) + c].v[l], u[NC * (q + 2) + c].v[l]);
    }
  }

  // R (+)= (F_{q+1} - F_{q-1}) / 2 - (d_{q+1/2} - d_{q-1/2}) on the interior nodes ra..rb; with the
  // time terms, every node of the segment (its ends get the time terms alone).
  const int ra = seg.periodic ? 2 : 3, rb = seg.periodic ? m + 1 : m;
  const int wa = a.time_terms ? 2 : ra, wb = a.time_terms ? m + 1 : rb;
  for (int q = wa; q <= wb; ++q) {
    LanePack d[NC];
    const bool interior = q >= ra && q <= rb;
#pragma GCC unroll 5
    for (int c = 0; c < NC; ++c) {
      AERO_LANE_LOOP
      for (int l = 0; l < kLanes; ++l)
        d[c].v[l] = interior ? 0.5 * (f[NC * (q + 1) + c].v[l] - f[NC * (q - 1) + c].v[l]) -
                                   (dis[NC * q + c].v[l] - dis[NC * (q - 1) + c].v[l])
                             : 0.0;
    }
    const std::size_t off = a.stride * static_cast<std::size_t>(seg.lo - 2 + q);
    for (int l = 0; l < b.lanes; ++l) {
      const std::size_t node = lane_node(l, off);
      double* r = a.R + NC * node;
      if (a.time_terms) {
        const double* up = a.U + NC * node;
        const double* un = a.Un + NC * node;
        const double* unm1 = a.Unm1 + NC * node;
        const double jinv = a.jinv[node], gcl = a.gcl[node];
        for (int c = 0; c < NC; ++c) r[c] = k::time_term(a.ct, jinv, gcl, up[c], un[c], unm1[c]) + d[c].v[l];
      } else {
        for (int c = 0; c < NC; ++c) r[c] += d[c].v[l];
      }
    }
  }
}

}  // namespace

void flux_difference(const FluxDifferenceArgs& a, const LineBundle& b, LanePack* work) {
  if (b.contiguous) flux_difference_lanes<true>(a, b, work);
  else flux_difference_lanes<false>(a, b, work);
}

}  // namespace aero::fluid
