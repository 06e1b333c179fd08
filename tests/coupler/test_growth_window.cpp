// The linear part of a response history (coupler_node/core/analysis/growth_window.hpp) on
// synthetic histories whose envelope is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "coupler_node/core/analysis/growth_window.hpp"

using namespace aero::coupler;

namespace {

constexpr double kPi = std::numbers::pi;

struct Series {
  std::vector<double> t, y;
};

Series sample(double dt, int n, const std::function<double(double)>& f) {
  Series s;
  for (int k = 0; k < n; ++k) {
    s.t.push_back(k * dt);
    s.y.push_back(f(k * dt));
  }
  return s;
}

/// Stuart-Landau envelope a' = sigma a (1 - a^2/A^2) (normal form of a supercritical Hopf
/// bifurcation): a(t) = A / sqrt(1 + (A^2/a0^2 - 1) exp(-2 sigma t)).
double stuart_landau(double t, double a0, double amp, double sigma) {
  return amp / std::sqrt(1.0 + (amp * amp / (a0 * a0) - 1.0) * std::exp(-2.0 * sigma * t));
}

}  // namespace

TEST(GrowthWindow, TurningPointsOfASineWithAnOffsetAndAWiggle) {
  // y = 2 + sin(2 pi 10 t) + 0.05 sin(2 pi 70 t): the 70 Hz wiggle makes extra local extrema near
  // the peaks (its slope 0.35 of the main one's largest), each reversing by less than 10 % of
  // the leg: 2 turning points a period, at the main peaks to within the wiggle's shift (its
  // maxima beside a main peak are 1/140 s away and as high).
  const Series s = sample(1e-4, 10001, [](double t) {
    return 2.0 + std::sin(2 * kPi * 10 * t) + 0.05 * std::sin(2 * kPi * 70 * t);
  });
  const auto p = turning_points(s.t, s.y);
  ASSERT_EQ(p.size(), 20u);  // 10 periods; the last minimum at t = 0.975 s is confirmed, the end is not a point
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].maximum, i % 2 == 0);
    EXPECT_NEAR(p[i].time_s, 0.025 + 0.05 * static_cast<double>(i), 1.0 / 140.0 + 1e-3) << i;
    EXPECT_NEAR(p[i].value, p[i].maximum ? 3.0 : 1.0, 0.06) << i;
  }
  const auto h = half_cycles(p);
  ASSERT_EQ(h.size(), 19u);
  EXPECT_NEAR(h[3].swing, 2.0, 0.12);  // peak to peak: the offset cancels
}

TEST(GrowthWindow, PureExponentialGrowthAndDecayUseTheWholeHistory) {
  // sigma = +5 /s and -3 /s at 20 Hz, 2 s: the envelope rate is constant, no levelling.
  const Series g = sample(1e-3, 2001, [](double t) { return 1e-6 * std::exp(5.0 * t) * std::sin(2 * kPi * 20 * t); });
  const GrowthWindow wg = growth_window(g.t, g.y);
  EXPECT_EQ(wg.trend, EnvelopeTrend::kGrowing) << wg.reason;
  EXPECT_FALSE(wg.slowing);
  EXPECT_DOUBLE_EQ(wg.end_s, 2.0);
  EXPECT_NEAR(wg.early_rate_per_s, 5.0, 0.05);
  EXPECT_NEAR(wg.late_rate_per_s, 5.0, 0.05);
  const Series d = sample(1e-3, 2001, [](double t) { return 1e-3 * std::exp(-3.0 * t) * std::cos(2 * kPi * 20 * t); });
  const GrowthWindow wd = growth_window(d.t, d.y);
  EXPECT_EQ(wd.trend, EnvelopeTrend::kDecaying) << wd.reason;
  EXPECT_DOUBLE_EQ(wd.end_s, 2.0);
  EXPECT_NEAR(wd.late_rate_per_s, -3.0, 0.05);
}

TEST(GrowthWindow, GrowthIntoALimitCycleEndsWhereTheAmplitudeReachesHalfTheLimit) {
  // Stuart-Landau, sigma = 5 /s, A = 0.01, a0 = 1e-5, 20 Hz, 4 s: a = A/2 at
  // t_half = ln((A^2/a0^2 - 1) / 3) / (2 sigma) = 1.2717 s. The window ends at the end of the
  // first half cycle whose swing reaches half the final one: within a half period (0.025 s)
  // after t_half.
  const double sigma = 5.0, amp = 0.01, a0 = 1e-5;
  const Series s = sample(1e-3, 4001, [&](double t) { return stuart_landau(t, a0, amp, sigma) * std::sin(2 * kPi * 20 * t); });
  const GrowthWindow w = growth_window(s.t, s.y);
  EXPECT_EQ(w.trend, EnvelopeTrend::kLevelled) << w.reason;
  const double t_half = std::log((amp * amp / (a0 * a0) - 1.0) / 3.0) / (2.0 * sigma);
  EXPECT_GE(w.end_s, t_half - 0.005) << w.reason;
  EXPECT_LE(w.end_s, t_half + 0.03) << w.reason;
  EXPECT_DOUBLE_EQ(w.start_s, 0.0);
  EXPECT_NEAR(w.late_swing, 2.0 * amp, 1e-3 * amp);
  // Over a << A the envelope is a0 e^{sigma t}: the early rate is sigma to the curvature of the
  // last half cycles (local rate sigma (1 - a^2/A^2) >= 0.75 sigma).
  EXPECT_NEAR(w.early_rate_per_s, sigma, 0.05 * sigma);
  EXPECT_NE(w.reason.find("levels off"), std::string::npos) << w.reason;
}

TEST(GrowthWindow, AGrowthThatIsOnlyStartingToLevelOffIsGrowingAndSlowing) {
  // The same Stuart-Landau history stopped where a = 0.7 A: the late rate sigma (1 - 0.49) is
  // half the early one: neither exponential to the end nor levelled.
  const double sigma = 5.0, amp = 0.01, a0 = 1e-5;
  const double t_stop = std::log((amp * amp / (a0 * a0) - 1.0) / (1.0 / 0.49 - 1.0)) / (2.0 * sigma);
  const Series s = sample(1e-3, static_cast<int>(t_stop / 1e-3), [&](double t) {
    return stuart_landau(t, a0, amp, sigma) * std::sin(2 * kPi * 20 * t);
  });
  const GrowthWindow w = growth_window(s.t, s.y);
  EXPECT_EQ(w.trend, EnvelopeTrend::kGrowing) << w.reason;
  EXPECT_TRUE(w.slowing) << w.reason;
  EXPECT_LT(w.end_s, s.t.back());
}

TEST(GrowthWindow, TooShortAHistoryIsUndeterminedAndSaysWhy) {
  const Series s = sample(1e-3, 120, [](double t) { return std::sin(2 * kPi * 20 * t); });  // 2.4 periods
  const GrowthWindow w = growth_window(s.t, s.y);
  EXPECT_EQ(w.trend, EnvelopeTrend::kUndetermined);
  EXPECT_NE(w.reason.find("half cycles in the history, 8 needed"), std::string::npos) << w.reason;
  EXPECT_THROW((void)growth_window({0.0, 1.0}, {1.0}), std::invalid_argument);
}
