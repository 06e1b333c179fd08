#include "line_bundles.hpp"

#include <algorithm>

namespace aero::fluid {

LineBundles make_line_bundles(const StructuredGrid& g, int dir) {
  LineBundles out;
  out.dir = dir;
  out.stride = dir == 0 ? 1 : (dir == 1 ? static_cast<std::size_t>(g.n[0]) : static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]));
  const int ta = dir == 0 ? 1 : 0, tb = dir == 2 ? 1 : 2;
  const int na = g.n[static_cast<std::size_t>(ta)], nb = g.n[static_cast<std::size_t>(tb)];
  // One open bundle per segment kind (at most three: whole line, below and above the slot).
  std::vector<LineBundle> open;
  auto flush = [&](LineBundle& b) {
    b.contiguous = b.lanes == kLanes;
    for (int l = 1; l < b.lanes; ++l)
      if (b.base[static_cast<std::size_t>(l)] != b.base[0] + static_cast<std::size_t>(l)) b.contiguous = false;
    for (int l = b.lanes; l < kLanes; ++l) b.base[static_cast<std::size_t>(l)] = b.base[0];
    out.bundles.push_back(b);
    b.lanes = 0;
    b.contiguous = false;
  };
  for (int b = 0; b < nb; ++b)
    for (int a = 0; a < na; ++a) {
      std::array<Segment, 2> seg;
      const int ns = g.segments(dir, a, b, seg);
      const auto q0 = line_node(dir, 0, a, b);
      const std::size_t base = g.index(q0[0], q0[1], q0[2]);
      for (int s = 0; s < ns; ++s) {
        const Segment& sg = seg[static_cast<std::size_t>(s)];
        out.max_segment = std::max(out.max_segment, sg.hi - sg.lo + 1);
        LineBundle* ob = nullptr;
        for (auto& o : open)
          if (o.seg.lo == sg.lo && o.seg.hi == sg.hi && o.seg.periodic == sg.periodic) ob = &o;
        if (!ob) {
          open.push_back(LineBundle{sg, 0, {}});
          ob = &open.back();
        }
        ob->base[static_cast<std::size_t>(ob->lanes++)] = base;
        if (ob->lanes == kLanes) flush(*ob);
      }
    }
  for (auto& o : open)
    if (o.lanes > 0) flush(o);
  return out;
}

}  // namespace aero::fluid
