// A node that computes (off the bus) when its coupler is killed or aborts the run still stops
// within the liveliness lease + 1 s: its watchdog (idl/transport/watchdog.hpp) notices, and ends
// it when it does not come back to the bus. The real coupler with the analytic stand-ins of
// tests/coupler_bus (NOT solvers); the fluid stand-in computes 8 s in every SUBITERATE
// (--busy-s), far longer than the lease of 2 s, so only the watchdog can meet the time. And a
// computing node that is held off the CPU for less than the lease is not taken for lost.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/coupler_bus/coupled_run.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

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

// The other side of the lease: a node that is alive but held off the CPU (here SIGSTOP, as a
// loaded machine can do to a process) for less than the lease is not lost. Its liveliness is
// renewed by Cyclone's event thread (automatic liveliness), not by the computing thread, with the
// participant's announcement every Discovery/SPDPInterval (500 ms, configs/dds/loopback.xml), so
// a stall of up to the lease - 0.5 s is survived. Without that setting Cyclone renews at 80 % of
// the lease, by two timers (announcement and liveliness message) whose phase is fixed for a
// run: a 3 s lease could be lost after a stall of 0.6 s (docs/protocol.md, "Failures"). Lease
// 4 s, the computing fluid stopped 4 times for 2.5 s with 2 s running between: the longest
// silence is 3 s, a margin of 1 s. (With Cyclone's own schedule, renewals every 3.2 s, resumed
// together after a stop, the silence from one resume to the end of the next stop is 4.5 s: lost.)
TEST(IntegrationFaults, ANodeStoppedForLessThanTheLeaseWhileItComputesIsNotLost) {
  const double lease_s = 4.0, stop_s = 2.5, running_s = 2.0;
  const int stops = 4;
  CoupledRun run(178, {"coupler.steps=1", "coupler.dt_s=1.0e-3", "coupler.max_subiterations=1",
                       "coupler.liveliness_lease_s=4.0", "coupler.node_timeout_s=60"});
  run.start("coupler_node", AERO_COUPLER_NODE, {});
  run.start("structure", AERO_STANDIN, {"--role", "structure"});
  run.start("fluid", AERO_STANDIN, {"--role", "fluid", "--busy-s", std::to_string(stops * (stop_s + running_s) + 2.0)});
  ASSERT_TRUE(wait_for(run["fluid"], "stand-in computing step 1 subiteration 1", 60.0)) << run["fluid"].log();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  double longest_s = 0.0;
  for (int i = 0; i < stops; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run["fluid"].kill(SIGSTOP);
    std::this_thread::sleep_for(std::chrono::duration<double>(stop_s));
    run["fluid"].kill(SIGCONT);
    longest_s = std::max(longest_s, since(t0));
    std::this_thread::sleep_for(std::chrono::duration<double>(running_s));
  }
  for (const char* n : {"coupler_node", "fluid", "structure"}) {
    const int code = run[n].wait(60.0);
    EXPECT_EQ(code, 0) << n << " after the fluid was stopped " << stops << " times for " << stop_s << " s (lease "
                       << lease_s << " s):\n"
                       << run[n].log();
  }
  EXPECT_THAT(run["coupler_node"].log(), Not(HasSubstr("lost fluid_node")));
  std::printf("fluid stopped %d times for %.2f s at most while computing, lease %.1f s: the run completed\n", stops,
              longest_s, lease_s);
}

TEST(IntegrationFaults, ABusyNodeStopsWithinTheLeaseWhenItsCouplerIsKilled) {
  expect_busy_fluid_stops(176, "coupler_node", "lost coupler_node (pid ");
}

TEST(IntegrationFaults, ABusyNodeStopsWithinTheLeaseWhenTheCouplerAbortsTheRun) {
  expect_busy_fluid_stops(177, "structure", "the coupler aborted the run: coupler_node stopped the run: ");
}

}  // namespace
}  // namespace aero::test
