#include "fluid_node/core/multigrid_levels.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace aero::fluid {
namespace {

const char* direction_name(int d) { return d == 0 ? "xi (i)" : d == 1 ? "eta (j)"
                                                                      : "zeta (k)"; }

/// Position of fine index f in the map, or -1.
int coarse_index(const DirectionMap& m, int f) {
  const auto it = std::lower_bound(m.fine.begin(), m.fine.end(), f);
  return it != m.fine.end() && *it == f ? static_cast<int>(it - m.fine.begin()) : -1;
}

int map_index(const DirectionMap& m, int f, const char* what) {
  const int c = coarse_index(m, f);
  if (c < 0) {
    std::ostringstream msg;
    msg << "multigrid: " << what << " at fine index " << f << " is not a node of the coarse grid";
    throw std::invalid_argument(msg.str());
  }
  return c;
}

/// Fills lo, hi, w from fine (linear interpolation in the fine index between coarse nodes).
void fill_prolongation(DirectionMap& m) {
  const int n = m.fine_n, nc = m.coarse_n();
  m.lo.assign(static_cast<std::size_t>(n), 0);
  m.hi.assign(static_cast<std::size_t>(n), 0);
  m.w.assign(static_cast<std::size_t>(n), 0.0);
  for (int c = 0; c < nc; ++c) {
    const int a = m.fine[static_cast<std::size_t>(c)];
    const bool last = c + 1 == nc;
    if (last && !m.periodic) {
      m.lo[static_cast<std::size_t>(a)] = m.hi[static_cast<std::size_t>(a)] = c;
      continue;
    }
    const int b = last ? n : m.fine[static_cast<std::size_t>(c) + 1];  // periodic: node n is node 0
    const int cb = last ? 0 : c + 1;
    for (int i = a; i < b; ++i) {
      m.lo[static_cast<std::size_t>(i)] = c;
      m.hi[static_cast<std::size_t>(i)] = i == a ? c : cb;
      m.w[static_cast<std::size_t>(i)] = static_cast<double>(i - a) / static_cast<double>(b - a);
    }
  }
}

}  // namespace

std::vector<int> fixed_indices(const StructuredGrid& g, int d) {
  const std::size_t ud = static_cast<std::size_t>(d);
  const int nd = g.n[ud];
  std::vector<int> f;
  if (!g.periodic[ud]) f = {0, nd - 1};
  for (const auto& p : g.patches) {
    if (p.dir == d) continue;
    const int ta = p.dir == 0 ? 1 : 0, tb = p.dir == 2 ? 1 : 2;
    const int t = d == ta ? 0 : d == tb ? 1
                                        : -1;
    if (t < 0) continue;
    f.push_back(p.lo[static_cast<std::size_t>(t)]);
    f.push_back(p.hi[static_cast<std::size_t>(t)] < 0 ? nd - 1 : p.hi[static_cast<std::size_t>(t)]);
  }
  if (g.slot) {
    const Slot& s = *g.slot;
    if (d == 0) f.insert(f.end(), {s.i0, s.i1});
    if (d == 1) f.insert(f.end(), {s.j0, s.j1});
    if (d == 2) f.insert(f.end(), {s.k_lower, s.k_lower + 1});
  }
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  if (g.periodic[ud] && f == std::vector<int>{0, nd - 1}) f.clear();  // full-range patches only
  return f;
}

DirectionMap identity_map(const StructuredGrid& g, int d) {
  DirectionMap m;
  m.fine_n = g.n[static_cast<std::size_t>(d)];
  m.periodic = g.periodic[static_cast<std::size_t>(d)];
  m.fine.resize(static_cast<std::size_t>(m.fine_n));
  for (int i = 0; i < m.fine_n; ++i) m.fine[static_cast<std::size_t>(i)] = i;
  fill_prolongation(m);
  return m;
}

