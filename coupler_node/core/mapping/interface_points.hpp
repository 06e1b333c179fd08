#pragma once
// Interface points: the nodes of an interface mesh (structure nodes or fluid wing-surface points).
//
// Layout: one row per point, columns (x, y, z) [m], global frame (x streamwise, y spanwise from
// the root, z normal; the undeformed wing lies near z = 0). Mappings are always built on the
// undeformed (reference) positions.
#include <Eigen/Core>
#include <string_view>

namespace aero::coupler {

/// Interface point coordinates, n x 3, row i = (x_i, y_i, z_i) [m], global frame.
using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// Throws std::invalid_argument naming the mesh, the point index and its coordinates when a
/// coordinate is NaN or infinite, or when the mesh has no points.
void check_points_finite(const PointMatrix& points, std::string_view mesh_name);

}  // namespace aero::coupler
