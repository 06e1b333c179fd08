// scripts/run.sh --continue-from OLD_RUN --from-step K --out NEW (docs/coupling.md section 6,
// "Continuation to another dynamic pressure"): a new run folder from OLD_RUN's checkpoint set of
// step K, where only the dynamic pressure may differ from the keys a restart keeps fixed.
//  - the real nodes on the short coarse case of RealNodes.RestartedRunEqualsTheUninterruptedRun
//    (8 steps, checkpointed at 4): at the same q the continuation's history.csv, iterations.log and
//    fluid_history.csv equal those of a plain restart of OLD_RUN from step 4, byte for byte; at
//    another q its first 4 rows are OLD_RUN's, the steps after differ (the load changed) and
//    summary.json records where it came from with the old and the new q; OLD_RUN is never written;
//  - with the analytic stand-ins (standin_node.cpp, NOT solvers; run.sh checks that need no
//    physics): another key changed as well is refused naming it, exit 2, no NEW folder; a plain
//    --restart with another q is still refused; the bad command lines; the post-processing of a
//    continuation uses the steps after K only, and a later restart of the continued run keeps its
//    summary's "continued_from".
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/io/json_file.hpp"
#include "common/units.hpp"
#include "tests/coupler_bus/log_files.hpp"
#include "tests/coupler_bus/standin_bin.hpp"
#include "tests/integration/process.hpp"

using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
using aero::test::Process;
using aero::test::slurp;
using aero::test::StandInBin;
namespace fs = std::filesystem;