DirectionMap coarsen_direction(const StructuredGrid& g, int d, CoarseningRule rule, std::string& why) {
  const std::size_t ud = static_cast<std::size_t>(d);
  const int nd = g.n[ud];
  why.clear();
  std::ostringstream msg;
  const std::vector<int> f = fixed_indices(g, d);
  DirectionMap m;
  m.fine_n = nd;
  m.periodic = g.periodic[ud];
  if (m.periodic) {
    // Every other node of the period: n even, and every fixed index even.
    bool ok = nd % 2 == 0;
    for (int x : f) ok = ok && x % 2 == 0;
    if (!ok) {
      msg << direction_name(d) << ": periodic with " << nd << " nodes" << (nd % 2 ? " (odd)" : "")
          << (f.empty() ? "" : " or a patch end on an odd index") << ": cannot take every other node";
      why = msg.str();
      return identity_map(g, d);
    }
    for (int i = 0; i < nd; i += 2) m.fine.push_back(i);
  } else {
    for (std::size_t s = 0; s + 1 < f.size(); ++s) {
      const int a = f[s], b = f[s + 1], len = b - a;
      if (len == 1 || len % 2 == 0) {
        for (int i = a; i < b; i += 2) m.fine.push_back(i);
        continue;
      }
      // An odd number (>= 3) of intervals between two fixed indices.
      if (rule == CoarseningRule::face_unit_interval && a == 0) {
        m.fine.push_back(0);
        for (int i = 1; i < b; i += 2) m.fine.push_back(i);
      } else if (rule == CoarseningRule::face_unit_interval && b == nd - 1) {
        for (int i = a; i < b - 1; i += 2) m.fine.push_back(i);
        m.fine.push_back(b - 1);
      } else {
        msg << direction_name(d) << ": the segment " << a << ".." << b << " between fixed indices has " << len
            << " intervals (odd)" << (rule == CoarseningRule::every_other ? "" : " and ends on no face");
        why = msg.str();
        return identity_map(g, d);
      }
    }
    m.fine.push_back(nd - 1);
  }
  if (m.coarse_n() == nd) {
    msg << direction_name(d) << ": every segment between fixed indices is a single interval";
    why = msg.str();
    return identity_map(g, d);
  }
  if (m.coarse_n() < 3) {
    msg << direction_name(d) << ": " << nd << " nodes would leave " << m.coarse_n() << " (fewer than 3)";
    why = msg.str();
    return identity_map(g, d);
  }
  fill_prolongation(m);
  return m;
}

StructuredGrid coarsen_grid(const StructuredGrid& fine, const std::array<DirectionMap, 3>& maps) {
  for (const auto& face : fine.interface)
    if (face[0] || face[1])
      throw std::invalid_argument(
          "multigrid: the grid is a block of a decomposed grid (it has interfaces); the multigrid levels are built for a "
          "whole grid only");
  StructuredGrid g;
  for (std::size_t d = 0; d < 3; ++d) {
    if (maps[d].fine_n != fine.n[d]) throw std::invalid_argument("multigrid: a direction map does not fit the grid");
    g.n[d] = maps[d].coarse_n();
  }
  g.periodic = fine.periodic;
  g.period_offset = fine.period_offset;
  g.xyz.resize(3 * g.points());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const double* x = fine.xyz.data() + 3 * fine.index(maps[0].fine[static_cast<std::size_t>(i)],
                                                           maps[1].fine[static_cast<std::size_t>(j)],
                                                           maps[2].fine[static_cast<std::size_t>(k)]);
        std::copy(x, x + 3, g.xyz.data() + 3 * g.index(i, j, k));
      }
  for (const auto& p : fine.patches) {
    FacePatch c = p;
    const int ta = p.dir == 0 ? 1 : 0, tb = p.dir == 2 ? 1 : 2;
    const auto& ma = maps[static_cast<std::size_t>(ta)];
    const auto& mb = maps[static_cast<std::size_t>(tb)];
    c.lo = {map_index(ma, p.lo[0], "a patch's range start"), map_index(mb, p.lo[1], "a patch's range start")};
    c.hi = {p.hi[0] < 0 ? -1 : map_index(ma, p.hi[0], "a patch's range end"),
            p.hi[1] < 0 ? -1 : map_index(mb, p.hi[1], "a patch's range end")};
    g.patches.push_back(c);
  }
  if (fine.slot) {
    const Slot& s = *fine.slot;
    Slot c;
    c.k_lower = map_index(maps[2], s.k_lower, "the slot's lower plane");
    if (map_index(maps[2], s.k_lower + 1, "the slot's upper plane") != c.k_lower + 1)
      throw std::invalid_argument("multigrid: the slot's two planes are not neighbours on the coarse grid");
    c.i0 = map_index(maps[0], s.i0, "the slot's edge i0");
    c.i1 = map_index(maps[0], s.i1, "the slot's edge i1");
    c.j0 = map_index(maps[1], s.j0, "the slot's edge j0");
    c.j1 = map_index(maps[1], s.j1, "the slot's edge j1");
    g.slot = c;
  }
  g.validate();
  return g;
}

