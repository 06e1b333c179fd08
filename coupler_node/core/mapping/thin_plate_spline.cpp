#include "coupler_node/core/mapping/thin_plate_spline.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "coupler_node/core/mapping/point_buckets.hpp"

namespace aero::coupler {

void check_distinct_in_plane(const Eigen::MatrixX2d& c, double tol) {
  PointMatrix p3(c.rows(), 3);
  p3.leftCols<2>() = c;
  p3.col(2).setZero();
  const PointBuckets buckets(p3, tol);
  std::vector<int> near;
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    buckets.all_within(p3.row(i).transpose(), near);
    for (int j : near) {
      if (j != i) {
        std::ostringstream msg;
        msg << "thin-plate spline: points " << std::min<Eigen::Index>(i, j) << " and "
            << std::max<Eigen::Index>(i, j)
            << " coincide in the surface's in-plane coordinates (distance "
            << (c.row(i) - c.row(j)).norm()
            << " of the point-set radius); remove duplicate points from the interface mesh "
               "(an interface mesh is one surface: one point per (x, y))";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

ThinPlateSpline::ThinPlateSpline(Eigen::MatrixX2d centres) : centres_(std::move(centres)) {
  const Eigen::Index n = centres_.rows();
  if (n < 3) {
    throw std::invalid_argument("thin-plate spline: " + std::to_string(n) +
                                " point(s); at least 3 non-collinear points are needed");
  }
  if (!centres_.allFinite()) {
    throw std::invalid_argument("thin-plate spline: a point coordinate is NaN or infinite");
  }
  check_distinct_in_plane(centres_, 1e-8);

  // P = [1 xi eta] and its QR factorization; collinear centres make R singular.
  Eigen::MatrixX3d p(n, 3);
  p.col(0).setOnes();
  p.rightCols<2>() = centres_;
  qr_.compute(p);
  const Eigen::Matrix3d r = qr_.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  const double rmax = r.diagonal().cwiseAbs().maxCoeff();
  if (!(r.diagonal().cwiseAbs().minCoeff() > 1e-10 * rmax)) {
    throw std::invalid_argument(
        "thin-plate spline: the points are collinear; at least 3 non-collinear points are "
        "needed to determine the linear polynomial part");
  }
  r_inverse_ = r.triangularView<Eigen::Upper>().solve(Eigen::Matrix3d::Identity());
  q1_ = qr_.householderQ() * Eigen::MatrixXd::Identity(n, 3);

  // Phi, then Q^T Phi (rows 0..2 give K), then Q^T Phi Q (its trailing block is C).
  Eigen::MatrixXd phi(n, n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < n; ++j) {
    const double xj = centres_(j, 0), yj = centres_(j, 1);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dx = centres_(i, 0) - xj, dy = centres_(i, 1) - yj;
      phi(i, j) = thin_plate_kernel_r2(dx * dx + dy * dy);
    }
  }
  phi.applyOnTheLeft(qr_.householderQ().transpose());
  k_ = r_inverse_ * phi.topRows<3>();
  phi.applyOnTheRight(qr_.householderQ());
  llt_.compute(phi.bottomRightCorner(n - 3, n - 3));
  if (llt_.info() != Eigen::Success) {
    throw std::invalid_argument(
        "thin-plate spline: the reduced system Q2^T Phi Q2 is not numerically positive definite "
        "(nearly coincident points?); check the interface mesh for points closer than the "
        "round-off of their coordinates");
  }
}

void ThinPlateSpline::apply_a(Eigen::MatrixXd& x) const {
  const Eigen::Index n = size();
  x.applyOnTheLeft(qr_.householderQ().transpose());
  x.topRows<3>().setZero();
  llt_.solveInPlace(x.bottomRows(n - 3));
  x.applyOnTheLeft(qr_.householderQ());
}

Eigen::Matrix<double, 3, Eigen::Dynamic> ThinPlateSpline::polynomial_rows(
    const Eigen::MatrixX2d& points) const {
  Eigen::Matrix<double, 3, Eigen::Dynamic> pt(3, points.rows());
  pt.row(0).setOnes();
  pt.bottomRows<2>() = points.transpose();
  return pt;
}

TpsCoefficients ThinPlateSpline::fit(const Eigen::MatrixXd& values) const {
  if (values.rows() != size()) {
    throw std::invalid_argument("thin-plate spline fit: " + std::to_string(values.rows()) +
                                " values for " + std::to_string(size()) + " points");
  }
  TpsCoefficients c;
  c.alpha = values;
  apply_a(c.alpha);                                                 // alpha = A f
  c.beta = r_inverse_ * (q1_.transpose() * values) - k_ * c.alpha;  // beta = R^-1 Q1^T f - K alpha
  return c;
}

Eigen::MatrixXd ThinPlateSpline::evaluate(const TpsCoefficients& c,
                                          const Eigen::MatrixX2d& points) const {
  const Eigen::Index n = size(), m = points.rows(), k = c.alpha.cols();
  // alpha^T so that the k coefficients of one centre are contiguous in the inner loop.
  const Eigen::MatrixXd alpha_t = c.alpha.transpose();
  Eigen::MatrixXd out(m, k);
#pragma omp parallel
  {
    std::vector<double> acc(static_cast<std::size_t>(k));
#pragma omp for schedule(static)
    for (Eigen::Index t = 0; t < m; ++t) {
      const double xt = points(t, 0), yt = points(t, 1);
      for (Eigen::Index f = 0; f < k; ++f) {
        acc[f] = c.beta(0, f) + c.beta(1, f) * xt + c.beta(2, f) * yt;
      }
      for (Eigen::Index j = 0; j < n; ++j) {
        const double dx = xt - centres_(j, 0), dy = yt - centres_(j, 1);
        const double phi = thin_plate_kernel_r2(dx * dx + dy * dy);
        const double* a = alpha_t.data() + j * k;
        for (Eigen::Index f = 0; f < k; ++f) acc[f] += phi * a[f];
      }
      for (Eigen::Index f = 0; f < k; ++f) out(t, f) = acc[f];
    }
  }
  return out;
}

Eigen::MatrixXd ThinPlateSpline::interpolation_matrix_transpose(
    const Eigen::MatrixX2d& points) const {
  const Eigen::Index n = size(), m = points.rows();
  const Eigen::Matrix<double, 3, Eigen::Dynamic> pt = polynomial_rows(points);
  // D^T = Phi_t^T - K^T P_t^T (n x m), column t for target t.
  Eigen::MatrixXd ht(n, m);
#pragma omp parallel for schedule(static)
  for (Eigen::Index t = 0; t < m; ++t) {
    const double xt = points(t, 0), yt = points(t, 1);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double dx = xt - centres_(j, 0), dy = yt - centres_(j, 1);
      ht(j, t) = thin_plate_kernel_r2(dx * dx + dy * dy) - k_(0, j) - k_(1, j) * xt -
                 k_(2, j) * yt;
    }
  }
  apply_a(ht);  // H^T = A D^T + Q1 R^-T P_t^T
  ht.noalias() += q1_ * (r_inverse_.transpose() * pt);
  return ht;
}

Eigen::MatrixXd ThinPlateSpline::apply_transpose(const Eigen::MatrixX2d& points,
                                                 const Eigen::MatrixXd& g) const {
  const Eigen::Index n = size(), m = points.rows(), k = g.cols();
  if (g.rows() != m) {
    throw std::invalid_argument("thin-plate spline transpose: " + std::to_string(g.rows()) +
                                " values for " + std::to_string(m) + " target points");
  }
  const Eigen::MatrixXd pg = polynomial_rows(points) * g;  // P_t^T g (3 x k)
  const Eigen::MatrixXd g_t = g.transpose();               // k x m, a target's values contiguous
  Eigen::MatrixXd d(n, k);                                 // d = Phi_t^T g - K^T P_t^T g
#pragma omp parallel
  {
    std::vector<double> acc(static_cast<std::size_t>(k));
#pragma omp for schedule(static)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double xj = centres_(j, 0), yj = centres_(j, 1);
      for (Eigen::Index f = 0; f < k; ++f) {
        acc[f] = -(k_(0, j) * pg(0, f) + k_(1, j) * pg(1, f) + k_(2, j) * pg(2, f));
      }
      for (Eigen::Index t = 0; t < m; ++t) {
        const double dx = points(t, 0) - xj, dy = points(t, 1) - yj;
        const double phi = thin_plate_kernel_r2(dx * dx + dy * dy);
        const double* gt = g_t.data() + t * k;
        for (Eigen::Index f = 0; f < k; ++f) acc[f] += phi * gt[f];
      }
      for (Eigen::Index f = 0; f < k; ++f) d(j, f) = acc[f];
    }
  }
  apply_a(d);
  d.noalias() += q1_ * (r_inverse_.transpose() * pg);
  return d;
}

}  // namespace aero::coupler
