// The real physics nodes in the coupled mode, launched by scripts/run.sh on a short coarse case
// (few steps, short steady start, the wing released with 0.5 m/s in its first bending mode):
//  - restart: a run of 8 steps checkpointed at 4, restarted with --restart --from-step 4, gives
//    history.csv and iterations.log equal to the uninterrupted run's, byte for byte (reference:
//    that run; the continuation repeats the same operations on reloaded copies of the same
//    numbers: docs/coupling.md section 6, "Restart"; stricter than 1e-10 relative);
// and the faults (docs/coupling.md section 6, "Faults"):
//  - structure_node killed mid-run (SIGKILL): coupler_node and fluid_node stop by themselves
//    within the liveliness lease (+1 s to wind down), the coupler's message names structure_node,
//    run.sh exits non-zero naming it, and no process of the run is left;
//  - a diverging run (the wing released with an absurd initial velocity): the node that fails
//    reports FAILED and the run stops with its message (node, step) in run.sh's output and in
//    summary.json (status "failed");
//  - the transport check, asked for by name ([coupler] mode = "transport-check"): summary.json
//    (verdict), the coupler's last log line and run.sh's last line say that no physics was computed.
// Never skipped: every machine that builds the tool can run these (loopback only), so a node that
// dies early, or one that does not run the coupled mode, fails them.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>
#include <unistd.h>

#include "tests/integration/process.hpp"
#include "tests/coupler_bus/log_files.hpp"
#include "common/io/json_file.hpp"

using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
using aero::test::Process;
namespace fs = std::filesystem;
using aero::test::slurp;
using aero::test::stamp_of;

namespace {

/// Pids whose command line names both `a` and `b`.
std::vector<pid_t> pids_naming(const std::string& a, const std::string& b = "") {
  std::vector<pid_t> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(::getpid())) continue;
    std::ifstream f(e.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(f)), {});
    for (auto& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(a) != std::string::npos && cmd.find(b) != std::string::npos) found.push_back(std::stoi(pid));
  }
  return found;
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::unique_ptr<Process> start_run_sh(const fs::path& out, const std::vector<std::string>& sets) {
  ::setenv("AEROELASTIC_BIN", AERO_BIN_DIR, 1);
  std::vector<std::string> a = {AERO_SOURCE_DIR "/scripts/run.sh", "--out", out.string(), "--no-postprocess"};
  for (const auto& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return std::make_unique<Process>("/bin/bash", a, out.string() + ".terminal.log");
}

/// Both physics nodes ran the coupled mode (they log "bus mode 'coupled'", idl/support/bus_setup.cpp):
/// checked after the exit code, so that a run whose failure is expected failed in the coupled
/// mode and not for another reason before it.
void expect_coupled_mode(const fs::path& out) {
  for (const char* n : {"fluid_node.log", "structure_node.log"})
    EXPECT_NE(slurp(out / n).find("bus mode 'coupled'"), std::string::npos)
        << n << ": the node did not run the coupled mode:\n"
        << slurp(out / n);
}

fs::path fresh_out(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_real_faults_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const std::vector<std::string> kShort = {"coupler.mode=\"coupled\"", "fluid.steady_max_iterations=30",
                                         "coupler.max_subiterations=3", "coupler.liveliness_lease_s=2.0"};

std::vector<std::string> with(std::vector<std::string> v, std::initializer_list<std::string> more) {
  v.insert(v.end(), more);
  return v;
}

}  // namespace

TEST(RealNodes, RestartedRunEqualsTheUninterruptedRun) {
  const fs::path out = fresh_out("restart");
  auto run = start_run_sh(out, with(kShort, {"coupler.steps=8", "coupler.max_subiterations=4",
                                             "coupler.checkpoint_interval=4",
                                             "structure.initial_condition=\"first_bending_mode\"",
                                             "structure.initial_velocity_m_s=0.5"}));
  const int code = run->wait(500.0);
  ASSERT_EQ(code, 0) << run->log();
  expect_coupled_mode(out);
  const std::string history = slurp(out / "history.csv"), iterations = slurp(out / "iterations.log");
  // The wall-time breakdown (docs/performance.md): one timing.csv line a step, with the nodes'
  // own figures (the flow subiterations, the structure's factorizations) in it.
  {
    std::ifstream t(out / "timing.csv");
    std::string header, line;
    std::getline(t, header);
    ASSERT_EQ(header.rfind("step,wall_s,fluid_flow_s,", 0), 0u) << header;
    int rows = 0;
    double flow = 0.0, factorizations = 0.0;
    while (std::getline(t, line)) {
      ++rows;
      std::vector<double> v;
      std::stringstream ls(line);
      for (std::string f; std::getline(ls, f, ',');) v.push_back(std::stod(f));
      flow += v[2];
      factorizations += v.back();
    }
    EXPECT_EQ(rows, 8);
    EXPECT_GT(flow, 0.0);
    EXPECT_GE(factorizations, 8.0);  // at least one a step
    const Json s = read_json_object((out / "summary.json").string());
    ASSERT_TRUE(s.contains("timing"));
    EXPECT_TRUE(s.at("timing").contains("factorizations_per_subiteration")) << s.at("timing");
  }
  ::setenv("AEROELASTIC_BIN", AERO_BIN_DIR, 1);
  Process again("/bin/bash",
                {AERO_SOURCE_DIR "/scripts/run.sh", "--restart", out.string(), "--from-step", "4", "--no-postprocess"},
                out.string() + ".restart.log");
  ASSERT_EQ(again.wait(500.0), 0) << again.log();
  EXPECT_NE(again.log().find("restart from step 4"), std::string::npos) << again.log();
  EXPECT_EQ(slurp(out / "history.csv"), history);
  EXPECT_EQ(slurp(out / "iterations.log"), iterations);
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 9);
  const std::string timing = slurp(out / "timing.csv");
  EXPECT_EQ(std::count(timing.begin(), timing.end(), '\n'), 9) << timing;  // steps 1..4 kept, 5..8 new
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(out);
    fs::remove(out.string() + ".terminal.log");
    fs::remove(out.string() + ".restart.log");
  }
}

