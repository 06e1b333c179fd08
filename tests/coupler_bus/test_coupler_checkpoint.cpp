// The coupler's restart files (coupler_node/loop/coupler_checkpoint.hpp, run_outputs.hpp): a
// state written and read back bitwise, and each refusal with its clear message (missing file
// with the steps present, another configuration hash, another mesh size, a cut-off, damaged or
// old-format file, a node's checkpoint damaged); history.csv checked before it is cut back.
// Reference: the values written. (The record format itself: tests/common/test_io.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unistd.h>

#include "tests/common/file_faults.hpp"
#include "coupler_node/loop/coupler_checkpoint.hpp"
#include "coupler_node/loop/run_outputs.hpp"
#include "common/io/record_file.hpp"

using namespace aero::coupler;
using aero::test::message_of;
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
  for (const auto& e : fs::directory_iterator(d / "checkpoints")) EXPECT_EQ(e.path(), fs::path(path)) << "left behind";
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
  EXPECT_NE(m.find(copy + ": cut off or damaged"), std::string::npos) << m;

  // One edited value (Aitken's omega, a double in the middle of the file): the checksum refuses it.
  fs::remove(copy);
  fs::copy_file(p20, copy);
  {
    std::string b = slurp(copy);
    const double omega = s.aitken_omega;
    const auto at = b.find(std::string(reinterpret_cast<const char*>(&omega), 8));
    ASSERT_NE(at, std::string::npos);
    b[at + 3] ^= 0x10;
    std::ofstream(copy, std::ios::binary | std::ios::trunc) << b;
  }
  m = message_of([&] { (void)read_coupler_checkpoint(copy, kHash, 20, 6); });
  EXPECT_NE(m.find(copy + ": checksum mismatch"), std::string::npos) << m;
  EXPECT_NE(m.find("restart from another checkpoint step"), std::string::npos) << m;

  // A checkpoint of the format before record files: refused, saying how to get a new one.
  std::ofstream(copy, std::ios::binary | std::ios::trunc) << "AEROCPL1" << std::string(200, '\0') << "END.CPL1";
  m = message_of([&] { (void)read_coupler_checkpoint(copy, kHash, 20, 6); });
  EXPECT_NE(m.find(copy + ": a coupler checkpoint in the format of an earlier version"), std::string::npos) << m;
  EXPECT_NE(m.find("Regenerate it"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(CouplerCheckpoint, TheNodesCheckpointsAreCheckedBeforeARestartChangesAnything) {
  const fs::path d = fresh_dir("set");
  CouplingLoopState s = sample_state(6);
  s.step = 10;
  write_coupler_checkpoint(checkpoint_path(d.string(), "coupler_node", 10), kHash, s);
  // Stand-ins for the nodes' files: record files of a checkpoint kind with the step.
  for (const char* node : {"fluid_node", "structure_node"}) {
    aero::io::RecordWriter w(checkpoint_path(d.string(), node, 10), std::string(node) + "_checkpoint");
    w.put("step", std::int64_t{10});
    w.put_array("state", std::vector<double>(100, 0.25));
    w.commit();
  }
  EXPECT_EQ(message_of([&] { check_checkpoint_set(d.string(), {"fluid_node", "structure_node"}, 10); }),
            "(no exception)");
  const std::string fluid = checkpoint_path(d.string(), "fluid_node", 10);
  std::string b = slurp(fluid);
  b[b.size() / 2] ^= 0x01;  // one flipped bit in the state
  std::ofstream(fluid, std::ios::binary | std::ios::trunc) << b;
  std::string m = message_of([&] { check_checkpoint_set(d.string(), {"fluid_node", "structure_node"}, 10); });
  EXPECT_EQ(m.rfind(fluid + ": checksum mismatch", 0), 0u) << m;
  fs::remove(checkpoint_path(d.string(), "structure_node", 10));
  m = message_of([&] { check_checkpoint_set(d.string(), {"structure_node"}, 10); });
  EXPECT_NE(m.find("the structure_node checkpoint " + checkpoint_path(d.string(), "structure_node", 10) +
                   " does not exist"),
            std::string::npos)
      << m;
  fs::remove_all(d);
}

TEST(HistoryTruncation, RunOutputsOnRestartRefuseAHistoryThatEndsBeforeTheStep) {
  const fs::path d = fresh_dir("outputs");
  {
    std::ofstream h(d / "history.csv");
    h << history_csv_header() << "\n1,0.1,0,0,0,1,1,0,0,0,1\n2,0.2,0,0,0,1,1,0,0,0,1\n";
  }
  const std::string before = slurp(d / "history.csv");
  std::string m = message_of([&] { RunOutputs::check_restart(d.string(), 5); });
  EXPECT_NE(m.find("holds 2 lines up to step 2, a restart from step 5 needs the lines of steps 1..5"),
            std::string::npos)
      << m;
  m = message_of([&] { RunOutputs o(d.string(), true, 1, 1, 5); });
  EXPECT_NE(m.find("holds 2 lines up to step 2"), std::string::npos) << m;
  EXPECT_EQ(slurp(d / "history.csv"), before) << "a refused restart leaves history.csv as it was";
  { RunOutputs o(d.string(), true, 1, 1, 1); }  // cut to step 1; iterations.log missing: a new one
  EXPECT_EQ(slurp(d / "history.csv"), std::string(history_csv_header()) + "\n1,0.1,0,0,0,1,1,0,0,0,1\n");
  EXPECT_TRUE(fs::exists(d / "iterations.log"));
  fs::remove_all(d);
}
