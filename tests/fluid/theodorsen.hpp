#pragma once
// Theodorsen's unsteady thin-airfoil theory for a flat plate in harmonic plunge (incompressible,
// small amplitude, planar wake), and the least-squares harmonic fit used to compare the solver's
// lift history with it.
//
// Theodorsen, "General theory of aerodynamic instability and the mechanism of flutter", NACA
// Report 496 (1935); Bisplinghoff, Ashley & Halfman, "Aeroelasticity" (1955), section 5-6:
//   C(k) = H1(k) / (H1(k) + i H0(k)),   Hn = Hn^(2) = J_n - i Y_n   (Hankel functions, 2nd kind),
//   k = omega b / U, b the semichord.
// Lift per unit span of a plate plunging with h(t) (positive UP here; Theodorsen's h is positive
// down), no pitch:  L = -pi rho b^2 h'' - 2 pi rho U b C(k) h'.
// With h = h0 exp(i omega t) and C_L = L / (q_inf c) = L / (rho U^2 b):
//   C_L / (h0 / b) = pi k^2 - 2 pi i k C(k)
// (first term: apparent mass; second: circulatory). For h = h0 sin(omega t) the lift is
// C_L = |.| (h0/b) sin(omega t + arg(.)).
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace aero::fluid::testing {

/// Theodorsen's function C(k) = F + iG from the Bessel functions of libstdc++ (C++17 special
/// functions: std::cyl_bessel_j, std::cyl_neumann).
inline std::complex<double> theodorsen_c(double k) {
  if (!(k > 0.0)) throw std::invalid_argument("theodorsen_c: the reduced frequency must be positive");
  const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return h1 / (h1 + std::complex<double>(0.0, 1.0) * h0);
}

/// Complex lift coefficient per unit plunge amplitude h0/b (h positive up), on the chord c = 2b.
inline std::complex<double> plunge_lift_per_amplitude(double k) {
  const std::complex<double> i(0.0, 1.0);
  return std::numbers::pi * k * k - 2.0 * std::numbers::pi * i * k * theodorsen_c(k);
}

/// y(t) ~ mean + amplitude sin(omega t + phase) by linear least squares on the samples given.
struct HarmonicFit {
  double mean = 0.0, amplitude = 0.0, phase_rad = 0.0;
  double rms_misfit = 0.0;  ///< RMS of y - fit over the samples
};

inline HarmonicFit fit_harmonic(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  if (t.size() != y.size() || t.size() < 4) throw std::invalid_argument("fit_harmonic: need >= 4 matching samples");
  // Normal equations of the basis (1, sin, cos), solved by Cramer's rule (3 x 3, well conditioned
  // over a whole number of periods).
  double A[3][3] = {}, r[3] = {};
  for (std::size_t n = 0; n < t.size(); ++n) {
    const double b[3] = {1.0, std::sin(omega * t[n]), std::cos(omega * t[n])};
    for (int a = 0; a < 3; ++a) {
      r[a] += b[a] * y[n];
      for (int c = 0; c < 3; ++c) A[a][c] += b[a] * b[c];
    }
  }
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(A);
  double x[3];
  for (int c = 0; c < 3; ++c) {
    double m[3][3];
    for (int a = 0; a < 3; ++a)
      for (int e = 0; e < 3; ++e) m[a][e] = e == c ? r[a] : A[a][e];
    x[c] = det3(m) / d;
  }
  HarmonicFit f;
  f.mean = x[0];
  f.amplitude = std::hypot(x[1], x[2]);  // a sin + b cos = A sin(wt + phase), A cos = a, A sin = b
  f.phase_rad = std::atan2(x[2], x[1]);
  double e2 = 0.0;
  for (std::size_t n = 0; n < t.size(); ++n) {
    const double e = y[n] - (x[0] + x[1] * std::sin(omega * t[n]) + x[2] * std::cos(omega * t[n]));
    e2 += e * e;
  }
  f.rms_misfit = std::sqrt(e2 / static_cast<double>(t.size()));
  return f;
}

/// Phase difference a - b wrapped to (-pi, pi].
inline double wrap_phase(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace aero::fluid::testing
