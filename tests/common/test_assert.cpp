// error/assert.hpp: AERO_ASSERT is active without NDEBUG (Debug builds) and aborts naming the
// condition, the file and line and the message; with NDEBUG it compiles to nothing. This file is
// compiled without NDEBUG whatever the build type (tests/common/CMakeLists.txt).
#undef NDEBUG
#include "common/error/assert.hpp"

#include <gtest/gtest.h>

TEST(DebugAssert, AViolatedInvariantAbortsNamingItInDebugBuilds) {
  const double rho = -1.0;
  EXPECT_DEATH(AERO_ASSERT(rho > 0.0, "density " << rho << " at node 7"),
               "assertion 'rho > 0.0' failed at .*test_assert.cpp:[0-9]+: density -1 at node 7");
  AERO_ASSERT(rho < 0.0, "never printed");
}
