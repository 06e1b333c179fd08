// Von Neumann analysis of the subiterations of paper Eq. 3 (von_neumann.hpp): the approximate
// factorisation of three directions makes the paper's scheme diverge at the directional Courant
// numbers of the coupled time step, and the dual-time bound of pseudo_time_step() (euler_solver.hpp)
// makes it converge at every Courant number. Reference values: the spectral radius rho(G) of the
// linearised subiteration error, computed here; the divergence at (58, 9, 192) and its absence in
// 2D are the observations of docs/fluid.md (the delta wing diverges for dtau >= dt/2 with 15-20
// subiterations, the plunging plate converges at dtau = dt).
#include <gtest/gtest.h>

#include "tests/fluid/von_neumann.hpp"

namespace aero::fluid::vonneumann {
namespace {

Case at(std::array<double, 3> nu, double r, double cfl_tau) {
  Case c;
  c.courant = nu;
  c.dt_ratio = r;
  c.pseudo_cfl = cfl_tau;
  c.samples = 16;
  return c;
}

TEST(VonNeumann, NewtonLimitIsExactWithoutFactorisationError) {
  // One direction only, r = 1: the operator is not factored and the subiteration is Newton's
  // method on the linear problem, so the error vanishes after one subiteration (G = 0) except for
  // the implicit dissipation being twice the explicit one.
  Case c = at({5.0, 0.0, 0.0}, 1.0, 0.0);
  c.implicit_dissipation = 1.0;
  EXPECT_LT(analyse(c).spectral_radius, 1e-12);
}

TEST(VonNeumann, PaperStepDivergesAtTheCoupledStepOfTheCoarseWing) {
  // Directional Courant numbers of the coarse wing at dt = 0.4 ms (fluid_node logs them).
  for (double r : {1.0, 0.5, 0.25}) EXPECT_GT(analyse(at({58, 9, 192}, r, 0.0)).spectral_radius, 1.0) << "r = " << r;
}

TEST(VonNeumann, PaperStepConvergesInTwoDimensions) {
  for (double r : {1.0, 0.5, 0.25}) EXPECT_LT(analyse(at({58, 0, 192}, r, 0.0)).spectral_radius, 1.0) << "r = " << r;
}

TEST(VonNeumann, PaperStepConvergesWhileTwoCourantNumbersStaySmall) {
  EXPECT_LT(analyse(at({1, 1, 100}, 1.0, 0.0)).spectral_radius, 0.9);
  EXPECT_GT(analyse(at({5, 5, 100}, 1.0, 0.0)).spectral_radius, 1.0);
}

TEST(VonNeumann, PseudoTimeBoundConvergesAtEveryCourantNumber) {
  for (double cfl_tau : {5.0, 10.0, 20.0})
    for (double nu : {0.1, 1.0, 10.0, 100.0, 1000.0})
      for (const auto& shape : {std::array<double, 3>{1, 1, 1}, std::array<double, 3>{1, 0.1, 10}, std::array<double, 3>{0.3, 0.05, 1}}) {
        const auto r = analyse(at({nu * shape[0], nu * shape[1], nu * shape[2]}, 1.0, cfl_tau));
        EXPECT_LT(r.spectral_radius, 1.0) << "CFL_tau " << cfl_tau << " nu " << nu << " shape " << shape[0] << "," << shape[1]
                                          << "," << shape[2];
      }
}

TEST(VonNeumann, SmoothErrorDecaysAsOneMinusTheEffectiveStepRatio) {
  // theta = 0: G = 1 - h (1 + phi) / dt; with the paper's step h = dtau / (1 + phi), 1 - r.
  for (double r : {1.0, 0.5, 0.25}) EXPECT_NEAR(analyse(at({0.5, 0.5, 0.5}, r, 0.0)).smooth_rate, 1.0 - r, 1e-14);
}

}  // namespace
}  // namespace aero::fluid::vonneumann