GridHierarchy make_grid_hierarchy(const StructuredGrid& fine, int levels, CoarseningRule rule) {
  if (levels < 0) throw std::invalid_argument("multigrid: the number of levels must be >= 0 (0: as many as the grid allows)");
  GridHierarchy h;
  h.levels.push_back({fine, {identity_map(fine, 0), identity_map(fine, 1), identity_map(fine, 2)}});
  while (levels == 0 || static_cast<int>(h.levels.size()) < levels) {
    const StructuredGrid& g = h.levels.back().grid;
    std::array<DirectionMap, 3> maps;
    std::ostringstream stop;
    bool any = false;
    for (int d = 0; d < 3; ++d) {
      std::string why;
      maps[static_cast<std::size_t>(d)] = coarsen_direction(g, d, rule, why);
      if (maps[static_cast<std::size_t>(d)].coarsened()) {
        // Coarsened alone, the grid must stay valid (e.g. the slot at least two planes off a face).
        std::array<DirectionMap, 3> alone{identity_map(g, 0), identity_map(g, 1), identity_map(g, 2)};
        alone[static_cast<std::size_t>(d)] = maps[static_cast<std::size_t>(d)];
        try {
          (void)coarsen_grid(g, alone);
        } catch (const std::invalid_argument& e) {
          why = std::string(direction_name(d)) + ": the coarse grid would be invalid (" + e.what() + ")";
          maps[static_cast<std::size_t>(d)] = identity_map(g, d);
        }
      }
      if (maps[static_cast<std::size_t>(d)].coarsened()) any = true;
      else stop << "level " << h.levels.size() - 1 << " (" << g.n[0] << "x" << g.n[1] << "x" << g.n[2] << ") " << why << "\n";
    }
    if (!any) {
      h.stop_reason = stop.str();
      break;
    }
    StructuredGrid c = coarsen_grid(g, maps);
    h.levels.push_back({std::move(c), std::move(maps)});
  }
  if (levels > 0 && static_cast<int>(h.levels.size()) < levels) {
    std::ostringstream msg;
    msg << "multigrid: the " << fine.n[0] << "x" << fine.n[1] << "x" << fine.n[2] << " grid allows " << h.levels.size()
        << " level(s), asked for " << levels << ": " << h.stop_reason;
    throw std::invalid_argument(msg.str());
  }
  return h;
}

GridTransfer::GridTransfer(const std::array<DirectionMap, 3>& maps) : maps_(maps) {
  for (std::size_t d = 0; d < 3; ++d) {
    const DirectionMap& m = maps_[d];
    fine_n_[d] = m.fine_n;
    coarse_n_[d] = m.coarse_n();
    std::vector<std::vector<std::pair<int, double>>> entries(static_cast<std::size_t>(m.coarse_n()));
    for (int i = 0; i < m.fine_n; ++i) {
      const std::size_t ui = static_cast<std::size_t>(i);
      if (m.w[ui] == 0.0) {
        entries[static_cast<std::size_t>(m.lo[ui])].push_back({i, 1.0});
      } else {
        entries[static_cast<std::size_t>(m.lo[ui])].push_back({i, 1.0 - m.w[ui]});
        entries[static_cast<std::size_t>(m.hi[ui])].push_back({i, m.w[ui]});
      }
    }
    Stencil1d& s = stencil_[d];
    s.begin.push_back(0);
    for (const auto& e : entries) {
      for (const auto& [i, w] : e) {
        s.index.push_back(i);
        s.weight.push_back(w);
      }
      s.begin.push_back(static_cast<int>(s.index.size()));
    }
  }
}

void GridTransfer::inject(const double* fine, double* coarse, int ncomp) const {
  const std::size_t nc = static_cast<std::size_t>(ncomp);
  const int n0 = coarse_n_[0], n1 = coarse_n_[1], n2 = coarse_n_[2];
  const std::size_t f0 = static_cast<std::size_t>(fine_n_[0]), f1 = static_cast<std::size_t>(fine_n_[1]);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const std::size_t pf = static_cast<std::size_t>(maps_[0].fine[static_cast<std::size_t>(i)]) +
                               f0 * (static_cast<std::size_t>(maps_[1].fine[static_cast<std::size_t>(j)]) +
                                     f1 * static_cast<std::size_t>(maps_[2].fine[static_cast<std::size_t>(k)]));
        const std::size_t pc = static_cast<std::size_t>(i) + static_cast<std::size_t>(n0) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n1) * static_cast<std::size_t>(k));
        for (std::size_t c = 0; c < nc; ++c) coarse[nc * pc + c] = fine[nc * pf + c];
      }
}

