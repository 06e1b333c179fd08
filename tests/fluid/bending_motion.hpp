#pragma once
// The wing plane of a generated delta-wing grid and a first-bending-like displacement of it, for
// the tests of the subiterations at the coupled step (test_subiteration_convergence.cpp,
// test_newton_krylov.cpp).
#include <algorithm>
#include <vector>

#include "fluid_node/core/grid_generation.hpp"
#include "fluid_node/core/grid_motion.hpp"

namespace aero::fluid::testing {

/// The slot rectangle of the wing in the grid of `s`.
inline WingPlane wing_plane(const DeltaWingGridSpec& s) {
  const auto [i_le, kl] = delta_wing_indices(s);
  return Slot{kl, i_le, i_le + s.surface.n_chord - 1, 0, s.surface.n_span - 1};
}

/// d_z = a (y / y_tip)^2 [m] at every wing-surface point (tip deflection a), 3 per point.
inline std::vector<double> bending(const StructuredGrid& g, const WingPlane& w, double a) {
  double y_tip = 0.0;
  for (int j = w.j0; j <= w.j1; ++j) y_tip = std::max(y_tip, g.xyz[3 * g.index(w.i0, j, w.k_lower) + 1]);
  std::vector<double> d;
  for (int j = w.j0; j <= w.j1; ++j)
    for (int i = w.i0; i <= w.i1; ++i) {
      const double y = g.xyz[3 * g.index(i, j, w.k_lower) + 1] / y_tip;
      d.insert(d.end(), {0.0, 0.0, a * y * y});
    }
  return d;
}

}  // namespace aero::fluid::testing
