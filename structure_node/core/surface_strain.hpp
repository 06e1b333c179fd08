#pragma once
// Strain of a deformed shell for the result files (not used by the solution): per element, at its
// centre, in the element's frame (e1 along the mean xi edge direction, n the normal of the
// diagonals' cross product, e2 = n x e1; undeformed geometry):
//   membrane strain   the Green-Lagrange strain of the mid-surface, E = (F^T F - I) / 2, with
//                     F = sum_a p_a (grad N_a)^T the deformation gradient of the bilinear
//                     interpolation of the deformed node positions p_a (3 x 2; exact for any rigid
//                     motion); components (E_xx, E_yy, gamma_xy = 2 E_xy)
//   curvature         kappa = (w_,xx, w_,yy, 2 w_,xy) from the gradient of the bilinear
//                     interpolation of the nodal rotations in the element frame, with the
//                     Kirchhoff slopes w_,x = -theta_y, w_,y = theta_x (small rotations: the
//                     rotation gradients, not the rigid rotation of the element)
//   surface strain    eps(z) = E - z kappa at z = +-t/2 (Kirchhoff-Love plate, e.g. Reddy,
//                     "Theory and Analysis of Elastic Plates and Shells", Eq. 3.3.9);
//   equivalent strain eps_eq = (2/sqrt 3) sqrt(e_xx^2 + e_yy^2 + e_xx e_yy + gamma_xy^2 / 4)
//                     (von Mises equivalent strain for an incompressible plane state), the larger
//                     of the two surfaces.
#include <vector>

#include <Eigen/Core>

#include "structure_node/core/shell_mesh.hpp"

namespace aero::structure {

struct ElementStrain {
  Eigen::Vector3d membrane = Eigen::Vector3d::Zero();   ///< (E_xx, E_yy, gamma_xy) [-]
  Eigen::Vector3d curvature = Eigen::Vector3d::Zero();  ///< (w_xx, w_yy, 2 w_xy) [1/m]
  double surface_equivalent = 0.0;                      ///< max over z = +-t/2 of eps_eq [-]
};

/// q: 6 per node (ux, uy, uz [m], theta_x, theta_y, theta_z [rad], global frame); thickness [m].
/// Throws std::invalid_argument when q does not have 6 entries a node.
std::vector<ElementStrain> element_strains(const ShellMesh& mesh, const Eigen::VectorXd& q, double thickness_m);

/// The von Mises equivalent strain of (e_xx, e_yy, gamma_xy) above.
double equivalent_strain(const Eigen::Vector3d& e);

}  // namespace aero::structure
