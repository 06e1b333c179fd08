// The three real executables in the "coupled" bus mode (docs/coupling.md section 5): the Euler
// fluid, the shell structure and the coupler as separate processes over loopback DDS, on a
// small version of the coarse delta-wing case (the smallest grid that keeps the case's
// topology), released from the steady flow with a velocity in the first bending mode (paper
// section 3).
//
//   CoupledRun.ShortRunMatchesTheStoredReferenceHistory   regression against
//       tests/integration/reference/coupled_short_history.csv (see the test for the tolerance;
//       AERO_UPDATE_REFERENCE=1 rewrites the file after a deliberate change of the numerics)
//   CoupledRun.StructuralModelsAgreeAtSmallAmplitude      --structure swap: the three models
//       run the same case with no other change and agree where they must (small deflection)
//   CoupledRun.RestartReproducesTheUninterruptedRun       checkpoint at step k, restart from k
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/integration/node_run.hpp"

namespace aero::test {
namespace {

using ::testing::HasSubstr;

const char* const kReference = AERO_SOURCE_DIR "/tests/integration/reference/coupled_short_history.csv";

/// The small coupled case: 11 x 9 wing-surface points (80 shell elements, matched meshes), a
/// 25 x 19 x 21 fluid grid, alpha = 0 (the steady start is the free stream), q = 2 psi (just
/// above the coarse grid's flutter onset), 4e-4 s steps, Aitken, the case's fluid scheme (dt_s = dt
/// with the dual-time bound CFL_tau = 20), one fluid subiteration an exchange and a fixed eight
/// global subiterations a step: with no convergence decision the sequence of operations is the
/// same on every machine, so two runs differ only by the round-off of each operation.
std::vector<std::string> small_case(int steps, const std::string& model, double v0_m_s) {
  return sets({"coupler.mode=\"coupled\"", "case.surface_points_chord=11", "case.surface_points_span=9",
               "fluid.grid_points=[25,19,21]", "fluid.threads=1", "fluid.subiterations_per_exchange=1",
               "case.dynamic_pressure_psi=2.0", "coupler.steps=" + std::to_string(steps), "coupler.dt_s=4.0e-4",
               "coupler.acceleration=\"aitken\"", "coupler.min_subiterations=8", "coupler.max_subiterations=8",
               "coupler.relative_tolerance=1.0e-14", "coupler.absolute_tolerance_m=1.0e-16",
               "coupler.on_max_subiterations=\"continue\"", "structure.model=\"" + model + "\"",
               "structure.initial_condition=\"first_bending_mode\"",
               "structure.initial_velocity_m_s=" + std::to_string(v0_m_s)});
}

struct HistoryRow {
  int step = 0;
  double time_s = 0.0, tip_uz_m = 0.0;
  int subiterations = 0;
};

std::vector<HistoryRow> read_history(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::string line;
  std::getline(in, line);
  if (line.rfind("step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations", 0) != 0)
    throw std::runtime_error(path.string() + ": unexpected header '" + line + "'");
  std::vector<HistoryRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::string f[6];
    for (auto& s : f) std::getline(ls, s, ',');
    rows.push_back({std::stoi(f[0]), std::stod(f[1]), std::stod(f[4]), std::stoi(f[5])});
  }
  return rows;
}

double max_abs_uz(const std::vector<HistoryRow>& h) {
  double m = 0.0;
  for (const auto& r : h) m = std::max(m, std::abs(r.tip_uz_m));
  return m;
}

/// Runs the three nodes to completion; returns the history (empty on failure, with the logs).
std::vector<HistoryRow> run_to_end(NodeRun& run, const std::vector<std::string>& args, double timeout_s) {
  for (const auto& n : kNodes) run.start(n, args);
  bool ok = true;
  for (const auto& n : kNodes) {
    const int code = run[n].wait(timeout_s);
    EXPECT_EQ(code, 0) << n << " log:\n"
                       << run[n].log();
    ok = ok && code == 0;
  }
  if (!ok) return {};
  return read_history(run.dir() / "history.csv");
}

TEST(CoupledRun, ShortRunMatchesTheStoredReferenceHistory) {
  NodeRun run(10);
  const auto h = run_to_end(run, small_case(40, "corotational", 0.05), 240.0);
  ASSERT_EQ(h.size(), 40u);
  EXPECT_THAT(run["coupler_node"].log(), HasSubstr("identity"));
  if (const char* u = std::getenv("AERO_UPDATE_REFERENCE"); u && std::string(u) == "1") {
    std::filesystem::copy_file(run.dir() / "history.csv", kReference, std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "reference rewritten: " << kReference;
  }
  const auto ref = read_history(kReference);
  ASSERT_EQ(ref.size(), h.size());
  // Tolerance: the run takes a fixed eight subiterations a step, so another compiler, -march or
  // BLAS changes only the round-off of each operation (1e-16 relative), amplified over 40 steps
  // by the growth of the flutter mode and the conditioning of the solves to well under 1e-10.
  // 1e-6 of the largest |u_z| is far above that and far below any change of the numerics
  // (a change of dt, of a model, of q or of the coupling shows at 1e-3 and more).
  const double scale = max_abs_uz(ref);
  ASSERT_GT(scale, 1e-5) << "the reference moves too little to test anything";
  for (std::size_t i = 0; i < h.size(); ++i) {
    ASSERT_EQ(h[i].step, ref[i].step);
    EXPECT_NEAR(h[i].tip_uz_m, ref[i].tip_uz_m, 1e-6 * scale) << "step " << h[i].step;
  }
}

TEST(CoupledRun, StructuralModelsAgreeAtSmallAmplitude) {
  // A 5e-4 m/s release keeps the TE tip within about 4 um (v0 / omega_1), 0.4 % of the 0.89 mm
  // plate thickness h. What separates the models is the membrane stretching and the rotation
  // terms, of relative size (w/h)^2 ~ 2e-5 here; the co-rotational and von Karman models reduce
  // to the linear one as u -> 0 (docs/structure.md). So the three histories must agree to 1e-4
  // of the amplitude (measured: 2e-8), and each run must have used the model it was asked for.
  std::map<std::string, std::vector<HistoryRow>> h;
  int index = 11;
  for (const std::string model : {"corotational", "von-karman", "linear"}) {
    NodeRun run(index++, "-" + model);
    h[model] = run_to_end(run, small_case(25, model, 5e-4), 240.0);
    ASSERT_EQ(h[model].size(), 25u) << model;
    EXPECT_THAT(run["structure_node"].log(), HasSubstr("structure model " + model + ":")) << "the structure node did not run the asked model";
  }
  const double scale = max_abs_uz(h["linear"]);
  ASSERT_GT(scale, 1e-7);
  for (const std::string model : {"corotational", "von-karman"}) {
    double worst = 0.0;
    for (std::size_t i = 0; i < h[model].size(); ++i) {
      EXPECT_NEAR(h[model][i].tip_uz_m, h["linear"][i].tip_uz_m, 1e-4 * scale) << model << " step " << i + 1;
      worst = std::max(worst, std::abs(h[model][i].tip_uz_m - h["linear"][i].tip_uz_m) / scale);
    }
    std::cout << model << " vs linear: largest TE-tip difference " << worst << " of the amplitude " << scale << " m\n";
  }
}

TEST(CoupledRun, RestartReproducesTheUninterruptedRun) {
  // 20 steps with a checkpoint every 10; then the same run restarted from the checkpoint of
  // step 10 in the first run's folder. Each node re-reads its own committed state and the
  // coupler its predictor and acceleration history, so steps 11..20 must repeat the
  // uninterrupted run (docs/coupling.md section 6, "Restart"; asserted to 1e-10 relative).
  NodeRun first(14, "-full");
  auto args = small_case(20, "corotational", 0.05);
  for (const auto& s : sets({"coupler.checkpoint_interval=10"})) args.push_back(s);
  const auto full = run_to_end(first, args, 240.0);
  ASSERT_EQ(full.size(), 20u);
  ASSERT_TRUE(std::filesystem::exists(first.dir() / "checkpoints"));

  // The restarted run works in a copy of the first run's folder (as scripts/run.sh --restart does).
  NodeRun second(15, "-restart");
  std::filesystem::copy(first.dir() / "checkpoints", second.dir() / "checkpoints",
                        std::filesystem::copy_options::recursive);
  std::filesystem::copy_file(first.dir() / "history.csv", second.dir() / "history.csv");
  for (const auto& s : sets({"coupler.restart_step=10"})) args.push_back(s);
  const auto restarted = run_to_end(second, args, 240.0);
  ASSERT_EQ(restarted.size(), 20u) << "history.csv of the restarted run should hold steps 1..20";
  const double scale = max_abs_uz(full);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(restarted[i].step, full[i].step);
    EXPECT_NEAR(restarted[i].tip_uz_m, full[i].tip_uz_m, 1e-10 * scale) << "step " << full[i].step;
  }
}

}  // namespace
}  // namespace aero::test
