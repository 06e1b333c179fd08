// Restart of a coupled run over DDS ([coupler] restart_step; docs/coupling.md section 6): the
// real coupler_node with the analytic stand-in nodes (standin_node.cpp, NOT solvers; the
// structure stand-in with memory, u_z = c p + b u_z(committed), so that its reloaded state
// matters). A TEST OF THE RESTART MACHINERY (CHECKPOINT/RESTART files of all three nodes, the
// coupler's predictor and acceleration state, history.csv / iterations.log cut back and
// continued), NOT OF THE PHYSICS.
// Reference: the uninterrupted run of the same case. The restarted run repeats the same
// floating-point operations on restored copies of the same numbers, so its history should equal
// the uninterrupted one exactly (docs/coupling.md section 6, "Restart"); 1e-10 relative is asserted
// and the difference printed (0 so far: that section's verification table).
// DDS domains 160..169: used by no other test.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/coupler_bus/coupled_run.hpp"
#include "coupler_node/postprocess/history_csv.hpp"
#include "common/config/case_config.hpp"
#include "common/io/json_file.hpp"
#include "common/io/record_file.hpp"
#include "coupler_node/loop/coupler_checkpoint.hpp"

using aero::test::CoupledRun;
using namespace aero::coupler;
using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSets = {"coupler.steps=30", "coupler.dt_s=1.0e-3", "coupler.relative_tolerance=1.0e-9",
                                        "coupler.absolute_tolerance_m=1.0e-18", "coupler.max_subiterations=30",
                                        "coupler.checkpoint_interval=10", "coupler.predictor_order=2",
                                        "coupler.node_timeout_s=30.0"};
const std::vector<std::string> kMemory = {"--memory", "0.5"};

std::vector<std::string> with(std::vector<std::string> v, const std::string& s) {
  v.push_back(s);
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void expect_clean_finish(CoupledRun& run) {
  ASSERT_EQ(run["coupler_node"].wait(120.0), 0) << run["coupler_node"].log();
  ASSERT_EQ(run["fluid"].wait(10.0), 0) << run["fluid"].log();
  ASSERT_EQ(run["structure"].wait(10.0), 0) << run["structure"].log();
}

/// The largest difference between two histories, relative to each column's largest magnitude.
double history_difference(const History& a, const History& b) {
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.rows(), b.rows());
  double worst = 0.0;
  for (std::size_t c = 0; c < a.columns.size() && c < b.columns.size(); ++c) {
    double scale = 0.0;
    for (double v : a.values[c]) scale = std::max(scale, std::abs(v));
    if (scale == 0.0) scale = 1.0;
    for (std::size_t r = 0; r < std::min(a.rows(), b.rows()); ++r)
      worst = std::max(worst, std::abs(a.values[c][r] - b.values[c][r]) / scale);
  }
  return worst;
}

/// Runs the restart in `run`'s folder from step k and compares with the uninterrupted history.
void restart_and_compare(CoupledRun& run, int domain, int k, const History& reference,
                         const std::string& reference_iterations) {
  run.add_set("coupler.restart_step=" + std::to_string(k));
  run.next_launch(domain, "-restart");
  run.start_all(false, kMemory);
  expect_clean_finish(run);
  const std::string log = run["coupler_node"].log();
  EXPECT_NE(log.find("restart from step " + std::to_string(k)), std::string::npos) << log;
  EXPECT_NE(run["structure"].log().find("stand-in restarted from step " + std::to_string(k)), std::string::npos)
      << run["structure"].log();
  const History h = read_history_csv((run.dir() / "history.csv").string());
  ASSERT_EQ(h.rows(), reference.rows());
  const double diff = history_difference(reference, h);
  EXPECT_LE(diff, 1e-10);
  EXPECT_EQ(slurp(run.dir() / "iterations.log"), reference_iterations) << "iterations.log differs";
  const Json s = read_json_object((run.dir() / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "completed");
  EXPECT_EQ(s.at("steps_done"), 30);
  EXPECT_EQ(s.at("restart_step"), k);
  std::printf("restart from step %d: %zu rows, largest relative difference to the uninterrupted run %.3g\n", k,
              h.rows(), diff);
}

}  // namespace

