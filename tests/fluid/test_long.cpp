// Slow fluid verification cases (label long, excluded from the default run):
//   ctest -L long -R fluid      (documented in docs/fluid.md)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "vortex.hpp"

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

}  // namespace
}  // namespace aero::fluid
