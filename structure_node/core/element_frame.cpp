#include "structure_node/core/element_frame.hpp"

#include <Eigen/Geometry>

namespace aero::structure {

ElementFrame flat_element_frame(const QuadXYZ& X) {
  ElementFrame f;
  f.origin = X.colwise().mean().transpose();
  const Eigen::Vector3d d13 = (X.row(2) - X.row(0)).transpose();
  const Eigen::Vector3d d24 = (X.row(3) - X.row(1)).transpose();
  const Eigen::Vector3d e3 = d13.cross(d24).normalized();
  // Mean of edges 1->2 and 4->3, projected on the plane.
  Eigen::Vector3d a = 0.5 * ((X.row(1) - X.row(0)) + (X.row(2) - X.row(3))).transpose();
  a -= a.dot(e3) * e3;
  const Eigen::Vector3d e1 = a.normalized();
  const Eigen::Vector3d e2 = e3.cross(e1);
  f.R.row(0) = e1.transpose();
  f.R.row(1) = e2.transpose();
  f.R.row(2) = e3.transpose();
  for (int n = 0; n < 4; ++n) {
    const Eigen::Vector3d r = f.R * (X.row(n).transpose() - f.origin);
    f.xy(n, 0) = r.x();
    f.xy(n, 1) = r.y();
    f.warp_m(n) = r.z();
  }
  return f;
}

double quad_area(const QuadXY& xy) {
  double a = 0.0;
  for (int n = 0; n < 4; ++n) {
    const int m = (n + 1) % 4;
    a += xy(n, 0) * xy(m, 1) - xy(m, 0) * xy(n, 1);
  }
  return 0.5 * a;
}

}  // namespace aero::structure
