// Pieces of the Theodorsen plunge verification (test_theodorsen.cpp) that run fast: Theodorsen's
// function against its table, the least-squares harmonic fit, the full-span slot grid (quasi-2D
// plate with symmetry planes on both spanwise faces) and that its flow stays two-dimensional.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/fluid/plate_case.hpp"
#include "tests/fluid/theodorsen.hpp"

namespace aero::fluid {
namespace {

using testing::PlungeCase;
using testing::theodorsen_c;

// Bisplinghoff, Ashley & Halfman (1955), Table 5-1: C(k) = F + iG.
TEST(Theodorsen, FunctionMatchesTabulatedValues) {
  struct Row {
    double k, F, G;
  };
  for (const Row r : {Row{0.1, 0.8319, -0.1723}, Row{0.2, 0.7276, -0.1886}, Row{0.5, 0.5979, -0.1507}, Row{1.0, 0.5394, -0.1003}}) {
    const auto c = theodorsen_c(r.k);
    EXPECT_NEAR(c.real(), r.F, 1e-4) << "k = " << r.k;
    EXPECT_NEAR(c.imag(), r.G, 1e-4) << "k = " << r.k;
  }
  // Limits: C -> 1 for k -> 0 (quasi-steady), C -> 1/2 for k -> infinity.
  EXPECT_NEAR(theodorsen_c(1e-4).real(), 1.0, 2e-3);
  EXPECT_NEAR(theodorsen_c(200.0).real(), 0.5, 1e-3);
}

TEST(Theodorsen, HarmonicFitRecoversAmplitudeAndPhase) {
  std::vector<double> t, y;
  for (int n = 0; n < 64; ++n) {
    t.push_back(10.0 + 0.1 * n);
    y.push_back(0.3 + 1.7 * std::sin(0.9817477 * t.back() - 1.2));
  }
  const auto f = testing::fit_harmonic(t, y, 0.9817477);
  EXPECT_NEAR(f.mean, 0.3, 1e-12);
  EXPECT_NEAR(f.amplitude, 1.7, 1e-12);
  EXPECT_NEAR(f.phase_rad, -1.2, 1e-12);
}

TEST(PlateGrid, FullSpanSlotNeedsSymmetryOnBothSpanwiseFaces) {
  PlateSlotGridSpec sp;
  sp.n_upstream = 4;
  sp.n_chord = 9;
  sp.n_downstream = 5;
  sp.n_normal = 12;
  StructuredGrid g = make_plate_slot_grid(sp);
  EXPECT_EQ(g.slot->j0, 0);
  EXPECT_EQ(g.slot->j1, g.n[1] - 1);
  g.patches[3].type = BcType::farfield;  // far spanwise face
  try {
    g.validate();
    ADD_FAILURE() << "a full-span slot with a far-field spanwise face was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("symmetry"), std::string::npos) << e.what();
  }
}

// The quasi-2D construction keeps the flow two-dimensional: after plunge steps (unconverged
// subiterations, so the iterate is far from a fixed point) every spanwise plane carries the same
// state to round-off and there is no spanwise velocity. (With the (4 f1 - f2)/3 symmetry formula
// on three planes, f2 being the opposite face, the planes differed by 9e-3 for rho w ~ 8e-2;
// with five planes the implicit eta sweep, whose ends are pinned, made them differ by 2e-2.)
TEST(PlateGrid, PlungingPlateFlowStaysTwoDimensional) {
  PlungeCase pc;
  pc.k = 0.5;
  pc.periods = 0.25;
  pc.fit_periods = 0;
  pc.steps_per_period = 32;
  pc.grid.n_upstream = 8;
  pc.grid.n_chord = 15;
  pc.grid.n_downstream = 10;
  pc.grid.n_normal = 16;
  pc.grid.normal = pc.grid.upstream = 5.0;
  pc.grid.downstream = 8.0;
  const StructuredGrid g = make_plate_slot_grid(pc.grid);
  EulerSolver solver(g, SchemeParameters{}, FreeStream{pc.mach, 0.0});
  solver.apply_boundary_conditions();
  solver.set_time_levels_from_state();
  const double omega = 2.0 * pc.k, dt = 2.0 * std::numbers::pi / omega / pc.steps_per_period;
  DeformingGridFlow flow(std::move(solver), AlgebraicGridMotion(g, *g.slot, 1.0), dt);
  std::vector<double> d(3 * static_cast<std::size_t>(flow.motion().surface_points()), 0.0);
  double max_dev = 0.0, max_pert = 0.0, max_v = 0.0;
  for (int n = 0; n < 8; ++n) {
    for (std::size_t p = 2; p < d.size(); p += 3) d[p] = 0.05 * std::sin(omega * (n + 1) * dt);
    flow.begin_step();
    flow.move_grid(d);
    for (int s = 0; s < 4; ++s) flow.subiteration(0.5 * dt);
    flow.commit();
  }
  const auto& U = flow.solver().state();
  const auto& G = flow.solver().grid();
  for (int k = 0; k < G.n[2]; ++k)
    for (int i = 0; i < G.n[0]; ++i) {
      const double* u1 = U.data() + kNumCons * G.index(i, 1, k);
      max_pert = std::max(max_pert, std::abs(u1[kMomZ]));
      for (int j = 0; j < G.n[1]; ++j) {
        const double* uj = U.data() + kNumCons * G.index(i, j, k);
        for (int c = 0; c < kNumCons; ++c) max_dev = std::max(max_dev, std::abs(uj[c] - u1[c]));
        // Coordinates: the same x, z on every plane.
        for (int c : {0, 2}) EXPECT_EQ(G.xyz[3 * G.index(i, j, k) + c], G.xyz[3 * G.index(i, 1, k) + c]);
      }
      max_v = std::max(max_v, std::abs(U[kNumCons * G.index(i, 1, k) + kMomY]));
    }
  std::printf("quasi-2D plate: largest spanwise difference %.3e, largest rho v %.3e (largest rho w %.3e)\n", max_dev, max_v, max_pert);
  EXPECT_LT(max_v, 1e-12);
  EXPECT_GT(max_pert, 1e-3);
  EXPECT_LT(max_dev, 1e-12 * (1.0 + max_pert));
}

}  // namespace
}  // namespace aero::fluid
