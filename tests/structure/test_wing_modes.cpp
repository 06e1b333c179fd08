// The delta wing's vibration modes: independent meshes (structured matched, unstructured Gmsh)
// converge to the same frequencies. (There is no published reference for this wing's modes with
// the case file's working planform; docs/structure.md tabulates them.)
#include <gtest/gtest.h>

#include <cstdio>

#include "structure_node/io/gmsh_wing_mesher.hpp"
#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/modal_analysis.hpp"

using namespace aero::structure;

namespace {
std::vector<double> wing_frequencies(ShellMesh mesh) {
  // Steel plate of the case: E 30e6 psi, nu 0.25, t 0.035 in, rho 0.283 lbm/in^3, in SI.
  const ShellMaterial steel{2.0684271e11, 0.25, 8.89e-4, 7833.49};
  const LinearShellModel model = LinearShellModel::clamped(std::move(mesh), steel, {});
  SparseMatrix K = model.make_matrix(), M = model.make_matrix();
  model.assemble_stiffness(K);
  model.assemble_mass(M);
  return lowest_modes(K, M, 6, -1.0).frequencies_hz();
}
}  // namespace

TEST(DeltaWingModes, MatchedAndGmshMeshesAgree) {
  aero::geometry::CroppedDeltaPlanform pf;
  const auto f_matched = wing_frequencies(matched_wing_mesh(pf, {31, 31, 0.5, 0.5}));  // 900 elements
  const auto f_gmsh = wing_frequencies(io::gmsh_wing_mesh(pf, 1260));                  // ~1260 elements
  for (int k = 0; k < 6; ++k) {
    std::printf("mode %d: matched 31x31 %.3f Hz, Gmsh ~1260 %.3f Hz\n", k + 1, f_matched[k], f_gmsh[k]);
    EXPECT_NEAR(f_gmsh[k], f_matched[k], 0.005 * f_matched[k]) << "mode " << k + 1;
  }
  // The first mode is the first bending mode: below the second by a wide margin.
  EXPECT_LT(f_matched[0], 0.5 * f_matched[1]);
}
