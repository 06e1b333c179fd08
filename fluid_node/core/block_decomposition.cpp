#include "fluid_node/core/block_decomposition.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace aero::fluid {
namespace {

/// Owned nodes per direction at least: one more than the overlap, so that the overlap a block
/// lends its neighbour is its own nodes.
int min_block(int overlap) { return overlap + 1; }
/// Cost factor per zeta cut: the zeta lines carry the stiffest implicit factor (directional
/// Courant numbers ~350 at the coupled step, normal to the clustered wall), and lagging it across a
/// cut stalls the subiterations there (measured, docs/fluid.md "Parallel (MPI)": 1x2x2 on the
/// coarse wing left an update RMS of 2.8e-4 after 80 subiterations of the coupled step, one block
/// 9.2e-7; 2x2x1 converges like one block).
constexpr double kZetaCutPenalty = 0.5;

/// Whether a cut before index c in direction d is allowed (see the header).
bool cut_allowed(const StructuredGrid& g, int d, int c, int overlap) {
  const int nd = g.n[static_cast<std::size_t>(d)];
  if (c < 3 || c > nd - 3) return false;
  if (d == 2 && g.slot) {
    const int kl = g.slot->k_lower;
    return c <= kl - overlap || c >= kl + 2 + overlap;
  }
  return true;
}

/// Whether a cut before c in direction d separates nodes of the wing planform (cuts the slot's lines).
bool cuts_planform(const StructuredGrid& g, int d, int c) {
  if (!g.slot || d == 2) return false;
  const Slot& s = *g.slot;
  return d == 0 ? (c > s.i0 && c <= s.i1) : (c > s.j0 && c <= s.j1);
}

/// Three times the work length of nodes a..b of a direction with nd nodes: a block's line passes
/// run along the lines through its owned nodes, each over its extended length, so a block of
/// owned lengths o_d with s_d cut sides (L layers each) does (o_d + L s_d) prod_{e != d} o_e
/// line-node work in the pass along d; the mean over the three passes is prod_d o_d (1 + sum_d
/// L s_d / (3 o_d)) ~ prod_d (o_d + L s_d / 3) to first order in L / o. The automatic choice
/// balances that product, per direction in thirds of a node.
int work_length3(int a, int b, int nd, int overlap) { return 3 * (b - a + 1) + overlap * ((a > 0 ? 1 : 0) + (b < nd - 1 ? 1 : 0)); }

struct Cost1D {
  int max_len = std::numeric_limits<int>::max();
  int planform_cuts = 0;
  [[nodiscard]] bool better(const Cost1D& o) const {
    return max_len < o.max_len || (max_len == o.max_len && planform_cuts < o.planform_cuts);
  }
};

/// Cuts of direction d into p blocks with the smallest largest work length (then the fewest
/// planform cuts): dynamic programming over the block ends. Returns false when impossible.
bool best_cuts(const StructuredGrid& g, int d, int p, int overlap, std::vector<int>& cuts, Cost1D& cost) {
  const int nd = g.n[static_cast<std::size_t>(d)];
  cuts.clear();
  if (p == 1) {
    cost = {3 * nd, 0};
    return true;
  }
  if (g.periodic[static_cast<std::size_t>(d)]) return false;
  // best[m][s]: blocks 0..m-1 cover nodes 0..s-1 and s is a cut (or nd).
  const Cost1D none;
  std::vector<std::vector<Cost1D>> best(static_cast<std::size_t>(p) + 1, std::vector<Cost1D>(static_cast<std::size_t>(nd) + 1, none));
  std::vector<std::vector<int>> from(static_cast<std::size_t>(p) + 1, std::vector<int>(static_cast<std::size_t>(nd) + 1, -1));
  best[0][0] = {0, 0};
  for (int m = 1; m <= p; ++m)
    for (int s = min_block(overlap); s <= nd; ++s) {
      if (m < p && (s == nd || !cut_allowed(g, d, s, overlap))) continue;
      if (m == p && s != nd) continue;
      for (int t = 0; t + min_block(overlap) <= s; ++t) {
        const Cost1D& prev = best[static_cast<std::size_t>(m) - 1][static_cast<std::size_t>(t)];
        if (prev.max_len == none.max_len) continue;
        const Cost1D c{std::max(prev.max_len, work_length3(t, s - 1, nd, overlap)),
                       prev.planform_cuts + (t > 0 && cuts_planform(g, d, t) ? 1 : 0)};
        if (c.better(best[static_cast<std::size_t>(m)][static_cast<std::size_t>(s)])) {
          best[static_cast<std::size_t>(m)][static_cast<std::size_t>(s)] = c;
          from[static_cast<std::size_t>(m)][static_cast<std::size_t>(s)] = t;
        }
      }
    }
  cost = best[static_cast<std::size_t>(p)][static_cast<std::size_t>(nd)];
  if (cost.max_len == none.max_len) return false;
  for (int m = p, s = nd; m > 1; --m) {
    s = from[static_cast<std::size_t>(m)][static_cast<std::size_t>(s)];
    cuts.push_back(s);
  }
  std::reverse(cuts.begin(), cuts.end());
  return true;
}

}  // namespace

