// The coupler's time-step loop (coupler_node/loop/coupling_loop.hpp) with analytic solver
// callbacks instead of DDS. THIS IS A TEST OF THE LOOP (predictor, mapping calls, subiterations,
// convergence, acceleration, commit, checkpoint, failure handling), NOT OF THE PHYSICS.
//
// Model (as in tests/coupler/test_coupled_time_stepping.cpp): a 2-DOF structure M a + K u = f,
// with a "fluid" whose load is an added mass, f = -M_a a(x) (Causin, Gerbeau & Nobile, CMAME 194,
// 2005: with M_a comparable to M the plain partitioned iteration diverges), both integrated by
// Newmark's average-acceleration rule (beta = 1/4, gamma = 1/2). The two DOFs are the z
// translations of two interface points; the fluid mesh has the same two points in reverse
// order, so the loop's identity mapping must permute. At convergence each step satisfies the
// monolithic equations (M + M_a) a + K u = 0 with the same rule, so the loop's history must be
// the monolithic Newmark history to the subiteration tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <Eigen/Dense>

#include "coupler_node/loop/coupler_checkpoint.hpp"
#include "coupler_node/loop/coupling_loop.hpp"
#include "coupler_node/loop/run_outputs.hpp"
#include "coupler_node/postprocess/history_csv.hpp"
#include "coupler_node/postprocess/response_report.hpp"

using namespace aero::coupler;

namespace {

constexpr double kBeta = 0.25, kGamma = 0.5, kDt = 0.05;

struct Model {
  Eigen::Matrix2d m, k, ma;
  Model() {
    m << 1.0, 0.0, 0.0, 1.0;
    k << 20.0, -10.0, -10.0, 10.0;
    ma << 1.5, 0.3, 0.3, 1.0;
  }
};

struct State {
  Eigen::Vector2d u = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero(), a = Eigen::Vector2d::Zero();
};

Eigen::Vector2d newmark_a(const State& s, const Eigen::Vector2d& u) {
  return (u - s.u - kDt * s.v) / (kBeta * kDt * kDt) - (0.5 / kBeta - 1.0) * s.a;
}
State newmark_commit(const State& s, const Eigen::Vector2d& u) {
  State n;
  n.u = u;
  n.a = newmark_a(s, u);
  n.v = s.v + kDt * ((1.0 - kGamma) * s.a + kGamma * n.a);
  return n;
}
Eigen::Vector2d solve_step(const Eigen::Matrix2d& mass, const Eigen::Matrix2d& k, const State& s,
                           const Eigen::Vector2d& f) {
  const Eigen::Vector2d pred = s.u + kDt * s.v + kDt * kDt * (0.5 - kBeta) * s.a;
  const Eigen::Vector2d a = (mass + kBeta * kDt * kDt * k).lu().solve(f - k * pred);
  return pred + kBeta * kDt * kDt * a;
}

/// Released from rest with a velocity in the first mode of the coupled system.
State initial_state(const Model& md) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(md.k, md.m + md.ma);
  State s;
  s.v = modes.eigenvectors().col(0).normalized();
  return s;
}

std::vector<Eigen::Vector2d> monolithic(const Model& md, int steps) {
  State s = initial_state(md);
  std::vector<Eigen::Vector2d> h;
  for (int n = 0; n < steps; ++n) {
    s = newmark_commit(s, solve_step(md.m + md.ma, md.k, s, Eigen::Vector2d::Zero()));
    h.push_back(s.u);
  }
  return h;
}

PointMatrix structure_points() {
  PointMatrix p(2, 3);
  p << 0.0, 0.0, 0.0, 0.3, 0.2, 0.0;  // node 1 is the "tip" (largest y)
  return p;
}
PointMatrix fluid_points() { return structure_points().colwise().reverse(); }

/// The 2-DOF model behind the loop's callbacks; the state is committed on COMMIT.
struct AddedMassProblem {
  Model md;
  State s;
  Eigen::Vector2d x_fluid = Eigen::Vector2d::Zero();  // last fluid input (DOF order)
  Eigen::Vector2d u_structure = Eigen::Vector2d::Zero();
  int commits = 0, checkpoints = 0;
  std::vector<int> checkpoint_steps;
  bool nan_at_step_3 = false;

