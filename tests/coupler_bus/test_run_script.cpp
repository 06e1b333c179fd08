// scripts/run.sh as users run it, with the analytic stand-ins (standin_node.cpp, NOT solvers)
// behind the fluid_node and structure_node names (wrapper scripts in a temporary bin folder;
// AEROELASTIC_BIN points there): live progress, post-processing on completion, --restart,
// and the faults (docs/coupling.md section 6, "Faults"):
//  - the structure node killed mid-run (SIGKILL): the coupler and the fluid node stop by
//    themselves within the liveliness lease (+1 s), run.sh names structure_node, exits
//    non-zero, and no process of the run is left;
//  - a node that reports FAILED (a NaN pressure): the run stops, run.sh names that node (not the
//    one the coupler aborted because of it) with its message, and the coupler's summary.json
//    says "failed" with it.
// A TEST OF THE LAUNCH SCRIPT AND THE COUPLER'S FAULT HANDLING, NOT OF THE PHYSICS.
#include <gtest/gtest.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <functional>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <sys/statvfs.h>
#include <thread>
#include <unistd.h>

#include "tests/common/file_faults.hpp"
#include "tests/integration/process.hpp"
#include "tests/coupler_bus/log_files.hpp"
#include "tests/coupler_bus/standin_bin.hpp"
#include "coupler_node/postprocess/history_csv.hpp"
#include "common/io/json_file.hpp"

using aero::test::Process;
using aero::test::SmallDisk;
using aero::test::StandInBin;
using namespace aero::coupler;
using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
namespace fs = std::filesystem;
using aero::test::slurp;
using aero::test::stamp_of;

namespace {

struct ScriptRun {
  int code = -1;
  std::string output;
};

ScriptRun run_sh(const StandInBin& bin, const std::vector<std::string>& args, double timeout_s,
                 const std::string& fluid_args = "", const std::string& structure_args = "") {
  ::setenv("AEROELASTIC_BIN", bin.dir().c_str(), 1);
  ::setenv("AERO_STANDIN_FLUID_ARGS", fluid_args.c_str(), 1);
  ::setenv("AERO_STANDIN_STRUCTURE_ARGS", structure_args.c_str(), 1);
  std::vector<std::string> a = {AERO_SOURCE_DIR "/scripts/run.sh"};
  a.insert(a.end(), args.begin(), args.end());
  const fs::path log = bin.dir() / ("terminal-" + std::to_string(std::rand()) + ".log");
  ScriptRun r;
  {
    Process p("/bin/bash", a, log.string());
    r.code = p.wait(timeout_s);
    r.output = p.log();
  }
  return r;
}

std::vector<std::string> case_args(const fs::path& out, std::vector<std::string> sets) {
  std::vector<std::string> a = {"--out", out.string(), "--set", "coupler.mode=coupled", "--set", "coupler.dt_s=1.0e-3",
                                "--set", "coupler.relative_tolerance=1.0e-9", "--set",
                                "coupler.absolute_tolerance_m=1.0e-18", "--set", "coupler.max_subiterations=30"};
  for (const auto& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

fs::path fresh_out(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_run_sh_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// Processes whose command line names `needle` (the run folder): none must be left.
std::vector<std::string> processes_naming(const std::string& needle) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(::getpid())) continue;
    std::ifstream f(e.path() / "cmdline");
    std::string cmd((std::istreambuf_iterator<char>(f)), {});
    for (auto& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(needle) != std::string::npos) found.push_back(pid + ": " + cmd);
  }
  return found;
}

/// run.sh started in the background (for the signal tests).
std::unique_ptr<Process> start_run_sh(const StandInBin& bin, const std::vector<std::string>& args) {
  ::setenv("AEROELASTIC_BIN", bin.dir().c_str(), 1);
  ::setenv("AERO_STANDIN_FLUID_ARGS", "", 1);
  ::setenv("AERO_STANDIN_STRUCTURE_ARGS", "", 1);
  std::vector<std::string> a = {AERO_SOURCE_DIR "/scripts/run.sh"};
  a.insert(a.end(), args.begin(), args.end());
  return std::make_unique<Process>("/bin/bash", a, (bin.dir() / ("terminal-" + std::to_string(std::rand()) + ".log")).string());
}

long lines_of(const fs::path& p) {
  std::ifstream f(p);
  return std::count(std::istreambuf_iterator<char>(f), {}, '\n');
}

bool wait_for(const std::function<bool()>& ok, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (ok()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ok();
}

/// Every line of `text` ends with its newline and has `fields` space-separated fields ('#' lines aside).
bool whole_lines(const std::string& text, int fields) {
  if (text.empty() || text.back() != '\n') return false;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream l(line);
    std::string w;
    int n = 0;
    while (l >> w) ++n;
    if (n != fields) return false;
  }
  return true;
}

}  // namespace

