#include "fluid_node/core/grid.hpp"

#include <sstream>
#include <stdexcept>

namespace aero::fluid {

const char* to_string(BcType t) {
  switch (t) {
    case BcType::farfield: return "farfield";
    case BcType::extrapolation: return "extrapolation";
    case BcType::symmetry: return "symmetry";
    case BcType::slip_wall: return "slip_wall";
  }
  return "?";
}

int StructuredGrid::segments(int dir, int a, int b, std::array<Segment, 2>& out) const {
  const int nd = n[static_cast<std::size_t>(dir)];
  if (dir == 2 && slot && slot->covers(a, b)) {
    out[0] = {0, slot->k_lower, false};
    out[1] = {slot->k_lower + 1, nd - 1, false};
    return 2;
  }
  out[0] = {0, nd - 1, periodic[static_cast<std::size_t>(dir)]};
  return 1;
}

void StructuredGrid::validate() const {
  std::ostringstream msg;
  for (int d = 0; d < 3; ++d)
    if (n[static_cast<std::size_t>(d)] < 3) msg << "grid: need at least 3 nodes in direction " << d << " (got " << n[static_cast<std::size_t>(d)] << "); ";
  if (xyz.size() != 3 * points()) msg << "grid: " << xyz.size() << " coordinates for " << points() << " nodes; ";
  if (slot) {
    const auto& s = *slot;
    // On a block of a decomposed grid the planform may reach a cut face (an interface).
    const int i_min = interface[0][0] ? 0 : 1, i_max = interface[0][1] ? n[0] - 1 : n[0] - 2;
    if (s.k_lower < 2 || s.k_lower + 3 > n[2] - 1 || s.i0 < i_min || s.i1 > i_max || s.i0 > s.i1 || s.j0 < 0 ||
        s.j1 > n[1] - 1 || s.j0 > s.j1)
      msg << "grid: slot k=" << s.k_lower << " i=[" << s.i0 << "," << s.i1 << "] j=[" << s.j0 << "," << s.j1
          << "] does not fit inside the block " << n[0] << "x" << n[1] << "x" << n[2] << "; ";
    // A slot that touches a spanwise face (the root, or both faces for a full-span quasi-2D plate)
    // needs a symmetry plane there: the wall nodes on that face then satisfy both conditions (the
    // wall normal lies in the plane), and the flow can be two-dimensional.
    for (int side = 0; side < 2 && !periodic[1]; ++side) {
      if ((side == 0 ? s.j0 : s.j1) != (side == 0 ? 0 : n[1] - 1)) continue;
      if (interface[1][static_cast<std::size_t>(side)]) continue;  // the face of a neighbouring block
      if (side == 0 && s.j1 < n[1] - 1) continue;                  // wing root on the y = 0 face: the delta wing's case
      bool sym = false;
      for (const auto& p : patches)
        if (p.dir == 1 && p.side == side && p.type == BcType::symmetry) sym = true;
      if (!sym)
        msg << "grid: the slot reaches the spanwise face j = " << (side == 0 ? 0 : n[1] - 1)
            << ": that face needs a symmetry patch (full-span slot, quasi-2D); ";
    }
  }
  if (!msg.str().empty()) throw std::invalid_argument(msg.str());
  // Every node of a non-periodic face must be covered by a patch.
  for (int d = 0; d < 3; ++d) {
    if (periodic[static_cast<std::size_t>(d)]) continue;
    const int ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
    for (int side = 0; side < 2; ++side) {
      if (interface[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)]) continue;
      for (int b = 0; b < n[static_cast<std::size_t>(tb)]; ++b)
        for (int a = 0; a < n[static_cast<std::size_t>(ta)]; ++a) {
          bool covered = false;
          for (const auto& p : patches) {
            if (p.dir != d || p.side != side) continue;
            const int ha = p.hi[0] < 0 ? n[static_cast<std::size_t>(ta)] - 1 : p.hi[0];
            const int hb = p.hi[1] < 0 ? n[static_cast<std::size_t>(tb)] - 1 : p.hi[1];
            if (a >= p.lo[0] && a <= ha && b >= p.lo[1] && b <= hb) covered = true;
          }
          if (!covered) {
            std::ostringstream m;
            m << "grid: face dir " << d << " side " << side << " node (" << a << "," << b
              << ") has no boundary condition: add a patch or make the direction periodic";
            throw std::invalid_argument(m.str());
          }
        }
    }
  }
}

}  // namespace aero::fluid
