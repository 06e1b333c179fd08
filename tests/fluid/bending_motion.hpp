#pragma once
// The wing plane of a generated delta-wing grid and a first-bending-like displacement of it, for
// the tests of the subiterations at the coupled step (test_subiteration_convergence.cpp,
// test_newton_krylov.cpp, test_multigrid_dual_time.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "fluid_node/core/deforming_flow.hpp"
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

/// The warm start of the dual-time step tests: three committed steps of the bending motion
/// 0.01 sin(0.4 n) m, five subiterations at dtau = dt/4 each (so the third step has a real U^{n-1},
/// phi = 1/2), then step 4 begun and its grid moved, ready to subiterate.
inline void begin_fourth_bending_step(DeformingGridFlow& flow, const StructuredGrid& g, const WingPlane& w, double dt) {
  auto move = [&](int n) { flow.move_grid(bending(g, w, 0.01 * std::sin(0.4 * n))); };
  for (int n = 1; n <= 3; ++n) {
    flow.begin_step();
    move(n);
    for (int p = 0; p < 5; ++p) flow.subiteration(0.25 * dt);
    flow.commit();
  }
  flow.begin_step();
  move(4);
}

}  // namespace aero::fluid::testing
