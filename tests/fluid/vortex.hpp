#pragma once
// Isentropic vortex (Yee, Sandham & Djomehri, J. Comput. Phys. 150, 1999; survey: Spiegel, Huynh
// & DeBonis, AIAA 2015-2444; docs/references.md): box [0,10]^2, strength eps = 5,
// gamma = 1.4, p/rho^gamma = 1, rho_inf = p_inf = 1, convected by a uniform stream (u0, v0).
#include <cmath>
#include <numbers>

#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/grid_generation.hpp"

namespace aero::fluid::testing {

inline Primitive isentropic_vortex(double x, double y, double xc, double yc, double u0, double v0) {
  const double eps = 5.0, gamma = 1.4, pi = std::numbers::pi;
  const double dx = x - xc, dy = y - yc, r2 = dx * dx + dy * dy;
  const double f = std::exp(0.5 * (1.0 - r2));
  const double T = 1.0 - (gamma - 1.0) * eps * eps / (8.0 * gamma * pi * pi) * f * f;
  const double rho = std::pow(T, 1.0 / (gamma - 1.0));
  return {rho, u0 - eps / (2 * pi) * f * dy, v0 + eps / (2 * pi) * f * dx, 0.0, rho * T};
}

/// Convects the vortex for time t_end on an N x N x 3 periodic box (x-y plane, quasi-2D) at a fixed
/// Courant number; returns the RMS density error against the exactly translated vortex.
inline double vortex_density_error(int N, double t_end, double courant, int subits, double phi) {
  const double L = 10.0, h = L / N;
  const auto g = make_periodic_box({N, N, 3}, {L, L, 3 * h}, 0.0);
  SchemeParameters par;
  par.phi = phi;
  EulerSolver s(g, par, FreeStream{1.0 / std::sqrt(1.4), 0.0});
  const double u0 = 1.0, v0 = 0.0;
  auto& U = s.state();
  for (std::size_t p = 0; p < g.points(); ++p) {
    const auto q = isentropic_vortex(g.xyz[3 * p], g.xyz[3 * p + 1], 5.0, 5.0, u0, v0);
    to_conserved(q, 1.4, U.data() + kNumCons * p);
  }
  s.set_time_levels_from_state();
  const double a_max = std::sqrt(1.4) + 1.0;
  const int steps = static_cast<int>(std::ceil(t_end / (courant * h / a_max)));
  const double dt = t_end / steps;
  for (int n = 0; n < steps; ++n) {
    s.begin_step();
    for (int p = 0; p < subits; ++p) s.subiteration(dt, dt);
    s.commit();
  }
  double e2 = 0.0;
  for (std::size_t p = 0; p < g.points(); ++p) {
    double xc = 5.0 + u0 * t_end, yc = 5.0 + v0 * t_end;
    xc -= L * std::floor(xc / L);
    // Nearest periodic image of the centre.
    double x = g.xyz[3 * p], y = g.xyz[3 * p + 1];
    double dx = x - xc;
    dx -= L * std::round(dx / L);
    double dy = y - yc;
    dy -= L * std::round(dy / L);
    const auto q = isentropic_vortex(xc + dx, yc + dy, xc, yc, u0, v0);
    const double e = s.state()[kNumCons * p] - q.rho;
    e2 += e * e;
  }
  return std::sqrt(e2 / static_cast<double>(g.points()));
}

}  // namespace aero::fluid::testing
