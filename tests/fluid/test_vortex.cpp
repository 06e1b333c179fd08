// Isentropic vortex convection: observed order of accuracy (space and time together at a fixed
// Courant number, phi = 1/2) from a three-grid refinement. Reference: Yee, Sandham & Djomehri,
// J. Comput. Phys. 150 (1999); docs/references.md. Requirement (fluid core issue):
// observed order >= 1.8.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/fluid/vortex.hpp"

namespace aero::fluid {
namespace {

TEST(IsentropicVortex, SecondOrderFromThreeGrids) {
  // Grids 24^2, 48^2, 96^2 (x 3 periodic planes), Courant 1 on |u| + a, 3 subiterations, t = 2.
  const double e1 = testing::vortex_density_error(24, 2.0, 1.0, 3, 0.5);
  const double e2 = testing::vortex_density_error(48, 2.0, 1.0, 3, 0.5);
  const double e3 = testing::vortex_density_error(96, 2.0, 1.0, 3, 0.5);
  const double p12 = std::log2(e1 / e2), p23 = std::log2(e2 / e3);
  RecordProperty("order_coarse", std::to_string(p12));
  RecordProperty("order_fine", std::to_string(p23));
  std::printf("vortex RMS density errors %.4e %.4e %.4e, observed orders %.3f %.3f\n", e1, e2, e3, p12, p23);
  EXPECT_GE(p23, 1.8) << "observed order on the two finer grids";
  EXPECT_GE(p12, 1.7) << "observed order on the two coarser grids (pre-asymptotic)";
}

TEST(IsentropicVortex, FirstOrderInTimeWithPhiZero) {
  // phi = 0 (backward Euler) at a large fixed Courant number: the time error dominates, the
  // observed order stays well below 2, and phi = 1/2 at the same steps is far more accurate --
  // the evidence that phi = 1/2 is what gives second order in time.
  const double e1 = testing::vortex_density_error(24, 2.0, 4.0, 6, 0.0);
  const double e2 = testing::vortex_density_error(48, 2.0, 4.0, 6, 0.0);
  const double e2_half = testing::vortex_density_error(48, 2.0, 4.0, 6, 0.5);
  const double p = std::log2(e1 / e2);
  std::printf("phi = 0: errors %.4e %.4e, observed order %.3f; phi = 1/2 on the finer grid: %.4e\n", e1, e2, p, e2_half);
  EXPECT_LT(p, 1.5);
  EXPECT_GT(e2, 2.0 * e2_half);
}

}  // namespace
}  // namespace aero::fluid
