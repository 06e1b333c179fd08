#include "coupler_node/core/mapping/identity_mapping.hpp"

#include <sstream>
#include <stdexcept>

#include "coupler_node/core/mapping/point_buckets.hpp"

namespace aero::coupler {

std::string CoincidenceReport::summary() const {
  std::ostringstream s;
  if (coincident) {
    s << "coincident: " << source_of_target.size() << " points, max distance " << max_distance_m
      << " m (tolerance " << tolerance_m << " m), "
      << (in_order ? "same numbering" : "renumbered by a permutation");
  } else {
    s << "not coincident within " << tolerance_m << " m (" << source_points << " source, "
      << source_of_target.size() << " target points): " << unmatched_targets << " of "
      << source_of_target.size() << " target points have no source point in reach, "
      << shared_sources << " source points are nearest to several target points"
      << (unmatched_targets < static_cast<int>(source_of_target.size())
              ? ", max distance of the matched ones " + std::to_string(max_distance_m) + " m"
              : std::string());
  }
  return s.str();
}

CoincidenceReport match_coincident_points(const PointMatrix& source, const PointMatrix& target,
                                          double tolerance_m) {
  check_points_finite(source, "source interface mesh");
  check_points_finite(target, "target interface mesh");
  if (!(tolerance_m > 0.0)) {
    throw std::invalid_argument("coincidence tolerance " + std::to_string(tolerance_m) +
                                " m: must be positive (e.g. 1e-8 m)");
  }
  CoincidenceReport rep;
  rep.tolerance_m = tolerance_m;
  rep.source_points = static_cast<int>(source.rows());
  rep.source_of_target.assign(static_cast<std::size_t>(target.rows()), -1);
  const PointBuckets buckets(source, tolerance_m);
  std::vector<int> uses(static_cast<std::size_t>(source.rows()), 0);
  for (Eigen::Index i = 0; i < target.rows(); ++i) {
    double d = 0.0;
    const int j = buckets.nearest_within(target.row(i).transpose(), d);
    rep.source_of_target[static_cast<std::size_t>(i)] = j;
    if (j < 0) {
      ++rep.unmatched_targets;
      continue;
    }
    if (++uses[static_cast<std::size_t>(j)] == 2) ++rep.shared_sources;
    rep.max_distance_m = std::max(rep.max_distance_m, d);
  }
  rep.coincident = source.rows() == target.rows() && rep.unmatched_targets == 0 &&
                   rep.shared_sources == 0;
  rep.in_order = rep.coincident;
  for (std::size_t i = 0; rep.in_order && i < rep.source_of_target.size(); ++i) {
    rep.in_order = rep.source_of_target[i] == static_cast<int>(i);
  }
  return rep;
}

}  // namespace aero::coupler
