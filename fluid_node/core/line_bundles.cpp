#include "fluid_node/core/line_bundles.hpp"

#include <algorithm>

namespace aero::fluid {

LineBundles make_line_bundles(const StructuredGrid& g, int dir, const IndexBox* within) {
  LineBundles out;
  out.dir = dir;
  out.stride = dir == 0 ? 1 : (dir == 1 ? static_cast<std::size_t>(g.n[0]) : static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]));
  const int ta = dir == 0 ? 1 : 0, tb = dir == 2 ? 1 : 2;
  const int na = g.n[static_cast<std::size_t>(ta)], nb = g.n[static_cast<std::size_t>(tb)];
  const int a_lo = within ? within->lo[static_cast<std::size_t>(ta)] : 0, a_hi = within ? within->hi[static_cast<std::size_t>(ta)] : na - 1;
  const int b_lo = within ? within->lo[static_cast<std::size_t>(tb)] : 0, b_hi = within ? within->hi[static_cast<std::size_t>(tb)] : nb - 1;
  // One open bundle per segment kind (at most three: whole line, below and above the slot). A
  // bundle holds consecutive lines of one row (transverse index b) only: it is closed at the end
  // of the row and when the next line of its kind is not the neighbour of its last one.
  struct Open {
    LineBundle b;
    int last_a = -2;
  };
  std::vector<Open> open;
  auto flush = [&](LineBundle& b) {
    b.contiguous = b.lanes == kLanes;
    for (int l = 1; l < b.lanes; ++l)
      if (b.base[static_cast<std::size_t>(l)] != b.base[0] + static_cast<std::size_t>(l)) b.contiguous = false;
    for (int l = b.lanes; l < kLanes; ++l) b.base[static_cast<std::size_t>(l)] = b.base[0];
    out.bundles.push_back(b);
    b.lanes = 0;
    b.contiguous = false;
  };
  out.row_begin.assign(static_cast<std::size_t>(nb) + 1, 0);
  for (int b = 0; b < nb; ++b) {
    out.row_begin[static_cast<std::size_t>(b)] = static_cast<int>(out.bundles.size());
    if (b < b_lo || b > b_hi) continue;
    for (int a = a_lo; a <= a_hi; ++a) {
      std::array<Segment, 2> seg;
      const int ns = g.segments(dir, a, b, seg);
      const auto q0 = line_node(dir, 0, a, b);
      const std::size_t base = g.index(q0[0], q0[1], q0[2]);
      for (int s = 0; s < ns; ++s) {
        const Segment& sg = seg[static_cast<std::size_t>(s)];
        out.max_segment = std::max(out.max_segment, sg.hi - sg.lo + 1);
        Open* ob = nullptr;
        for (auto& o : open)
          if (o.b.seg.lo == sg.lo && o.b.seg.hi == sg.hi && o.b.seg.periodic == sg.periodic) ob = &o;
        if (!ob) {
          open.push_back(Open{LineBundle{sg, 0, {}, false}, -2});
          ob = &open.back();
        }
        if (ob->b.lanes > 0 && ob->last_a != a - 1) flush(ob->b);
        ob->b.base[static_cast<std::size_t>(ob->b.lanes++)] = base;
        ob->last_a = a;
        if (ob->b.lanes == kLanes) flush(ob->b);
      }
    }
    for (auto& o : open)
      if (o.b.lanes > 0) flush(o.b);
  }
  out.row_begin[static_cast<std::size_t>(nb)] = static_cast<int>(out.bundles.size());
  out.work_before.assign(out.bundles.size() + 1, 0);
  for (std::size_t i = 0; i < out.bundles.size(); ++i)
    out.work_before[i + 1] = out.work_before[i] + static_cast<std::size_t>(out.bundles[i].seg.hi - out.bundles[i].seg.lo + 1);
  return out;
}

}  // namespace aero::fluid
