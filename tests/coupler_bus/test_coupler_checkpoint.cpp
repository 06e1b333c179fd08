// The coupler's restart files (coupler_node/loop/coupler_checkpoint.hpp, history_truncation.hpp):
// a state written and read back bitwise, and each refusal with its clear message (missing file
// with the steps present, another configuration hash, another mesh size, a cut-off file); the
// run folder's per-step files cut back to the restart step. Reference: the values written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unistd.h>

#include "coupler_node/loop/coupler_checkpoint.hpp"
#include "coupler_node/loop/history_truncation.hpp"
#include "coupler_node/loop/run_outputs.hpp"

using namespace aero::coupler;
namespace fs = std::filesystem;

namespace {

const char* const kHash = "00112233aabbccdd";

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("aero_ckpt_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

CouplingLoopState sample_state(Eigen::Index n) {
  CouplingLoopState s;
  s.step = 20;
  s.acceleration = AccelerationKind::kIqnIls;
  s.committed = Eigen::VectorXd::LinSpaced(n, -1e-3, 2e-3);
  s.predictor_history = {s.committed, 0.5 * s.committed, Eigen::VectorXd::Constant(n, 1.0 / 3.0)};
  s.aitken_omega = 0.123456789012345678;
  s.iqn.size = n;
  s.iqn.dr = {{Eigen::VectorXd::Constant(n, 1e-9), Eigen::VectorXd::LinSpaced(n, 0.0, 1.0)}, {}};
  s.iqn.dxt = {{Eigen::VectorXd::Constant(n, -2e-9), Eigen::VectorXd::LinSpaced(n, 1.0, 0.0)}, {}};
  s.total_subiterations = 123;
  s.steps_done = 20;
  s.unconverged_steps = 2;
  s.max_subiterations_used = 9;
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST(CouplerCheckpoint, StateRoundTripsBitwise) {
  const fs::path d = fresh_dir("roundtrip");
  const std::string path = checkpoint_path(d.string(), "coupler_node", 20);
  EXPECT_EQ(path, (d / "checkpoints" / "coupler_node_step_000020.bin").string());
  const CouplingLoopState s = sample_state(9);
  write_coupler_checkpoint(path, kHash, s);
  EXPECT_FALSE(fs::exists(path + ".part"));
  const CouplingLoopState r = read_coupler_checkpoint(path, kHash, 20, 9);
  EXPECT_EQ(r.step, 20);
  EXPECT_EQ(r.acceleration, AccelerationKind::kIqnIls);
  EXPECT_EQ(r.committed, s.committed);
  ASSERT_EQ(r.predictor_history.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.predictor_history[i], s.predictor_history[i]);
  EXPECT_EQ(r.aitken_omega, s.aitken_omega);
  EXPECT_EQ(r.iqn.size, 9);
  ASSERT_EQ(r.iqn.dr.size(), 2u);
  ASSERT_EQ(r.iqn.dr[0].size(), 2u);
  EXPECT_TRUE(r.iqn.dr[1].empty());
  EXPECT_EQ(r.iqn.dr[0][1], s.iqn.dr[0][1]);
  EXPECT_EQ(r.iqn.dxt[0][0], s.iqn.dxt[0][0]);
  EXPECT_EQ(r.total_subiterations, 123);
  EXPECT_EQ(r.steps_done, 20);
  EXPECT_EQ(r.unconverged_steps, 2);
  EXPECT_EQ(r.max_subiterations_used, 9);
  fs::remove_all(d);
}

TEST(CouplerCheckpoint, RefusalsNameTheFileAndWhatIsWrong) {
  const fs::path d = fresh_dir("refusals");
  const std::string p10 = checkpoint_path(d.string(), "coupler_node", 10);
  const std::string p20 = checkpoint_path(d.string(), "coupler_node", 20);
  CouplingLoopState s = sample_state(6);
  s.step = 10;
  write_coupler_checkpoint(p10, kHash, s);
  s.step = 20;
  write_coupler_checkpoint(p20, kHash, s);

  const std::string missing = checkpoint_path(d.string(), "coupler_node", 15);
  std::string m = message_of([&] { (void)read_coupler_checkpoint(missing, kHash, 15, 6); });
  EXPECT_NE(m.find(missing + " does not exist"), std::string::npos) << m;
  EXPECT_NE(m.find("coupler checkpoints in " + (d / "checkpoints").string() + ": 10, 20"), std::string::npos) << m;

  m = message_of([&] { (void)read_coupler_checkpoint(p10, "ffffffffffffffff", 10, 6); });
  EXPECT_NE(m.find(p10 + " was written with case configuration hash 00112233aabbccdd, this run has ffffffffffffffff"),
            std::string::npos)
      << m;

  m = message_of([&] { (void)read_coupler_checkpoint(p10, kHash, 10, 9); });
  EXPECT_NE(m.find("interface vectors of 6 entries, this run has 9"), std::string::npos) << m;

  const std::string copy = checkpoint_path(d.string(), "coupler_node", 30);
  fs::copy_file(p20, copy);
  m = message_of([&] { (void)read_coupler_checkpoint(copy, kHash, 30, 6); });
  EXPECT_NE(m.find("it holds step 20, its name says step 30"), std::string::npos) << m;

  fs::resize_file(copy, fs::file_size(copy) - 5);
  m = message_of([&] { (void)read_coupler_checkpoint(copy, kHash, 20, 6); });
  EXPECT_NE(m.find(copy + ": cut off while reading the end mark"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(HistoryTruncation, KeepsHeadersAndStepsUpToTheRestartStep) {
  const fs::path d = fresh_dir("truncate");
  {
    std::ofstream h(d / "history.csv");
    h << "step,time_s,x\n1,0.1,5\n2,0.2,6\n3,0.3,7\n10,1.0,8\n";
    std::ofstream it(d / "iterations.log");
    it << "# step subiteration\n1 1 a\n1 2 b\n2 1 c\n3 1 d\n3 2 e\n";
  }
  TruncationResult r = truncate_to_step((d / "history.csv").string(), 2);
  EXPECT_EQ(r.lines_kept, 2);
  EXPECT_EQ(r.lines_dropped, 2);
  EXPECT_EQ(r.last_step, 2);
  EXPECT_EQ(slurp(d / "history.csv"), "step,time_s,x\n1,0.1,5\n2,0.2,6\n");
  r = truncate_to_step((d / "iterations.log").string(), 2);
  EXPECT_EQ(r.lines_kept, 3);
  EXPECT_EQ(slurp(d / "iterations.log"), "# step subiteration\n1 1 a\n1 2 b\n2 1 c\n");
  EXPECT_FALSE(fs::exists(d / "history.csv.part"));
  const std::string m = message_of([&] { (void)truncate_to_step((d / "nothing.csv").string(), 2); });
  EXPECT_NE(m.find("nothing.csv: not found"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(HistoryTruncation, RunOutputsOnRestartRefuseAHistoryThatEndsBeforeTheStep) {
  const fs::path d = fresh_dir("outputs");
  {
    std::ofstream h(d / "history.csv");
    h << history_csv_header() << "\n1,0.1,0,0,0,1,1,0,0,0,1\n2,0.2,0,0,0,1,1,0,0,0,1\n";
  }
  const std::string m = message_of([&] { RunOutputs o(d.string(), true, 1, 1, 5); });
  EXPECT_NE(m.find("holds 2 lines up to step 2, a restart from step 5 needs the lines of steps 1..5"),
            std::string::npos)
      << m;
  { RunOutputs o(d.string(), true, 1, 1, 1); }  // cut to step 1; iterations.log missing: a new one
  EXPECT_EQ(slurp(d / "history.csv"), std::string(history_csv_header()) + "\n1,0.1,0,0,0,1,1,0,0,0,1\n");
  EXPECT_TRUE(fs::exists(d / "iterations.log"));
  fs::remove_all(d);
}

TEST(HistoryTruncation, DropsALineCutOffByAKill) {
  const fs::path d = fresh_dir("torn");
  {
    std::ofstream h(d / "history.csv");
    h << "step,x\n1,5\n2,6\n3,7\n1";  // "1" of "14,..." written when the node was killed
  }
  const TruncationResult r = truncate_to_step((d / "history.csv").string(), 3);
  EXPECT_EQ(r.lines_kept, 3);
  EXPECT_EQ(r.lines_dropped, 1);
  EXPECT_EQ(slurp(d / "history.csv"), "step,x\n1,5\n2,6\n3,7\n");
  fs::remove_all(d);
}
