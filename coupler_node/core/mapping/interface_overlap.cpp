#include "coupler_node/core/mapping/interface_overlap.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace aero::coupler {

namespace {

std::string box(const Eigen::RowVector3d& lo, const Eigen::RowVector3d& hi) {
  std::ostringstream o;
  o.precision(4);
  o << "[" << lo(0) << ", " << hi(0) << "] x [" << lo(1) << ", " << hi(1) << "] x [" << lo(2) << ", " << hi(2) << "] m";
  return o.str();
}

}  // namespace

void check_interfaces_overlap(const PointMatrix& fluid, const PointMatrix& structure, double fraction) {
  if (fluid.rows() == 0 || structure.rows() == 0)
    throw std::invalid_argument(std::string("the ") + (fluid.rows() == 0 ? "fluid" : "structure") +
                                " interface mesh has no points");
  const Eigen::RowVector3d flo = fluid.colwise().minCoeff(), fhi = fluid.colwise().maxCoeff();
  const Eigen::RowVector3d slo = structure.colwise().minCoeff(), shi = structure.colwise().maxCoeff();
  const double size = std::max((fhi - flo).norm(), (shi - slo).norm());
  const double off = std::max((flo - slo).norm(), (fhi - shi).norm());
  if (!(off <= fraction * size)) {
    std::ostringstream o;
    o.precision(4);
    o << "the structure's interface mesh (" << box(slo, shi) << ") is not on the fluid's wing surface (" << box(flo, fhi)
      << "): their bounding boxes' corners are " << off << " m apart, more than " << 100.0 * fraction
      << " % of the wing's size " << size
      << " m; check [structure] mesh_file (metres, root leading edge at the origin, the wing in z = 0) and [fluid] "
         "grid_file (root chords) against the [case] planform";
    throw std::invalid_argument(o.str());
  }
}

}  // namespace aero::coupler
