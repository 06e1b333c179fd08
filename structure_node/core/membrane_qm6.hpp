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
#include <array>

#include "structure_node/core/element_types.hpp"

namespace aero::structure {

/// Membrane stiffness in the element frame over (u_a, v_a, theta_z,a), a = 0..3, 12 x 12
/// [N/m, N/rad, N m/rad]. C: plane-stress matrix [Pa]; t [m]; G shear modulus [Pa];
/// drilling_factor alpha [-].
Mat12 qm6_drilling_membrane_stiffness(const QuadXY& xy, const Eigen::Matrix3d& C, double t, double G,
                                      double drilling_factor);

/// Membrane strain operators of the condensed QM6 element at the 2 x 2 Gauss points (order: xi
/// from -, eta from - fastest, as in qm6_drilling_membrane_stiffness): eps_g = B_g (u_1, v_1, ...,
/// u_4, v_4), eps = (u_x, v_y, u_y + v_x), with the incompatible-mode parameters eliminated as
/// the condensation does (alpha = -K_ii^-1 K_ic u), so that sum_g t det J_g B_g^T C B_g is exactly
/// the condensed membrane stiffness. Used where a nonlinear strain is added to the membrane strain
/// (von_karman_element.hpp): the energy then stays 1/2 int t |eps + eps_N|_C^2 dA, a sum of squares.
/// detJ receives det J at the Gauss points [m^2].
std::array<Eigen::Matrix<double, 3, 8>, 4> qm6_condensed_strain(const QuadXY& xy, const Eigen::Matrix3d& C,
                                                                Eigen::Vector4d& detJ);

}  // namespace aero::structure
