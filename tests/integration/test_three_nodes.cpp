// The three real executables as separate processes over loopback DDS, in the "transport check"
// mode (scaffolding: synthetic fields, every value checked exactly by its receiver).
//
// Each test has its own domain id and run id (partition), so ctest -j runs them side by side
// (node_run.hpp).
#include <chrono>
#include <cstdio>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error/failure.hpp"
#include "tests/integration/node_run.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// The case file runs the coupled solvers; these tests run the protocol scaffolding.
const std::string kTransportCheck = "coupler.mode=\"transport-check\"";

TEST(IntegrationThreeNodes, ThousandExchangesOfBaselineSizeFieldsEveryValueChecked) {
  // 250 steps x 4 subiterations = 1000 exchanges; fluid interface 141 x 109 points (baseline).
  NodeRun run(0);
  const auto args = sets({kTransportCheck, "fluid.grid_points=[141,109,161]", "coupler.steps=250", "coupler.min_subiterations=4",
                          "coupler.max_subiterations=4"});
  for (const auto& n : kNodes) run.start(n, args);
  for (const auto& n : kNodes) EXPECT_EQ(run[n].wait(90.0), 0) << n << " log:\n"
                                                               << run[n].log();
  EXPECT_THAT(run["coupler_node"].log(), HasSubstr("transport check passed: 1000 exchanges (250 steps x 4 subiterations)"));
  EXPECT_THAT(run["coupler_node"].log(), HasSubstr("fluid mesh 15369 points"));
  EXPECT_THAT(run["fluid_node"].log(), HasSubstr("transport check passed: 1000 displacements of 15369 points checked over 250 steps"));
  EXPECT_THAT(run["structure_node"].log(), HasSubstr("transport check passed: 1000 loads of"));
}

/// Starts a long run and, once the exchange runs, SIGKILLs `victim` (or, with `stop_s` > 0,
/// SIGSTOPs it for `stop_s` [s] and then SIGCONTs it); checks that the two others exit non-zero
/// within the liveliness lease (+1 s to wind down), naming the victim. A stopped victim, once
/// continued, must find the run gone and exit non-zero by itself with its own error line.
void fault_and_expect_detection(const std::string& victim, int index, double stop_s = 0.0) {
  const double lease_s = 2.0;
  const char* what = stop_s > 0.0 ? "stopped" : "killed";
  NodeRun run(index);
  const auto args = sets({kTransportCheck, "coupler.steps=100000000", "coupler.liveliness_lease_s=2.0"});
  for (const auto& n : kNodes) run.start(n, args);
  ASSERT_TRUE(run.wait_for_log("coupler_node", "both nodes joined", 30.0)) << run["coupler_node"].log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto t_fault = std::chrono::steady_clock::now();
  const double t_fault_epoch_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  run[victim].kill(stop_s > 0.0 ? SIGSTOP : SIGKILL);
  if (stop_s == 0.0) {
    EXPECT_EQ(run[victim].wait(5.0), 128 + SIGKILL);
  }
  for (const auto& n : kNodes) {
    if (n == victim) continue;
    const int code = run[n].wait(lease_s + 10.0);
    const double after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_fault).count();
    EXPECT_NE(code, 0) << n << " did not fail after " << victim << " was " << what;
    EXPECT_NE(code, -1) << n << " still runs " << after_s << " s after " << victim << " was " << what;
    EXPECT_LE(after_s, lease_s + 1.0) << n << " took " << after_s << " s to notice (lease " << lease_s << " s)";
    // One line a survivor, for the loaded repetitions (docs/protocol.md, "Failures").
    std::printf("fault-detection: %s %s at %.3f (epoch s); %s exited %.3f s after\n", victim.c_str(), what,
                t_fault_epoch_s, n.c_str(), after_s);
    const std::string log = run[n].log();
    EXPECT_THAT(log, HasSubstr("[" + n + "] ERROR")) << log;
    EXPECT_THAT(log, HasSubstr("lost " + victim)) << log;
  }
  if (stop_s > 0.0) {
    const double stopped_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_fault).count();
    if (stopped_s < stop_s)
      std::this_thread::sleep_for(std::chrono::duration<double>(stop_s - stopped_s));
    run[victim].kill(SIGCONT);
    const auto t_cont = std::chrono::steady_clock::now();
    const int code = run[victim].wait(lease_s + 10.0);
    const double after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cont).count();
    const std::string log = run[victim].log();
    EXPECT_NE(code, -1) << victim << " still runs " << after_s << " s after SIGCONT:\n"
                        << log;
    EXPECT_NE(code, 0) << victim << " carried on after being stopped:\n"
                       << log;
    EXPECT_LT(code, 128) << victim << " did not exit by itself (signal " << code - 128 << "):\n"
                         << log;
    const std::string final_line = "[" + victim + "] ERROR ";  // its one final line (docs/exit_codes.md)
    EXPECT_THAT(log, HasSubstr(final_line)) << log;
    std::printf("fault-detection: %s continued after %.1f s stopped; exited %.3f s after SIGCONT with: %s\n",
                victim.c_str(), stop_s, after_s,
                log.find(final_line) == std::string::npos ? "" : log.substr(log.find(final_line)).c_str());
  }
  for (const auto& n : kNodes) EXPECT_FALSE(run[n].running()) << n << " left behind";
}