namespace {

struct ScriptRun {
  int code = -1;
  std::string output;
};

/// scripts/run.sh ARGS with the executables of `bin_dir`.
ScriptRun run_sh(const std::string& bin_dir, const std::vector<std::string>& args, double timeout_s) {
  ::setenv("AEROELASTIC_BIN", bin_dir.c_str(), 1);
  ::setenv("AERO_STANDIN_FLUID_ARGS", "", 1);
  ::setenv("AERO_STANDIN_STRUCTURE_ARGS", "", 1);
  std::vector<std::string> a = {AERO_SOURCE_DIR "/scripts/run.sh"};
  a.insert(a.end(), args.begin(), args.end());
  static int n = 0;
  const fs::path log = fs::temp_directory_path() /
                       ("aero_continuation_terminal_" + std::to_string(::getpid()) + "_" + std::to_string(++n) + ".log");
  ScriptRun r;
  {
    Process p("/bin/bash", a, log.string());
    r.code = p.wait(timeout_s);
    r.output = p.log();
  }
  fs::remove(log);
  return r;
}

/// The folder of the real executables (build/bin).
std::string real_bin() { return fs::path(AERO_COUPLER_NODE).parent_path().string(); }

fs::path fresh(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_continuation_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// Every file under `dir` with its content: a folder that must not change.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

/// The lines of `text` (without their line breaks).
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// Field `column` (0-based) of a CSV line.
std::string field(const std::string& line, int column) {
  std::istringstream in(line);
  std::string f;
  for (int c = 0; c <= column && std::getline(in, f, ','); ++c) {
  }
  return f;
}

/// The short coarse case of the real nodes (tests/coupler_bus/test_real_nodes_coupled.cpp): 8
/// steps, checkpoints at 4 and 8, the wing released with 0.5 m/s in its first bending mode.
std::vector<std::string> real_case(const fs::path& out) {
  std::vector<std::string> a = {"--out", out.string(), "--no-postprocess"};
  for (const char* s : {"coupler.mode=\"coupled\"", "fluid.steady_max_iterations=30", "coupler.liveliness_lease_s=2.0",
                        "coupler.steps=8", "coupler.max_subiterations=4", "coupler.checkpoint_interval=4",
                        "structure.initial_condition=\"first_bending_mode\"", "structure.initial_velocity_m_s=0.5"}) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

/// The stand-in case of tests/coupler_bus/test_run_script.cpp, with `sets` added.
std::vector<std::string> standin_case(const fs::path& out, std::vector<std::string> sets) {
  std::vector<std::string> a = {"--out", out.string(), "--no-postprocess"};
  sets.insert(sets.begin(), {"coupler.mode=coupled", "coupler.dt_s=1.0e-3", "coupler.relative_tolerance=1.0e-9",
                             "coupler.absolute_tolerance_m=1.0e-18", "coupler.max_subiterations=30",
                             "coupler.checkpoint_interval=10", "coupler.steps=30"});
  for (const auto& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

std::vector<std::string> plus(std::vector<std::string> a, std::initializer_list<std::string> more) {
  a.insert(a.end(), more);
  return a;
}

double q_of(const fs::path& run) { return read_json_object((run / "summary.json").string()).at("dynamic_pressure_pa"); }

}  // namespace

TEST(Continuation, AtTheSameDynamicPressureItEqualsThePlainRestart) {
  const fs::path old = fresh("same_old"), cont = fresh("same_new");
  const ScriptRun a = run_sh(real_bin(), real_case(old), 300.0);
  ASSERT_EQ(a.code, 0) << a.output;
  const auto before = snapshot(old);
  const ScriptRun c = run_sh(real_bin(), {"--continue-from", old.string(), "--from-step", "4", "--out", cont.string(), "--no-postprocess"}, 300.0);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("run.sh: continuing " + old.string() + " from step 4 in " + cont.string()), std::string::npos)
      << c.output;
  EXPECT_TRUE(snapshot(old) == before) << "the continuation wrote into " << old;
  const Json s = read_json_object((cont / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "completed");
  ASSERT_TRUE(s.contains("continued_from")) << s.dump(1);
  EXPECT_EQ(json_string(s.at("continued_from"), "run_dir"), old.string());
  EXPECT_EQ(s.at("continued_from").at("step"), 4);
  EXPECT_EQ(s.at("continued_from").at("dynamic_pressure_pa").get<double>(), q_of(old));
  EXPECT_EQ(s.at("dynamic_pressure_pa").get<double>(), q_of(old));
  // The plain restart of OLD_RUN from step 4 (it rewrites OLD_RUN's steps 5..8).
  const ScriptRun r = run_sh(real_bin(), {"--restart", old.string(), "--from-step", "4", "--no-postprocess"}, 300.0);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"history.csv", "iterations.log", "fluid_history.csv"})
    EXPECT_EQ(slurp(cont / f), slurp(old / f)) << f;
  EXPECT_EQ(lines_of(slurp(cont / "history.csv")).size(), 9u);
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(old);
    fs::remove_all(cont);
  }
}

TEST(Continuation, AtAnotherDynamicPressureTheStepsAfterKChangeAndTheSummarySaysFromWhere) {
  const fs::path old = fresh("q_old"), cont = fresh("q_new");
  const ScriptRun a = run_sh(real_bin(), real_case(old), 300.0);
  ASSERT_EQ(a.code, 0) << a.output;
  const auto before = snapshot(old);
  const ScriptRun c = run_sh(
      real_bin(), {"--continue-from", old.string(), "--from-step", "4", "--out", cont.string(), "--q-psi", "3.0", "--no-postprocess"},
      300.0);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_TRUE(snapshot(old) == before) << "the continuation wrote into " << old;
  // Each node took the checkpoints of the other q, naming the key.
  for (const char* n : {"coupler_node.log", "fluid_node.log", "structure_node.log"})
    EXPECT_NE(slurp(cont / n).find("case.dynamic_pressure_psi ("), std::string::npos) << n << ":\n" << slurp(cont / n);
  const Json s = read_json_object((cont / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "completed");
  ASSERT_TRUE(s.contains("continued_from")) << s.dump(1);
  EXPECT_EQ(s.at("continued_from").at("step"), 4);
  EXPECT_DOUBLE_EQ(s.at("continued_from").at("dynamic_pressure_pa").get<double>(), q_of(old));
  EXPECT_DOUBLE_EQ(s.at("dynamic_pressure_pa").get<double>(), 3.0 * aero::units::pa_per_psi);
  // history.csv: OLD_RUN's header and steps 1..4, then steps 5..8 of the new q, whose tip
  // displacement differs from OLD_RUN's (the load changed); timing.csv alike.
  const auto h_old = lines_of(slurp(old / "history.csv")), h_new = lines_of(slurp(cont / "history.csv"));
  ASSERT_EQ(h_old.size(), 9u);
  ASSERT_EQ(h_new.size(), 9u);
  for (std::size_t i = 0; i <= 4; ++i) EXPECT_EQ(h_new[i], h_old[i]) << "line " << i;
  int uz = -1, c0 = 0;
  {
    std::istringstream in(h_old[0]);
    for (std::string f; std::getline(in, f, ','); ++c0)
      if (f == "tip_uz_m") uz = c0;
  }
  ASSERT_GE(uz, 0) << h_old[0];
  for (std::size_t i = 5; i <= 8; ++i) {
    EXPECT_EQ(field(h_new[i], 0), field(h_old[i], 0)) << "the same step numbers";
    EXPECT_NE(field(h_new[i], uz), field(h_old[i], uz)) << "step " << i << ": " << h_new[i];
  }
  const auto t_old = lines_of(slurp(old / "timing.csv")), t_new = lines_of(slurp(cont / "timing.csv"));
  ASSERT_EQ(t_new.size(), 9u);
  for (std::size_t i = 0; i <= 4; ++i) EXPECT_EQ(t_new[i], t_old[i]) << "timing.csv line " << i;
  std::printf("continuation at 3 psi from step 4 of a 2 psi run: tip z at step 8 %s m (the 2 psi run %s m)\n",
              field(h_new[8], uz).c_str(), field(h_old[8], uz).c_str());
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(old);
    fs::remove_all(cont);
  }
}

TEST(Continuation, AnotherChangedKeyIsRefusedNamedAndNoNewFolderIsMade) {
  StandInBin bin;
  const fs::path old = fresh("key_old"), cont = fresh("key_new");
  const ScriptRun a = run_sh(bin.dir().string(), standin_case(old, {}), 120.0);
  ASSERT_EQ(a.code, 0) << a.output;
  const auto before = snapshot(old);
  for (const auto& [args, key] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--set", "fluid.dissipation_k4=0.0625"}, "fluid.dissipation_k4 ("},
           {{"--structure", "von-karman"}, "structure.model ("}}) {
    std::vector<std::string> cmd = {"--continue-from", old.string(), "--from-step", "20", "--out", cont.string(),
                                    "--q-psi", "3.0"};
    cmd.insert(cmd.end(), args.begin(), args.end());
    const ScriptRun r = run_sh(bin.dir().string(), cmd, 60.0);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("run.sh: --continue-from " + old.string() + " --from-step 20: the continuation of " +
                            old.string() + " from step 20 is refused: "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(cont)) << "a refused continuation left " << cont;
  }
  // A plain restart with another q is still refused (by the coupler, naming the key and the way).
  const ScriptRun p = run_sh(bin.dir().string(), {"--restart", old.string(), "--from-step", "20", "--q-psi", "3.0", "--no-postprocess"}, 60.0);
  EXPECT_EQ(p.code, 3) << p.output;
  EXPECT_NE(p.output.find("case.dynamic_pressure_psi ("), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("may change only on a continuation"), std::string::npos) << p.output;
  EXPECT_EQ(slurp(old / "history.csv"), before.at("history.csv"));
  if (!::testing::Test::HasFailure()) fs::remove_all(old);
}

TEST(Continuation, BadCommandLinesAreRefusedWithExitTwoAndLeaveNoNewFolder) {
  StandInBin bin;
  const fs::path old = fresh("bad_old"), cont = fresh("bad_new"), full = fresh("bad_full");
  const ScriptRun a = run_sh(bin.dir().string(), standin_case(old, {}), 120.0);
  ASSERT_EQ(a.code, 0) << a.output;
  fs::create_directories(full);
  std::ofstream(full / "keep.txt") << "mine\n";
  const std::string o = old.string(), n = cont.string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--continue-from", o + "-nosuch", "--from-step", "10", "--out", n}, "no such folder"},
      {{"--continue-from", o, "--out", n}, "needs --from-step K"},
      {{"--continue-from", o, "--restart", o, "--from-step", "10", "--out", n}, "exclude each other"},
      {{"--continue-from", o, "--from-step", "15", "--out", n},
       "no complete checkpoint set of step 15 in " + o + "/checkpoints"},
      {{"--continue-from", o, "--from-step", "0", "--out", n}, "--from-step '0'"},
      {{"--continue-from", o, "--from-step", "10", "--out", full.string()}, "exists and is not an empty folder"},
      {{"--continue-from", o, "--from-step", "10", "--out", o + "/inside"}, "a continuation leaves OLD_RUN as it is"},
      {{AERO_SOURCE_DIR "/configs/delta_wing_coarse.toml", "--continue-from", o, "--from-step", "10", "--out", n},
       "leave out CASE.toml"},
  };
  for (const auto& [args, text] : cases) {
    const ScriptRun r = run_sh(bin.dir().string(), args, 30.0);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("run.sh: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << text << ":\n" << r.output;
    EXPECT_FALSE(fs::exists(cont)) << r.output;
    EXPECT_FALSE(fs::exists(old / "inside")) << r.output;
  }
  // The steps that have a complete set are named.
  const ScriptRun r = run_sh(bin.dir().string(), {"--continue-from", o, "--from-step", "15", "--out", n}, 30.0);
  EXPECT_NE(r.output.find("steps with a complete set: 10 20 30"), std::string::npos) << r.output;
  // A set without its structure file is not complete.
  fs::remove(old / "checkpoints" / "structure_node_step_000020.bin");
  const ScriptRun s = run_sh(bin.dir().string(), {"--continue-from", o, "--from-step", "20", "--out", n}, 30.0);
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_NE(s.output.find("missing structure_node_step_000020.bin"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("steps with a complete set: 10 30"), std::string::npos) << s.output;
  EXPECT_FALSE(fs::exists(cont));
  EXPECT_EQ(slurp(full / "keep.txt"), "mine\n");
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(old);
    fs::remove_all(full);
  }
}

TEST(Continuation, ThePostprocessingIsOfTheStepsAfterKAndALaterRestartKeepsTheRecord) {
  StandInBin bin;
  const fs::path old = fresh("post_old"), cont = fresh("post_new");
  // IQN-ILS: its reuse columns are of the old q and are dropped at a continuation to another q.
  const ScriptRun a = run_sh(bin.dir().string(),
                             standin_case(old, {"coupler.steps=60", "coupler.checkpoint_interval=20",
                                                "coupler.acceleration=\"iqn-ils\"", "coupler.relaxation=0.3"}),
                             120.0);
  ASSERT_EQ(a.code, 0) << a.output;
  const ScriptRun c = run_sh(bin.dir().string(), {"--continue-from", old.string(), "--from-step", "20", "--out", cont.string(), "--q-psi", "3.0"},
                             120.0);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("the steps after 20 (the 20 before are those of " + old.string()), std::string::npos)
      << c.output;
  EXPECT_NE(slurp(cont / "coupler_node.log").find("IQN-ILS reuse columns of the checkpoint"), std::string::npos)
      << slurp(cont / "coupler_node.log");
  const Json s = read_json_object((cont / "summary.json").string());
  ASSERT_TRUE(s.contains("postprocess")) << s.dump(1);
  EXPECT_EQ(s.at("postprocess").at("analysed_from_step"), 21);
  EXPECT_GE(s.at("postprocess").at("window_start_s").get<double>(), 0.021 - 1e-12);
  EXPECT_TRUE(fs::exists(cont / "history.png"));
  ASSERT_TRUE(s.contains("continued_from"));
  const Json origin = s.at("continued_from");
  EXPECT_DOUBLE_EQ(origin.at("dynamic_pressure_pa").get<double>(), q_of(old));
  EXPECT_DOUBLE_EQ(s.at("dynamic_pressure_pa").get<double>(), 3.0 * aero::units::pa_per_psi);
  // A later plain restart of the continued run from a checkpoint of its own: the plain rule (the
  // same q), and summary.json still says where the run came from.
  const ScriptRun r = run_sh(bin.dir().string(), {"--restart", cont.string(), "--from-step", "40", "--no-postprocess"}, 120.0);
  ASSERT_EQ(r.code, 0) << r.output;
  const Json t = read_json_object((cont / "summary.json").string());
  EXPECT_EQ(t.at("restart_step"), 40);
  ASSERT_TRUE(t.contains("continued_from")) << t.dump(1);
  EXPECT_EQ(t.at("continued_from"), origin);
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(old);
    fs::remove_all(cont);
  }
}
