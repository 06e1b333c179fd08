// Predictor (coupler_node/core/acceleration/predictor.hpp): polynomial extrapolation of order p
// is exact for polynomials of degree p in time and has error O(dt^(p+1)) for smooth histories.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupler_node/core/acceleration/predictor.hpp"

using namespace aero::coupler;

namespace {
Eigen::VectorXd at(double t) {
  Eigen::VectorXd v(2);
  v << std::sin(3.0 * t), std::cos(2.0 * t) + t;
  return v;
}
}  // namespace

TEST(Predictor, ExactForPolynomialsOfItsOrder) {
  auto poly = [](double t) { return Eigen::VectorXd::Constant(1, 2.0 - 3.0 * t + 0.5 * t * t); };
  Predictor quad(2);
  for (int n = 0; n <= 2; ++n) quad.push_converged(poly(0.1 * n));
  EXPECT_EQ(quad.effective_order(), 2);
  EXPECT_NEAR(quad.predict()(0), poly(0.3)(0), 1e-14);
  Predictor lin(1);
  lin.push_converged(Eigen::VectorXd::Constant(1, 1.0));
  EXPECT_EQ(lin.effective_order(), 0);  // one step known: constant
  EXPECT_EQ(lin.predict()(0), 1.0);
  lin.push_converged(Eigen::VectorXd::Constant(1, 1.5));
  EXPECT_EQ(lin.predict()(0), 2.0);
}

TEST(Predictor, ObservedOrderOfTheExtrapolationError) {
  // Error of x^{n+1,0} against x(t_{n+1}) for dt and dt/2: order p + 1 expected.
  for (int p = 0; p <= 2; ++p) {
    double err[2];
    for (int level = 0; level < 2; ++level) {
      const double dt = 0.02 / (1 << level);
      Predictor pr(p);
      for (int n = 0; n <= p; ++n) pr.push_converged(at(1.0 + n * dt));
      err[level] = (pr.predict() - at(1.0 + (p + 1) * dt)).norm();
    }
    const double rate = std::log2(err[0] / err[1]);
    std::printf("predictor order %d: observed error order %.2f\n", p, rate);
    EXPECT_NEAR(rate, p + 1.0, 0.15);
  }
}

TEST(Predictor, BadUseIsRefused) {
  EXPECT_THROW(Predictor(3), std::invalid_argument);
  Predictor p(1);
  EXPECT_THROW((void)p.predict(), std::logic_error);
  p.push_converged(Eigen::VectorXd::Zero(2));
  EXPECT_THROW(p.push_converged(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}
