#include "coupler_node/core/mapping/planar_frame.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aero::coupler {

Eigen::MatrixX2d PlanarFrame::to_plane(const PointMatrix& points) const {
  Eigen::MatrixX2d q(points.rows(), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d d = points.row(i).transpose() - origin_m;
    q.row(i) = (axes.transpose() * d).transpose() / scale_m;
  }
  return q;
}

PlanarFrame fit_planar_frame(const PointMatrix& points, std::string_view mesh_name) {
  check_points_finite(points, mesh_name);
  const Eigen::Index n = points.rows();
  if (n < 3) {
    std::ostringstream msg;
    msg << mesh_name << ": " << n
        << " interface point(s); the thin-plate spline needs at least 3 non-collinear points";
    throw std::invalid_argument(msg.str());
  }
  PlanarFrame f;
  f.origin_m = points.colwise().mean().transpose();
  const Eigen::MatrixX3d centred = points.rowwise() - f.origin_m.transpose();
  // Only V (3 x 3) is used: the full V is the thin one. (Eigen allows thin unitaries only for a
  // dynamic number of columns and asserts that; the assertion stopped the coupler in builds with
  // assertions on.)
  const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(centred, Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  f.in_plane_aspect = sigma(0) > 0.0 ? sigma(1) / sigma(0) : 0.0;
  if (!(f.in_plane_aspect >= 1e-8)) {
    std::ostringstream msg;
    msg << mesh_name << ": the " << n << " interface points are "
        << (sigma(0) > 0.0 ? "collinear" : "all the same point")
        << " (singular values of the centred coordinates " << sigma(0) << ", " << sigma(1)
        << " m); the thin-plate spline needs at least 3 non-collinear points";
    throw std::invalid_argument(msg.str());
  }
  f.axes = svd.matrixV().leftCols<2>();
  f.out_of_plane_rms_m = sigma(2) / std::sqrt(static_cast<double>(n));
  double s = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    s = std::max(s, (f.axes.transpose() * centred.row(i).transpose()).norm());
  }
  f.scale_m = s;
  return f;
}

}  // namespace aero::coupler
