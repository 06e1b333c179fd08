#include "fluid_node/core/grid_check.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aero::fluid {

namespace {

using Vec = std::array<double, 3>;

Vec at(const std::vector<double>& xyz, const StructuredGrid& g, int i, int j, int k) {
  const std::size_t p = 3 * g.index(i, j, k);
  return {xyz[p], xyz[p + 1], xyz[p + 2]};
}

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

double triple(const Vec& a, const Vec& b, const Vec& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

std::string node(int i, int j, int k, const Vec& x) {
  std::ostringstream o;
  o.precision(6);
  o << "node (i, j, k) = (" << i << ", " << j << ", " << k << ") at (" << x[0] << ", " << x[1] << ", " << x[2]
    << ") root chords";
  return o.str();
}

}  // namespace

void check_grid_geometry(const StructuredGrid& g, const std::vector<double>& xyz,
                         const geometry::CroppedDeltaPlanform& planform, double tol) {
  if (xyz.size() != 3 * g.points())
    throw std::invalid_argument("the grid has " + std::to_string(xyz.size() / 3) + " nodes, the case " +
                                std::to_string(g.points()));
  for (std::size_t q = 0; q < xyz.size(); ++q)
    if (!std::isfinite(xyz[q])) {
      const std::size_t p = q / 3;
      const int i = static_cast<int>(p % static_cast<std::size_t>(g.n[0]));
      const int j = static_cast<int>((p / static_cast<std::size_t>(g.n[0])) % static_cast<std::size_t>(g.n[1]));
      const int k = static_cast<int>(p / (static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1])));
      throw std::invalid_argument("node (i, j, k) = (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                                  std::to_string(k) + ") has a coordinate that is not a finite number");
    }

  // 1. Every cell the same way round as the reference's first cell, at all of its corners.
  const double ref = triple(sub(at(g.xyz, g, 1, 0, 0), at(g.xyz, g, 0, 0, 0)), sub(at(g.xyz, g, 0, 1, 0), at(g.xyz, g, 0, 0, 0)),
                            sub(at(g.xyz, g, 0, 0, 1), at(g.xyz, g, 0, 0, 0)));
  const double sign = ref < 0.0 ? -1.0 : 1.0;
  for (int k = 0; k + 1 < g.n[2]; ++k)
    for (int j = 0; j + 1 < g.n[1]; ++j)
      for (int i = 0; i + 1 < g.n[0]; ++i)
        for (int c = 0; c < 8; ++c) {
          const int a = c & 1, b = (c >> 1) & 1, d = (c >> 2) & 1;
          const Vec ei = sub(at(xyz, g, i + 1, j + b, k + d), at(xyz, g, i, j + b, k + d));
          const Vec ej = sub(at(xyz, g, i + a, j + 1, k + d), at(xyz, g, i + a, j, k + d));
          const Vec ek = sub(at(xyz, g, i + a, j + b, k + 1), at(xyz, g, i + a, j + b, k));
          if (!(sign * triple(ei, ej, ek) > 0.0))
            throw std::invalid_argument("the cell at " + node(i, j, k, at(xyz, g, i, j, k)) +
                                        " is inside out or flat (its corner volume has the wrong sign): two grid "
                                        "planes are swapped or the grid folds; write the planes in order, i, j and k "
                                        "increasing as in the H-H topology");
        }

  // 2. The wing surface (the slot's planes) on the case's planform.
  if (!g.slot) return;
  const Slot& s = *g.slot;
  const double cr = planform.root_chord_m;
  double thickness = 0.0;
  for (int j = s.j0; j <= s.j1; ++j)
    for (int i = s.i0; i <= s.i1; ++i)
      thickness = std::max(thickness, std::abs(at(g.xyz, g, i, j, s.k_lower + 1)[2] - at(g.xyz, g, i, j, s.k_lower)[2]));
  for (const int k : {s.k_lower, s.k_lower + 1})
    for (const auto& [i, j] : {std::array<int, 2>{s.i0, s.j0}, {s.i1, s.j0}, {s.i0, s.j1}, {s.i1, s.j1}}) {
      const Vec x = at(xyz, g, i, j, k), want = at(g.xyz, g, i, j, k);
      const double d = std::hypot(x[0] - want[0], x[1] - want[1], x[2] - want[2]);
      if (d > tol) {
        std::ostringstream o;
        o.precision(6);
        o << "the wing corner " << node(i, j, k, x) << " is " << d << " root chords from the planform's corner ("
          << want[0] << ", " << want[1] << ", " << want[2] << "), more than the tolerance " << tol
          << ": the grid is of another wing (scaled or moved); make it for the [case] planform, in root chords";
        throw std::invalid_argument(o.str());
      }
    }
  for (const int k : {s.k_lower, s.k_lower + 1})
    for (int j = s.j0; j <= s.j1; ++j)
      for (int i = s.i0; i <= s.i1; ++i) {
        const Vec x = at(xyz, g, i, j, k);
        const double y_m = x[1] * cr;
        const bool inside = x[1] >= -tol && x[1] <= planform.semispan_m / cr + tol &&
                            x[0] >= planform.x_le(y_m) / cr - tol && x[0] <= planform.x_te(y_m) / cr + tol &&
                            std::abs(x[2]) <= thickness + tol;
        if (!inside)
          throw std::invalid_argument("the wing-surface " + node(i, j, k, x) +
                                      " is off the [case] planform (by more than the tolerance " + std::to_string(tol) +
                                      " root chords): make the grid for this planform, in root chords");
      }
}

}  // namespace aero::fluid