void GridTransfer::restrict_sum(const double* fine, double* coarse, int ncomp) const {
  const std::size_t nc = static_cast<std::size_t>(ncomp);
  const int n0 = coarse_n_[0], n1 = coarse_n_[1], n2 = coarse_n_[2];
  const std::size_t f0 = static_cast<std::size_t>(fine_n_[0]), f1 = static_cast<std::size_t>(fine_n_[1]);
  const Stencil1d &sx = stencil_[0], &sy = stencil_[1], &sz = stencil_[2];
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        double* out = coarse + nc * (static_cast<std::size_t>(i) + static_cast<std::size_t>(n0) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n1) * static_cast<std::size_t>(k)));
        for (std::size_t c = 0; c < nc; ++c) out[c] = 0.0;
        for (int ez = sz.begin[static_cast<std::size_t>(k)]; ez < sz.begin[static_cast<std::size_t>(k) + 1]; ++ez)
          for (int ey = sy.begin[static_cast<std::size_t>(j)]; ey < sy.begin[static_cast<std::size_t>(j) + 1]; ++ey) {
            const double wyz = sz.weight[static_cast<std::size_t>(ez)] * sy.weight[static_cast<std::size_t>(ey)];
            const std::size_t row = f0 * (static_cast<std::size_t>(sy.index[static_cast<std::size_t>(ey)]) +
                                          f1 * static_cast<std::size_t>(sz.index[static_cast<std::size_t>(ez)]));
            for (int ex = sx.begin[static_cast<std::size_t>(i)]; ex < sx.begin[static_cast<std::size_t>(i) + 1]; ++ex) {
              const double w = wyz * sx.weight[static_cast<std::size_t>(ex)];
              const double* in = fine + nc * (row + static_cast<std::size_t>(sx.index[static_cast<std::size_t>(ex)]));
              for (std::size_t c = 0; c < nc; ++c) out[c] += w * in[c];
            }
          }
      }
}

void GridTransfer::prolong_add(const double* coarse, double* fine, int ncomp) const {
  const std::size_t nc = static_cast<std::size_t>(ncomp);
  const int n0 = fine_n_[0], n1 = fine_n_[1], n2 = fine_n_[2];
  const std::size_t c0 = static_cast<std::size_t>(coarse_n_[0]), c1 = static_cast<std::size_t>(coarse_n_[1]);
  const DirectionMap &mx = maps_[0], &my = maps_[1], &mz = maps_[2];
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    const std::size_t uk = static_cast<std::size_t>(k);
    const std::array<std::size_t, 2> kz{static_cast<std::size_t>(mz.lo[uk]), static_cast<std::size_t>(mz.hi[uk])};
    const std::array<double, 2> wz{1.0 - mz.w[uk], mz.w[uk]};
    for (int j = 0; j < n1; ++j) {
      const std::size_t uj = static_cast<std::size_t>(j);
      const std::array<std::size_t, 2> jy{static_cast<std::size_t>(my.lo[uj]), static_cast<std::size_t>(my.hi[uj])};
      const std::array<double, 2> wy{1.0 - my.w[uj], my.w[uj]};
      for (int i = 0; i < n0; ++i) {
        const std::size_t ui = static_cast<std::size_t>(i);
        const std::array<std::size_t, 2> ix{static_cast<std::size_t>(mx.lo[ui]), static_cast<std::size_t>(mx.hi[ui])};
        const std::array<double, 2> wx{1.0 - mx.w[ui], mx.w[ui]};
        double* out = fine + nc * (ui + static_cast<std::size_t>(n0) * (uj + static_cast<std::size_t>(n1) * uk));
        for (std::size_t a = 0; a < 2; ++a) {
          if (wz[a] == 0.0) continue;
          for (std::size_t b = 0; b < 2; ++b) {
            if (wy[b] == 0.0) continue;
            for (std::size_t e = 0; e < 2; ++e) {
              if (wx[e] == 0.0) continue;
              const double w = wz[a] * wy[b] * wx[e];
              const double* in = coarse + nc * (ix[e] + c0 * (jy[b] + c1 * kz[a]));
              for (std::size_t c = 0; c < nc; ++c) out[c] += w * in[c];
            }
          }
        }
      }
    }
  }
}

}  // namespace aero::fluid
