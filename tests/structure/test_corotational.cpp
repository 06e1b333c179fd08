// Co-rotational element: consistent tangent against central differences of the internal force
// at a strongly deformed state, invariance under a finite rigid rotation, the projector.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "structure_node/core/corotational_element.hpp"
#include "structure_node/core/rotation.hpp"
#include "structure_node/core/shell_element.hpp"

using namespace aero::structure;

namespace {

// A warped, distorted quad [m] and a steel-like plate.
QuadXYZ test_quad() {
  QuadXYZ X;
  X << 0.0, 0.0, 0.0, 1.1, -0.1, 0.02, 1.2, 0.9, -0.01, -0.1, 1.0, 0.015;
  return X;
}
const ShellMaterial kMat{2.0e11, 0.3, 0.01, 7800.0};

// A strongly deformed state: a large rigid rotation (about 60 degrees) times finite
// deformations of ~10% strain and ~0.3 rad relative rotations.
CorotationalNodes deformed(const QuadXYZ& X) {
  const Eigen::Matrix3d Rr = rotation_exp(Eigen::Vector3d(0.5, -0.7, 0.6));
  CorotationalNodes n;
  const double du[4][6] = {{0.01, -0.02, 0.05, 0.1, -0.2, 0.05},
                           {0.08, 0.03, -0.12, -0.25, 0.15, -0.1},
                           {-0.05, 0.1, 0.2, 0.3, 0.1, 0.08},
                           {0.03, -0.06, -0.07, -0.1, -0.3, 0.02}};
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector3d u(du[a][0], du[a][1], du[a][2]), th(du[a][3], du[a][4], du[a][5]);
    n.x.row(a) = (Rr * (X.row(a).transpose() + u) + Eigen::Vector3d(0.3, -0.2, 0.5)).transpose();
    n.R[a] = Rr * rotation_exp(th);
  }
  return n;
}

// The state moved by the global-DOF increment h e_j: translation or spatial rotation increment.
CorotationalNodes perturbed(const CorotationalNodes& n, int j, double h) {
  CorotationalNodes p = n;
  const int a = j / 6, k = j % 6;
  if (k < 3) p.x(a, k) += h;
  else p.R[a] = rotation_exp(h * Eigen::Vector3d::Unit(k - 3)) * n.R[a];
  return p;
}

}  // namespace

TEST(CorotationalElement, TangentMatchesCentralDifferenceAtStronglyDeformedState) {
  // K = df/dq along x_a += dq, R_a <- exp(dphi) R_a; central differences with h = 1e-6 have a
  // truncation error ~h^2 |f'''| and a round-off ~eps |f| / h, both far below 1e-6 of |K|.
  const QuadXYZ X = test_quad();
  const ElementFrame f0 = flat_element_frame(X);
  const Mat24 Kl = shell_local_stiffness(f0, kMat, {});
  const CorotationalNodes n = deformed(X);
  Vec24 f;
  Mat24 K;
  corotational_element(f0, Kl, n, f, &K);
  Mat24 Kfd;
  const double h = 1e-6;
  for (int j = 0; j < 24; ++j) {
    Vec24 fp, fm;
    corotational_element(f0, Kl, perturbed(n, j, h), fp, nullptr);
    corotational_element(f0, Kl, perturbed(n, j, -h), fm, nullptr);
    Kfd.col(j) = (fp - fm) / (2.0 * h);
  }
  const double rel = (K - Kfd).norm() / Kfd.norm();
  std::printf("|f| = %.4e, |K| = %.4e, |K - K_fd| / |K_fd| = %.3e\n", f.norm(), K.norm(), rel);
  EXPECT_LT(rel, 1e-6);
  // The stress-stiffening terms matter at this state: without them the error would be large.
  Mat24 B;
  corotational_element(f0, Kl, n, f, nullptr, &B);
  const Mat24 Km = B.transpose() * Kl * B;
  EXPECT_GT((Km - Kfd).norm() / Kfd.norm(), 1e-3);
}

