// Newmark average acceleration with Newton: energy conservation and period of linear free
// vibration (exact properties of the trapezoidal rule: Newmark 1959; period elongation
// (omega dt)^2 / 12, Hughes, "The Finite Element Method", 2000, Sec. 9.3), bounded energy in large-
// amplitude co-rotational free vibration, exact re-solves and a continued copy of the state.
// Generalized-alpha (Chung & Hulbert, J. Appl. Mech. 60, 1993): its parameters, second-order
// convergence and the dissipation of what dt omega resolves poorly (the large-amplitude von Karman
// wing that average acceleration lets blow up: test_long_dynamics.cpp, label long).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "structure_node/core/modal_analysis.hpp"
#include "structure_node/core/newmark.hpp"

using namespace aero::structure;

namespace {

struct StripDyn {
  LinearShellModel base;
  SparseMatrix M;
  Modes modes;
  int tip;
};

// Cantilever strip L = 10, b = 1, h = 0.1, E = 1.2e6, nu = 0, rho = 1 on 10 x 1 elements.
StripDyn strip() {
  const int nx = 10;
  ShellMesh mesh = rectangle_mesh(10.0, 1.0, nx, 1);
  mesh.clamped_nodes = {0, nx + 1};
  StripDyn s{LinearShellModel::clamped(mesh, ShellMaterial{1.2e6, 0.0, 0.1, 1.0}, {}), {}, {}, nx};
  s.M = s.base.make_matrix();
  s.base.assemble_mass(s.M);
  SparseMatrix K = s.base.make_matrix();
  s.base.assemble_stiffness(K);
  s.modes = lowest_modes(K, s.M, 1, -0.1);
  return s;
}

// Initial velocity in the first mode with the tip's transverse velocity `amplitude` [m/s].
Eigen::VectorXd mode_velocity(const StripDyn& s, double amplitude) {
  const Eigen::VectorXd phi = s.modes.phi.col(0);
  return amplitude / phi(s.base.dofs().equation(s.tip, 2)) * phi;
}

}  // namespace

TEST(Newmark, LinearFreeVibrationConservesEnergyAndMatchesModalPeriod) {
  const StripDyn s = strip();
  const NonlinearShellModel lin(s.base, ModelKind::linear);
  NewmarkIntegrator nm(lin, s.M, 0.0, 0.0, {});
  const double omega = std::sqrt(s.modes.omega2(0)), T = 2.0 * M_PI / omega, dt = T / 40.0;
  const Eigen::VectorXd v0 = mode_velocity(s, 0.01);
  DynamicState d = nm.initial(&v0), next;
  const double E0 = nm.kinetic_energy(d);
  double max_drift = 0.0, w_prev = 0.0, first = -1.0, last = -1.0;
  int crossings = 0;
  for (int n = 0; n < 1000; ++n) {
    const NewtonReport r = nm.step(d, dt, {}, next);
    ASSERT_TRUE(r.converged) << r.failure;
    d = next;
    const double E = nm.kinetic_energy(d) + nm.strain_energy(d);
    max_drift = std::max(max_drift, std::abs(E / E0 - 1.0));
    const double w = d.s.q(6 * s.tip + 2);
    if (n > 0 && w_prev < 0.0 && w >= 0.0) {  // upward zero crossing, linear interpolation
      const double tc = d.time_s - dt * w / (w - w_prev);
      if (first < 0.0) first = tc;
      last = tc;
      ++crossings;
    }
    w_prev = w;
  }
  const double period = (last - first) / (crossings - 1);
  std::printf("1000 steps at T/40: energy drift %.3e; period %.6f s vs modal %.6f s (%+.3f%%; (omega dt)^2/12 = "
              "%.3f%%)\n",
              max_drift, period, T, 100 * (period / T - 1), 100 * std::pow(2 * M_PI / 40, 2) / 12);
  EXPECT_LT(max_drift, 1e-8);
  EXPECT_NEAR(period, T, 0.005 * T);
}