TEST(RealNodeFaults, KilledStructureNodeStopsTheOthersWithinTheLease) {
  const fs::path out = fresh_out("killed");
  const double lease_s = 2.0;
  auto run = start_run_sh(out, with(kShort, {"coupler.steps=100000"}));
  // Kill it once the first step is committed (the run is under way).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(400.0 * aero::test::kSlowdown);
  while (std::chrono::steady_clock::now() < deadline && run->running() &&
         slurp(out / "coupler_node.log").find("] INFO  step 1 ") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!run->running()) {
    run->wait(1.0);
    expect_coupled_mode(out);
    FAIL() << "the run ended before its first step:\n"
           << run->log();
  }
  const std::vector<pid_t> victims = pids_naming("/structure_node ", out.string());
  ASSERT_EQ(victims.size(), 1u) << run->log();
  const double t_kill = now_s();
  ::kill(victims.front(), SIGKILL);
  const int code = run->wait(lease_s + 30.0);
  EXPECT_NE(code, 0) << run->log();
  EXPECT_NE(run->log().find("run.sh: structure_node failed (exit 137): "), std::string::npos)
      << run->log();
  const std::string coupler = slurp(out / "coupler_node.log"), fluid = slurp(out / "fluid_node.log");
  EXPECT_NE(coupler.find("lost structure_node"), std::string::npos) << coupler;
  const double t_coupler = stamp_of(coupler, "lost structure_node");
  const double t_fluid = stamp_of(fluid, "aborted");
  EXPECT_LE(t_coupler - t_kill, lease_s + 1.0) << coupler;
  EXPECT_LE(t_fluid - t_kill, lease_s + 1.0) << fluid;
  EXPECT_TRUE(pids_naming(out.string()).empty());
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
  std::printf("real nodes, structure_node killed: coupler noticed after %.2f s, fluid after %.2f s (lease %.1f s)\n",
              t_coupler - t_kill, t_fluid - t_kill, lease_s);
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(out);
    fs::remove(out.string() + ".terminal.log");
  }
}

TEST(RealNodeFaults, DivergingRunStopsWithTheFailingNodesMessage) {
  const fs::path out = fresh_out("diverging");
  // Released with 1000 m/s in its first bending mode: the grid or the flow cannot follow.
  auto run = start_run_sh(out, with(kShort, {"coupler.steps=20", "structure.initial_condition=\"first_bending_mode\"",
                                             "structure.initial_velocity_m_s=1000.0"}));
  const int code = run->wait(500.0);
  ASSERT_NE(code, -1) << "timed out:\n"
                      << run->log();
  EXPECT_NE(code, 0) << run->log();
  expect_coupled_mode(out);
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
  const std::string msg = json_string(s, "message");
  EXPECT_TRUE(msg.find("fluid_node failed at step") != std::string::npos ||
              msg.find("structure_node failed at step") != std::string::npos)
      << msg;
  EXPECT_NE(run->log().find(msg.substr(0, 40)), std::string::npos) << run->log();
  EXPECT_TRUE(pids_naming(out.string()).empty());
  std::printf("diverging real run: %s\n", msg.c_str());
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(out);
    fs::remove(out.string() + ".terminal.log");
  }
}

/// The last non-empty line of `text`.
std::string last_line_of(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

TEST(RealNodes, TheTransportCheckIsAskedForByNameAndSaysItComputedNoPhysics) {
  const fs::path out = fresh_out("transport_check");
  auto run = start_run_sh(out, {"coupler.mode=\"transport-check\"", "coupler.steps=5", "coupler.min_subiterations=1",
                                "coupler.max_subiterations=2"});
  ASSERT_EQ(run->wait(200.0), 0) << run->log();
  const Json s = read_json_object((out / "summary.json").string());
  for (const char* key : {"status", "mode", "verdict"}) ASSERT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(json_string(s, "status"), "completed");
  EXPECT_EQ(json_string(s, "mode"), "transport-check");
  EXPECT_EQ(json_string(s, "verdict"), "transport check: no physics computed");
  EXPECT_FALSE(fs::exists(out / "history.csv"));  // nothing computed, nothing to post-process
  const std::string coupler = last_line_of(slurp(out / "coupler_node.log"));
  EXPECT_NE(coupler.find("transport check: no physics computed (10 exchanges"), std::string::npos) << coupler;
  const std::string final_line = last_line_of(run->log());
  EXPECT_EQ(final_line.rfind("run.sh: transport check: no physics computed", 0), 0u) << run->log();
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(out);
    fs::remove(out.string() + ".terminal.log");
  }
}
