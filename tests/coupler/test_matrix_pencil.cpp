// Matrix pencil method (coupler_node/core/analysis/matrix_pencil.hpp; Hua & Sarkar, IEEE Trans.
// ASSP 38(5), 1990). Synthetic signals with known growth rates and frequencies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "coupler_node/core/analysis/matrix_pencil.hpp"

using namespace aero::coupler;

namespace {
constexpr double kPi = std::numbers::pi;

struct Sinusoid {
  double a, sigma, f, phi;
};

std::vector<double> signal(const std::vector<Sinusoid>& s, int n, double dt, double noise,
                           unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> g(0.0, noise);
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    double v = 0.0;
    for (const auto& m : s) v += m.a * std::exp(m.sigma * t) * std::cos(2 * kPi * m.f * t + m.phi);
    y[static_cast<std::size_t>(k)] = v + (noise > 0.0 ? g(gen) : 0.0);
  }
  return y;
}
}  // namespace

TEST(MatrixPencil, RecoversTwoDampedSinusoidsExactlyWithoutNoise) {
  // Growing 12 Hz (sigma = +1.5 /s) and decaying 31 Hz (sigma = -4 /s), 0.5 s at 1 kHz.
  const std::vector<Sinusoid> s = {{1.0, 1.5, 12.0, 0.3}, {0.4, -4.0, 31.0, -1.0}};
  const auto y = signal(s, 500, 1e-3, 0.0, 0);
  MatrixPencilOptions o;
  o.model_order = 4;
  const auto modes = matrix_pencil(y, 1e-3, o);
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NEAR(modes[0].frequency_Hz, 12.0, 1e-8);
  EXPECT_NEAR(modes[0].growth_rate_per_s, 1.5, 1e-7);
  EXPECT_NEAR(modes[0].amplitude, 1.0, 1e-8);
  EXPECT_NEAR(modes[0].phase_rad, 0.3, 1e-8);
  EXPECT_NEAR(modes[1].frequency_Hz, 31.0, 1e-8);
  EXPECT_NEAR(modes[1].growth_rate_per_s, -4.0, 1e-7);
  EXPECT_NEAR(modes[1].amplitude, 0.4, 1e-8);
  // damping ratio of mode 2: zeta = -sigma / |s| = 4 / sqrt(16 + (2 pi 31)^2)
  EXPECT_NEAR(modes[1].damping_ratio, 4.0 / std::hypot(4.0, 2 * kPi * 31.0), 1e-9);
}

TEST(MatrixPencil, RecoversDampingAndFrequencyInNoise) {
  // Same signal plus white Gaussian noise of standard deviation 1e-3 (60 dB below the main
  // mode). The Cramer-Rao bound for one sinusoid, N = 500, is a frequency error of order
  // 1e-4 Hz (Rife & Boorstyn, IEEE Trans. Inf. Theory 20, 1974); Hua & Sarkar show the matrix
  // pencil near that bound. Required: frequencies within 0.01 Hz, growth rates within 0.05 /s,
  // amplitude within 0.5 % (automatic order from the singular values).
  const std::vector<Sinusoid> s = {{1.0, 1.5, 12.0, 0.3}, {0.4, -4.0, 31.0, -1.0}};
  const auto y = signal(s, 500, 1e-3, 1e-3, 17);
  MatrixPencilOptions o;
  o.singular_value_threshold = 1e-2;
  const auto modes = matrix_pencil(y, 1e-3, o);
  ASSERT_GE(modes.size(), 2u);
  std::printf("matrix pencil in noise: %zu modes; f = %.5f, %.5f Hz; sigma = %.4f, %.4f /s\n",
              modes.size(), modes[0].frequency_Hz, modes[1].frequency_Hz,
              modes[0].growth_rate_per_s, modes[1].growth_rate_per_s);
  EXPECT_NEAR(modes[0].frequency_Hz, 12.0, 0.01);
  EXPECT_NEAR(modes[0].growth_rate_per_s, 1.5, 0.05);
  EXPECT_NEAR(modes[0].amplitude, 1.0, 0.005);
  EXPECT_NEAR(modes[1].frequency_Hz, 31.0, 0.01);
  EXPECT_NEAR(modes[1].growth_rate_per_s, -4.0, 0.05);
  const ExponentialMode d = dominant_oscillation(modes);
  EXPECT_NEAR(d.frequency_Hz, 12.0, 0.01);
}

// Near the flutter onset: a strongly damped mode that starts larger than the growing one,
// y = e^{-50 t} cos(2 pi 25 t) + 0.3 e^{12 t} cos(2 pi 31 t), 0.1 s at 0.4 ms (the coarse wing at
// 1.75 psi looks like this). The dominant mode over the window is the one largest at its end,
// 0.3 e^{1.2} = 1.0 against e^{-5} = 0.0067: the growing 31 Hz mode (at the window start the
// damped one leads, as before).
TEST(MatrixPencil, TheDominantModeOfAWindowIsTheLargestAtItsEnd) {
  const std::vector<Sinusoid> s = {{1.0, -50.0, 25.0, 0.0}, {0.3, 12.0, 31.0, 0.0}};
  const auto y = signal(s, 251, 4e-4, 0.0, 0);
  const auto modes = matrix_pencil(y, 4e-4);
  const ExponentialMode at_start = dominant_oscillation(modes);
  EXPECT_NEAR(at_start.frequency_Hz, 25.0, 1e-6);
  const ExponentialMode over_window = dominant_oscillation(modes, 0.1);
  EXPECT_NEAR(over_window.frequency_Hz, 31.0, 1e-6);
  EXPECT_NEAR(over_window.growth_rate_per_s, 12.0, 1e-5);
}

TEST(MatrixPencil, WindowOfATimeHistoryAndAnOffset) {
  // y = 0.2 + e^{-2 t} sin(2 pi 8 t), sampled at 2 ms from t = 0 to 2 s; window [0.5, 1.5] s.
  std::vector<double> t, y;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(2e-3 * k);
    y.push_back(0.2 + std::exp(-2.0 * t.back()) * std::sin(2 * kPi * 8.0 * t.back()));
  }
  MatrixPencilOptions o;
  o.model_order = 3;  // a conjugate pair and the constant (z = 1)
  const auto modes = matrix_pencil_window(t, y, 0.5, 1.5, o);
  const ExponentialMode d = dominant_oscillation(modes);
  EXPECT_NEAR(d.frequency_Hz, 8.0, 1e-7);
  EXPECT_NEAR(d.growth_rate_per_s, -2.0, 1e-6);
  EXPECT_NEAR(d.amplitude, std::exp(-2.0 * 0.5), 1e-7);  // amplitude at the window start
  bool found_offset = false;
  for (const auto& m : modes) {
    if (m.frequency_Hz == 0.0 && std::abs(m.amplitude - 0.2) < 1e-8) found_offset = true;
  }
  EXPECT_TRUE(found_offset);
  t[300] += 1e-4;  // non-uniform sampling is refused with the sample named
  try {
    (void)matrix_pencil_window(t, y, 0.5, 1.5, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 300"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)matrix_pencil(std::vector<double>(5, 1.0), 1e-3), std::invalid_argument);
}
