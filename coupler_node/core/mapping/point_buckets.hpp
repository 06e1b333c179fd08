#pragma once
// A uniform-grid spatial hash of points for "which points lie within distance d of q" queries,
// used to match coincident points (identity mapping) and to find duplicate points (TPS).
//
// The cell size equals the search radius, so a query visits the 3 x 3 x 3 cells around q; the
// cost is O(1) per query for well-spread points and O(n) to build.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "coupler_node/core/mapping/interface_points.hpp"

namespace aero::coupler {

class PointBuckets {
 public:
  /// points: n x 3 [m] (2-D data: z = 0); radius > 0 [m] the search radius of later queries.
  PointBuckets(const PointMatrix& points, double radius_m);

  /// Index of the point nearest to q among those within the radius, or -1 if there is none.
  /// distance_m receives the distance to it [m].
  [[nodiscard]] int nearest_within(const Eigen::Vector3d& q, double& distance_m) const;

  /// Indices of all points within the radius of q (q itself included if it is one of them).
  void all_within(const Eigen::Vector3d& q, std::vector<int>& out) const;

 private:
  [[nodiscard]] std::int64_t cell_of(double c) const;
  [[nodiscard]] static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k);

  PointMatrix points_;  // a copy: the buckets outlive any caller buffer
  double radius_m_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace aero::coupler