TEST(CoupledRestart, IqnIlsRunRestartedAtStep20MatchesTheUninterruptedRun) {
  CoupledRun run(160, with(kSets, "coupler.acceleration=\"iqn-ils\""));
  run.start_all(false, kMemory);
  expect_clean_finish(run);
  const History reference = read_history_csv((run.dir() / "history.csv").string());
  const std::string iterations = slurp(run.dir() / "iterations.log");
  for (const char* node : {"coupler_node", "fluid_node", "structure_node"})
    for (int k : {10, 20, 30})
      EXPECT_TRUE(fs::exists(run.dir() / "checkpoints" / (std::string(node) + "_step_0000" + std::to_string(k) + ".bin")))
          << node << " " << k;
  restart_and_compare(run, 161, 20, reference, iterations);
}

TEST(CoupledRestart, AitkenRunKilledAfterItsCheckpointAndRestartedMatchesTheUninterruptedRun) {
  const auto sets = with(kSets, "coupler.acceleration=\"aitken\"");
  CoupledRun full(162, sets, "-full");
  full.start_all(false, kMemory);
  expect_clean_finish(full);
  const History reference = read_history_csv((full.dir() / "history.csv").string());
  const std::string iterations = slurp(full.dir() / "iterations.log");

  // The same run, killed (SIGKILL, all three) once the coupler's checkpoint of step 10 exists.
  CoupledRun run(163, sets, "-killed");
  run.start_all(false, kMemory);
  const fs::path marker = run.dir() / "checkpoints" / "coupler_node_step_000010.bin";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(90.0 * aero::test::kSlowdown);
  while (!fs::exists(marker) && std::chrono::steady_clock::now() < deadline && run["coupler_node"].running())
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  for (const char* n : {"coupler_node", "fluid", "structure"}) run[n].kill(SIGKILL);
  ASSERT_TRUE(fs::exists(marker)) << run["coupler_node"].log();
  const History partial = read_history_csv((run.dir() / "history.csv").string());
  std::printf("killed after the step-10 checkpoint with %zu history lines\n", partial.rows());
  restart_and_compare(run, 164, 10, reference, iterations);
}

