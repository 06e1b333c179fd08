#pragma once
// NACA 0012 at M = 0.8, alpha = 1.25 deg (AGARD AR-211; Vassberg & Jameson, J. Aircraft 47(4),
// 2010; docs/references.md) as a quasi-2D case: an O-grid with three spanwise
// planes and symmetry on both side faces.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid::testing {

struct AirfoilResult {
  double cl = 0, cd = 0, cm = 0, shock_upper = 0, drop = 0;
  int iterations = 0;
};

inline AirfoilResult run_naca0012(int n_around, int n_normal, int max_iterations, double cfl, bool verbose,
                                  double wall_spacing = 0.0) {
  AirfoilOGridSpec spec;
  spec.n_around = n_around;
  spec.n_normal = n_normal;
  spec.wall_spacing = wall_spacing > 0.0 ? wall_spacing : 4e-3 * 49.0 / n_normal * 193.0 / n_around;
  EulerSolver s(make_naca0012_ogrid(spec), SchemeParameters{}, FreeStream{0.8, 1.25 * std::numbers::pi / 180.0});
  s.apply_boundary_conditions();
  ForceReference ref;
  ref.area = spec.span_width;
  ref.moment_point = {0.25, 0.0, 0.0};
  AirfoilResult r;
  double r0 = 0;
  for (int it = 1; it <= max_iterations; ++it) {
    const double res = s.steady_iteration(cfl);
    if (it == 1) r0 = res;
    r.drop = std::log10(r0 / res);
    r.iterations = it;
    if (verbose && it % 200 == 0) {
      const auto c = integrate_forces(s, ref);
      std::printf("%d res %.3e drop %.2f CL %.4f CD %.5f\n", it, res, r.drop, c.cl, c.cd);
      std::fflush(stdout);
    }
    if (r.drop > 10.0) break;
  }
  const auto c = integrate_forces(s, ref);
  r.cl = c.cl;
  r.cd = c.cd;
  r.cm = c.cm;
  // Upper surface (z > 0, i > n/2 on the clockwise O-grid): the shock is where Cp rises fastest
  // going aft, between x/c = 0.2 and 0.95.
  const auto& g = s.grid();
  const double pinf = s.free_stream_state().state(1.4).p;
  double best = 0.0;
  for (int i = n_around / 2; i + 1 < n_around; ++i) {
    // Upper surface runs from the LE (i = n/2) back to the TE (i = n-1): x increases with i.
    const std::size_t a = g.index(i, 1, 0), b = g.index(i + 1, 1, 0);
    const double xa = g.xyz[3 * a], xb = g.xyz[3 * b];
    if (xa < 0.2 || xb > 0.95) continue;
    const double cpa = (pressure(s.state().data() + kNumCons * a, 1.4) - pinf) / 0.5;
    const double cpb = (pressure(s.state().data() + kNumCons * b, 1.4) - pinf) / 0.5;
    const double slope = (cpb - cpa) / (xb - xa);
    if (slope > best) {
      best = slope;
      r.shock_upper = 0.5 * (xa + xb);
    }
  }
  return r;
}

}  // namespace aero::fluid::testing
