// Vorticity for the result files (fluid_node/core/flow_diagnostics.hpp): exact for a linear
// velocity field on an affinely mapped grid, and not differenced across the wing slot.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_node/core/flow_diagnostics.hpp"
#include "fluid_node/core/grid.hpp"

using namespace aero::fluid;

namespace {

/// x = A xi + b on a 7 x 6 x 8 index box (a sheared, stretched, rotated box), with a wing slot
/// between k = 3 and 4 over i = 2..4, j = 0..3 (patches are not needed here).
StructuredGrid affine_grid() {
  StructuredGrid g;
  g.n = {7, 6, 8};
  g.xyz.resize(3 * g.points());
  const double A[3][3] = {{0.10, 0.02, 0.01}, {-0.01, 0.08, 0.03}, {0.02, -0.015, 0.05}}, b[3] = {0.3, -0.1, 0.2};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        for (int c = 0; c < 3; ++c)
          g.xyz[3 * g.index(i, j, k) + static_cast<std::size_t>(c)] = A[c][0] * i + A[c][1] * j + A[c][2] * k + b[c];
  g.slot = Slot{3, 2, 4, 0, 3};
  return g;
}

/// u = u0 + Omega x x: curl u = 2 Omega everywhere.
std::vector<double> rotation(const StructuredGrid& g, const double om[3], const double u0[3]) {
  std::vector<double> v(3 * g.points());
  for (std::size_t p = 0; p < g.points(); ++p) {
    const double* x = &g.xyz[3 * p];
    v[3 * p] = u0[0] + om[1] * x[2] - om[2] * x[1];
    v[3 * p + 1] = u0[1] + om[2] * x[0] - om[0] * x[2];
    v[3 * p + 2] = u0[2] + om[0] * x[1] - om[1] * x[0];
  }
  return v;
}

}  // namespace

TEST(FlowDiagnostics, VorticityOfASolidBodyRotationIsTwiceTheRotationRate) {
  const StructuredGrid g = affine_grid();
  const double om[3] = {0.3, -1.2, 0.5}, u0[3] = {1.0, 0.0, 0.1};
  std::vector<double> w;
  vorticity_magnitude(g, rotation(g, om, u0), w);
  const double expected = 2.0 * std::sqrt(om[0] * om[0] + om[1] * om[1] + om[2] * om[2]);
  for (double v : w) EXPECT_NEAR(v, expected, 1e-12 * expected);
}

TEST(FlowDiagnostics, TheSlotIsNotDifferencedAcross) {
  // A different rotation above and below the wing: on the planes of the slot, inside the
  // planform, each side sees only its own field (a difference across would mix the two).
  const StructuredGrid g = affine_grid();
  const double below[3] = {0.0, 0.0, 1.0}, above[3] = {0.0, 2.0, 0.0}, u0[3] = {1.0, 0.0, 0.0};
  const std::vector<double> vb = rotation(g, below, u0), va = rotation(g, above, u0);
  std::vector<double> v(vb);
  for (int k = 4; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        for (int c = 0; c < 3; ++c) {
          const std::size_t q = 3 * g.index(i, j, k) + static_cast<std::size_t>(c);
          v[q] = va[q];
        }
  std::vector<double> w;
  vorticity_magnitude(g, v, w);
  for (int j = 0; j <= 3; ++j)
    for (int i = 2; i <= 4; ++i) {
      EXPECT_NEAR(w[g.index(i, j, 3)], 2.0, 1e-12) << i << " " << j;  // lower surface: below's 2 |(0, 0, 1)|
      EXPECT_NEAR(w[g.index(i, j, 4)], 4.0, 1e-12) << i << " " << j;  // upper surface: above's 2 |(0, 2, 0)|
    }
  EXPECT_THROW(vorticity_magnitude(g, std::vector<double>(5), w), std::invalid_argument);
}
