// A node that computes (off the bus) when its coupler is killed or aborts the run still stops
// within the liveliness lease + 1 s: its watchdog (idl/transport/watchdog.hpp) notices, and ends
// it when it does not come back to the bus. The real coupler with the analytic stand-ins of
// tests/coupler_bus (NOT solvers); the fluid stand-in computes 8 s in every SUBITERATE
// (--busy-s), far longer than the lease of 2 s, so only the watchdog can meet the time.
#include <chrono>
#include <cstdio>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/coupler_bus/coupled_run.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool wait_for(Process& p, const std::string& text, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (since(t0) < timeout_s) {
    if (p.log().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// Kills `victim` while the fluid stand-in computes its first subiteration; the fluid must exit
/// non-zero within the lease + 1 s with `why` and the watchdog's words.
void expect_busy_fluid_stops(int domain, const std::string& victim, const std::string& why) {
  const double lease_s = 2.0;
  CoupledRun run(domain, {"coupler.steps=1000", "coupler.dt_s=1.0e-3", "coupler.max_subiterations=30",
                          "coupler.liveliness_lease_s=2.0", "coupler.node_timeout_s=30"});
  run.start("coupler_node", AERO_COUPLER_NODE, {});
  run.start("structure", AERO_STANDIN, {"--role", "structure"});
  run.start("fluid", AERO_STANDIN, {"--role", "fluid", "--busy-s", "8"});
  ASSERT_TRUE(wait_for(run["fluid"], "stand-in computing step 1 subiteration 1", 60.0)) << run["fluid"].log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto t_kill = std::chrono::steady_clock::now();
  run[victim].kill(SIGKILL);
  const int code = run["fluid"].wait(lease_s + 15.0);
  const double after_s = since(t_kill);
  const std::string log = run["fluid"].log();
  EXPECT_NE(code, -1) << "the fluid still runs " << after_s << " s after the kill:\n"
                      << log;
  EXPECT_EQ(code, 5) << log;  // stopped because another node failed or vanished (docs/exit_codes.md)
  EXPECT_LE(after_s, lease_s + 1.0) << "the computing fluid took " << after_s << " s to stop (lease " << lease_s
                                    << " s):\n"
                                    << log;
  EXPECT_THAT(log, HasSubstr("] ERROR " + why)) << log;  // its final line (the stand-in logs as itself)
  EXPECT_THAT(log, HasSubstr("(fluid_node was computing: stopped without finishing it)")) << log;
  std::printf("busy fluid, %s killed: the fluid stopped %.2f s after (lease %.1f s, 8 s of computing)\n", victim.c_str(),
              after_s, lease_s);
}

TEST(IntegrationFaults, ABusyNodeStopsWithinTheLeaseWhenItsCouplerIsKilled) {
  expect_busy_fluid_stops(176, "coupler_node", "lost coupler_node (pid ");
}

TEST(IntegrationFaults, ABusyNodeStopsWithinTheLeaseWhenTheCouplerAbortsTheRun) {
  expect_busy_fluid_stops(177, "structure", "the coupler aborted the run: coupler_node stopped the run: ");
}

}  // namespace
}  // namespace aero::test
