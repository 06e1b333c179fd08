// Linear statics: cantilever strip (beam theory) and the Scordelis-Lo roof.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/linear_statics.hpp"

using namespace aero::structure;

TEST(CantileverStrip, TipDeflectionMatchesBeamTheory) {
  // Strip L = 10, b = 1, h = 0.1, E = 1.2e6, nu = 0 (Sze, Liu & Lo 2004 geometry), tip shear
  // P = 1 shared by the two tip nodes. Euler-Bernoulli: w = P L^3 / (3 E I), I = b h^3 / 12
  // (the DKQ is a Kirchhoff element, no shear deformation). Within 0.5%.
  const double L = 10.0, b = 1.0, h = 0.1, E = 1.2e6, P = 1.0;
  const ShellMaterial mat{E, 0.0, h, 1.0};
  const int nx = 16, ny = 1;
  ShellMesh mesh = rectangle_mesh(L, b, nx, ny);
  for (int j = 0; j <= ny; ++j) mesh.clamped_nodes.push_back(j * (nx + 1));
  const LinearShellModel model = LinearShellModel::clamped(mesh, mat, {});
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofs().n_free());
  const int tip[2] = {nx, 2 * nx + 1};
  for (int v : tip) f(model.dofs().equation(v, 2)) = P / 2.0;
  const Eigen::VectorXd u = solve_linear_static(model, f);
  const double I = b * h * h * h / 12.0;
  const double exact = P * L * L * L / (3.0 * E * I);
  const double w = 0.5 * (u(6 * tip[0] + 2) + u(6 * tip[1] + 2));
  std::printf("tip deflection %.6f, P L^3/(3EI) = %.6f, error %+.4f%%\n", w, exact, 100.0 * (w / exact - 1.0));
  EXPECT_NEAR(w, exact, 0.005 * exact);
}

namespace {

// Scordelis-Lo roof (MacNeal & Harder 1985, Finite Elem. Anal. Des. 1, Fig. 5): cylinder R = 25,
// L = 50, t = 0.25, E = 4.32e8, nu = 0, 80-degree arc, self-weight 90 per unit area, ends on rigid
// diaphragms (u_y = u_z = 0). Quarter model: x in [0, L/2] (x = 0 diaphragm, x = L/2 symmetry),
// arc angle phi in [0, 40 deg] from the crown (phi = 0 symmetry). Reference: vertical displacement
// at the midside of the free edge 0.3024 (MacNeal & Harder's normalising value).
double scordelis_lo_midside(int n, double drilling_factor) {
  const double R = 25.0, L = 50.0, phi_max = 40.0 * M_PI / 180.0;
  ShellMesh mesh;
  // Nodes: i along x (axial), j along the arc; y = R sin(phi), z = R cos(phi).
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = 0.5 * L * i / n, phi = phi_max * j / n;
      mesh.nodes_m.emplace_back(x, R * std::sin(phi), R * std::cos(phi));
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) mesh.quads.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
  DofMap dofs(mesh.n_nodes());
  for (int j = 0; j <= n; ++j) {
    dofs.fix(id(0, j), 1);  // diaphragm x = 0: u_y = u_z = 0, theta_x = 0
    dofs.fix(id(0, j), 2);
    dofs.fix(id(0, j), 3);
    dofs.fix(id(n, j), 0);  // symmetry x = L/2: u_x = 0, theta_y = theta_z = 0
    dofs.fix(id(n, j), 4);
    dofs.fix(id(n, j), 5);
  }
  for (int i = 0; i <= n; ++i) {
    dofs.fix(id(i, 0), 1);  // symmetry phi = 0 (plane y = 0): u_y = 0, theta_x = theta_z = 0
    dofs.fix(id(i, 0), 3);
    dofs.fix(id(i, 0), 5);
  }
  dofs.number();
  ShellElementOptions opt;
  opt.drilling_factor = drilling_factor;
  const LinearShellModel model(mesh, ShellMaterial{4.32e8, 0.0, 0.25, 1.0}, opt, dofs);
  const Eigen::VectorXd u = solve_linear_static(model, model.area_load(Eigen::Vector3d(0.0, 0.0, -90.0)));
  return -u(6 * id(n, n) + 2);
}

}  // namespace

TEST(ScordelisLoRoof, MidsideVerticalDisplacementWithinTwoPercentOn16x16) {
  const double ref = 0.3024;
  const double w = scordelis_lo_midside(16, 1.0e-3);
  std::printf("Scordelis-Lo 16 x 16: %.5f (ref %.4f, error %+.3f%%)\n", w, ref, 100.0 * (w / ref - 1.0));
  EXPECT_NEAR(w, ref, 0.02 * ref);
}

TEST(ScordelisLoRoof, RefinementAndDrillingFactor) {
  // Refinement 4, 8, 16, 32: the change between successive meshes must shrink (convergence), the
  // limit stays within 2% of the reference, and the drilling factor has only a small effect (it
  // regularises the in-plane rotation; it is not a stiffness of the structure).
  const double ref = 0.3024;
  std::vector<double> w;
  for (int n : {4, 8, 16, 32}) {
    w.push_back(scordelis_lo_midside(n, 1.0e-3));
    std::printf("Scordelis-Lo %2d x %-2d: %.5f\n", n, n, w.back());
  }
  EXPECT_LT(std::abs(w[2] - w[1]), std::abs(w[1] - w[0]));
  EXPECT_LT(std::abs(w[3] - w[2]), std::abs(w[2] - w[1]));
  EXPECT_NEAR(w[3], ref, 0.02 * ref);
  const double w3 = w[2], w2 = scordelis_lo_midside(16, 1.0e-2), w4 = scordelis_lo_midside(16, 1.0e-4);
  std::printf("drilling factor 1e-2: %.5f, 1e-3: %.5f, 1e-4: %.5f\n", w2, w3, w4);
  EXPECT_NEAR(w2, w3, 0.01 * w3);
  EXPECT_NEAR(w4, w3, 0.01 * w3);
}
