// The shell element's identities: patch tests on a distorted patch (constant membrane strain and
// constant curvature reproduced to round-off, also in a tilted plane), rigid-body motions of flat
// and warped elements free of strain energy, exactly six zero-frequency modes of a free plate.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "structure_node/core/linear_solver.hpp"
#include "tests/structure/shell_test_util.hpp"

using namespace aero::structure;
using namespace aero::structure::test;

namespace {

const ShellMaterial kMat{1.0e6, 0.25, 0.001, 1.0};

// The distorted five-element patch of MacNeal & Harder, "A proposed standard set of problems to
// test finite element accuracy", Finite Elements in Analysis and Design 1 (1985) 3-20, Fig. 2:
// a 0.24 x 0.12 rectangle with four interior nodes. Nodes 0-3 are the boundary.
ShellMesh macneal_harder_patch(const Eigen::Matrix3d& Q = Eigen::Matrix3d::Identity()) {
  ShellMesh m;
  const double xy[8][2] = {{0, 0}, {0.24, 0}, {0.24, 0.12}, {0, 0.12}, {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  for (auto& p : xy) m.nodes_m.push_back(Q * Eigen::Vector3d(p[0], p[1], 0.0));
  m.quads = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  return m;
}

Eigen::Matrix3d tilt() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::vector<int> boundary_dofs() {
  std::vector<int> p;
  for (int v = 0; v < 4; ++v)
    for (int d = 0; d < 6; ++d) p.push_back(6 * v + d);
  return p;
}

// Strain energy 1/2 u_e^T K_e u_e of each element, from the element routine itself.
std::vector<double> element_energies(const LinearShellModel& model, const Eigen::VectorXd& u) {
  std::vector<double> out;
  for (int e = 0; e < model.mesh().n_elements(); ++e) {
    Vec24 ue;
    for (int a = 0; a < 4; ++a) ue.segment<6>(6 * a) = u.segment<6>(6 * model.mesh().quads[e][a]);
    const Mat24 Kg = to_global(model.frames()[e], shell_local_stiffness(model.frames()[e], model.material(), model.options()));
    out.push_back(0.5 * ue.dot(Kg * ue));
  }
  return out;
}

void membrane_patch(const Eigen::Matrix3d& Q) {
  const ShellMesh mesh = macneal_harder_patch(Q);
  const LinearShellModel model = free_model(mesh, kMat);
  // In-plane linear field (plane coordinates): u = a1 x + a2 y, v = b1 x + b2 y, rotation
  // omega = (b1 - a2)/2 carried by theta_z. Strain (a1, b2, a2 + b1).
  const double a1 = 1.0e-3, a2 = 0.7e-3, b1 = -0.4e-3, b2 = 2.0e-3;
  const double omega = 0.5 * (b1 - a2);
  Eigen::VectorXd exact(6 * mesh.n_nodes());
  for (int v = 0; v < mesh.n_nodes(); ++v) {
    const Eigen::Vector3d p = Q.transpose() * mesh.nodes_m[v];
    exact.segment<3>(6 * v) = Q * Eigen::Vector3d(a1 * p.x() + a2 * p.y(), b1 * p.x() + b2 * p.y(), 0.0);
    exact.segment<3>(6 * v + 3) = Q * Eigen::Vector3d(0.0, 0.0, omega);
  }
  const Eigen::MatrixXd K = dense_stiffness(model);
  const Eigen::VectorXd u = solve_prescribed(K, boundary_dofs(), exact);
  // Round-off: K of this thin patch (t/L ~ 1e-2) has a condition number of ~1e6.
  EXPECT_LT((u - exact).cwiseAbs().maxCoeff(), 1e-10 * exact.cwiseAbs().maxCoeff())
      << "interior nodes must follow the linear displacement field";
  // Each element holds exactly the constant-strain energy 1/2 t A eps^T C eps.
  const Eigen::Vector3d eps(a1, b2, a2 + b1);
  const double w_per_area = 0.5 * kMat.thickness_m * eps.dot(plane_stress_matrix(kMat) * eps);
  const auto E = element_energies(model, u);
  for (int e = 0; e < mesh.n_elements(); ++e)
    EXPECT_NEAR(E[e], w_per_area * quad_area(model.frames()[e].xy), 1e-11 * w_per_area * 0.0288) << "element " << e;
}

void bending_patch(const Eigen::Matrix3d& Q) {
  const ShellMesh mesh = macneal_harder_patch(Q);
  const LinearShellModel model = free_model(mesh, kMat);
  // w = (kx x^2 + ky y^2 + kxy x y) / 2: theta_x = w_y, theta_y = -w_x (plane coordinates).
  const double kx = 1.0e-2, ky = -2.0e-2, kxy = 3.0e-2;
  Eigen::VectorXd exact(6 * mesh.n_nodes());
  for (int v = 0; v < mesh.n_nodes(); ++v) {
    const Eigen::Vector3d p = Q.transpose() * mesh.nodes_m[v];
    const double x = p.x(), y = p.y();
    const double w = 0.5 * (kx * x * x + ky * y * y + kxy * x * y);
    exact.segment<3>(6 * v) = Q * Eigen::Vector3d(0.0, 0.0, w);
    exact.segment<3>(6 * v + 3) = Q * Eigen::Vector3d(ky * y + 0.5 * kxy * x, -(kx * x + 0.5 * kxy * y), 0.0);
  }
  const Eigen::MatrixXd K = dense_stiffness(model);
  const Eigen::VectorXd u = solve_prescribed(K, boundary_dofs(), exact);
  EXPECT_LT((u - exact).cwiseAbs().maxCoeff(), 1e-10 * exact.cwiseAbs().maxCoeff())
      << "interior nodes must follow the quadratic deflection";
  // Constant curvature kappa = (-w_xx, -w_yy, -2 w_xy): energy 1/2 A kappa^T D_b kappa.
  const Eigen::Vector3d kappa(kx, ky, kxy);
  const double t = kMat.thickness_m;
  const double w_per_area = 0.5 * t * t * t / 12.0 * kappa.dot(plane_stress_matrix(kMat) * kappa);
  const auto E = element_energies(model, u);
  for (int e = 0; e < mesh.n_elements(); ++e)
    EXPECT_NEAR(E[e], w_per_area * quad_area(model.frames()[e].xy), 1e-10 * w_per_area * 0.0288) << "element " << e;
}

}  // namespace

TEST(ShellPatchTest, ConstantMembraneStrainOnDistortedPatch) { membrane_patch(Eigen::Matrix3d::Identity()); }
TEST(ShellPatchTest, ConstantMembraneStrainInTiltedPlane) { membrane_patch(tilt()); }
TEST(ShellPatchTest, ConstantCurvatureOnDistortedPatch) { bending_patch(Eigen::Matrix3d::Identity()); }
TEST(ShellPatchTest, ConstantCurvatureInTiltedPlane) { bending_patch(tilt()); }

TEST(ShellElement, StiffnessIsSymmetric) {
  const ShellMesh mesh = macneal_harder_patch(tilt());
  const LinearShellModel model = free_model(mesh, kMat);
  const Mat24 K = shell_local_stiffness(model.frames()[0], kMat, model.options());
  EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
}

namespace {
// A 4 x 3 mesh of a doubly curved, distorted and warped surface.
ShellMesh warped_plate() {
  ShellMesh m = rectangle_mesh(1.0, 0.8, 4, 3);
  for (auto& p : m.nodes_m) {
    const double x = p.x(), y = p.y();
    p.x() += 0.04 * std::sin(7.0 * y + 1.0) * std::sin(M_PI * x);
    p.y() += 0.03 * std::cos(5.0 * x) * std::sin(M_PI * y / 0.8);
    p.z() = 0.15 * x * x - 0.1 * y * y + 0.05 * x * y + 0.02 * std::sin(9.0 * x * y);
  }
  return m;
}
}  // namespace

TEST(ShellRigidBody, RigidMotionsOfWarpedElementsStoreNoEnergy) {
  const ShellMesh mesh = warped_plate();
  const LinearShellModel model = free_model(mesh, kMat);
  double max_warp = 0.0;
  for (const auto& f : model.frames()) max_warp = std::max(max_warp, f.warp_m.cwiseAbs().maxCoeff());
  ASSERT_GT(max_warp, 1e-4) << "the test mesh must contain warped elements";
  const Eigen::MatrixXd K = dense_stiffness(model);
  const Eigen::Vector3d directions[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    for (int rot = 0; rot < 2; ++rot) {
      const Eigen::VectorXd u = rot ? rigid_motion(mesh, Eigen::Vector3d::Zero(), 0.01 * directions[k])
                                    : rigid_motion(mesh, 0.01 * directions[k], Eigen::Vector3d::Zero());
      const Eigen::VectorXd f = K * u;
      EXPECT_LT(f.norm(), 1e-12 * K.norm() * u.norm()) << (rot ? "rotation" : "translation") << " about/along axis " << k;
    }
  }
}

TEST(ShellRigidBody, FreeWarpedPlateHasExactlySixZeroModes) {
  const ShellMesh mesh = warped_plate();
  for (MassKind kind : {MassKind::consistent, MassKind::lumped}) {
    ShellElementOptions opt;
    opt.mass = kind;
    const LinearShellModel model = free_model(mesh, kMat, opt);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(dense_stiffness(model), dense_mass(model));
    ASSERT_EQ(es.info(), Eigen::Success);
    const Eigen::VectorXd lam = es.eigenvalues();
    // The six rigid modes are zero to round-off relative to the largest eigenvalue, and the
    // seventh (the first flexible mode) stands far above them: a mechanism would be a seventh
    // eigenvalue at round-off level.
    const double scale = lam(lam.size() - 1);
    for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(lam(k)), 1e-12 * scale) << "rigid mode " << k;
    EXPECT_GT(lam(6), 1e4 * lam.head(6).cwiseAbs().maxCoeff()) << "a seventh zero-energy mode (mechanism)";
  }
}

TEST(ShellMass, ConsistentAndLumpedMassCarryTheTotalMass) {
  const ShellMesh mesh = warped_plate();
  for (MassKind kind : {MassKind::consistent, MassKind::lumped}) {
    ShellElementOptions opt;
    opt.mass = kind;
    const LinearShellModel model = free_model(mesh, kMat, opt);
    const Eigen::MatrixXd M = dense_mass(model);
    // A unit rigid translation along z has kinetic "mass" u^T M u equal to the total mass.
    const Eigen::VectorXd u = rigid_motion(mesh, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
    EXPECT_NEAR(u.dot(M * u), model.total_mass_kg(), 1e-12 * model.total_mass_kg());
    EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
  }
}

TEST(SparseSolvers, CholmodAndUmfpackSolveTheAssembledSystems) {
  // A clamped plate: CHOLMOD solves K u = f; UMFPACK (the unsymmetric solver of part 2) solves
  // (K + S) u = f with an unsymmetric S on the same pattern. Residuals at round-off.
  ShellMesh mesh = rectangle_mesh(1.0, 0.5, 4, 2);
  for (int j = 0; j <= 2; ++j) mesh.clamped_nodes.push_back(j * 5);
  const LinearShellModel model = LinearShellModel::clamped(mesh, kMat, {});
  SparseMatrix K = model.make_matrix();
  model.assemble_stiffness(K);
  const Eigen::VectorXd f = model.pressure_load(1.0);
  SpdSolver chol;
  chol.analyze(K);
  chol.factorize(K);
  const Eigen::VectorXd u = chol.solve(f);
  EXPECT_LT((K * u - f).norm(), 1e-10 * f.norm());
  SparseMatrix A = K;
  for (int k = 0; k < A.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(A, k); it; ++it)
      if (it.row() < it.col()) it.valueRef() *= 1.01;  // unsymmetric, same pattern
  UnsymmetricSolver lu;
  lu.analyzePattern(A);
  lu.factorize(A);
  ASSERT_EQ(lu.info(), Eigen::Success);
  const Eigen::VectorXd v = lu.solve(f);
  EXPECT_LT((A * v - f).norm(), 1e-10 * f.norm());
  EXPECT_GT((v - u).norm(), 1e-6 * u.norm()) << "the perturbation must matter";
}
