// Slow fluid verification cases (label long, excluded from the default run):
//   ctest -L long -R fluid      (documented in docs/fluid.md)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/fluid/airfoil_case.hpp"
#include "tests/fluid/delta_case.hpp"
#include "tests/fluid/vortex.hpp"

namespace aero::fluid {
namespace {

TEST(IsentropicVortexLong, FullPeriodThreeGrids) {
  // One full period (t = 10): the vortex returns to its initial position.
  const double e1 = testing::vortex_density_error(32, 10.0, 1.0, 3, 0.5);
  const double e2 = testing::vortex_density_error(64, 10.0, 1.0, 3, 0.5);
  const double e3 = testing::vortex_density_error(128, 10.0, 1.0, 3, 0.5);
  std::printf("full period: errors %.4e %.4e %.4e, orders %.3f %.3f\n", e1, e2, e3, std::log2(e1 / e2), std::log2(e2 / e3));
  EXPECT_GE(std::log2(e2 / e3), 1.8);
}

TEST(DeltaWingSteadyLong, ResidualFallsEightOrdersOnCoarseGrid) {
  // Fluid core issue: steady convergence on the coarse delta wing grid, residual drop >= 8 orders.
  const auto r = testing::run_delta_steady(0.87, 2.0, 4000, 8.0);
  std::printf("M 0.87 alpha 2: CL %.5f, drop %.2f orders in %d iterations\n", r.cl, r.drop, r.iterations);
  EXPECT_GE(r.drop, 8.0);
  // DATCOM (Helmbold-Diederich) at M = 0.87: C_L_alpha = 2.76 /rad -> C_L(2 deg) = 0.0964.
  EXPECT_NEAR(r.cl, 0.0964, 0.08 * 0.0964);
}

TEST(Naca0012Long, TransonicAgardCase) {
  // AGARD AR-211 / Vassberg & Jameson (2010): C_L 0.33-0.38, C_D 0.020-0.026, upper shock x/c 0.55-0.68
  // (fluid core issue), on a 193 x 49 O-grid with first spacing 0.001 c (measured: C_L 0.3657,
  // C_D 0.02484, shock x/c 0.651 after 5000 iterations, residual down 5.7 orders).
  const auto r = testing::run_naca0012(193, 49, 5000, 5.0, false, 1e-3);
  std::printf("NACA 0012 193x49: CL %.4f CD %.5f CM %.4f shock %.3f drop %.2f (%d iterations)\n", r.cl, r.cd, r.cm,
              r.shock_upper, r.drop, r.iterations);
  EXPECT_GE(r.cl, 0.33);
  EXPECT_LE(r.cl, 0.38);
  EXPECT_GE(r.cd, 0.020);
  EXPECT_LE(r.cd, 0.026);
  EXPECT_GE(r.shock_upper, 0.55);
  EXPECT_LE(r.shock_upper, 0.68);
}

}  // namespace
}  // namespace aero::fluid