std::size_t IndexBox::points() const {
  if (empty()) return 0;
  return static_cast<std::size_t>(size(0)) * static_cast<std::size_t>(size(1)) * static_cast<std::size_t>(size(2));
}

IndexBox intersect(const IndexBox& a, const IndexBox& b) {
  IndexBox r;
  for (std::size_t d = 0; d < 3; ++d) {
    r.lo[d] = std::max(a.lo[d], b.lo[d]);
    r.hi[d] = std::min(a.hi[d], b.hi[d]);
  }
  return r;
}

int BlockDecomposition::blocks() const {
  const auto c = counts();
  return c[0] * c[1] * c[2];
}

std::array<int, 3> BlockDecomposition::block_position(int b) const {
  const auto c = counts();
  return {b % c[0], (b / c[0]) % c[1], b / (c[0] * c[1])};
}

IndexBox BlockDecomposition::owned(int b) const {
  const auto q = block_position(b);
  IndexBox r;
  for (std::size_t d = 0; d < 3; ++d) {
    const auto& c = cuts[d];
    const auto m = static_cast<std::size_t>(q[d]);
    r.lo[d] = m == 0 ? 0 : c[m - 1];
    r.hi[d] = m == c.size() ? n[d] - 1 : c[m] - 1;
  }
  return r;
}

IndexBox BlockDecomposition::extended(int b) const {
  IndexBox r = owned(b);
  for (std::size_t d = 0; d < 3; ++d) {
    if (r.lo[d] > 0) r.lo[d] -= overlap;
    if (r.hi[d] < n[d] - 1) r.hi[d] += overlap;
  }
  return r;
}

IndexBox BlockDecomposition::output_piece(int b) const {
  IndexBox r = owned(b);
  for (std::size_t d = 0; d < 3; ++d)
    if (r.hi[d] < n[d] - 1) ++r.hi[d];
  return r;
}

int BlockDecomposition::owner(int i, int j, int k) const {
  const std::array<int, 3> q{i, j, k};
  std::array<int, 3> pos{};
  for (std::size_t d = 0; d < 3; ++d)
    pos[d] = static_cast<int>(std::upper_bound(cuts[d].begin(), cuts[d].end(), q[d]) - cuts[d].begin());
  const auto c = counts();
  return pos[0] + c[0] * (pos[1] + c[1] * pos[2]);
}

double BlockDecomposition::imbalance() const {
  std::size_t largest = 0;
  for (int b = 0; b < blocks(); ++b) largest = std::max(largest, extended(b).points());
  const double mean = static_cast<double>(n[0]) * n[1] * n[2] / blocks();
  return static_cast<double>(largest) / mean;
}

double BlockDecomposition::line_work(int b) const {
  const IndexBox o = owned(b), e = extended(b);
  double w = 0.0;
  for (int d = 0; d < 3; ++d) w += static_cast<double>(o.points()) / o.size(d) * e.size(d);
  return w / 3.0;
}

double BlockDecomposition::work_imbalance() const {
  double largest = 0.0;
  for (int b = 0; b < blocks(); ++b) largest = std::max(largest, line_work(b));
  return largest / (static_cast<double>(n[0]) * n[1] * n[2] / blocks());
}

std::size_t BlockDecomposition::halo_points() const {
  std::size_t s = 0;
  for (int b = 0; b < blocks(); ++b) s += extended(b).points() - owned(b).points();
  return s;
}

std::string BlockDecomposition::describe() const {
  const auto c = counts();
  std::ostringstream m;
  m << c[0] << "x" << c[1] << "x" << c[2] << " (" << (automatic ? "automatic" : "from [fluid] decomposition") << "): " << blocks()
    << (blocks() == 1 ? " block" : " blocks");
  const char* names = "ijk";
  for (std::size_t d = 0; d < 3; ++d) {
    m << (d == 0 ? "; " : " | ") << names[d];
    int lo = 0;
    for (std::size_t q = 0; q <= cuts[d].size(); ++q) {
      const int hi = q < cuts[d].size() ? cuts[d][q] - 1 : n[d] - 1;
      m << " " << lo << "-" << hi;
      lo = hi + 1;
    }
  }
  m.setf(std::ios::fixed);
  m.precision(2);
  m << "; overlap " << overlap << " layers; largest block (overlap included) " << imbalance() << " x the mean, its line-pass work "
    << work_imbalance() << " x";
  return m.str();
}

