#pragma once
// The flat mean plane of a (possibly warped) four-node shell element and its local frame.
#include "structure_node/core/element_types.hpp"

namespace aero::structure {

/// Local frame of a quad: origin at the node centroid, e3 along the cross product of the
/// diagonals (d13 x d24), e1 along the mean direction of edges 1-2 and 4-3 projected on the plane,
/// e2 = e3 x e1. Rows of `R` are e1, e2, e3, so x_local = R (x_global - origin).
struct ElementFrame {
  Eigen::Matrix3d R;       ///< rotation global -> element frame [-]
  Eigen::Vector3d origin;  ///< node centroid, global frame [m]
  QuadXY xy;               ///< nodes projected on the mean plane, element frame [m]
  Eigen::Vector4d warp_m;  ///< signed distance of each node from the mean plane along e3 [m]
};

/// Builds the frame from the global node coordinates (counter-clockwise about e3).
/// For a warped quad the four offsets are +-h (the mean plane passes through the edge midpoints).
ElementFrame flat_element_frame(const QuadXYZ& X);

/// Area of the projected quad [m^2] (shoelace formula); negative when ordered clockwise.
double quad_area(const QuadXY& xy);

}  // namespace aero::structure
