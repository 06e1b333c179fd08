#include "coupler_node/core/mapping/interface_points.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aero::coupler {

void check_points_finite(const PointMatrix& points, std::string_view mesh_name) {
  if (points.rows() == 0) {
    throw std::invalid_argument(std::string(mesh_name) +
                                ": the interface mesh has no points; check that the node sent "
                                "its interface mesh");
  }
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!points.row(i).allFinite()) {
      std::ostringstream msg;
      msg << mesh_name << ": point " << i << " has a non-finite coordinate (" << points(i, 0)
          << ", " << points(i, 1) << ", " << points(i, 2)
          << ") m; the interface mesh must contain finite coordinates only";
      throw std::invalid_argument(msg.str());
    }
  }
}

}  // namespace aero::coupler