TEST(RunScript, ShowsProgressPostprocessesAndRestartsTheRunFolder) {
  StandInBin bin;
  const fs::path out = fresh_out("restart");
  const ScriptRun a = run_sh(bin, case_args(out, {"coupler.steps=30", "coupler.checkpoint_interval=10", "coupler.progress_interval=5"}),
                             180.0);
  ASSERT_EQ(a.code, 0) << a.output;
  // Not a terminal: the coupler's progress lines, plain, as they come (timestamps, level and
  // the numerical detail stripped; the log keeps them).
  EXPECT_NE(a.output.find("\n  step 5 of 30 (16 %), "), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("\n  step 30 of 30 (100 %), "), std::string::npos) << a.output;
  EXPECT_NE(a.output.find(" left, tip amplitude "), std::string::npos) << a.output;
  EXPECT_EQ(a.output.find("TE tip ("), std::string::npos) << a.output;
  EXPECT_EQ(a.output.find('\r'), std::string::npos) << "no terminal control characters in a pipe";
  EXPECT_NE(a.output.find("run.sh: post-processing (scripts/postprocess.sh " + out.string() + ")"), std::string::npos)
      << a.output;
  const History reference = read_history_csv((out / "history.csv").string());
  const std::string first_log = slurp(out / "coupler_node.log");

  const ScriptRun b = run_sh(bin, {"--restart", out.string(), "--from-step", "20", "--no-postprocess"}, 180.0);
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_NE(b.output.find("restart from step 20"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("\n  step 25 of 30 (83 %), "), std::string::npos) << b.output;
  EXPECT_EQ(b.output.find("\n  step 15 of"), std::string::npos) << b.output;
  EXPECT_EQ(slurp(out / "coupler_node.log"), first_log) << "the first launch's log was changed";
  EXPECT_TRUE(fs::exists(out / "coupler_node.restart-20.log"));
  const History h = read_history_csv((out / "history.csv").string());
  ASSERT_EQ(h.rows(), reference.rows());
  double worst = 0.0;
  for (std::size_t c = 0; c < h.columns.size(); ++c)
    for (std::size_t r = 0; r < h.rows(); ++r)
      worst = std::max(worst, std::abs(h.values[c][r] - reference.values[c][r]) /
                                  std::max(std::abs(reference.values[c][r]), 1e-300));
  EXPECT_LE(worst, 1e-10);
  std::printf("run.sh --restart --from-step 20: largest relative difference to the uninterrupted run %.3g\n", worst);
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

TEST(RunScript, OnATerminalTheProgressIsOneUpdatingLine) {
  // script(1) (util-linux) runs run.sh on a pseudo-terminal, as a user's shell would.
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "script(1) not installed";
  StandInBin bin;
  const fs::path out = fresh_out("tty");
  ::setenv("AEROELASTIC_BIN", bin.dir().c_str(), 1);
  ::setenv("AERO_STANDIN_FLUID_ARGS", "--delay-ms 20", 1);
  ::setenv("AERO_STANDIN_STRUCTURE_ARGS", "", 1);
  ::setenv("TERM", "xterm", 1);
  std::string cmd = "bash " AERO_SOURCE_DIR "/scripts/run.sh --no-postprocess";
  for (const auto& a : case_args(out, {"coupler.steps=120", "coupler.progress_interval=10"})) cmd += " '" + a + "'";
  const fs::path log = bin.dir() / "tty.log";
  std::string output;
  int code = -1;
  {
    Process p("/usr/bin/script", {"-qfec", cmd, "/dev/null"}, log.string());
    code = p.wait(180.0);
    output = p.log();
  }
  ASSERT_EQ(code, 0) << output;
  // Redrawn in place (carriage return, clear to the end of the line), never a plain line per
  // progress_interval, and the last state stays on the screen.
  EXPECT_NE(output.find("\r\033[K  step "), std::string::npos) << output;
  EXPECT_EQ(output.find("\n  step 10 of 120"), std::string::npos) << output;
  EXPECT_NE(output.find("\r\033[K  step 120 of 120 (100 %), "), std::string::npos) << output;
  EXPECT_NE(output.find("coupled run complete"), std::string::npos) << output;
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

TEST(RunScript, KilledStructureNodeStopsTheOthersWithinTheLeaseAndNamesIt) {
  StandInBin bin;
  const fs::path out = fresh_out("killed");
  const double lease_s = 2.0;
  const ScriptRun r = run_sh(bin, case_args(out, {"coupler.steps=100000", "coupler.liveliness_lease_s=2.0"}), 120.0,
                             "", "--die-at-step 5");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("run.sh: structure_node failed (exit 137): "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lost structure_node"), std::string::npos) << r.output;
  const std::string coupler = slurp(out / "coupler_node.log"), fluid = slurp(out / "fluid_node.log");
  EXPECT_NE(coupler.find("lost structure_node"), std::string::npos) << coupler;
  // Each of the others noticed by itself (exit before run.sh would stop it) within the lease + 1 s.
  const double t_kill = stamp_of(slurp(out / "structure_node.log"), "stand-in killing itself");
  const double t_coupler = stamp_of(coupler, "lost structure_node");
  const double t_fluid = stamp_of(fluid, "aborted");
  EXPECT_LE(t_coupler - t_kill, lease_s + 1.0) << coupler;
  EXPECT_LE(t_fluid - t_kill, lease_s + 1.0) << fluid;
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
  EXPECT_EQ(json_string(s, "failed_node"), "structure_node");
  EXPECT_NE(json_string(s, "message").find("lost structure_node"), std::string::npos) << json_string(s, "message");
  EXPECT_TRUE(processes_naming(out.string()).empty()) << processes_naming(out.string()).front();
  std::printf("structure_node killed: coupler noticed after %.2f s, fluid after %.2f s (lease %.1f s)\n",
              t_coupler - t_kill, t_fluid - t_kill, lease_s);
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

TEST(RunScript, NodeReportingNaNStopsTheRunWithItsMessage) {
  StandInBin bin;
  const fs::path out = fresh_out("nan");
  const ScriptRun r = run_sh(bin, case_args(out, {"coupler.steps=20"}), 120.0, "--nan-at-step 4");
  EXPECT_NE(r.code, 0) << r.output;
  const std::string what = "NaN pressure jump at step 4, subiteration 1, fluid point";
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  // The node that failed is named, not the structure node the coupler aborted because of it.
  EXPECT_NE(r.output.find("run.sh: fluid_node failed (exit 1): "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("run.sh: structure_node failed"), std::string::npos) << r.output;
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
  EXPECT_NE(json_string(s, "message").find("fluid_node failed at step 4 subiteration 1: " + std::string("fluid_node (stand-in): ") + what),
            std::string::npos)
      << json_string(s, "message");
  EXPECT_EQ(s.at("steps_done"), 3);
  EXPECT_EQ(json_string(s, "failed_node"), "fluid_node");
  EXPECT_TRUE(processes_naming(out.string()).empty()) << processes_naming(out.string()).front();
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

// A physics node that fails by itself after the coupler completed the run (after its STOPPED:
// e.g. its own last outputs, or mpirun's non-zero exit at the end) is not a clean finish: run.sh
// post-processes the complete coupled results, then its last line names the node and its exit
// code is the node's; summary.json stays "completed" (every step was committed by all three
// nodes) and records the failure in "failed_after_completion".
TEST(RunScript, ANodeFailingAfterTheCompletedRunIsTheLastLineAndTheExitCode) {
  StandInBin bin;
  const fs::path out = fresh_out("after");
  const ScriptRun r = run_sh(bin, case_args(out, {"coupler.steps=12"}), 120.0, "", "--exit-after-stop 6");
  EXPECT_EQ(r.code, 6) << r.output;
  EXPECT_EQ(r.output.find("all three nodes finished cleanly"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run.sh: post-processing"), std::string::npos) << r.output;
  std::string last = r.output.substr(0, r.output.find_last_not_of('\n') + 1);
  last = last.substr(last.rfind('\n') + 1);
  EXPECT_EQ(last.rfind("run.sh: structure_node failed (exit 6) after the coupler completed the run: structure_node "
                       "exited with code 6 (an output could not be written) after the coupler had completed the run: ",
                       0),
            0u)
      << r.output;
  EXPECT_NE(last.find("stand-in failing with exit code 6 after the run"), std::string::npos) << last;
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "completed");
  ASSERT_TRUE(s.contains("failed_after_completion")) << s.dump();
  EXPECT_EQ(json_string(s.at("failed_after_completion"), "node"), "structure_node");
  EXPECT_EQ(s.at("failed_after_completion").at("exit"), 6);
  EXPECT_TRUE(fs::exists(out / "history.png"));
  EXPECT_TRUE(processes_naming(out.string()).empty()) << processes_naming(out.string()).front();
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

// Ctrl-C / SIGTERM to run.sh: the coupler ends the run after the current step, the nodes stop,
// summary.json says "stopped" with how to continue, exit 128 + 15, nothing left running.
TEST(RunScript, SigtermStopsTheRunCleanlyAndSummarySaysStopped) {
  StandInBin bin;
  const fs::path out = fresh_out("sigterm");
  auto args = case_args(out, {"coupler.steps=1000000", "coupler.checkpoint_interval=10"});
  args.push_back("--no-postprocess");
  auto run = start_run_sh(bin, args);
  ASSERT_TRUE(wait_for([&] { return fs::exists(out / "checkpoints" / "coupler_node_step_000010.bin"); }, 90.0))
      << run->log();
  run->kill(SIGTERM);
  EXPECT_EQ(run->wait(60.0), 128 + SIGTERM) << run->log();
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "stopped") << run->log();
  EXPECT_NE(json_string(s, "message").find("stopped by SIGTERM after step"), std::string::npos) << json_string(s, "message");
  EXPECT_NE(json_string(s, "message").find("--from-step"), std::string::npos) << json_string(s, "message");
  EXPECT_NE(run->log().find("run.sh: the run was stopped: stopped by SIGTERM"), std::string::npos) << run->log();
  EXPECT_TRUE(whole_lines(slurp(out / "iterations.log"), 10));
  EXPECT_NO_THROW(read_history_csv((out / "history.csv").string()));
  // The command loop's line at STOP (node_command_loop.hpp): the nodes were told to stop.
  EXPECT_NE(slurp(out / "fluid_node.log").find("checkpoints; stopping ("), std::string::npos) << "the nodes were told to stop";
  EXPECT_TRUE(processes_naming(out.string()).empty()) << processes_naming(out.string()).front();
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

// The coupler killed (SIGKILL): run.sh writes summary.json's final state (failed, failed_node
// coupler_node), exits 137, and iterations.log / history.csv hold whole lines only.
TEST(RunScript, KilledCouplerLeavesSummaryFailedAndWholeLines) {
  StandInBin bin;
  const fs::path out = fresh_out("killcoupler");
  auto args = case_args(out, {"coupler.steps=1000000", "coupler.liveliness_lease_s=2.0"});
  args.push_back("--no-postprocess");
  auto run = start_run_sh(bin, args);
  ASSERT_TRUE(wait_for([&] { return lines_of(out / "history.csv") > 30; }, 90.0)) << run->log();
  pid_t coupler = -1;
  for (const auto& p : processes_naming(out.string()))
    if (p.find("/coupler_node ") != std::string::npos && p.find("bash") == std::string::npos)
      coupler = std::stoi(p.substr(0, p.find(':')));
  ASSERT_GT(coupler, 0);
  ::kill(coupler, SIGKILL);
  EXPECT_EQ(run->wait(60.0), 128 + SIGKILL) << run->log();
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
  EXPECT_EQ(json_string(s, "failed_node"), "coupler_node");
  EXPECT_NE(json_string(s, "message").find("coupler_node killed by signal 9 (SIGKILL)"), std::string::npos)
      << json_string(s, "message");
  EXPECT_NE(run->log().find("run.sh: coupler_node failed (exit 137): "), std::string::npos) << run->log();
  EXPECT_TRUE(whole_lines(slurp(out / "iterations.log"), 10)) << "iterations.log cut mid-line";
  EXPECT_NO_THROW(read_history_csv((out / "history.csv").string()));
  EXPECT_TRUE(processes_naming(out.string()).empty()) << processes_naming(out.string()).front();
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

// Post-processing on a disk that fills: no truncated or empty PNG is left, the exit is non-zero.
TEST(PostprocessScript, AFullDiskLeavesNoPartialPlotAndFails) {
  StandInBin bin;
  const fs::path roomy = fresh_out("pp_roomy");
  const ScriptRun a = run_sh(bin, case_args(roomy, {"coupler.steps=60"}), 180.0);
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_TRUE(fs::exists(roomy / "history.png"));
  const fs::path out = fresh_out("pp_full");
  SmallDisk disk(out, 256);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  for (const char* f : {"history.csv", "summary.json"}) fs::copy_file(roomy / f, out / f);
  // Fill the disk but for room for envelope.csv and summary.json, not for the plots.
  struct statvfs st {};
  ASSERT_EQ(::statvfs(out.c_str(), &st), 0);
  const auto free_b = static_cast<long long>(st.f_bavail) * static_cast<long long>(st.f_frsize);
  const long long keep = static_cast<long long>(fs::file_size(roomy / "envelope.csv")) + 16 * 1024;
  ASSERT_GT(free_b, keep);
  std::ofstream(out / "filler", std::ios::binary) << std::string(static_cast<std::size_t>(free_b - keep), 'f');
  ::setenv("AEROELASTIC_BIN", bin.dir().c_str(), 1);
  Process p("/bin/bash", {AERO_SOURCE_DIR "/scripts/postprocess.sh", out.string()}, (bin.dir() / "pp.log").string());
  const int code = p.wait(120.0);
  EXPECT_NE(code, 0) << p.log();
  EXPECT_NE(code, -1) << p.log();
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".png"), std::string::npos) << "left: " << name << "\n"
                                                    << p.log();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "left: " << name;
  }
  std::printf("postprocess.sh on a full disk: exit %d: %s\n", code, p.log().c_str());
  if (!::testing::Test::HasFailure()) fs::remove_all(roomy);
}

// The run folder on a disk that fills during the coupled run (a 400 KiB tmpfs): the node that
// cannot write stops the run with exit 6 (an output could not be written, docs/exit_codes.md),
// summary.json says "failed" (not "running") naming the full disk, history.csv and
// iterations.log end with whole lines, no temporary file and no process is left.
TEST(RunScript, AFullDiskDuringTheRunEndsItFailedWithWholeLines) {
  StandInBin bin;
  const fs::path out = fresh_out("fulldisk");
  SmallDisk disk(out, 400);
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  auto args = case_args(out, {"coupler.steps=1000000", "coupler.checkpoint_interval=5",
                              "coupler.liveliness_lease_s=2.0"});
  args.push_back("--no-postprocess");
  const ScriptRun r = run_sh(bin, args, 180.0);
  EXPECT_EQ(r.code, 6) << r.output;
  EXPECT_NE(r.output.find("failed (exit 6): "), std::string::npos) << r.output;
  const Json s = read_json_object((out / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed") << r.output;
  EXPECT_NE(json_string(s, "message").find("full"), std::string::npos) << json_string(s, "message");
  EXPECT_TRUE(s.contains("failed_node"));
  EXPECT_TRUE(whole_lines(slurp(out / "iterations.log"), 10)) << "iterations.log cut mid-line";
  EXPECT_NO_THROW(read_history_csv((out / "history.csv").string()));
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left: " << e.path();
  EXPECT_TRUE(processes_naming(out.string()).empty()) << processes_naming(out.string()).front();
  std::printf("full disk during the run: exit %d, %s\n", r.code, json_string(s, "message").c_str());
}

// build/bin/run_summary, the launcher's last word: a summary.json left by an earlier launch in
// the same folder (another run id) is not this launch's outcome. Here the coupler of a restart
// launch failed on its case file before it wrote anything: the outcome is its failure, with its
// final line, and exit 2, not the earlier launch's "completed" and exit 0.
TEST(RunSummary, AnEarlierLaunchsSummaryIsNotThisLaunchsOutcome) {
  const fs::path dir = fresh_out("stale_summary");
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{\n  \"case\": \"c\",\n  \"run_id\": \"first-1\",\n  \"status\": \"completed\","
                                         "\n  \"message\": \"8 steps\",\n  \"steps_done\": 8\n}\n";
  const std::string final_line = "2026-01-01T00:00:00.000Z [coupler_node] ERROR case.toml: [coupler] steps: bad value";
  std::ofstream(dir / "coupler_node.restart-4.log") << "2026-01-01T00:00:00.000Z [coupler_node] INFO  start\n"
                                                    << final_line << "\n";
  const auto summary = [&](const std::string& run_id, int coupler_code, const std::string& tag) {
    // The physics nodes had not exited and the launcher stopped them (SIGTERM): --late.
    Process p(AERO_RUN_SUMMARY,
              {dir.string(), "--script", "run.sh", "--log-suffix", ".restart-4", "--run-id", run_id,
               "coupler_node=" + std::to_string(coupler_code), "fluid_node=143", "structure_node=143", "--late",
               "fluid_node", "--late", "structure_node"},
              (dir.string() + "." + tag + ".log"));
    const int code = p.wait(30.0);
    return std::make_pair(code, p.log());
  };
  // The same run id and exit 0: the coupler's own final state stands.
  const auto same = summary("first-1", 0, "same");
  EXPECT_EQ(same.first, 0) << same.second;
  EXPECT_EQ(same.second, "completed\n");  // its status on stdout, nothing on stderr
  EXPECT_EQ(json_string(read_json_object((dir / "summary.json").string()), "status"), "completed");
  const auto other = summary("second-2", 2, "other");
  EXPECT_EQ(other.first, 2) << other.second;
  EXPECT_NE(other.second.find("run.sh: coupler_node failed (exit 2): coupler_node exited with code 2 (a bad command "
                              "line or case file) before it wrote the run's final state: " +
                              final_line),
            std::string::npos)
      << other.second;
  const Json s = read_json_object((dir / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
  EXPECT_EQ(json_string(s, "failed_node"), "coupler_node");
  EXPECT_EQ(json_string(s, "run_id"), "second-2");
  EXPECT_EQ(json_string(s, "case"), "c");  // what the file says of the case is kept
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(dir);
    fs::remove(dir.string() + ".same.log");
    fs::remove(dir.string() + ".other.log");
  }
}

// run_summary's command line (CLI11, cli/command_line.hpp), converted strictly: a bad word from
// the launcher is refused with exit 2 and a message naming it, and summary.json is left as it was
// ("--interrupted 5abc" is not read as signal 5).
TEST(RunSummary, ABadCommandLineIsRefusedAndLeavesSummaryJsonAsItWas) {
  const fs::path dir = fresh_out("summary_cli");
  fs::create_directories(dir);
  const std::string before = "{\n  \"run_id\": \"r-1\",\n  \"status\": \"running\"\n}\n";
  std::ofstream(dir / "summary.json") << before;
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--interrupted", "5abc"}, "run_summary: error: --interrupted 5abc: not an integer"},
      {{"--interrupted", "99"}, "run_summary: error: --interrupted 99: give a signal number 1..64 (2 INT, 15 TERM)"},
      {{"--interrupted"}, "run_summary: error: --interrupted needs a value"},
      {{"--interupted", "2"}, "run_summary: error: unknown flag --interupted (did you mean --interrupted?)"},
      {{"--first", "--run-id", "r-1"}, "run_summary: error: --first needs a value (got the flag --run-id)"},
      {{"fluid_node=4x"}, "run_summary: error: fluid_node=4x: the exit code must be an integer in 0..255"},
      {{"fluid_node"}, "run_summary: error: unexpected argument 'fluid_node' (give each node's exit code as NODE=CODE"},
  };
  int i = 0;
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args = {dir.string(), "--run-id", "r-1", "coupler_node=0"};
    args.insert(args.end(), extra.begin(), extra.end());
    const std::string log = dir.string() + ".cli" + std::to_string(i++) + ".log";
    Process p(AERO_RUN_SUMMARY, args, log);
    const int code = p.wait(30.0);
    const std::string out = p.log();
    EXPECT_EQ(code, 2) << extra.front() << "\n"
                       << out;
    EXPECT_EQ(out.rfind("usage: run_summary RUN_DIR", 0), 0u) << out;  // the usage first
    EXPECT_NE(out.find(message), std::string::npos) << out;
    EXPECT_EQ(slurp(dir / "summary.json"), before) << extra.front();
    fs::remove(log);
  }
  // An empty --log-suffix is the first launch's (its logs are RUN_DIR/<node>.log): not an error.
  std::ofstream(dir / "summary.json") << "{\"run_id\": \"r-1\", \"status\": \"completed\"}\n";
  Process p(AERO_RUN_SUMMARY, {dir.string(), "--log-suffix", "", "--run-id", "r-1", "coupler_node=0"},
            dir.string() + ".cli_empty_suffix.log");
  EXPECT_EQ(p.wait(30.0), 0) << p.log();
  EXPECT_EQ(p.log(), "completed\n");
  fs::remove(dir.string() + ".cli_empty_suffix.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}