TEST(Newmark, LargeAmplitudeCorotationalFreeVibrationEnergyBounded) {
  // Tip velocity amplitude 3 m/s: tip deflection about 2.7 = 0.27 L, well into the nonlinear range.
  const StripDyn s = strip();
  const NonlinearShellModel cr(s.base, ModelKind::corotational);
  NewmarkIntegrator nm(cr, s.M, 0.0, 0.0, {});
  const double T = 2.0 * M_PI / std::sqrt(s.modes.omega2(0)), dt = T / 40.0;
  const Eigen::VectorXd v0 = mode_velocity(s, 3.0);
  DynamicState d = nm.initial(&v0), next;
  const double E0 = nm.kinetic_energy(d);
  double max_drift = 0.0, w_max = 0.0;
  for (int n = 0; n < 200; ++n) {
    const NewtonReport r = nm.step(d, dt, {}, next);
    ASSERT_TRUE(r.converged) << r.failure;
    d = next;
    max_drift = std::max(max_drift, std::abs((nm.kinetic_energy(d) + nm.strain_energy(d)) / E0 - 1.0));
    w_max = std::max(w_max, std::abs(d.s.q(6 * s.tip + 2)));
  }
  std::printf("co-rotational, 5 periods at T/40, max tip w %.3f: max energy drift %.3e\n", w_max, max_drift);
  EXPECT_GT(w_max, 2.0);
  EXPECT_LT(max_drift, 0.02);
}

TEST(Newmark, ResolvingFromCommittedStateAndCheckpointAreExact) {
  const StripDyn s = strip();
  const NonlinearShellModel cr(s.base, ModelKind::corotational);
  NewmarkIntegrator nm(cr, s.M, 0.01, 0.001, {});
  const double dt = 0.1;
  const Eigen::VectorXd v0 = mode_velocity(s, 2.0);
  DynamicState d = nm.initial(&v0), next;
  for (int n = 0; n < 5; ++n) {
    nm.step(d, dt, {}, next);
    d = next;
  }
  auto load = [&](double P) {
    return [&s, P](const ShellState&, Eigen::VectorXd& f, SparseMatrix*) {
      f = Eigen::VectorXd::Zero(s.base.dofs().n_free());
      f(s.base.dofs().equation(s.tip, 2)) = P;
    };
  };
  DynamicState a, b, c;
  nm.step(d, dt, load(0.1), a);
  nm.step(d, dt, load(0.3), c);  // another subiteration with other loads in between
  nm.step(d, dt, load(0.1), b);
  EXPECT_TRUE(a.s.q == b.s.q && a.v == b.v && a.a == b.a);
  EXPECT_FALSE(a.s.q == c.s.q);
  // A copy of the committed state (what a checkpoint holds, structure_node/node_checkpoint.hpp)
  // continues exactly.
  const DynamicState r = d;
  DynamicState e;
  nm.step(r, dt, load(0.1), e);
  EXPECT_TRUE(e.s.q == a.s.q && e.v == a.v);
}

TEST(Newmark, RayleighFromTwoRatios) {
  double alpha, beta;
  rayleigh_from_ratios(0.02, 10.0, 0.05, 100.0, alpha, beta);
  EXPECT_NEAR(alpha / 20.0 + beta * 5.0, 0.02, 1e-14);
  EXPECT_NEAR(alpha / 200.0 + beta * 50.0, 0.05, 1e-14);
}

TEST(GeneralizedAlpha, ParametersOfChungAndHulbert) {
  // Chung & Hulbert 1993, Eqs. 25, 17 and 20: alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1),
  // gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2 / 4. Three values of rho_inf:
  // 1 (the generalized midpoint rule: 1/2, 1/2, 1/4, 1/2), 1/2 (0, 1/3, 4/9, 5/6), 0 (-1, 0, 1, 3/2).
  struct Case {
    double rho, am, af, beta, gamma;
  };
  for (const Case c : {Case{1.0, 0.5, 0.5, 0.25, 0.5}, Case{0.5, 0.0, 1.0 / 3.0, 4.0 / 9.0, 5.0 / 6.0},
                       Case{0.0, -1.0, 0.0, 1.0, 1.5}}) {
    const TimeIntegration t = TimeIntegration::generalized_alpha(c.rho);
    EXPECT_NEAR(t.alpha_m, c.am, 1e-15) << c.rho;
    EXPECT_NEAR(t.alpha_f, c.af, 1e-15) << c.rho;
    EXPECT_NEAR(t.beta, c.beta, 1e-15) << c.rho;
    EXPECT_NEAR(t.gamma, c.gamma, 1e-15) << c.rho;
  }
  EXPECT_THROW(TimeIntegration::generalized_alpha(1.5), std::invalid_argument);
  EXPECT_THROW(TimeIntegration::generalized_alpha(-0.1), std::invalid_argument);
  EXPECT_FALSE(TimeIntegration::average_acceleration().averaged());
}

