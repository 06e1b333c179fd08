#pragma once
// Membrane part of the flat shell: the QM6 incompatible-mode quadrilateral with a drilling
// rotation penalty.
//
// QM6: Wilson, Taylor, Doherty & Ghaboussi (1973) incompatible modes (1 - xi^2), (1 - eta^2) for u
// and v, with the derivatives of the incompatible modes evaluated with the centre Jacobian J0 and
// scaled by det J0 / det J (Taylor, Beresford & Wilson, IJNME 10, 1976) so that the element passes
// the constant-strain patch test on distorted meshes; the four internal parameters are condensed
// statically.
//
// Drilling: the penalty of Hughes & Brezzi (CMAME 72, 1989), energy
//   Pi_d = 1/2 gamma int_A (theta_z - omega)^2 dA,   omega = (v_x - u_y) / 2,
// with theta_z bilinear, omega from the bilinear (compatible) displacements, 2 x 2 Gauss points and
// gamma = alpha G t (alpha the small drilling stiffness factor of the paper). Rigid in-plane
// rotation (theta_z = omega) costs nothing; any other drilling motion is resisted.
#include "element_types.hpp"

namespace aero::structure {

/// Membrane stiffness in the element frame over (u_a, v_a, theta_z,a), a = 0..3, 12 x 12
/// [N/m, N/rad, N m/rad]. C: plane-stress matrix [Pa]; t [m]; G shear modulus [Pa];
/// drilling_factor alpha [-].
Mat12 qm6_drilling_membrane_stiffness(const QuadXY& xy, const Eigen::Matrix3d& C, double t, double G,
                                      double drilling_factor);

}  // namespace aero::structure
