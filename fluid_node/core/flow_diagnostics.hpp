#pragma once
// Derived flow quantities for the result files (not used by the solution):
//   vorticity  omega = curl u, from the velocity gradient du/dx = (du/dxi) (dx/dxi)^-1 with the
//              derivatives along the grid lines by second-order central differences (one-sided,
//              first order, at the faces of the block and on the two sides of the wing slot, which
//              is not differenced across, as in the solver); exact for a linear velocity field on
//              an affinely mapped grid.
// Non-dimensional like the solver (conserved.hpp): velocity by U_inf, length by c_r, so omega is
// in U_inf / c_r.
#include <vector>

#include "fluid_node/core/grid.hpp"

namespace aero::fluid {

/// |curl u| at every node; velocity: 3 per node (u, v, w). Throws std::invalid_argument on a size
/// mismatch or a degenerate cell (det dx/dxi = 0, naming the node).
void vorticity_magnitude(const StructuredGrid& grid, const std::vector<double>& velocity, std::vector<double>& out);

}  // namespace aero::fluid
