// Acceleration of the global subiteration (coupler_node/core/acceleration/): constant
// relaxation, Aitken (Irons & Tuck 1969; Kuettler & Wall 2008), IQN-ILS (Degroote et al. 2009)
// with the QR2 filter (Haelterman et al. 2016) and reuse of past steps. Model problems with a
// known solution; the iteration counts are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>

#include <Eigen/Dense>

#include "coupler_node/core/acceleration/aitken_relaxation.hpp"
#include "coupler_node/core/acceleration/constant_relaxation.hpp"
#include "coupler_node/core/acceleration/iqn_ils.hpp"
#include "coupler_node/core/acceleration/qr_filter.hpp"

using namespace aero::coupler;
using Operator = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

namespace {

/// Subiterations (evaluations of x~ = op(x)) until |x~ - x| <= tol |x~_0 - x_0|; -1 if not
/// within max_it. x receives the last input.
int solve(Acceleration& acc, const Operator& op, Eigen::VectorXd& x, double tol, int max_it) {
  acc.begin_step();
  double r0 = -1.0;
  for (int k = 1; k <= max_it; ++k) {
    const Eigen::VectorXd xt = op(x);
    const double r = (xt - x).norm();
    if (r0 < 0.0) r0 = r;
    if (!std::isfinite(r)) return -1;
    if (r <= tol * r0) {
      acc.end_step();
      return k;
    }
    x = acc.next(x, xt);
  }
  return -1;
}

/// A symmetric linear fixed-point map x~ = A x + b with eigenvalues of A spread over
/// [-3, 0.5]: plain iteration (omega = 1) diverges, as with a strong added-mass effect.
struct LinearProblem {
  Eigen::MatrixXd a;
  Eigen::VectorXd b, solution;
  explicit LinearProblem(int n) {
    std::mt19937 gen(11);
    std::normal_distribution<double> g;
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = g(gen);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m);
    const Eigen::MatrixXd q = qr.householderQ();
    Eigen::VectorXd lambda(n);
    for (int i = 0; i < n; ++i) lambda(i) = -3.0 + 3.5 * i / double(n - 1);
    a = q * lambda.asDiagonal() * q.transpose();
    solution = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    b = solution - a * solution;  // x* = A x* + b
  }
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return a * x + b; }
};

/// A nonlinear partitioned model: a chain of springs K (tridiag(-1, 2, -1), eigenvalues
/// 0.08..3.92) with cubic hardening kappa u^3 ("structure"), loaded by f = f0 - m u, a load
/// that opposes the displacement like an added mass ("fluid"). One subiteration:
///   x~ = S(F(x)),  F(x) = f0 - m x,  S(f) = u solving K u + kappa u^3 = f (Newton, 1e-14).
/// f0 is manufactured from the chosen solution u*: f0 = K u* + kappa u*^3 + m u*.
struct NonlinearProblem {
  int n;
  double kappa = 0.5, m = 4.0;
  Eigen::MatrixXd k;
  Eigen::VectorXd f0, solution;
  explicit NonlinearProblem(int n_) : n(n_), k(Eigen::MatrixXd::Zero(n_, n_)) {
    for (int i = 0; i < n; ++i) {
      k(i, i) = 2.0;
      if (i > 0) k(i, i - 1) = k(i - 1, i) = -1.0;
    }
    solution.resize(n);
    for (int i = 0; i < n; ++i) solution(i) = 0.3 + std::sin(3.14159265358979 * (i + 1) / (n + 1));
    f0 = k * solution + kappa * solution.array().cube().matrix() + m * solution;
  }
  Eigen::VectorXd structure(const Eigen::VectorXd& f) const {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    for (int it = 0; it < 50; ++it) {
      const Eigen::VectorXd res = k * u + kappa * u.array().cube().matrix() - f;
      if (res.norm() <= 1e-14 * f.norm()) break;
      Eigen::MatrixXd jac = k;
      jac.diagonal() += 3.0 * kappa * u.array().square().matrix();
      u -= jac.ldlt().solve(res);
    }
    return u;
  }
  Eigen::VectorXd operator()(const Eigen::VectorXd& x) const { return structure(f0 - m * x); }
};

}  // namespace

TEST(Acceleration, LinearProblemAitkenAndIqnIlsBeatConstantRelaxation) {
  const LinearProblem p(20);
  const Operator op = [&](const Eigen::VectorXd& x) { return p(x); };
  // omega = 0.4 is about the best constant factor here: 1 + omega (lambda - 1) in [-0.6, 0.8].
  ConstantRelaxation constant(0.4);
  AitkenRelaxation aitken(0.4);
  IqnIls iqn(IqnIlsOptions{0.4, 0, 1e-10, 100});
  int it[3];
  Acceleration* accs[3] = {&constant, &aitken, &iqn};
  for (int a = 0; a < 3; ++a) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
    it[a] = solve(*accs[a], op, x, 1e-10, 1000);
    ASSERT_GT(it[a], 0) << accs[a]->name() << " did not converge";
    EXPECT_LT((x - p.solution).norm(), 1e-8 * p.solution.norm()) << accs[a]->name();
  }
  std::printf("linear n=20: constant %d, Aitken %d, IQN-ILS %d subiterations\n", it[0], it[1],
              it[2]);
  EXPECT_LT(it[1], it[0]);
  EXPECT_LT(it[2], it[1]);
  // Plain iteration diverges on this problem: the acceleration is needed.
  ConstantRelaxation plain(1.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
  EXPECT_EQ(solve(plain, op, x, 1e-10, 200), -1);
}

