#include "structure_node/core/membrane_qm6.hpp"

#include <Eigen/Cholesky>

#include "structure_node/core/bilinear_quad.hpp"

namespace aero::structure {

namespace {

// Compatible (bilinear) and incompatible-mode strain operators at (xi, eta).
struct Qm6Point {
  Eigen::Matrix<double, 3, 8> Bc;
  Eigen::Matrix<double, 3, 4> Bi;
  BilinearPoint p;
};

Qm6Point qm6_point(const QuadXY& xy, const BilinearPoint& centre, const Eigen::Matrix2d& J0inv, double xi, double eta) {
  Qm6Point q;
  q.p = bilinear_point(xy, xi, eta);
  q.Bc.setZero();
  for (int a = 0; a < 4; ++a) {
    q.Bc(0, 2 * a) = q.p.dN(0, a);
    q.Bc(1, 2 * a + 1) = q.p.dN(1, a);
    q.Bc(2, 2 * a) = q.p.dN(1, a);
    q.Bc(2, 2 * a + 1) = q.p.dN(0, a);
  }
  // Incompatible modes P1 = 1 - xi^2, P2 = 1 - eta^2: natural derivatives (-2 xi, 0), (0, -2 eta),
  // mapped with J0 and scaled by det J0 / det J (Taylor, Beresford & Wilson 1976, eq. 14).
  const double s = centre.detJ / q.p.detJ;
  const Eigen::Vector2d dP1 = s * J0inv * Eigen::Vector2d(-2.0 * xi, 0.0);
  const Eigen::Vector2d dP2 = s * J0inv * Eigen::Vector2d(0.0, -2.0 * eta);
  q.Bi << dP1(0), dP2(0), 0.0, 0.0,  //
      0.0, 0.0, dP1(1), dP2(1),      //
      dP1(1), dP2(1), dP1(0), dP2(0);
  return q;
}

}  // namespace

std::array<Eigen::Matrix<double, 3, 8>, 4> qm6_condensed_strain(const QuadXY& xy, const Eigen::Matrix3d& C,
                                                                Eigen::Vector4d& detJ) {
  const BilinearPoint centre = bilinear_point(xy, 0.0, 0.0);
  const Eigen::Matrix2d J0inv = centre.J.inverse();
  std::array<Qm6Point, 4> pts;
  Eigen::Matrix<double, 4, 8> Kic = Eigen::Matrix<double, 4, 8>::Zero();
  Eigen::Matrix4d Kii = Eigen::Matrix4d::Zero();
  for (int g = 0; g < 4; ++g) {
    pts[g] = qm6_point(xy, centre, J0inv, (g / 2) ? kGauss2 : -kGauss2, (g % 2) ? kGauss2 : -kGauss2);
    const Eigen::Matrix<double, 3, 4> CBi = C * pts[g].Bi;
    Kic.noalias() += pts[g].p.detJ * CBi.transpose() * pts[g].Bc;
    Kii.noalias() += pts[g].p.detJ * pts[g].Bi.transpose() * CBi;
    detJ(g) = pts[g].p.detJ;
  }
  const Eigen::Matrix<double, 4, 8> G = -Kii.llt().solve(Kic);  // alpha = G u
  std::array<Eigen::Matrix<double, 3, 8>, 4> B;
  for (int g = 0; g < 4; ++g) B[g] = pts[g].Bc + pts[g].Bi * G;
  return B;
}

Mat12 qm6_drilling_membrane_stiffness(const QuadXY& xy, const Eigen::Matrix3d& C, double t, double G,
                                      double drilling_factor) {
  using Mat8 = Eigen::Matrix<double, 8, 8>;
  Mat8 Kcc = Mat8::Zero();
  Eigen::Matrix<double, 8, 4> Kci = Eigen::Matrix<double, 8, 4>::Zero();
  Eigen::Matrix4d Kii = Eigen::Matrix4d::Zero();
  Mat12 Kd = Mat12::Zero();
  const double gamma = drilling_factor * G * t;

  const BilinearPoint centre = bilinear_point(xy, 0.0, 0.0);
  const Eigen::Matrix2d J0inv = centre.J.inverse();

  for (int gi = 0; gi < 2; ++gi) {
    for (int gj = 0; gj < 2; ++gj) {
      const double xi = (gi == 0 ? -kGauss2 : kGauss2);
      const double eta = (gj == 0 ? -kGauss2 : kGauss2);
      const Qm6Point q = qm6_point(xy, centre, J0inv, xi, eta);
      const BilinearPoint& p = q.p;
      const Eigen::Matrix<double, 3, 8>& Bc = q.Bc;
      const Eigen::Matrix<double, 3, 4>& Bi = q.Bi;
      const double dA = p.detJ;  // unit Gauss weights

      const Eigen::Matrix<double, 3, 8> CBc = C * Bc;
      Kcc.noalias() += (t * dA) * Bc.transpose() * CBc;
      Kci.noalias() += (t * dA) * CBc.transpose() * Bi;
      Kii.noalias() += (t * dA) * Bi.transpose() * (C * Bi);

      // Drilling penalty row: theta_z - omega, omega = (v_x - u_y)/2.
      Eigen::Matrix<double, 1, 12> g;
      for (int a = 0; a < 4; ++a) {
        g(3 * a) = 0.5 * p.dN(1, a);
        g(3 * a + 1) = -0.5 * p.dN(0, a);
        g(3 * a + 2) = p.N(a);
      }
      Kd.noalias() += ((gamma * dA) * g.transpose()).lazyProduct(g);
    }
  }
  // Static condensation of the incompatible modes: K = Kcc - Kci Kii^-1 Kic.
  const Mat8 Kc = Kcc - Kci * Kii.llt().solve(Kci.transpose());
  Mat12 K = Kd;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) K(3 * a + i, 3 * b + j) += Kc(2 * a + i, 2 * b + j);
  return K;
}

}  // namespace aero::structure
