#pragma once
// Before a mapping is built: do the fluid's and the structure's interface meshes describe the
// same surface? Two discretisations of one wing have the same bounding box to the meshers'
// precision (the matched, Gmsh and .msh meshes and the fluid's wing surface all have nodes on the
// planform's corners); a mesh moved, scaled or of another wing does not, and the thin-plate
// spline would extrapolate to it without complaint.
#include <string>

#include "coupler_node/core/mapping/interface_points.hpp"

namespace aero::coupler {

/// The default tolerance of check_interfaces_overlap, as a fraction of the larger bounding-box
/// diagonal: 1 %, a third of the surface spacing of the coarsest committed mesh (1/17 of the span
/// between span stations, 1/21 of the chord), so that boundary nodes that sit off the outline by a
/// fraction of a cell pass and a mesh moved or scaled by more than that does not.
inline constexpr double kOverlapTolerance = 0.01;

/// Throws std::invalid_argument naming both meshes, their bounding boxes [m], the distance of
/// their corners and what to check, when a corner of one bounding box is farther than
/// `fraction` x (the larger diagonal) from the same corner of the other.
void check_interfaces_overlap(const PointMatrix& fluid, const PointMatrix& structure, double fraction = kOverlapTolerance);

}  // namespace aero::coupler