namespace {

// Linear free vibration of the strip from a velocity in mode k: the tip's transverse displacement
// at t_end and the energy at every step.
struct LinearRun {
  double w_end = 0.0, energy_end = 0.0, energy_0 = 0.0;
};
LinearRun linear_free_vibration(const StripDyn& s, const Modes& modes, int k, TimeIntegration scheme, double dt,
                                int steps) {
  const NonlinearShellModel lin(s.base, ModelKind::linear);
  NewmarkIntegrator nm(lin, s.M, 0.0, 0.0, {}, scheme);
  const Eigen::VectorXd v0 = 0.01 * modes.phi.col(k);
  DynamicState d = nm.initial(&v0), next;
  LinearRun out;
  out.energy_0 = nm.kinetic_energy(d);
  for (int n = 0; n < steps; ++n) {
    const NewtonReport r = nm.step(d, dt, {}, next);
    EXPECT_TRUE(r.converged) << r.failure;
    d = next;
  }
  out.w_end = d.s.q(6 * s.tip + 2);
  out.energy_end = nm.kinetic_energy(d) + nm.strain_energy(d);
  return out;
}

}  // namespace

TEST(GeneralizedAlpha, SecondOrderAndDissipatesWhatTheStepResolvesPoorly) {
  const StripDyn s = strip();
  SparseMatrix K = s.base.make_matrix();
  s.base.assemble_stiffness(K);
  const Modes modes = lowest_modes(K, s.M, 12, -0.1);
  const double omega1 = std::sqrt(modes.omega2(0)), T = 2.0 * M_PI / omega1;
  for (const double rho : {0.8, 0.5}) {
    SCOPED_TRACE(rho);
    const TimeIntegration ga = TimeIntegration::generalized_alpha(rho);
    // Mode 1 from a velocity v0 phi: w(t) = v0 phi_tip sin(omega t) / omega exactly; the error at
    // t = 2 T at dt = T/20, T/40, T/80 falls by 4 a halving (Chung & Hulbert: second order for
    // any rho_inf).
    const double exact = 0.01 * modes.phi(s.base.dofs().equation(s.tip, 2), 0) * std::sin(omega1 * 2.0 * T) / omega1;
    double err[3];
    for (int m = 0; m < 3; ++m) {
      const int per = 20 << m;
      err[m] = std::abs(linear_free_vibration(s, modes, 0, ga, T / per, 2 * per).w_end - exact);
    }
    const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
    std::printf("generalized-alpha rho_inf %.1f, mode 1 at t = 2T: errors %.3e, %.3e, %.3e at T/20, T/40, T/80: "
                "observed orders %.3f, %.3f\n",
                rho, err[0], err[1], err[2], p1, p2);
    EXPECT_GT(p1, 1.9);
    EXPECT_GT(p2, 1.9);
    // The highest of the modes computed, at the step of T1/40 where dt omega is large: 40 steps
    // leave almost nothing of it (the spectral radius there is near rho_inf a step), while
    // average acceleration keeps its energy exactly (a linear system). Mode 1 at the same step
    // loses little in 10 periods (the algorithmic damping ratio is of third order in dt omega).
    const int k = 11;
    const double dt = T / 40.0, omega_dt = std::sqrt(modes.omega2(k)) * dt;
    const LinearRun high_ga = linear_free_vibration(s, modes, k, ga, dt, 40);
    const LinearRun high_nm = linear_free_vibration(s, modes, k, TimeIntegration::average_acceleration(), dt, 40);
    const LinearRun low_ga = linear_free_vibration(s, modes, 0, ga, dt, 400);
    std::printf("mode %d (dt omega = %.1f) after 40 steps: energy ratio %.3e (generalized-alpha), %.12f (average "
                "acceleration); mode 1 (dt omega = %.3f) after 10 periods: %.6f\n",
                k + 1, omega_dt, high_ga.energy_end / high_ga.energy_0, high_nm.energy_end / high_nm.energy_0,
                omega1 * dt, low_ga.energy_end / low_ga.energy_0);
    ASSERT_GT(omega_dt, 10.0);
    EXPECT_LT(high_ga.energy_end / high_ga.energy_0, 1e-3);
    EXPECT_NEAR(high_nm.energy_end / high_nm.energy_0, 1.0, 1e-8);
    // Mode 1: energy E_0 exp(-4 pi xi) a period, so xi = -ln(E_end / E_0) / (40 pi) over 10
    // periods; required below 1e-4, a thousandth of the aerodynamic damping ratios near flutter
    // onset (docs/results.md; measured: 5.0e-6 at rho_inf 0.8, 9.2e-5 at 0.5).
    const double xi = -std::log(low_ga.energy_end / low_ga.energy_0) / (40.0 * M_PI);
    std::printf("algorithmic damping ratio of mode 1: %.2e\n", xi);
    EXPECT_LT(xi, 1e-4);
  }
}
