// Runs on one machine never cross (docs/protocol.md, "Run isolation"):
//  - a second run started with the domain and run id of a running one is refused at its start,
//    each of its nodes naming the run id and the domain, and the first run goes on to the end;
//  - two coupled runs started at the same moment on one domain (run ids differ) give the
//    histories of each run alone, byte for byte. The coupled runs use the real coupler with the
//    analytic stand-ins of tests/coupler_bus (NOT solvers) behind the node names: what is tested
//    is the transport, not the physics.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/coupler_bus/coupled_run.hpp"
#include "tests/integration/node_run.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;

const std::string kTransportCheck = "coupler.mode=\"transport-check\"";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(IntegrationRuns, ASecondRunWithTheSameDomainAndRunIdIsRefusedAndTheFirstGoesOn) {
  // First run: 8000 exchanges of the coarse case (several seconds); the second claims its
  // domain and run id once it runs.
  NodeRun first(8, "-first");
  const auto args = sets({kTransportCheck, "coupler.steps=4000", "coupler.min_subiterations=2",
                          "coupler.max_subiterations=2", "coupler.node_timeout_s=20"});
  for (const auto& n : kNodes) first.start(n, args);
  ASSERT_TRUE(first.wait_for_log("coupler_node", "both nodes joined", 30.0)) << first["coupler_node"].log();
  ASSERT_TRUE(first.wait_for_log("coupler_node", "step 50 of 4000 committed", 30.0)) << first["coupler_node"].log();

  NodeRun second(8, "-second", first.run_id());
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& n : kNodes) second.start(n, args);
  for (const auto& n : kNodes) {
    const int code = second[n].wait(30.0);
    const std::string log = second[n].log();
    EXPECT_NE(code, -1) << n << " of the second run still runs:\n"
                        << log;
    EXPECT_NE(code, 0) << n << " of the second run joined a run id in use:\n"
                       << log;
    // Its one final line (docs/exit_codes.md), and the code of a bad command line.
    EXPECT_THAT(log, HasSubstr("[" + n + "] ERROR run id '" + first.run_id() + "' on DDS domain " +
                               std::to_string(first.domain()) + " is in use: "))
        << log;
    EXPECT_EQ(code, 2) << log;
  }
  const double refused_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The first run was still running when the second had given up, and it ends normally.
  EXPECT_TRUE(first["coupler_node"].running()) << "the first run ended before the second was refused";
  for (const auto& n : kNodes) EXPECT_EQ(first[n].wait(120.0), 0) << n << " of the first run:\n"
                                                                  << first[n].log();
  EXPECT_THAT(first["coupler_node"].log(),
              HasSubstr("transport check passed: 8000 exchanges (4000 steps x 2 subiterations), every value checked, "
                        "none lost, duplicated or reordered"));
  std::printf("second run refused after %.2f s:\n", refused_after_s);
  for (const auto& n : kNodes) {
    const std::string log = second[n].log();
    if (const auto at = log.find("[" + n + "] ERROR"); at != std::string::npos)
      std::printf("  %s", log.substr(at, log.find('\n', at) - at + 1).c_str());
  }
}

/// A coupled stand-in run on domain 174; `b` selects the second parameter set (another time step
/// and a structure with memory), so that crossed samples would change both histories.
void start_standins(CoupledRun& run, bool b) {
  run.start("coupler_node", AERO_COUPLER_NODE, {});
  std::vector<std::string> structure = {"--role", "structure"};
  if (b) structure.insert(structure.end(), {"--memory", "0.5"});
  run.start("structure", AERO_STANDIN, structure);
  run.start("fluid", AERO_STANDIN, {"--role", "fluid"});
}

std::vector<std::string> standin_sets(bool b) {
  return {"coupler.steps=30", b ? "coupler.dt_s=0.7e-3" : "coupler.dt_s=1.0e-3", "coupler.max_subiterations=30",
          "coupler.relative_tolerance=1.0e-10", "coupler.absolute_tolerance_m=1.0e-18"};
}

void expect_clean_end(CoupledRun& run) {
  for (const char* n : {"coupler_node", "fluid", "structure"}) EXPECT_EQ(run[n].wait(120.0), 0) << n << ":\n"
                                                                                                << run[n].log();
}

TEST(IntegrationRuns, TwoCoupledRunsSideBySideGiveTheHistoriesOfEachRunAlone) {
  const int domain = 174;
  std::string alone[2], side[2], alone_it[2], side_it[2];
  for (int b = 0; b < 2; ++b) {
    CoupledRun run(domain, standin_sets(b == 1), b ? "-B-alone" : "-A-alone");
    start_standins(run, b == 1);
    expect_clean_end(run);
    alone[b] = slurp(run.dir() / "history.csv");
    alone_it[b] = slurp(run.dir() / "iterations.log");
  }
  {
    // Both at the same moment, in one domain: only the run ids (partitions) keep them apart.
    CoupledRun a(domain, standin_sets(false), "-A-side"), b(domain, standin_sets(true), "-B-side");
    start_standins(a, false);
    start_standins(b, true);
    expect_clean_end(a);
    expect_clean_end(b);
    side[0] = slurp(a.dir() / "history.csv");
    side[1] = slurp(b.dir() / "history.csv");
    side_it[0] = slurp(a.dir() / "iterations.log");
    side_it[1] = slurp(b.dir() / "iterations.log");
  }
  for (int b = 0; b < 2; ++b) {
    EXPECT_EQ(std::count(alone[b].begin(), alone[b].end(), '\n'), 31) << alone[b];
    EXPECT_EQ(side[b], alone[b]) << "run " << (b ? "B" : "A") << " side by side:\n"
                                 << side[b] << "alone:\n"
                                 << alone[b];
    EXPECT_EQ(side_it[b], alone_it[b]) << "run " << (b ? "B" : "A");
  }
  EXPECT_NE(alone[0], alone[1]) << "the two parameter sets must give different histories";
  std::printf("side by side: history.csv of %zu and %zu bytes, each identical to its run alone: %s\n", side[0].size(),
              side[1].size(), side[0] == alone[0] && side[1] == alone[1] ? "yes" : "no");
}

}  // namespace
}  // namespace aero::test