BlockDecomposition decompose(const StructuredGrid& g, int ranks, std::array<int, 3> counts, int overlap) {
  if (ranks < 1) throw std::invalid_argument("decomposition: the rank count must be at least 1");
  if (overlap < kMinBlockOverlap || overlap > kMaxBlockOverlap)
    throw std::invalid_argument("decomposition: an overlap of " + std::to_string(overlap) + " layers; it must be " +
                                std::to_string(kMinBlockOverlap) + " to " + std::to_string(kMaxBlockOverlap) +
                                " (2: what the owned nodes' right-hand side reads)");
  const bool automatic = counts == std::array<int, 3>{0, 0, 0};
  if (!automatic && counts[0] * counts[1] * counts[2] != ranks) {
    std::ostringstream m;
    m << "decomposition " << counts[0] << "x" << counts[1] << "x" << counts[2] << " has " << counts[0] * counts[1] * counts[2]
      << " blocks for " << ranks << " ranks: the product must be the rank count";
    throw std::invalid_argument(m.str());
  }
  BlockDecomposition best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int p0 = 1; p0 <= ranks; ++p0) {
    if (ranks % p0) continue;
    for (int p1 = 1; p1 <= ranks / p0; ++p1) {
      if ((ranks / p0) % p1) continue;
      const std::array<int, 3> p{p0, p1, ranks / p0 / p1};
      if (!automatic && p != counts) continue;
      BlockDecomposition dec;
      dec.n = g.n;
      dec.automatic = automatic;
      dec.overlap = overlap;
      double work = 1.0;
      int planform_cuts = 0;
      bool ok = true;
      for (int d = 0; d < 3 && ok; ++d) {
        Cost1D c;
        ok = best_cuts(g, d, p[static_cast<std::size_t>(d)], overlap, dec.cuts[static_cast<std::size_t>(d)], c);
        work *= c.max_len;
        planform_cuts += c.planform_cuts;
      }
      if (!ok) continue;
      const double cost = work * (1.0 + 0.03 * planform_cuts) * (1.0 + kZetaCutPenalty * (p[2] - 1));
      if (cost < best_cost) {
        best_cost = cost;
        best = dec;
      }
    }
  }
  if (!(best_cost < std::numeric_limits<double>::infinity())) {
    std::ostringstream m;
    m << "decomposition: the " << g.n[0] << "x" << g.n[1] << "x" << g.n[2] << " grid cannot be split into " << ranks << " blocks";
    if (!automatic) m << " as " << counts[0] << "x" << counts[1] << "x" << counts[2];
    m << " (each block owns at least " << min_block(overlap) << " nodes per direction, cuts stay 3 nodes off the faces and "
      << overlap << " off the wing slot's planes, periodic directions are not cut): use fewer ranks"
      << (automatic ? "" : " or another decomposition");
    throw std::invalid_argument(m.str());
  }
  return best;
}

