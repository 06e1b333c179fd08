// Newmark average acceleration with Newton: energy conservation and period of linear free
// vibration (exact properties of the trapezoidal rule: Newmark 1959; period elongation
// (omega dt)^2 / 12, Hughes, "The Finite Element Method", 2000, Sec. 9.3), bounded energy in large-
// amplitude co-rotational free vibration, exact re-solves and a continued copy of the state.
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
