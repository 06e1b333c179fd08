// Thin flat plate in harmonic plunge at M = 0.3 against Theodorsen's theory (fluid part 2 issue;
// reference: docs/references.md, Theodorsen NACA Report 496, 1935; Bisplinghoff,
// Ashley & Halfman, "Aeroelasticity", 1955, section 5-6 and Table 5-1 for C(k)).
//
// Quasi-2D case with the wing's slot topology: make_plate_slot_grid (zero-thickness plate in a
// slot that spans the whole block, symmetry planes on both spanwise faces, 3 spanwise planes).
// h(t) = h0 sin(omega t), h0 = 0.1 b, started from the uniform stream; 3 periods of 64 steps,
// 20 subiterations with dtau = dt/4, lift fitted (mean + sin + cos, least squares) over the last
// period. Requirement of the issue: |C_L| within 8 % and phase within 8 degrees of the
// incompressible theory. Compressibility (M = 0.3, beta = 0.954) is NOT corrected for: see
// docs/fluid.md (the steady lift slope of this grid is 0.99 x 2 pi = 0.946 x 2 pi / beta).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/fluid/plate_case.hpp"
#include "tests/fluid/theodorsen.hpp"

namespace aero::fluid {
namespace {

using testing::plunge_lift_per_amplitude;
using testing::PlungeCase;
using testing::run_plunge;

PlungeCase theodorsen_case(double k) {
  PlungeCase pc;
  pc.k = k;
  pc.mach = 0.3;
  pc.amplitude_b = 0.1;
  pc.periods = 3.0;
  pc.fit_periods = 1;
  pc.steps_per_period = 64;
  // 20 subiterations at dtau = dt/4 (docs/fluid.md, subiteration table): with 10 at dt/2 the
  // lift at k = 0.1 (dt = 0.49 c/U) is 6.2 % low from unconverged subiterations (also on a domain
  // of 40 chords), with 20 at dt/4 1.7 %.
  pc.subiterations = 20;
  pc.dtau_ratio = 0.25;
  pc.grid.chord_clustering = 1.0;  // cosine: resolves the LE and TE (steady slope 0.99 x 2 pi)
  pc.grid.normal = 20.0;
  pc.grid.upstream = 20.0;
  pc.grid.downstream = 20.0;
  return pc;
}

class TheodorsenPlunge : public ::testing::TestWithParam<double> {};

TEST_P(TheodorsenPlunge, LiftWithin8PercentAndPhaseWithin8Degrees) {
  const double k = GetParam();
  const auto r = run_plunge(theodorsen_case(k));
  const auto th = plunge_lift_per_amplitude(k);
  const double amp_err = r.cl_per_amplitude / std::abs(th) - 1.0;
  const double ph_err = testing::wrap_phase(r.phase_deg * std::numbers::pi / 180.0 - std::arg(th)) * 180.0 / std::numbers::pi;
  std::printf("k = %.2f: |C_L|/(h0/b) = %.4f (Theodorsen %.4f, %+.1f %%), phase %.2f deg (Theodorsen %.2f, %+.2f deg), "
              "subiteration residual drop %.2f orders, %.0f s\n",
              k, r.cl_per_amplitude, std::abs(th), 100.0 * amp_err, r.phase_deg, std::arg(th) * 180.0 / std::numbers::pi,
              ph_err, r.mean_residual_drop, r.seconds);
  EXPECT_LT(std::abs(amp_err), 0.08);
  EXPECT_LT(std::abs(ph_err), 8.0);
}

INSTANTIATE_TEST_SUITE_P(ReducedFrequencies, TheodorsenPlunge, ::testing::Values(0.1, 0.2, 0.5));

}  // namespace
}  // namespace aero::fluid
