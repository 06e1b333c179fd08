// Vibration of a cantilever square plate against Leissa, with a mesh refinement study.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/modal_analysis.hpp"

using namespace aero::structure;

namespace {

// Cantilever (one edge clamped, three free) square plate, nu = 0.3: frequency parameters
// lambda = omega a^2 sqrt(rho h / D) = 3.492, 8.525, 21.43, 27.33, 31.11
// (A. W. Leissa, "Vibration of Plates", NASA SP-160, 1969, Table 4.59).
constexpr double kLeissa[5] = {3.492, 8.525, 21.43, 27.33, 31.11};

std::vector<double> cantilever_lambdas(int n, MassKind mass) {
  const double a = 1.0;
  const ShellMaterial mat{2.0e11, 0.3, 0.01, 7800.0};
  ShellMesh mesh = rectangle_mesh(a, a, n, n);
  for (int j = 0; j <= n; ++j) mesh.clamped_nodes.push_back(j * (n + 1));  // edge x = 0
  ShellElementOptions opt;
  opt.mass = mass;
  const LinearShellModel model = LinearShellModel::clamped(mesh, mat, opt);
  SparseMatrix K = model.make_matrix(), M = model.make_matrix();
  model.assemble_stiffness(K);
  model.assemble_mass(M);
  const Modes modes = lowest_modes(K, M, 5, -1.0);
  const double scale = a * a * std::sqrt(mat.density_kg_m3 * mat.thickness_m / mat.flexural_rigidity_nm());
  std::vector<double> lam;
  for (int k = 0; k < 5; ++k) lam.push_back(std::sqrt(modes.omega2(k)) * scale);
  return lam;
}

}  // namespace

TEST(LeissaCantileverPlate, FirstFiveFrequencyParametersWithinOnePercentOn16x16) {
  const auto lam = cantilever_lambdas(16, MassKind::consistent);
  for (int k = 0; k < 5; ++k) {
    std::printf("mode %d: lambda = %.4f (Leissa %.4g, error %+.3f%%)\n", k + 1, lam[k], kLeissa[k],
                100.0 * (lam[k] / kLeissa[k] - 1.0));
    EXPECT_NEAR(lam[k], kLeissa[k], 0.01 * kLeissa[k]) << "mode " << k + 1;
  }
}

TEST(LeissaCantileverPlate, RefinementConverges) {
  // Refinement 4, 8, 16, 32: for every mode the change between successive meshes must shrink,
  // at an observed order of at least 1 on the last two (2 expected asymptotically; measured 1.86,
  // 1.36, 1.97, 1.96, 1.97: the torsion mode 2 is not yet asymptotic on these meshes).
  // Note: the converged values lie slightly below Leissa's (mode 1: 3.4706 on 32 x 32 vs 3.492);
  // Leissa's table comes from a Ritz solution, an upper bound, so this is the expected side.
  std::vector<std::vector<double>> lam;
  for (int n : {4, 8, 16, 32}) {
    lam.push_back(cantilever_lambdas(n, MassKind::consistent));
    std::printf("%2d x %-2d:", n, n);
    for (double l : lam.back()) std::printf(" %.4f", l);
    std::printf("\n");
  }
  for (int k = 0; k < 5; ++k) {
    const double d1 = std::abs(lam[1][k] - lam[0][k]), d2 = std::abs(lam[2][k] - lam[1][k]),
                 d3 = std::abs(lam[3][k] - lam[2][k]);
    const double order = std::log2(d2 / d3);
    const double extrapolated = lam[3][k] + (lam[3][k] - lam[2][k]) / (std::pow(2.0, order) - 1.0);
    std::printf("mode %d: changes %.2e %.2e %.2e, observed order %.2f, extrapolated %.4f (Leissa %.4g)\n", k + 1, d1,
                d2, d3, order, extrapolated, kLeissa[k]);
    EXPECT_LT(d2, d1) << "mode " << k + 1;
    EXPECT_LT(d3, d2) << "mode " << k + 1;
    EXPECT_GT(order, 1.0) << "mode " << k + 1;
    EXPECT_NEAR(extrapolated, kLeissa[k], 0.01 * kLeissa[k]) << "mode " << k + 1;
  }
}

TEST(LeissaCantileverPlate, LumpedMassWithinTwoPercentOn16x16) {
  // The lumped option is a cheaper approximation of the same plate; it must converge to the
  // same values (2% on 16 x 16).
  const auto lam = cantilever_lambdas(16, MassKind::lumped);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(lam[k], kLeissa[k], 0.02 * kLeissa[k]) << "mode " << k + 1;
}
