// The whole per-step loop of coupler_core on a partitioned model with a strong added-mass effect:
// predictor -> subiterations (convergence criterion, acceleration) -> commit, as in the coupler
// (docs/coupling.md, section 3). Model: a 2-DOF structure M a + K u = f, a "fluid" whose load is
// an added mass f = -M_a a(x) for the interface displacement x (Causin, Gerbeau & Nobile, CMAME
// 194, 2005: the added-mass instability of plain partitioned iteration when M_a is comparable to
// M), both integrated by Newmark's average-acceleration rule (beta = 1/4, gamma = 1/2).
// At convergence every step satisfies the monolithic equations (M + M_a) a + K u = 0 with the
// same Newmark rule, so the partitioned history must equal the monolithic one to the
// subiteration tolerance, for every acceleration; the accelerated ones need fewer subiterations.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include <Eigen/Dense>

#include "coupler_node/core/acceleration/aitken_relaxation.hpp"
#include "coupler_node/core/acceleration/constant_relaxation.hpp"
#include "coupler_node/core/acceleration/iqn_ils.hpp"
#include "coupler_node/core/acceleration/predictor.hpp"
#include "coupler_node/core/convergence/convergence_criterion.hpp"

using namespace aero::coupler;

namespace {

constexpr double kBeta = 0.25, kGamma = 0.5, kDt = 0.05;
constexpr int kSteps = 100;

struct Model {
  Eigen::Matrix2d m, k, ma;
  Model() {
    m << 1.0, 0.0, 0.0, 1.0;
    k << 20.0, -10.0, -10.0, 10.0;
    ma << 1.5, 0.3, 0.3, 1.0;  // added mass above the structural mass: omega = 1 diverges
  }
};

struct State {
  Eigen::Vector2d u, v, a;
};

/// Newmark acceleration implied by a displacement u at t_{n+1}.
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

/// Newmark step of mass * a + K u = f (f fixed over the step).
Eigen::Vector2d solve_step(const Eigen::Matrix2d& mass, const Eigen::Matrix2d& k, const State& s,
                           const Eigen::Vector2d& f) {
  const Eigen::Vector2d pred = s.u + kDt * s.v + kDt * kDt * (0.5 - kBeta) * s.a;
  const Eigen::Vector2d a = (mass + kBeta * kDt * kDt * k).lu().solve(f - k * pred);
  return pred + kBeta * kDt * kDt * a;
}

State initial_state(const Model& md) {
  // Released from rest position with a velocity in the first mode of the coupled system
  // (paper section 3: the structure is given an initial velocity in its first mode).
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(md.k, md.m + md.ma);
  State s;
  s.u.setZero();
  s.v = modes.eigenvectors().col(0).normalized();
  s.a.setZero();
  return s;
}

std::vector<Eigen::Vector2d> monolithic(const Model& md) {
  State s = initial_state(md);
  std::vector<Eigen::Vector2d> h;
  for (int n = 0; n < kSteps; ++n) {
    s = newmark_commit(s, solve_step(md.m + md.ma, md.k, s, Eigen::Vector2d::Zero()));
    h.push_back(s.u);
  }
  return h;
}

struct CoupledRun {
  std::vector<Eigen::Vector2d> history;
  double mean_subiterations = 0.0;
  bool all_converged = true;
};

CoupledRun partitioned(const Model& md, Acceleration& acc) {
  ConvergenceCriterion crit;
  crit.relative_tolerance = 1e-11;
  crit.absolute_tolerance_m = 1e-15;
  crit.max_subiterations = 200;
  crit.validate();
  Predictor predictor(1);
  State s = initial_state(md);
  predictor.push_converged(s.u);
  CoupledRun run;
  long total = 0;
  for (int n = 0; n < kSteps; ++n) {
    Eigen::VectorXd x = predictor.predict();
    acc.begin_step();
    for (int k = 1;; ++k) {
      const Eigen::Vector2d f = -md.ma * newmark_a(s, x);       // fluid: load from x
      const Eigen::VectorXd xt = solve_step(md.m, md.k, s, f);  // structure: x~
      const SubiterationDecision d = decide(crit, k, residual_norms(x, xt));
      if (d == SubiterationDecision::kConverged) {
        x = xt;
        total += k;
        break;
      }
      if (d != SubiterationDecision::kContinue) {
        run.all_converged = false;
        total += k;
        break;
      }
      x = acc.next(x, xt);
    }
    acc.end_step();
    s = newmark_commit(s, x);
    predictor.push_converged(s.u);
    run.history.push_back(s.u);
  }
  run.mean_subiterations = static_cast<double>(total) / kSteps;
  return run;
}

}  // namespace

TEST(CoupledTimeStepping, AcceleratedSchemesGiveTheMonolithicHistoryWithFewerSubiterations) {
  const Model md;
  const auto mono = monolithic(md);
  double umax = 0.0;
  for (const auto& u : mono) umax = std::max(umax, u.cwiseAbs().maxCoeff());

  ConstantRelaxation constant(0.3);
  AitkenRelaxation aitken(0.3);
  IqnIls iqn(IqnIlsOptions{0.3, 2, 1e-8, 20});
  ConstantRelaxation plain(1.0);
  const CoupledRun rp = partitioned(md, plain);
  EXPECT_FALSE(rp.all_converged) << "plain iteration should diverge with this added mass";

  double mean[3];
  Acceleration* accs[3] = {&constant, &aitken, &iqn};
  for (int a = 0; a < 3; ++a) {
    const CoupledRun r = partitioned(md, *accs[a]);
    ASSERT_TRUE(r.all_converged) << accs[a]->name();
    double err = 0.0;
    for (int n = 0; n < kSteps; ++n) err = std::max(err, (r.history[n] - mono[n]).cwiseAbs().maxCoeff());
    EXPECT_LT(err, 1e-8 * umax) << accs[a]->name();
    mean[a] = r.mean_subiterations;
  }
  std::printf("mean subiterations per step: constant %.2f, Aitken %.2f, IQN-ILS %.2f\n", mean[0],
              mean[1], mean[2]);
  EXPECT_LT(mean[1], mean[0]);
  EXPECT_LT(mean[2], mean[0]);
}