std::array<int, 3> parse_decomposition(const std::string& s) {
  if (s == "auto") return {0, 0, 0};
  std::array<int, 3> c{0, 0, 0};
  std::size_t pos = 0;
  for (std::size_t d = 0; d < 3; ++d) {
    std::size_t used = 0;
    int v = 0;
    try {
      if (pos >= s.size() || s[pos] < '0' || s[pos] > '9') throw std::invalid_argument("digit");
      v = std::stoi(s.substr(pos), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || v < 1) throw std::invalid_argument("decomposition '" + s + "': expected \"auto\" or PxQxR (e.g. 1x2x1)");
    c[d] = v;
    pos += used;
    if (d < 2) {
      if (pos >= s.size() || s[pos] != 'x')
        throw std::invalid_argument("decomposition '" + s + "': expected \"auto\" or PxQxR (e.g. 1x2x1)");
      ++pos;
    }
  }
  if (pos != s.size()) throw std::invalid_argument("decomposition '" + s + "': expected \"auto\" or PxQxR (e.g. 1x2x1)");
  return c;
}

StructuredGrid block_grid(const StructuredGrid& global, const IndexBox& box) {
  StructuredGrid b;
  for (std::size_t d = 0; d < 3; ++d) {
    b.n[d] = box.size(static_cast<int>(d));
    b.interface[d] = {box.lo[d] > 0, box.hi[d] < global.n[d] - 1};
    b.periodic[d] = global.periodic[d];
    b.period_offset[d] = global.period_offset[d];
    if (global.periodic[d] && (b.interface[d][0] || b.interface[d][1]))
      throw std::invalid_argument("decomposition: a periodic direction cannot be cut");
  }
  b.xyz.resize(3 * b.points());
  copy_box_to_block(global.n, global.xyz.data(), box, 3, b.xyz.data());
  for (const auto& p : global.patches) {
    const auto d = static_cast<std::size_t>(p.dir);
    if (p.side == 0 ? box.lo[d] != 0 : box.hi[d] != global.n[d] - 1) continue;
    const std::size_t ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
    FacePatch q = p;
    const std::array<std::size_t, 2> t{ta, tb};
    bool empty = false;
    for (std::size_t e = 0; e < 2; ++e) {
      const int hi = p.hi[e] < 0 ? global.n[t[e]] - 1 : p.hi[e];
      const int lo = std::max(p.lo[e], box.lo[t[e]]), h = std::min(hi, box.hi[t[e]]);
      if (lo > h) empty = true;
      q.lo[e] = lo - box.lo[t[e]];
      q.hi[e] = h - box.lo[t[e]];
    }
    if (!empty) b.patches.push_back(q);
  }
  if (global.slot) {
    const Slot& s = *global.slot;
    Slot c = s;
    c.i0 = std::max(s.i0, box.lo[0]) - box.lo[0];
    c.i1 = std::min(s.i1, box.hi[0]) - box.lo[0];
    c.j0 = std::max(s.j0, box.lo[1]) - box.lo[1];
    c.j1 = std::min(s.j1, box.hi[1]) - box.lo[1];
    c.k_lower = s.k_lower - box.lo[2];
    const bool in_k = s.k_lower >= box.lo[2] && s.k_lower <= box.hi[2], in_k1 = s.k_lower + 1 >= box.lo[2] && s.k_lower + 1 <= box.hi[2];
    if (in_k != in_k1) throw std::invalid_argument("decomposition: a block boundary lies between the wing slot's planes");
    if (in_k && c.i0 <= c.i1 && c.j0 <= c.j1) b.slot = c;
  }
  b.validate();
  return b;
}

BlockPlacement block_placement(const BlockDecomposition& dec, int b) {
  BlockPlacement p;
  const IndexBox e = dec.extended(b), o = dec.owned(b);
  p.offset = e.lo;
  p.global_n = dec.n;
  for (std::size_t d = 0; d < 3; ++d) {
    p.owned.lo[d] = o.lo[d] - e.lo[d];
    p.owned.hi[d] = o.hi[d] - e.lo[d];
  }
  p.rank = b;
  return p;
}

void copy_box_to_block(const std::array<int, 3>& gn, const double* global, const IndexBox& box, int ncomp, double* block) {
  const std::size_t nc = static_cast<std::size_t>(ncomp), w = static_cast<std::size_t>(box.size(0)) * nc;
  std::size_t q = 0;
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j, q += w) {
      const std::size_t p = static_cast<std::size_t>(box.lo[0]) +
                            static_cast<std::size_t>(gn[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(gn[1]) * static_cast<std::size_t>(k));
      std::copy(global + nc * p, global + nc * p + w, block + q);
    }
}

void copy_block_to_box(const IndexBox& box, const double* block, const IndexBox& sub, const std::array<int, 3>& gn, int ncomp,
                       double* global) {
  const std::size_t nc = static_cast<std::size_t>(ncomp), w = static_cast<std::size_t>(sub.size(0)) * nc;
  for (int k = sub.lo[2]; k <= sub.hi[2]; ++k)
    for (int j = sub.lo[1]; j <= sub.hi[1]; ++j) {
      const std::size_t p = static_cast<std::size_t>(sub.lo[0]) +
                            static_cast<std::size_t>(gn[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(gn[1]) * static_cast<std::size_t>(k));
      const std::size_t q = static_cast<std::size_t>(sub.lo[0] - box.lo[0]) +
                            static_cast<std::size_t>(box.size(0)) *
                                (static_cast<std::size_t>(j - box.lo[1]) + static_cast<std::size_t>(box.size(1)) * static_cast<std::size_t>(k - box.lo[2]));
      std::copy(block + nc * q, block + nc * q + w, global + nc * p);
    }
}

}  // namespace aero::fluid