  CoupledSolvers solvers() {
    CoupledSolvers c;
    // Fluid point j is structure node 1 - j (fluid_points() reverses the order).
    c.fluid = [this](int step, int, double, const Eigen::MatrixXd& d) {
      EXPECT_EQ(d.rows(), 2);
      EXPECT_EQ(d.cols(), 3);
      x_fluid = Eigen::Vector2d(d(1, 2), d(0, 2));
      const Eigen::Vector2d f = -md.ma * newmark_a(s, x_fluid);
      FluidAnswer a;
      a.pressure_jump_pa = Eigen::Vector2d(f(1), f(0));  // on the fluid points; unit area
      if (nan_at_step_3 && step == 3) a.pressure_jump_pa(0) = std::nan("");
      a.residual = 1e-7;
      a.iterations = 11;
      return a;
    };
    c.structure = [this](int, int, double, const Eigen::VectorXd& p) {
      EXPECT_EQ(p.size(), 2);
      u_structure = solve_step(md.m, md.k, s, p);
      StructureAnswer a;
      a.translation_m = Eigen::VectorXd::Zero(6);
      a.translation_m(2) = u_structure(0);
      a.translation_m(5) = u_structure(1);
      a.newton_iterations = 1;
      return a;
    };
    c.commit = [this](int, double) {
      s = newmark_commit(s, u_structure);
      ++commits;
    };
    c.checkpoint = [this](int step, double) {
      ++checkpoints;
      checkpoint_steps.push_back(step);
    };
    return c;
  }
};

struct Recorder final : LoopObserver {
  std::vector<SubiterationRecord> subs;
  std::vector<StepRecord> steps;
  void on_subiteration(const SubiterationRecord& r) override { subs.push_back(r); }
  void on_step(const StepRecord& r) override { steps.push_back(r); }
};

LoopOptions tight(AccelerationKind kind, double omega) {
  LoopOptions o;
  o.dt_s = kDt;
  o.criterion.relative_tolerance = 1e-11;
  o.criterion.absolute_tolerance_m = 1e-15;
  o.criterion.max_subiterations = 200;
  o.acceleration = kind;
  o.relaxation = omega;
  o.iqn_reuse_steps = 2;
  o.iqn_filter_epsilon = 1e-8;
  o.iqn_max_columns = 20;
  o.predictor_order = 1;
  return o;
}

struct LoopRun {
  std::vector<StepRecord> steps;
  double mean_subiterations = 0.0;
};

LoopRun run_loop(const LoopOptions& o, int steps, AddedMassProblem& pb, Recorder& rec) {
  const InterfaceMapping s2f(structure_points(), fluid_points());
  const InterfaceMapping f2s(fluid_points(), structure_points());
  pb.s = initial_state(pb.md);
  CouplingLoop loop(o, s2f, f2s, trailing_edge_tip(structure_points()), Eigen::VectorXd::Zero(6), pb.solvers(), &rec);
  loop.run(1, steps);
  return {rec.steps, static_cast<double>(loop.total_subiterations()) / steps};
}

}  // namespace

TEST(CouplingLoop, TrailingEdgeTipIsTheAftmostNodeOfTheTipSection) {
  PointMatrix p(5, 3);
  p << 0.0, 0.0, 0.0,  //
      0.4, 0.0, 0.0,   //
      0.2, 0.3, 0.0,   // tip leading edge
      0.35, 0.3, 0.0,  // tip trailing edge
      0.3, 0.2, 0.0;
  EXPECT_EQ(trailing_edge_tip(p), 3);
}

TEST(CouplingLoop, IdentityMappingIsDetectedForThePermutedFluidMesh) {
  const InterfaceMapping s2f(structure_points(), fluid_points());
  EXPECT_TRUE(s2f.is_identity()) << s2f.description();
}

TEST(CouplingLoop, EveryAccelerationReachesTheMonolithicNewmarkHistory) {
  const int steps = 100;
  const auto mono = monolithic(Model{}, steps);
  double umax = 0.0;
  for (const auto& u : mono) umax = std::max(umax, u.cwiseAbs().maxCoeff());
  double mean[3];
  const AccelerationKind kinds[3] = {AccelerationKind::kConstant, AccelerationKind::kAitken, AccelerationKind::kIqnIls};
  for (int a = 0; a < 3; ++a) {
    AddedMassProblem pb;
    Recorder rec;
    const LoopRun r = run_loop(tight(kinds[a], 0.3), steps, pb, rec);
    ASSERT_EQ(r.steps.size(), static_cast<std::size_t>(steps));
    EXPECT_EQ(pb.commits, steps);
    double err = 0.0;
    for (int n = 0; n < steps; ++n) {
      EXPECT_TRUE(r.steps[n].converged) << "step " << n + 1;
      EXPECT_EQ(r.steps[n].step, n + 1);
      EXPECT_DOUBLE_EQ(r.steps[n].time_s, (n + 1) * kDt);
      // The tip node is structure node 1, i.e. DOF 1; x and y translations stay zero.
      err = std::max(err, std::abs(r.steps[n].tip_displacement_m.z() - mono[n](1)));
      EXPECT_EQ(r.steps[n].tip_displacement_m.x(), 0.0);
      EXPECT_EQ(r.steps[n].newton_iterations, r.steps[n].subiterations);  // 1 Newton iteration a solve
    }
    EXPECT_LT(err, 1e-8 * umax) << "acceleration " << a;
    EXPECT_EQ(rec.subs.size(), static_cast<std::size_t>(std::lround(r.mean_subiterations * steps)));
    mean[a] = r.mean_subiterations;
  }
  std::printf("loop, 2-DOF added-mass model, mean subiterations a step: constant(0.3) %.2f, Aitken %.2f, IQN-ILS %.2f\n",
              mean[0], mean[1], mean[2]);
  EXPECT_LT(mean[1], mean[0]);
  EXPECT_LT(mean[2], mean[1]);
}

