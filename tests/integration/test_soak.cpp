// Soak (label long): 100,000 coupling exchanges of baseline size in the transport-check mode
// (scaffolding: synthetic fields, every value checked exactly by its receiver). Every exchange
// is a Displacement of 141 x 109 fluid points out (translation and rotation, 92 214 doubles), the
// SurfacePressure back, StructuralLoads out and the structure's Displacement back, with a command
// and a status each way. Nothing lost (a lost sample times out), duplicated or reordered (each
// receiver counts samples that arrive with a (step, subiteration) not after the previous one, and
// the ones it drops as foreign or stale: all must be 0). The coupler logs the exchange rate and
// the round-trip percentiles (docs/protocol.md, "Measuring the transport").
#include <cstdio>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/integration/node_run.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;

TEST(IntegrationSoak, HundredThousandExchangesOfBaselineSizeNothingLostDuplicatedOrReordered) {
  NodeRun run(9);
  const auto args = sets({"coupler.mode=\"transport-check\"", "fluid.grid_points=[141,109,161]", "coupler.steps=25000",
                          "coupler.min_subiterations=4", "coupler.max_subiterations=4", "coupler.node_timeout_s=60"});
  for (const auto& n : kNodes) run.start(n, args);
  for (const auto& n : kNodes) EXPECT_EQ(run[n].wait(3000.0), 0) << n << " log:\n"
                                                                 << run[n].log();
  const std::string coupler = run["coupler_node"].log();
  EXPECT_THAT(coupler, HasSubstr("transport check passed: 100000 exchanges (25000 steps x 4 subiterations), every value "
                                 "checked, none lost, duplicated or reordered"));
  EXPECT_THAT(run["fluid_node"].log(), HasSubstr("transport check passed: 100000 displacements of 15369 points checked "
                                                 "over 25000 steps, none dropped, repeated or out of order"));
  EXPECT_THAT(run["structure_node"].log(), HasSubstr("transport check passed: 100000 loads of"));
  EXPECT_THAT(run["structure_node"].log(), HasSubstr("none dropped, repeated or out of order"));
  if (const auto at = coupler.find("transport check passed:"); at != std::string::npos)
    std::printf("soak: %s", coupler.substr(at, coupler.find('\n', at) - at + 1).c_str());
}

}  // namespace
}  // namespace aero::test