TEST(CorotationalElement, FastKinematicsMatchJets) {
  // The production element (chain rule through the frame spin and the rotation log, with small
  // jets) against the straightforward 12/15-variable jets of the whole kinematics: force, B and
  // both tangents agree to round-off, at the strongly deformed state, at the undeformed state
  // and at a rigidly rotated deformed state.
  const QuadXYZ X = test_quad();
  const ElementFrame f0 = flat_element_frame(X);
  const Mat24 Kl = shell_local_stiffness(f0, kMat, {});
  CorotationalNodes rotated = deformed(X);
  const Eigen::Matrix3d Q = rotation_exp(Eigen::Vector3d(1.2, 0.4, -2.0));
  for (int a = 0; a < 4; ++a) {
    rotated.x.row(a) = (Q * rotated.x.row(a).transpose()).transpose();
    rotated.R[a] = Q * rotated.R[a];
  }
  const CorotationalNodes states[3] = {
      deformed(X), {X, {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()}}, rotated};
  for (const auto& n : states)
    for (const bool spin : {true, false}) {
      Vec24 f, fj;
      Mat24 K, Kj, B, Bj;
      const double E = corotational_element(f0, Kl, n, f, &K, &B, spin);
      const double Ej = corotational_element_jets(f0, Kl, n, fj, &Kj, &Bj, spin);
      const double ef = (f - fj).norm() / std::max(fj.norm(), 1e-300), eK = (K - Kj).norm() / Kj.norm(),
                   eB = (B - Bj).norm() / Bj.norm();
      std::printf("spin %d: |f - f_jets| / |f| = %.2e, |K - K_jets| / |K| = %.2e, |B - B_jets| / |B| = %.2e\n", spin, ef,
                  eK, eB);
      EXPECT_LT((f - fj).norm(), 1e-12 * Kl.norm() * X.norm());
      EXPECT_LT(eK, 1e-12);
      EXPECT_LT(eB, 1e-13);
      // Energy: relative, plus the round-off of d (1e-14 of the element size) at the undeformed state.
      EXPECT_NEAR(E, Ej, 1e-12 * std::abs(Ej) + Kl.norm() * 1e-28 * X.squaredNorm());
    }
}

TEST(CorotationalElement, ForceWithoutTangentEqualsForceWithTangent) {
  // The force alone is evaluated with first-order jets (no Hessians): modified Newton's residual
  // must be the residual full Newton sees at the same state, to round-off (the two paths are
  // the same arithmetic on values and gradients; vectorisation may order a sum differently).
  const QuadXYZ X = test_quad();
  const ElementFrame f0 = flat_element_frame(X);
  const Mat24 Kl = shell_local_stiffness(f0, kMat, {});
  for (const bool spin : {true, false}) {
    Vec24 f, f_alone;
    Mat24 K, B, B_alone;
    const double E = corotational_element(f0, Kl, deformed(X), f, &K, &B, spin);
    const double E_alone = corotational_element(f0, Kl, deformed(X), f_alone, nullptr, &B_alone, spin);
    EXPECT_LT((f - f_alone).norm(), 1e-13 * f.norm());
    EXPECT_LT((B - B_alone).norm(), 1e-14 * B.norm());
    EXPECT_NEAR(E, E_alone, 1e-13 * std::abs(E));
  }
}

TEST(CorotationalElement, FiniteRigidRotationRotatesInternalForces) {
  // A 90-degree rigid rotation about an in-plane axis (x) of the deformed element: forces and
  // moments rotate with it, their magnitudes unchanged (to round-off).
  const QuadXYZ X = test_quad();
  const ElementFrame f0 = flat_element_frame(X);
  const Mat24 Kl = shell_local_stiffness(f0, kMat, {});
  const CorotationalNodes n = deformed(X);
  const Eigen::Matrix3d Q = rotation_exp(Eigen::Vector3d(0.5 * M_PI, 0.0, 0.0));
  CorotationalNodes r = n;
  for (int a = 0; a < 4; ++a) {
    r.x.row(a) = (Q * n.x.row(a).transpose()).transpose();
    r.R[a] = Q * n.R[a];
  }
  Vec24 f, fr;
  Mat24 K, Kr;
  const double E = corotational_element(f0, Kl, n, f, &K);
  const double Er = corotational_element(f0, Kl, r, fr, &Kr);
  Vec24 f_expected;
  for (int b = 0; b < 8; ++b) f_expected.segment<3>(3 * b) = Q * f.segment<3>(3 * b);
  std::printf("|f| = %.6e, |f_rot| = %.6e, |f_rot - Q f| = %.3e, energy %.6e / %.6e\n", f.norm(), fr.norm(),
              (fr - f_expected).norm(), E, Er);
  EXPECT_LT((fr - f_expected).norm(), 1e-12 * f.norm());
  EXPECT_NEAR(fr.norm(), f.norm(), 1e-12 * f.norm());
  EXPECT_NEAR(Er, E, 1e-12 * E);
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(fr.segment<3>(6 * a).norm(), f.segment<3>(6 * a).norm(), 1e-12 * f.norm());
}

