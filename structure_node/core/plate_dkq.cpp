#include "structure_node/core/plate_dkq.hpp"

#include <cmath>

#include "structure_node/core/bilinear_quad.hpp"

namespace aero::structure {

DkqInterpolation dkq_interpolation(const QuadXY& xy) {
  DkqInterpolation h;
  h.Ax.setZero();
  h.Ay.setZero();
  // Corners: beta_x = theta_y (DOF 3a+2), beta_y = -theta_x (DOF 3a+1).
  for (int a = 0; a < 4; ++a) {
    h.Ax(a, 3 * a + 2) = 1.0;
    h.Ay(a, 3 * a + 1) = -1.0;
  }
  for (int k = 0; k < 4; ++k) {
    const int i = k, j = (k + 1) % 4;
    const double dx = xy(j, 0) - xy(i, 0), dy = xy(j, 1) - xy(i, 1);
    const double l = std::sqrt(dx * dx + dy * dy);
    const double C = dx / l, S = dy / l;
    // beta_s and beta_n at the corners as rows over q.
    Eigen::Matrix<double, 1, 12> bs_i = C * h.Ax.row(i) + S * h.Ay.row(i);
    Eigen::Matrix<double, 1, 12> bs_j = C * h.Ax.row(j) + S * h.Ay.row(j);
    Eigen::Matrix<double, 1, 12> bn_i = S * h.Ax.row(i) - C * h.Ay.row(i);
    Eigen::Matrix<double, 1, 12> bn_j = S * h.Ax.row(j) - C * h.Ay.row(j);
    Eigen::Matrix<double, 1, 12> bs_k = -0.25 * (bs_i + bs_j);
    bs_k(3 * j) += -1.5 / l;
    bs_k(3 * i) += 1.5 / l;
    const Eigen::Matrix<double, 1, 12> bn_k = 0.5 * (bn_i + bn_j);
    // Back to (x, y): beta_x = C beta_s + S beta_n, beta_y = S beta_s - C beta_n.
    h.Ax.row(4 + k) = C * bs_k + S * bn_k;
    h.Ay.row(4 + k) = S * bs_k - C * bn_k;
  }
  return h;
}

void serendipity8(double xi, double eta, Eigen::Matrix<double, 1, 8>& N, Eigen::Matrix<double, 2, 8>& dN) {
  for (int a = 0; a < 4; ++a) {
    const double xa = kXiNode[a], ya = kEtaNode[a];
    const double p = 1.0 + xi * xa, q = 1.0 + eta * ya, r = xi * xa + eta * ya - 1.0;
    N(a) = 0.25 * p * q * r;
    dN(0, a) = 0.25 * xa * q * (r + p);
    dN(1, a) = 0.25 * ya * p * (r + q);
  }
  // Midpoints of edges 01 (eta = -1), 12 (xi = 1), 23 (eta = 1), 30 (xi = -1).
  N(4) = 0.5 * (1.0 - xi * xi) * (1.0 - eta);
  dN(0, 4) = -xi * (1.0 - eta);
  dN(1, 4) = -0.5 * (1.0 - xi * xi);
  N(5) = 0.5 * (1.0 + xi) * (1.0 - eta * eta);
  dN(0, 5) = 0.5 * (1.0 - eta * eta);
  dN(1, 5) = -eta * (1.0 + xi);
  N(6) = 0.5 * (1.0 - xi * xi) * (1.0 + eta);
  dN(0, 6) = -xi * (1.0 + eta);
  dN(1, 6) = 0.5 * (1.0 - xi * xi);
  N(7) = 0.5 * (1.0 - xi) * (1.0 - eta * eta);
  dN(0, 7) = -0.5 * (1.0 - eta * eta);
  dN(1, 7) = -eta * (1.0 - xi);
}

namespace {
// B at (xi, eta) given the bilinear geometry there (its Jacobian maps the natural derivatives).
Eigen::Matrix<double, 3, 12> curvature_matrix(const BilinearPoint& p, const DkqInterpolation& h, double xi, double eta) {
  Eigen::Matrix<double, 1, 8> N;
  Eigen::Matrix<double, 2, 8> dnat;
  serendipity8(xi, eta, N, dnat);
  const Eigen::Matrix<double, 2, 8> dxy = p.J.inverse() * dnat;  // (d/dx; d/dy) of N8
  Eigen::Matrix<double, 3, 12> B;
  // Small fixed-size products: lazyProduct keeps them coefficient-wise (no dynamic GEMM kernels).
  B.row(0) = dxy.row(0).lazyProduct(h.Ax);
  B.row(1) = dxy.row(1).lazyProduct(h.Ay);
  B.row(2) = dxy.row(1).lazyProduct(h.Ax) + dxy.row(0).lazyProduct(h.Ay);
  return B;
}
}  // namespace

Eigen::Matrix<double, 3, 12> dkq_curvature_matrix(const QuadXY& xy, const DkqInterpolation& h, double xi,
                                                  double eta) {
  return curvature_matrix(bilinear_point(xy, xi, eta), h, xi, eta);
}

Mat12 dkq_stiffness(const QuadXY& xy, const Eigen::Matrix3d& Db) {
  const DkqInterpolation h = dkq_interpolation(xy);
  Mat12 K = Mat12::Zero();
  for (int gi = 0; gi < 2; ++gi) {
    for (int gj = 0; gj < 2; ++gj) {
      const double xi = (gi == 0 ? -kGauss2 : kGauss2);
      const double eta = (gj == 0 ? -kGauss2 : kGauss2);
      const BilinearPoint p = bilinear_point(xy, xi, eta);
      const Eigen::Matrix<double, 3, 12> B = curvature_matrix(p, h, xi, eta);
      const Eigen::Matrix<double, 3, 12> DB = (p.detJ * Db).lazyProduct(B);
      K.noalias() += B.transpose().lazyProduct(DB);
    }
  }
  return K;
}

}  // namespace aero::structure
