// The coupler's "coupled" bus mode (coupler_node/coupled_bus.cpp) as a real process over loopback
// DDS, with the analytic stand-in nodes of standin_node.cpp in place of the fluid and structure
// nodes (which do not run the coupled mode yet). A TEST OF THE COUPLER'S DDS SIDE (handshake in
// mode "coupled", meshes, mapping choice, subiteration exchanges, commit, checkpoint, STOP/ABORT,
// run-folder files), NOT OF THE PHYSICS.
// Reference: the stand-ins' coupled solution, uniform over the wing,
//   u_z(t) = c q0 sin(2 pi f t) / (1 + c k_f),  c = 1e-6 m/Pa, q0 = 1e3 Pa, f = 50 Hz, k_f = 1.5e6 Pa/m.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/coupler_bus/coupled_run.hpp"
#include "coupler_node/postprocess/history_csv.hpp"
#include "common/io/json_file.hpp"

using aero::test::CoupledRun;
using aero::test::Process;
using namespace aero::coupler;
using aero::io::Json;
using aero::io::json_string;
using aero::io::read_json_object;
namespace fs = std::filesystem;

namespace {

double reference_uz(double t) {
  const double c = 1e-6, q0 = 1000.0, f = 50.0, kf = 1.5e6;
  return c * q0 * std::sin(2.0 * std::acos(-1.0) * f * t) / (1.0 + c * kf);
}

void expect_history_matches_reference(const fs::path& dir, int steps) {
  const History h = read_history_csv((dir / "history.csv").string());
  ASSERT_EQ(h.rows(), static_cast<std::size_t>(steps));
  const double amp = reference_uz(0.005);  // the amplitude (sin = 1 at t = 1/(4 f))
  double err = 0.0;
  for (std::size_t k = 0; k < h.rows(); ++k) {
    err = std::max(err, std::abs(h.column("tip_uz_m")[k] - reference_uz(h.column("time_s")[k])));
    EXPECT_EQ(h.column("converged")[k], 1.0) << "step " << k + 1;
    EXPECT_EQ(h.column("tip_ux_m")[k], 0.0);
  }
  // Subiteration tolerance 1e-10 relative; the TPS reproduces a uniform field to round-off.
  EXPECT_LT(err, 1e-8 * amp) << "max |u_z - reference| = " << err;
  std::printf("coupled mode over DDS: max |u_z - reference| = %.3g m of %.3g m\n", err, amp);
}

}  // namespace

TEST(CoupledModeOverDds, ThinPlateSplineRunMatchesTheStandInsCoupledSolution) {
  const int steps = 40;
  CoupledRun run(170, {"coupler.steps=40", "coupler.dt_s=1.0e-3", "coupler.relative_tolerance=1.0e-10",
                       "coupler.absolute_tolerance_m=1.0e-18", "coupler.max_subiterations=30",
                       "coupler.checkpoint_interval=10", "coupler.node_timeout_s=30.0",
                       "coupler.progress_interval=1"});
  run.start_all(false);
  ASSERT_EQ(run["coupler_node"].wait(90.0), 0) << run["coupler_node"].log();
  ASSERT_EQ(run["fluid"].wait(10.0), 0) << run["fluid"].log();
  ASSERT_EQ(run["structure"].wait(10.0), 0) << run["structure"].log();
  const std::string log = run["coupler_node"].log();
  EXPECT_NE(log.find("thin-plate-spline mapping 357 -> 1271 points"), std::string::npos) << log;
  // The progress line of the last step, then its numerical detail.
  EXPECT_NE(log.find("step 40 of 40 (100 %), "), std::string::npos) << log;
  EXPECT_NE(log.find(" mm  |  t = 0.04 s  TE tip ("), std::string::npos) << log;
  EXPECT_NE(run["fluid"].log().find("4 checkpoints"), std::string::npos) << run["fluid"].log();
  expect_history_matches_reference(run.dir(), steps);
  const Json s = read_json_object((run.dir() / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "completed");
  EXPECT_EQ(s.at("steps_done"), 40);
  EXPECT_TRUE(fs::exists(run.dir() / "iterations.log"));
  // timing.csv: a line a step (the stand-ins send the timing records of the nodes' command loop).
  std::ifstream timing(run.dir() / "timing.csv");
  std::string line;
  int lines = 0;
  while (std::getline(timing, line)) ++lines;
  EXPECT_EQ(lines, steps + 1);
  EXPECT_TRUE(s.contains("timing"));
}

TEST(CoupledModeOverDds, CoincidentMeshesUseTheIdentityMapping) {
  CoupledRun run(171, {"coupler.steps=10", "coupler.dt_s=1.0e-3", "coupler.relative_tolerance=1.0e-10",
                       "coupler.absolute_tolerance_m=1.0e-18", "coupler.max_subiterations=30"});
  run.start_all(true);
  ASSERT_EQ(run["coupler_node"].wait(90.0), 0) << run["coupler_node"].log();
  EXPECT_NE(run["coupler_node"].log().find("structure -> fluid: identity mapping"), std::string::npos)
      << run["coupler_node"].log();
  expect_history_matches_reference(run.dir(), 10);
}

TEST(CoupledModeOverDds, StopAtMaxSubiterationsAbortsTheRunWithTheStep) {
  // Plain iteration (constant, omega = 1) diverges (c k_f = 1.5 > 1); "stop" ends the run.
  CoupledRun run(172, {"coupler.steps=10", "coupler.dt_s=1.0e-3", "coupler.acceleration=\"constant\"",
                       "coupler.relaxation=1.0", "coupler.max_subiterations=3", "coupler.relative_tolerance=1.0e-10",
                       "coupler.on_max_subiterations=\"stop\""});
  run.start_all(false);
  EXPECT_NE(run["coupler_node"].wait(90.0), 0);
  EXPECT_NE(run["fluid"].wait(10.0), 0);
  EXPECT_NE(run["structure"].wait(10.0), 0);
  const std::string log = run["coupler_node"].log();
  EXPECT_NE(log.find("step 1 (t = 0.001 s): interface residual after 3 subiterations"), std::string::npos) << log;
  EXPECT_NE(run["fluid"].log().find("aborted"), std::string::npos) << run["fluid"].log();
  const Json s = read_json_object((run.dir() / "summary.json").string());
  EXPECT_EQ(json_string(s, "status"), "failed");
}
