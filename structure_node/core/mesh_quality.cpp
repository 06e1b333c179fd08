#include "structure_node/core/mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "structure_node/core/bilinear_quad.hpp"
#include "structure_node/core/element_frame.hpp"

namespace aero::structure {

ElementQuality element_quality(const QuadXYZ& X) {
  ElementQuality q;
  double lmin = std::numeric_limits<double>::infinity(), lmax = 0.0;
  for (int a = 0; a < 4; ++a) {
    const double l = (X.row((a + 1) % 4) - X.row(a)).norm();
    lmin = std::min(lmin, l);
    lmax = std::max(lmax, l);
  }
  q.aspect_ratio = lmax / lmin;
  const Eigen::RowVector3d m01 = 0.5 * (X.row(0) + X.row(1)), m12 = 0.5 * (X.row(1) + X.row(2));
  const Eigen::RowVector3d m23 = 0.5 * (X.row(2) + X.row(3)), m30 = 0.5 * (X.row(3) + X.row(0));
  const Eigen::RowVector3d r = (m12 - m30).normalized(), s = (m23 - m01).normalized();
  q.skew_deg = std::abs(90.0 - std::acos(std::clamp(r.dot(s), -1.0, 1.0)) * 180.0 / M_PI);
  const ElementFrame f = flat_element_frame(X);
  q.warping = f.warp_m.cwiseAbs().maxCoeff() / std::sqrt(std::abs(quad_area(f.xy)));
  double jmin = std::numeric_limits<double>::infinity(), jmax = -jmin;
  for (int a = 0; a < 4; ++a) {
    const double j = bilinear_point(f.xy, kXiNode[a], kEtaNode[a]).detJ;
    jmin = std::min(jmin, j);
    jmax = std::max(jmax, j);
  }
  q.jacobian_ratio = jmin / jmax;
  return q;
}

MeshQuality mesh_quality(const ShellMesh& mesh) {
  MeshQuality mq;
  QualityStat* stats[4] = {&mq.aspect_ratio, &mq.skew_deg, &mq.warping, &mq.jacobian_ratio};
  for (QualityStat* s : stats) {
    s->min = std::numeric_limits<double>::infinity();
    s->max = -s->min;
    s->mean = 0.0;
  }
  const int ne = mesh.n_elements();
  for (int e = 0; e < ne; ++e) {
    const ElementQuality q = element_quality(mesh.element_nodes(e));
    const double v[4] = {q.aspect_ratio, q.skew_deg, q.warping, q.jacobian_ratio};
    for (int k = 0; k < 4; ++k) {
      QualityStat& s = *stats[k];
      s.mean += v[k] / ne;
      const bool worse_low = (k == 3);
      if (v[k] < s.min) {
        s.min = v[k];
        if (worse_low) s.worst = e;
      }
      if (v[k] > s.max) {
        s.max = v[k];
        if (!worse_low) s.worst = e;
      }
    }
  }
  return mq;
}

}  // namespace aero::structure
