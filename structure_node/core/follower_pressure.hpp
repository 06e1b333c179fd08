#pragma once
// Pressure as a follower load: a uniform pressure jump p [Pa] acting normal to the current
// (bilinear) surface of the element, nodal forces (consistent, no nodal moments)
//   f_a = p int N_a (x_xi x x_eta) dxi deta          (2 x 2 Gauss points)
// and their derivative with respect to the current node positions, the load stiffness
//   df_a/dx_b = p int N_a ( N_b,eta [x_xi]x - N_b,xi [x_eta]x ) dxi deta,
// unsymmetric in general (Hibbitt, "Some follower forces and load stiffness", IJNME 14, 1979;
// Schweizerhof & Ramm, Comput. Struct. 18, 1984). The nodes are counter-clockwise about the
// normal on which p acts (p > 0 pushes the flat wing in +z).
#include "structure_node/core/element_types.hpp"

namespace aero::structure {

/// Nodal forces (translations of the 24-vector; rotation entries zero) [N] and, when dfdx !=
/// nullptr, df/dx on the translation rows/columns (rotation rows/columns zero) [N/m].
void follower_pressure(const QuadXYZ& x, double p_pa, Vec24& f, Mat24* dfdx);
/// The same with a pressure field interpolated bilinearly from nodal values p_a [Pa]
/// (p(xi, eta) = sum_b N_b p_b: the coupler's pressure jump at the interface nodes).
void follower_pressure(const QuadXYZ& x, const Eigen::Vector4d& p_nodes_pa, Vec24& f, Mat24* dfdx);

}  // namespace aero::structure
