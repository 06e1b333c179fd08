#pragma once
// Identity mapping between matching interface meshes (paper section 3: the 3600-element
// structural mesh has its nodes on the fluid grid's wing-surface points, so no interpolation is
// needed, only a renumbering).
//
// Two meshes match when they have the same number of points and every target point has exactly
// one source point within the tolerance, one to one. The match is a permutation pi with
//   target point i  <->  source point pi(i),   |x_target,i - x_source,pi(i)| <= tol.
// The consistent map is then f_target(i) = f_source(pi(i)) and the conservative map (its
// transpose) F_source(pi(i)) = F_target(i): both exact, both conserving.
#include <string>
#include <vector>

#include "coupler_node/core/mapping/interface_points.hpp"

namespace aero::coupler {

/// Outcome of the coincidence test, to be reported by the coupler at start.
struct CoincidenceReport {
  bool coincident = false;            ///< the meshes match one to one within the tolerance
  double tolerance_m = 0.0;           ///< the tolerance used [m]
  std::vector<int> source_of_target;  ///< pi(i) for target point i; -1 where none is in reach
  double max_distance_m = 0.0;        ///< max |x_target,i - x_source,pi(i)| over matched pairs [m]
  int source_points = 0;              ///< number of source points
  int unmatched_targets = 0;          ///< target points with no source point within tolerance
  int shared_sources = 0;             ///< source points nearest to more than one target point
  bool in_order = false;              ///< pi is the identity permutation (same numbering)
  /// One line for the log, e.g. "coincident: 3721 points, max distance 0 m, same numbering".
  [[nodiscard]] std::string summary() const;
};

/// Matches target points to source points within tolerance_m > 0 [m]. The tolerance should be
/// well below half the smallest point spacing. Throws std::invalid_argument on non-finite or
/// empty input or a non-positive tolerance.
[[nodiscard]] CoincidenceReport match_coincident_points(const PointMatrix& source,
                                                        const PointMatrix& target,
                                                        double tolerance_m);

}  // namespace aero::coupler
