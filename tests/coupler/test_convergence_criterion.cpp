// Convergence test of the global subiteration (coupler_node/core/convergence/).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coupler_node/core/convergence/convergence_criterion.hpp"

using namespace aero::coupler;

TEST(ConvergenceCriterion, NormsFollowTheirDefinitions) {
  Eigen::VectorXd x(4), xt(4);
  x << 1, 2, 3, 4;
  xt << 1, 2, 3, 6;  // r = (0, 0, 0, 2): |r|_2 = 2, |r|_rms = 2 / sqrt(4) = 1
  const ResidualNorms n = residual_norms(x, xt);
  EXPECT_DOUBLE_EQ(n.absolute_rms, 1.0);
  EXPECT_DOUBLE_EQ(n.relative, 2.0 / std::sqrt(1.0 + 4.0 + 9.0 + 36.0));
  EXPECT_EQ(residual_norms(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)).relative, 0.0);
  EXPECT_THROW((void)residual_norms(x, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(ConvergenceCriterion, MinMaxAndEitherTolerance) {
  ConvergenceCriterion c;
  c.relative_tolerance = 1e-4;
  c.absolute_tolerance_m = 1e-9;
  c.min_subiterations = 2;
  c.max_subiterations = 5;
  c.validate();
  const ResidualNorms small_rel{1.0, 1e-5}, small_abs{1e-10, 0.5}, big{1e-3, 1e-2};
  EXPECT_EQ(decide(c, 1, small_rel), SubiterationDecision::kContinue);  // below the minimum
  EXPECT_EQ(decide(c, 2, small_rel), SubiterationDecision::kConverged);
  EXPECT_EQ(decide(c, 2, small_abs), SubiterationDecision::kConverged);
  EXPECT_EQ(decide(c, 4, big), SubiterationDecision::kContinue);
  EXPECT_EQ(decide(c, 5, big), SubiterationDecision::kMaxReached);
  EXPECT_EQ(decide(c, 5, small_rel), SubiterationDecision::kConverged);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decide(c, 3, ResidualNorms{nan, nan}), SubiterationDecision::kNotFinite);
  c.absolute_tolerance_m = 0.0;  // disabled: a tiny absolute residual alone does not converge
  EXPECT_EQ(decide(c, 3, small_abs), SubiterationDecision::kContinue);
}

TEST(ConvergenceCriterion, FluidMustAlsoBeConvergedWhenItsToleranceIsSet) {
  ConvergenceCriterion c;
  c.relative_tolerance = 1e-4;
  c.min_subiterations = 1;
  c.max_subiterations = 5;
  const ResidualNorms small{1e-12, 1e-6};
  EXPECT_EQ(decide(c, 1, small, 0.5), SubiterationDecision::kConverged);  // fluid not tested
  c.fluid_tolerance = 1e-3;
  c.validate();
  EXPECT_EQ(decide(c, 1, small, 2e-3), SubiterationDecision::kContinue);
  EXPECT_EQ(decide(c, 1, small, 1e-3), SubiterationDecision::kConverged);
  EXPECT_EQ(decide(c, 5, small, 2e-3), SubiterationDecision::kMaxReached);
  EXPECT_EQ(decide(c, 2, small, std::numeric_limits<double>::infinity()), SubiterationDecision::kNotFinite);
  c.fluid_tolerance = -1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(ConvergenceCriterion, InvalidSettingsAreNamed) {
  auto message = [](ConvergenceCriterion c) -> std::string {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(valid)";
  };
  ConvergenceCriterion c;
  c.max_subiterations = 0;
  EXPECT_NE(message(c).find("max_subiterations = 0 is below min_subiterations = 1"),
            std::string::npos)
      << message(c);
  c = {};
  c.relative_tolerance = -1.0;
  EXPECT_NE(message(c).find("relative_tolerance"), std::string::npos);
  c = {};
  c.relative_tolerance = 0.0;
  c.absolute_tolerance_m = 0.0;
  EXPECT_NE(message(c).find("both 0"), std::string::npos);
}