TEST(CouplingLoop, MaxSubiterationsContinueWarnsAndCommitsStopThrows) {
  // Plain iteration (omega = 1) diverges with this added mass; with max 3 subiterations and
  // "continue" every step is committed unconverged; with "stop" the first step throws.
  LoopOptions o = tight(AccelerationKind::kConstant, 1.0);
  o.criterion.max_subiterations = 3;
  {
    AddedMassProblem pb;
    Recorder rec;
    const LoopRun r = run_loop(o, 4, pb, rec);
    EXPECT_EQ(pb.commits, 4);
    for (const auto& s : r.steps) {
      EXPECT_FALSE(s.converged);
      EXPECT_EQ(s.subiterations, 3);
    }
    EXPECT_EQ(rec.subs.back().decision, SubiterationDecision::kMaxReached);
  }
  {
    o.on_max = OnMaxSubiterations::kStop;
    AddedMassProblem pb;
    Recorder rec;
    try {
      run_loop(o, 4, pb, rec);
      FAIL() << "expected CouplingFailure";
    } catch (const CouplingFailure& e) {
      EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("on_max_subiterations"), std::string::npos) << e.what();
    }
    EXPECT_EQ(pb.commits, 0);  // nothing committed
  }
}

TEST(CouplingLoop, NonFiniteFluidPressureStopsWithTheStep) {
  AddedMassProblem pb;
  pb.nan_at_step_3 = true;
  Recorder rec;
  try {
    run_loop(tight(AccelerationKind::kIqnIls, 0.3), 5, pb, rec);
    FAIL() << "expected CouplingFailure";
  } catch (const CouplingFailure& e) {
    EXPECT_NE(std::string(e.what()).find("diverged at step 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(pb.commits, 2);
}

TEST(CouplingLoop, CheckpointEveryNSteps) {
  LoopOptions o = tight(AccelerationKind::kIqnIls, 0.3);
  o.checkpoint_interval = 4;
  AddedMassProblem pb;
  Recorder rec;
  const LoopRun r = run_loop(o, 10, pb, rec);
  EXPECT_EQ(pb.checkpoint_steps, (std::vector<int>{4, 8}));
  EXPECT_TRUE(r.steps[3].checkpointed);
  EXPECT_FALSE(r.steps[4].checkpointed);
}

TEST(CouplingLoop, MinSubiterationsAreHonoured) {
  LoopOptions o = tight(AccelerationKind::kIqnIls, 0.3);
  o.criterion.relative_tolerance = 0.5;  // converged at once, but at least 4
  o.criterion.min_subiterations = 4;
  AddedMassProblem pb;
  Recorder rec;
  const LoopRun r = run_loop(o, 3, pb, rec);
  for (const auto& s : r.steps) EXPECT_EQ(s.subiterations, 4);
}

TEST(CouplingLoop, HistoryWrittenByTheLoopGivesTheDiscreteNewmarkFrequencyAndNoGrowth) {
  // Released in the first coupled mode, the converged partitioned history is the monolithic
  // Newmark one, a single undamped mode. Newmark's average-acceleration rule conserves the
  // amplitude exactly and shifts the frequency to tan(omega_h dt / 2) = omega dt / 2 (e.g.
  // Hughes, The Finite Element Method, 1987, sec. 9.3). So the analysis of the history.csv the
  // loop writes must give sigma = 0 and f = atan(omega_1 dt / 2) / (pi dt).
  const Model md;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(md.k, md.m + md.ma);
  const double omega1 = std::sqrt(modes.eigenvalues()(0));
  const double f_ref = std::atan(omega1 * kDt / 2.0) / (std::acos(-1.0) * kDt);
  const auto dir = std::filesystem::temp_directory_path() / ("aero_loop_history_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int steps = 800;  // 8 periods of 5 s
  {
    RunOutputs out(dir.string(), true, 50, 1000000);
    const InterfaceMapping s2f(structure_points(), fluid_points());
    const InterfaceMapping f2s(fluid_points(), structure_points());
    AddedMassProblem pb;
    pb.s = initial_state(pb.md);
    CouplingLoop loop(tight(AccelerationKind::kIqnIls, 0.3), s2f, f2s, 1, Eigen::VectorXd::Zero(6), pb.solvers(),
                      &out);
    loop.run(1, steps);
  }
  const History h = read_history_csv((dir / "history.csv").string());
  ASSERT_EQ(h.rows(), static_cast<std::size_t>(steps));
  const ResponseReport r = analyse_response(h, {});
  ASSERT_TRUE(r.have_oscillation) << r.oscillation_message;
  ASSERT_TRUE(r.have_lco) << r.lco_message;
  std::printf("loop history: f %.10g Hz (Newmark reference %.10g), sigma %.3g /s; constant amplitude %.8g, drift %.2g\n",
              r.dominant.frequency_Hz, f_ref, r.dominant.growth_rate_per_s, r.lco.amplitude, r.lco.relative_drift);
  EXPECT_NEAR(r.dominant.frequency_Hz, f_ref, 1e-6 * f_ref);
  EXPECT_NEAR(r.dominant.growth_rate_per_s, 0.0, 1e-6);
  EXPECT_TRUE(r.lco.settled);
  EXPECT_NEAR(r.lco.frequency_Hz, f_ref, 1e-3 * f_ref);
  std::filesystem::remove_all(dir);
}

// Restart (docs/coupling.md section 6): a loop stopped after step k, its state through the
// coupler's checkpoint file, and a new loop (with the model's committed state of step k, as a
// node would reload it) continue with the history of the uninterrupted loop. Reference: that
// uninterrupted run in the same process; the continuation repeats the same floating-point
// operations on the same restored numbers, so 1e-10 relative is a loose bound on what should be 0.
TEST(CouplingLoop, RestartFromTheCheckpointFileContinuesTheUninterruptedHistory) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("aero_loop_restart_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int steps = 24, k = 10;
  for (AccelerationKind kind : {AccelerationKind::kIqnIls, AccelerationKind::kAitken, AccelerationKind::kConstant}) {
    LoopOptions o = tight(kind, 0.3);
    o.criterion.relative_tolerance = 1e-6;  // loose enough that the predictor and reuse matter
    o.predictor_order = 2;
    const InterfaceMapping s2f(structure_points(), fluid_points());
    const InterfaceMapping f2s(fluid_points(), structure_points());
    const Eigen::Index tip = trailing_edge_tip(structure_points());

    AddedMassProblem full;
    Recorder rec_full;
    const LoopRun ref = run_loop(o, steps, full, rec_full);

    AddedMassProblem first;
    Recorder rec_first;
    first.s = initial_state(first.md);
    CouplingLoop a(o, s2f, f2s, tip, Eigen::VectorXd::Zero(6), first.solvers(), &rec_first);
    a.run(1, k);
    const std::string file = checkpoint_path(dir.string(), "coupler_node", k);
    write_coupler_checkpoint(file, "0123456789abcdef", a.state());

    AddedMassProblem second;
    second.s = first.s;  // the node's committed state of step k
    Recorder rec_second;
    CouplingLoop b(o, s2f, f2s, tip, Eigen::VectorXd::Zero(6), second.solvers(), &rec_second);
    b.restore(read_coupler_checkpoint(file, "0123456789abcdef", k, 6));
    b.run(k + 1, steps);

    ASSERT_EQ(rec_second.steps.size(), static_cast<std::size_t>(steps - k));
    double worst = 0.0;
    for (int n = k; n < steps; ++n) {
      const StepRecord& x = ref.steps[static_cast<std::size_t>(n)];
      const StepRecord& y = rec_second.steps[static_cast<std::size_t>(n - k)];
      EXPECT_EQ(x.step, y.step);
      EXPECT_EQ(x.subiterations, y.subiterations) << "step " << x.step;
      const double scale = std::max(x.tip_displacement_m.norm(), 1e-300);
      worst = std::max(worst, (x.tip_displacement_m - y.tip_displacement_m).norm() / scale);
      worst = std::max(worst, std::abs(x.norms.relative - y.norms.relative) / std::max(x.norms.relative, 1e-300));
    }
    EXPECT_LE(worst, 1e-10);
    EXPECT_EQ(b.total_subiterations(), static_cast<long>(ref.mean_subiterations * steps + 0.5));
    EXPECT_EQ(b.steps_done(), steps);
    std::printf("restart at step %d of %d (%s): worst relative difference %.3g, mean subiterations %.3f\n", k, steps,
                b.acceleration().name().c_str(), worst, ref.mean_subiterations);
  }
  fs::remove_all(dir);
}