TEST(CorotationalElement, ProjectorFiltersRigidMotionAndUndeformedIsStressFree) {
  const QuadXYZ X = test_quad();
  const ElementFrame f0 = flat_element_frame(X);
  const Mat24 Kl = shell_local_stiffness(f0, kMat, {});
  // Undeformed: d = 0, f = 0 and K = T^T K_l T (the linear element).
  CorotationalNodes n0{X, {Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()}};
  Vec24 f;
  Mat24 K, B;
  corotational_element(f0, Kl, n0, f, &K);
  EXPECT_LT(f.norm(), 1e-6);
  EXPECT_LT((K - to_global(f0, Kl)).norm(), 1e-9 * K.norm());
  // At a deformed state, B annihilates the six infinitesimal rigid motions about the current
  // configuration: translations t and spins w (dx_a = w x x_a, dphi_a = w).
  const CorotationalNodes n = deformed(X);
  corotational_element(f0, Kl, n, f, nullptr, &B);
  for (int k = 0; k < 6; ++k) {
    Vec24 r = Vec24::Zero();
    for (int a = 0; a < 4; ++a) {
      if (k < 3) r(6 * a + k) = 1.0;
      else {
        const Eigen::Vector3d w = Eigen::Vector3d::Unit(k - 3);
        r.segment<3>(6 * a) = w.cross(Eigen::Vector3d(n.x.row(a).transpose()));
        r.segment<3>(6 * a + 3) = w;
      }
    }
    EXPECT_LT((B * r).norm(), 1e-12 * B.norm()) << "rigid mode " << k;
  }
}

#include "structure_node/core/nonlinear_shell_model.hpp"

TEST(NonlinearShellModel, AssembledTangentsWithFollowerPressureMatchCentralDifference) {
  // A skewed 3 x 3 plate clamped on one edge, at a finite deformed state, under a follower
  // pressure of 1 kPa: the assembled consistent tangent of f_int - f_ext (with the load
  // stiffness) against central differences, for the co-rotational and von Karman models.
  ShellMesh mesh = rectangle_mesh(1.0, 1.0, 3, 3);
  for (auto& x : mesh.nodes_m) x.x() += 0.4 * x.y() + 0.1 * x.x() * x.y();
  mesh.clamped_nodes = {0, 1, 2, 3};
  const LinearShellModel lm = LinearShellModel::clamped(mesh, ShellMaterial{2e11, 0.25, 1e-3, 7800}, {});
  for (ModelKind k : {ModelKind::corotational, ModelKind::von_karman}) {
    const NonlinearShellModel m(lm, k);
    ShellState s = m.initial_state();
    Eigen::VectorXd dq(m.n_free());
    for (int i = 0; i < dq.size(); ++i) dq(i) = 0.05 * std::sin(1.3 * i);
    m.apply_increment(s, dq);
    SparseMatrix K = lm.make_matrix();
    Eigen::VectorXd f, fp;
    m.internal_force(s, f, &K, TangentKind::consistent);
    m.pressure_force(s, 1000.0, fp, &K);
    const Eigen::MatrixXd Kd(K);
    Eigen::MatrixXd Kfd(Kd.rows(), Kd.cols());
    const double h = 1e-7;
    for (int j = 0; j < Kd.cols(); ++j) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(Kd.cols());
      d(j) = h;
      ShellState a = s, b = s;
      m.apply_increment(a, d);
      m.apply_increment(b, -d);
      Eigen::VectorXd fa, fb, pa, pb;
      m.internal_force(a, fa, nullptr);
      m.internal_force(b, fb, nullptr);
      m.pressure_force(a, 1000.0, pa, nullptr);
      m.pressure_force(b, 1000.0, pb, nullptr);
      Kfd.col(j) = ((fa - pa) - (fb - pb)) / (2 * h);
    }
    const double rel = (Kd - Kfd).norm() / Kfd.norm();
    std::printf("%s: assembled |K - K_fd| / |K_fd| = %.3e, |K - K^T| / |K| = %.3e\n", model_kind_name(k), rel,
                (Kd - Kd.transpose()).norm() / Kd.norm());
    EXPECT_LT(rel, 1e-6) << model_kind_name(k);
  }
}

TEST(NonlinearShellModel, AnElementBeyondNinetyDegreesIsNamedWithItsNodesAndPlace) {
  // A 2 x 1 strip clamped at x = 0 whose two tip nodes are rotated by 120 degrees about y: the
  // co-rotational element's deformational rotation exceeds 90 degrees (its frame follows the
  // nodes' mean position, not their rotations), and the message names element 1, its nodes and
  // its undeformed centre (x = 1.5 m, y = 0.5 m).
  ShellMesh mesh = rectangle_mesh(2.0, 1.0, 2, 1);
  mesh.clamped_nodes = {0, 3};
  const LinearShellModel lm = LinearShellModel::clamped(mesh, ShellMaterial{2e11, 0.25, 1e-3, 7800}, {});
  const NonlinearShellModel m(lm, ModelKind::corotational);
  ShellState s = m.initial_state();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(2.0 * std::numbers::pi / 3.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (int v = 0; v < mesh.n_nodes(); ++v)
    if (mesh.nodes_m[v].x() > 1.5) s.R[v] = R;
  Eigen::VectorXd f;
  try {
    m.internal_force(s, f, nullptr);
    FAIL() << "no error for a 120-degree nodal rotation";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    std::printf("%s\n", msg.c_str());
    EXPECT_NE(msg.find("exceeds 90 degrees"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at element 1 (nodes "), std::string::npos) << msg;
    EXPECT_NE(msg.find("x = 1.5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("y = 0.5"), std::string::npos) << msg;
  }
}
