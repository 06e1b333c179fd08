#pragma once
// The coarse delta wing of configs/delta_wing_coarse.toml (41 x 31 x 45 nodes, 21 x 17 on the
// wing, first normal spacing 0.002 root chords) for the steady verification tests.
#include <cmath>
#include <numbers>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/forces.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid::testing {

inline DeltaWingGridSpec coarse_delta_spec() {
  DeltaWingGridSpec spec;
  spec.n = {41, 31, 45};
  spec.surface.n_chord = 21;
  spec.surface.n_span = 17;
  spec.wall_spacing = 2e-3;
  return spec;
}

struct SteadyResult {
  double cl = 0, drop = 0;
  int iterations = 0;
};

inline SteadyResult run_delta_steady(double mach, double alpha_deg, int max_iterations, double target_drop) {
  EulerSolver s(make_delta_wing_grid(coarse_delta_spec()), SchemeParameters{},
                FreeStream{mach, alpha_deg * std::numbers::pi / 180.0});
  s.apply_boundary_conditions();
  ForceReference ref;
  ref.area = slot_planform_area(s.grid());
  SteadyResult r;
  double r0 = 0;
  for (int it = 1; it <= max_iterations; ++it) {
    const double res = s.steady_iteration(10.0);
    if (it == 1) r0 = res;
    r.drop = std::log10(r0 / res);
    r.iterations = it;
    if (r.drop >= target_drop) break;
  }
  r.cl = integrate_forces(s, ref).cl;
  return r;
}

/// Lift-curve slope of a swept wing of aspect ratio A at Mach M (Helmbold-Diederich / DATCOM
/// formula, USAF DATCOM section 4.1.3.2; Polhamus, NASA TN D-3324 form with kappa = 1):
///   C_L_alpha = 2 pi A / (2 + sqrt(A^2 beta^2 (1 + tan^2(Lambda_c/2) / beta^2) + 4)),  beta^2 = 1 - M^2.
inline double datcom_lift_slope(double A, double tan_half_chord_sweep, double mach) {
  const double b2 = 1.0 - mach * mach;
  return 2.0 * std::numbers::pi * A /
         (2.0 + std::sqrt(A * A * b2 * (1.0 + tan_half_chord_sweep * tan_half_chord_sweep / b2) + 4.0));
}

}  // namespace aero::fluid::testing
