#include "fluid_node/core/forced_motion.hpp"

#include <cmath>
#include <stdexcept>

namespace aero::fluid {

double ForcedMotion::q(double t) const {
  if (history == TimeHistory::sine) return amplitude * std::sin(omega * t);
  const double c = 1.0 - std::cos(omega * t);
  return 0.25 * amplitude * c * c;
}

void ForcedMotion::displacement(double t, const std::vector<geometry::SurfacePoint>& pts, double cr,
                                std::vector<double>& out) const {
  out.resize(3 * pts.size());
  const double a = q(t);
  if (kind == ForcedKind::mode && mode_shape.size() != out.size())
    throw std::invalid_argument("forced motion: the mode shape has " + std::to_string(mode_shape.size()) +
                                " values for " + std::to_string(pts.size()) + " wing-surface points (3 per point expected)");
  for (std::size_t p = 0; p < pts.size(); ++p) {
    double* d = out.data() + 3 * p;
    switch (kind) {
      case ForcedKind::plunge:
        d[0] = 0.0;
        d[1] = 0.0;
        d[2] = a;
        break;
      case ForcedKind::pitch: {
        const double r = pts[p].x_m - axis_x_c * cr;
        d[0] = r * (std::cos(a) - 1.0);
        d[1] = 0.0;
        d[2] = -r * std::sin(a);
        break;
      }
      case ForcedKind::mode:
        for (int c = 0; c < 3; ++c) d[c] = a * mode_shape[3 * p + static_cast<std::size_t>(c)];
        break;
    }
  }
}

}  // namespace aero::fluid
