// The mappings on the real mode shapes of the delta wing: the Gmsh structural meshes of the
// paper's finer runs (about 262 and 1260 elements, Attar & Gordnier 2005 section 3) against the
// baseline's 61 x 61 fluid wing-surface points, the partition-of-unity TPS against the dense TPS
// (today's mapping, the oracle) and both against the baseline's own matched 3600-element mesh,
// whose nodes are those fluid points (its modes there are the reference of the discretised
// structure; what separates it from a mapped Gmsh mode is mostly the structural discretisation).
// Structure -> fluid: u_z of the six lowest modes (what the fluid grid follows); fluid -> structure:
// the matched mesh's u_z mapped to the Gmsh nodes (as the pressure jump is). Each mode is scaled
// to max |u_z| = 1 at the reference. The table is printed; docs/coupling.md quotes it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupler_node/core/mapping/interface_mapping.hpp"
#include "structure_node/io/gmsh_wing_mesher.hpp"
#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/modal_analysis.hpp"

using namespace aero;

namespace {

constexpr int kModes = 6;

struct WingModes {
  coupler::PointMatrix points;  ///< mesh nodes [m]
  Eigen::MatrixXd uz;           ///< u_z of the modes at the nodes, one column a mode
  std::vector<double> frequencies_hz;
};

WingModes wing_modes(structure::ShellMesh mesh) {
  // Steel plate of the case: E 30e6 psi, nu 0.25, t 0.035 in, rho 0.283 lbm/in^3, in SI.
  const structure::ShellMaterial steel{2.0684271e11, 0.25, 8.89e-4, 7833.49};
  const auto model = structure::LinearShellModel::clamped(std::move(mesh), steel, {});
  structure::SparseMatrix K = model.make_matrix(), M = model.make_matrix();
  model.assemble_stiffness(K);
  model.assemble_mass(M);
  const structure::Modes modes = structure::lowest_modes(K, M, kModes, -1.0);
  WingModes w;
  const int n = model.mesh().n_nodes();
  w.points.resize(n, 3);
  for (int v = 0; v < n; ++v) w.points.row(v) = model.mesh().nodes_m[static_cast<std::size_t>(v)].transpose();
  w.uz.resize(n, kModes);
  for (int k = 0; k < kModes; ++k) {
    const Eigen::VectorXd full = model.dofs().expand(modes.phi.col(k));
    for (int v = 0; v < n; ++v) w.uz(v, k) = full(6 * v + 2);
  }
  w.frequencies_hz = modes.frequencies_hz();
  return w;
}

double max_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int k) { return (a.col(k) - b.col(k)).cwiseAbs().maxCoeff(); }

}  // namespace

TEST(MappingModeShapes, PartitionOfUnityAgreesWithTheDenseTpsOnTheGmshWingModes) {
  const geometry::CroppedDeltaPlanform planform;
  const WingModes matched = wing_modes(structure::matched_wing_mesh(planform, {61, 61, 0.5, 0.5}));  // 3600 elements
  const coupler::PointMatrix& fluid = matched.points;                                                // = the baseline's fluid wing-surface points
  coupler::MappingOptions dense, pu;
  dense.method = coupler::MappingMethod::kThinPlateSpline;
  pu.method = coupler::MappingMethod::kPartitionOfUnity;

  std::printf("mode shapes u_z (max 1), max |difference| at the points mapped to:\n");
  std::printf("%-22s %-4s %-9s %-12s %-12s %-12s\n", "mesh", "mode", "f [Hz]", "PU - dense", "dense - ref", "PU - ref");
  for (const int requested : {262, 1260}) {
    const WingModes g = wing_modes(structure::io::gmsh_wing_mesh(planform, requested));
    // Structure -> fluid: the Gmsh mesh's modes at the fluid points.
    const coupler::InterfaceMapping s2f_dense(g.points, fluid, dense), s2f_pu(g.points, fluid, pu);
    ASSERT_EQ(s2f_pu.method(), coupler::MappingMethod::kPartitionOfUnity);
    Eigen::MatrixXd ref = matched.uz, vd = s2f_dense.map_consistent(g.uz), vp = s2f_pu.map_consistent(g.uz);
    // Reference scaled to max |u_z| = 1; the Gmsh mode scaled (sign included) so that its dense
    // TPS image fits the reference best in least squares, c = (vd . ref) / (vd . vd); by
    // linearity the same c scales the PU image.
    for (int k = 0; k < kModes; ++k) {
      ref.col(k) /= ref.col(k).cwiseAbs().maxCoeff();
      const double c = vd.col(k).dot(ref.col(k)) / vd.col(k).squaredNorm();
      vd.col(k) *= c;
      vp.col(k) *= c;
    }
    for (int k = 0; k < kModes; ++k) {
      const double d_pu = max_diff(vp, vd, k), d_dense = max_diff(vd, ref, k), d_pu_ref = max_diff(vp, ref, k);
      std::printf("%4d (%4d nodes) -> fluid %-4d %-9.3f %-12.3e %-12.3e %-12.3e\n", requested, static_cast<int>(g.points.rows()), k + 1,
                  g.frequencies_hz[static_cast<std::size_t>(k)], d_pu, d_dense, d_pu_ref);
      // The PU image is within 1 % of the mode's amplitude of the dense TPS image (measured at
      // most 6.6e-3, mode 5 of the 262-element mesh, where the dense image itself is 1.6e-2 from
      // the reference), and no more than 25 % further from the reference than the dense image
      // (measured: at most 9 % further, mode 2 of the 262-element mesh; mostly closer).
      EXPECT_LT(d_pu, 1e-2) << requested << " elements, mode " << k + 1;
      EXPECT_LT(d_pu_ref, 1.25 * d_dense) << requested << " elements, mode " << k + 1;
    }
    // Fluid -> structure: the reference modes at the fluid points mapped to the Gmsh nodes; the
    // PU image within 2e-3 of the dense one (measured at most 7.5e-4).
    const coupler::InterfaceMapping f2s_dense(fluid, g.points, dense), f2s_pu(fluid, g.points, pu);
    Eigen::MatrixXd src = matched.uz;
    for (int k = 0; k < kModes; ++k) src.col(k) /= src.col(k).cwiseAbs().maxCoeff();
    const Eigen::MatrixXd wd = f2s_dense.map_consistent(src), wp = f2s_pu.map_consistent(src);
    for (int k = 0; k < kModes; ++k) {
      const double d = max_diff(wp, wd, k);
      std::printf("fluid -> %4d (%4d nodes) %-4d %-9s %-12.3e\n", requested, static_cast<int>(g.points.rows()), k + 1, "", d);
      EXPECT_LT(d, 2e-3) << "fluid -> " << requested << " elements, mode " << k + 1;
    }
  }
}
