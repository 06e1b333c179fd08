// LCO amplitude and frequency (coupler_node/core/analysis/lco_estimate.hpp) on a synthetic
// oscillation that grows and saturates. Its envelope solves the Landau (Stuart-Landau) amplitude
// equation da/dt = sigma a (1 - a^2 / A^2), whose exact solution is
//   a(t) = A / sqrt(1 + (A^2 / a0^2 - 1) e^{-2 sigma t})
// (the Landau equation: Landau & Lifshitz, Fluid Mechanics, 2nd ed. 1987, sec. 26), so the
// settled amplitude is A exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "coupler_node/core/analysis/lco_estimate.hpp"
#include "coupler_node/core/analysis/matrix_pencil.hpp"

using namespace aero::coupler;

namespace {
constexpr double kA = 0.01, kA0 = 1e-4, kSigma = 2.0, kF = 11.0;  // [m], [m], [1/s], [Hz]

double envelope(double t) {
  return kA / std::sqrt(1.0 + (kA * kA / (kA0 * kA0) - 1.0) * std::exp(-2.0 * kSigma * t));
}

void history(double t_end, double dt, double noise, std::vector<double>& t, std::vector<double>& y) {
  std::mt19937 gen(3);
  std::normal_distribution<double> g(0.0, noise);
  t.clear();
  y.clear();
  for (int k = 0; k * dt <= t_end; ++k) {
    t.push_back(k * dt);
    y.push_back(1e-3 + envelope(k * dt) * std::sin(2 * std::numbers::pi * kF * k * dt) +
                (noise > 0.0 ? g(gen) : 0.0));
  }
}
}  // namespace

TEST(LcoEstimate, SettledAmplitudeAndFrequency) {
  // 6 s at 1 ms: the envelope is within 1e-6 of A after t = 5 s.
  std::vector<double> t, y;
  history(6.0, 1e-3, 0.0, t, y);
  const LcoEstimate e = estimate_lco(t, y);
  EXPECT_TRUE(e.settled);
  EXPECT_NEAR(e.amplitude, kA, 1e-4 * kA);  // parabolic peak refinement, 91 samples a cycle
  EXPECT_NEAR(e.frequency_Hz, kF, 1e-4 * kF);
  EXPECT_NEAR(e.mean, 1e-3, 1e-6);
  EXPECT_LT(e.amplitude_uncertainty, 1e-4 * kA);
}

TEST(LcoEstimate, GrowthPhaseIsNotSettled) {
  // Stopped at 2 s, in the middle of the growth (a(2 s) = 0.36 A and rising).
  std::vector<double> t, y;
  history(2.0, 1e-3, 0.0, t, y);
  const LcoEstimate e = estimate_lco(t, y);
  EXPECT_FALSE(e.settled);
  EXPECT_GT(e.relative_drift, 0.1);
  // Early growth is linear: the matrix pencil gives sigma = 2 /s within 1 % over [0, 0.8] s
  // (there a <= 5 a0 = A / 20, so the nonlinear factor 1 - a^2/A^2 is above 0.997).
  MatrixPencilOptions o;
  o.model_order = 3;  // the oscillation and the 1 mm offset
  const ExponentialMode d = dominant_oscillation(matrix_pencil_window(t, y, 0.0, 0.8, o));
  EXPECT_NEAR(d.growth_rate_per_s, kSigma, 0.01 * kSigma);
  EXPECT_NEAR(d.frequency_Hz, kF, 1e-3 * kF);
}

TEST(LcoEstimate, NoisySignalUncertaintyCoversTheTruth) {
  // Noise of 0.5 % of A: the half peak to peak is biased up by the noise at the peaks (of the
  // order of its standard deviation), so A is required within 1 %; the frequency within 0.1 %;
  // both within 3 of their estimated uncertainties.
  std::vector<double> t, y;
  history(6.0, 1e-3, 5e-3 * kA, t, y);
  LcoOptions o;
  o.cycles = 10;
  const LcoEstimate e = estimate_lco(t, y, o);
  std::printf("noisy LCO: A = %.6e +- %.1e m (true %.1e), f = %.5f +- %.5f Hz (true %.1f)\n",
              e.amplitude, e.amplitude_uncertainty, kA, e.frequency_Hz,
              e.frequency_uncertainty_Hz, kF);
  EXPECT_TRUE(e.settled);
  EXPECT_NEAR(e.amplitude, kA, 0.01 * kA);
  EXPECT_NEAR(e.frequency_Hz, kF, 1e-3 * kF);
  EXPECT_LE(std::abs(e.frequency_Hz - kF), 3.0 * e.frequency_uncertainty_Hz + 1e-9);
  EXPECT_GT(e.amplitude_uncertainty, 0.0);
  EXPECT_LE(std::abs(e.amplitude - kA), 3.0 * e.amplitude_uncertainty);
}

TEST(LcoEstimate, TooFewCyclesIsRefused) {
  std::vector<double> t, y;
  history(0.3, 1e-3, 0.0, t, y);  // 3.3 cycles
  try {
    (void)estimate_lco(t, y);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("full cycles found, 5 needed"), std::string::npos)
        << e.what();
  }
}