TEST(CoupledRestart, MissingCheckpointAndOtherCaseAreRefusedWithTheFile) {
  CoupledRun run(165, with(kSets, "coupler.steps=12"));
  run.start_all(false, kMemory);
  expect_clean_finish(run);

  // No checkpoint of step 7 (every 10 steps): the coupler names the file and the steps it has.
  run.add_set("coupler.restart_step=7");
  run.next_launch(166, "-missing");
  run.start_all(false, kMemory);
  EXPECT_NE(run["coupler_node"].wait(60.0), 0);
  EXPECT_NE(run["fluid"].wait(15.0), 0);
  EXPECT_NE(run["structure"].wait(15.0), 0);
  std::string log = run["coupler_node"].log();
  EXPECT_NE(log.find("coupler_node_step_000007.bin does not exist (coupler checkpoints in"), std::string::npos) << log;
  EXPECT_NE(log.find("checkpoints: 10)"), std::string::npos) << log;
  Json s = read_json_object((run.dir() / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");

  // Step 10 exists, but this case has another relaxation: another configuration hash.
  run.add_set("coupler.restart_step=10");
  run.add_set("coupler.relaxation=0.4");
  run.next_launch(167, "-otherhash");
  run.start_all(false, kMemory);
  EXPECT_NE(run["coupler_node"].wait(60.0), 0);
  EXPECT_NE(run["fluid"].wait(15.0), 0);
  EXPECT_NE(run["structure"].wait(15.0), 0);
  log = run["coupler_node"].log();
  EXPECT_NE(log.find("coupler_node_step_000010.bin was written with case configuration hash"), std::string::npos)
      << log;
  // The key that differs is named, with both values, from the run folder's record of the keys
  // (config/restart_record.hpp).
  EXPECT_NE(log.find("the keys that differ from the configuration that wrote it ("), std::string::npos) << log;
  EXPECT_NE(log.find("coupler.relaxation ("), std::string::npos) << log;
  EXPECT_NE(log.find(" then, 0.4"), std::string::npos) << log;
  s = read_json_object((run.dir() / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
}

// A checkpoint written before a key was added (here made so: the run's checkpoints and its
// record of the restart keys rewritten without [structure] time_integration and
// spectral_radius_infinity, as a version before generalized-alpha wrote them) continues when
// the keys' declarations promise that their defaults do what the code did before
// (Restart::fixed_default_as_before) and the run leaves them at their defaults: all three nodes
// accept it, say so, and the history equals the uninterrupted run's.
TEST(CoupledRestart, ACheckpointFromBeforeAKeyDeclaredDefaultAsBeforeContinues) {
  CoupledRun run(181, with(kSets, "coupler.steps=12"));
  run.start_all(false, kMemory);
  expect_clean_finish(run);
  const History reference = read_history_csv((run.dir() / "history.csv").string());
  const fs::path ck = run.dir() / "checkpoints";
  std::string hash;
  for (const auto& e : fs::directory_iterator(ck))
    if (e.path().filename().string().rfind("restart_config_", 0) == 0) hash = e.path().stem().string().substr(15);
  ASSERT_EQ(hash.size(), 16u) << "no record of the restart keys in " << ck;
  std::string before;
  {
    std::istringstream in(slurp(ck / ("restart_config_" + hash + ".txt")));
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("structure.time_integration = ", 0) != 0 && line.rfind("structure.spectral_radius_infinity = ", 0) != 0)
        before += line + "\n";
  }
  const std::string old_hash = aero::config::hex16(aero::config::fnv1a64(before));
  fs::remove(ck / ("restart_config_" + hash + ".txt"));
  std::ofstream(ck / ("restart_config_" + old_hash + ".txt")) << before;
  for (const char* node : {"fluid_node", "structure_node"}) {
    const std::string path = (ck / (std::string(node) + "_step_000010.bin")).string();
    const auto f = aero::io::RecordFile::read(path, "standin_checkpoint", "");
    const std::vector<double> state = f.reals("state");
    const std::int64_t step = f.integer("step");
    aero::io::RecordWriter w(path, "standin_checkpoint");
    w.put_text("config_hash", old_hash);
    w.put("step", step);
    w.put_array("state", state);
    w.commit();
  }
  const std::string coupler = (ck / "coupler_node_step_000010.bin").string();
  const auto n = aero::io::RecordFile::read(coupler, "", "").integer("n");
  write_coupler_checkpoint(coupler, old_hash, read_coupler_checkpoint(coupler, hash, 10, n));

  run.add_set("coupler.restart_step=10");
  run.next_launch(182, "-continued");
  run.start_all(false, kMemory);
  expect_clean_finish(run);
  const std::string added = "written before structure.time_integration; structure.spectral_radius_infinity were added";
  for (const char* n : {"coupler_node", "fluid", "structure"})
    EXPECT_NE(run[n].log().find(added), std::string::npos) << n << ":\n"
                                                           << run[n].log();
  const double d = history_difference(read_history_csv((run.dir() / "history.csv").string()), reference);
  EXPECT_LE(d, 1e-10);
  std::printf("checkpoint of a version before the two keys continued; history difference %.3g\n", d);
}

// One restart rule for all three nodes (CaseConfig::restart_hash): [coupler] steps may change on a
// restart, so a finished run of 12 steps continues from its step-10 checkpoint to 30 steps, and
// gives the uninterrupted 30-step run's history.
TEST(CoupledRestart, AFinishedRunContinuedWithMoreStepsMatchesTheUninterruptedRun) {
  CoupledRun full(168, kSets, "-full");
  full.start_all(false, kMemory);
  expect_clean_finish(full);
  const History reference = read_history_csv((full.dir() / "history.csv").string());
  const std::string iterations = slurp(full.dir() / "iterations.log");

  CoupledRun run(169, with(kSets, "coupler.steps=12"), "-short");
  run.start_all(false, kMemory);
  expect_clean_finish(run);
  run.add_set("coupler.steps=30");                           // the later --set wins
  restart_and_compare(run, 168, 10, reference, iterations);  // 168: the full run has ended
}