TEST(IntegrationFaults, KilledFluidNodeIsDetectedWithinTheLease) { fault_and_expect_detection("fluid_node", 1); }
TEST(IntegrationFaults, KilledStructureNodeIsDetectedWithinTheLease) { fault_and_expect_detection("structure_node", 2); }
TEST(IntegrationFaults, KilledCouplerIsDetectedWithinTheLease) { fault_and_expect_detection("coupler_node", 3); }

// SIGSTOP for longer than the lease (4 s against 2 s), then SIGCONT: a node that hangs without
// dying is detected like a killed one, and when it resumes it stops by itself.
TEST(IntegrationFaults, StoppedFluidNodeIsDetectedWithinTheLeaseAndStopsWhenContinued) {
  fault_and_expect_detection("fluid_node", 6, 4.0);
}
TEST(IntegrationFaults, StoppedCouplerIsDetectedWithinTheLeaseAndStopsWhenContinued) {
  fault_and_expect_detection("coupler_node", 7, 4.0);
}

// The structure joins first, then the fluid with another dynamic pressure comes: the coupler
// refuses it and aborts the run, the fluid refuses the coupler, and the structure, which had joined
// the coupler, is told. (Started all at once, a structure slowed down by a loaded machine may find
// the coupler already gone and report only that it "did not appear", which shows nothing of the
// refusal; a short node_timeout_s could end the coupler's wait before a slow fluid announced.)
TEST(IntegrationFaults, ANodeWithAnotherConfigurationIsRefused) {
  NodeRun run(4);
  const auto args = sets({kTransportCheck, "coupler.node_timeout_s=60"});
  auto fluid_args = args;
  for (const auto& s : sets({"case.dynamic_pressure_psi=4.0"})) fluid_args.push_back(s);
  run.start("coupler_node", args);
  run.start("structure_node", args);
  ASSERT_TRUE(run.wait_for_log("structure_node", "joined the run", 60.0)) << run["structure_node"].log();
  run.start("fluid_node", fluid_args);
  for (const auto& n : kNodes) EXPECT_NE(run[n].wait(60.0), 0) << n << " ran with a mismatched fluid_node";
  const std::string coupler = run["coupler_node"].log();
  EXPECT_THAT(coupler, HasSubstr("[coupler_node] ERROR refusing fluid_node (pid "));  // its final line
  EXPECT_THAT(coupler, HasSubstr("configuration hash is"));
  EXPECT_THAT(coupler, HasSubstr("same --config and --set"));
  EXPECT_THAT(run["fluid_node"].log(), HasSubstr("refusing coupler_node"));
  // The structure node is told by the coupler's ABORT, or notices that the coupler left (if the
  // ABORT was lost): never a timeout.
  const std::string structure = run["structure_node"].log();
  EXPECT_TRUE(structure.find("refusing fluid_node") != std::string::npos ||
              structure.find("lost coupler_node") != std::string::npos)
      << structure;
}

TEST(IntegrationFaults, AMissingNodeIsNamedWithTheDomainAndProfile) {
  NodeRun run(5);
  const auto args = sets({kTransportCheck, "coupler.node_timeout_s=1.5"});
  run.start("coupler_node", args);
  run.start("fluid_node", args);
  EXPECT_EQ(run["coupler_node"].wait(20.0), code(ExitCode::protocol));  // a node did not answer (docs/exit_codes.md)
  EXPECT_NE(run["fluid_node"].wait(20.0), 0);
  const std::string coupler = run["coupler_node"].log();
  EXPECT_THAT(coupler, HasSubstr("structure_node did not appear within 1.5"));
  EXPECT_THAT(coupler, HasSubstr("domain " + std::to_string(run.domain())));
  EXPECT_THAT(coupler, HasSubstr("loopback.xml"));
  EXPECT_THAT(coupler, Not(HasSubstr("fluid_node did not appear")));
}

}  // namespace
}  // namespace aero::test