TEST(Acceleration, NonlinearModelProblemAitkenAndIqnIlsBeatConstantRelaxation) {
  const NonlinearProblem p(10);
  const Operator op = [&](const Eigen::VectorXd& x) { return p(x); };
  // The linearized iteration matrix -m (K + 3 kappa diag(u*^2))^-1 has negative eigenvalues,
  // the largest magnitude above 1 (plain iteration diverges, checked below); constant
  // relaxation converges for small omega only.
  ConstantRelaxation constant(0.15);
  AitkenRelaxation aitken(0.15);
  IqnIls iqn(IqnIlsOptions{0.15, 0, 1e-10, 100});
  int it[3];
  Acceleration* accs[3] = {&constant, &aitken, &iqn};
  for (int a = 0; a < 3; ++a) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
    it[a] = solve(*accs[a], op, x, 1e-10, 2000);
    ASSERT_GT(it[a], 0) << accs[a]->name() << " did not converge";
    EXPECT_LT((x - p.solution).norm(), 1e-8 * p.solution.norm()) << accs[a]->name();
  }
  std::printf("nonlinear n=10: constant %d, Aitken %d, IQN-ILS %d subiterations\n", it[0], it[1],
              it[2]);
  EXPECT_LT(it[1], it[0]);
  EXPECT_LT(it[2], it[0]);
  ConstantRelaxation plain(1.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
  EXPECT_EQ(solve(plain, op, x, 1e-10, 200), -1);
}

TEST(Acceleration, IqnIlsSolvesALinearProblemOfSizeNInNPlusOneIterations) {
  // For x~ = A x + b, IQN-ILS is equivalent to GMRES (Haelterman et al., SIAM J. Numer. Anal.
  // 47, 2009): after N + 1 evaluations of x~ the N difference columns span R^N and the update
  // x_{N+1} is exact. A nonsymmetric, I - A nonsingular, N = 12.
  const int n = 12;
  std::mt19937 gen(5);
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = 0.4 * g(gen);
  const Eigen::VectorXd xs = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  const Eigen::VectorXd b = xs - a * xs;
  IqnIls iqn(IqnIlsOptions{0.5, 0, 1e-12, 100});
  iqn.begin_step();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  int first_exact = -1;
  for (int k = 0; k <= n + 1; ++k) {  // x holds x_k
    if ((x - xs).norm() <= 1e-9 * xs.norm()) {
      first_exact = k;
      break;
    }
    x = iqn.next(x, a * x + b);
  }
  std::printf("IQN-ILS, linear N=%d: exact at x_%d\n", n, first_exact);
  ASSERT_GE(first_exact, 1);
  EXPECT_LE(first_exact, n + 1);
}

TEST(Acceleration, IqnIlsReuseOfPastStepsSavesSubiterations) {
  // Time steps of one linear problem with a changing b (the Jacobian is the same each step, as
  // for a slowly varying coupled problem): columns from past steps carry its information over.
  const LinearProblem p(20);
  auto mean_iterations = [&](int reuse) {
    IqnIls iqn(IqnIlsOptions{0.4, reuse, 1e-10, 100});
    Eigen::VectorXd x = Eigen::VectorXd::Zero(20);
    int total = 0;
    for (int step = 0; step < 10; ++step) {
      const Eigen::VectorXd b = p.b * (1.0 + 0.1 * step);
      const Operator op = [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(p.a * y + b); };
      const int it = solve(iqn, op, x, 1e-10, 200);
      EXPECT_GT(it, 0);
      total += it;
    }
    return total / 10.0;
  };
  const double without = mean_iterations(0), with = mean_iterations(2);
  std::printf("IQN-ILS mean subiterations per step: reuse 0: %.1f, reuse 2: %.1f\n", without, with);
  EXPECT_LT(with, without);
}

TEST(QrFilter, RemovesNearlyDependentColumnsAndFactorsTheRest) {
  Eigen::MatrixXd v(5, 4);
  v.col(0) << 1, 2, 0, 1, 0;
  v.col(1) << 0, 1, 1, 0, 2;
  v.col(2) = 2.0 * v.col(0) - v.col(1);  // dependent: removed
  v.col(2)(4) += 1e-9;
  v.col(3) << 1, 0, 0, 0, 3;
  const FilteredQr f = qr_filter(v, 1e-6);
  ASSERT_EQ(f.kept, (std::vector<int>{0, 1, 3}));
  Eigen::MatrixXd vk(5, 3);
  vk << v.col(0), v.col(1), v.col(3);
  EXPECT_LT((f.q * f.r - vk).norm(), 1e-14 * vk.norm());
  EXPECT_LT((f.q.transpose() * f.q - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  // A looser threshold keeps the perturbed column, a zero column never survives.
  EXPECT_EQ(qr_filter(v, 1e-12).kept.size(), 4u);
  EXPECT_TRUE(qr_filter(Eigen::MatrixXd::Zero(5, 1), 1e-6).kept.empty());
}

TEST(Acceleration, BadSettingsAreRefused) {
  EXPECT_THROW(ConstantRelaxation(0.0), std::invalid_argument);
  EXPECT_THROW(AitkenRelaxation(-0.1), std::invalid_argument);
  EXPECT_THROW(IqnIls(IqnIlsOptions{0.5, -1, 1e-6, 10}), std::invalid_argument);
  EXPECT_THROW(IqnIls(IqnIlsOptions{0.5, 1, 1.5, 10}), std::invalid_argument);
  IqnIls iqn;
  iqn.begin_step();
  (void)iqn.next(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3));
  EXPECT_THROW((void)iqn.next(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Ones(4)),
               std::invalid_argument);
}
