#pragma once
// The von Karman plate variant of the flat shell, total Lagrangian in the undeformed element
// frame (the paper's Eqs. 9-11 keeping only the products of transverse-displacement derivatives;
// von Karman 1910, e.g. Reddy, "Theory and Analysis of Elastic Plates and Shells", 2nd ed., 2007,
// Sec. 3.3):
//   eps_xx = u_x + w_x^2 / 2,  eps_yy = v_y + w_y^2 / 2,  gamma_xy = u_y + v_x + w_x w_y,
// curvatures linear (DKQ). Energy of the element:
//   Pi = 1/2 q^T K_l q + int t [ eps_L^T C eps_N + 1/2 eps_N^T C eps_N ] dA
// with K_l the linear element (shell_element.hpp: QM6 + drilling + DKQ), eps_L the linear membrane strain,
// eps_N = (w_x^2/2, w_y^2/2, w_x w_y) from the bilinear interpolation of the
// nodal w (the DKQ has no interior w field) on 2 x 2 Gauss points. eps_L is the QM6 strain with its
// incompatible modes condensed (membrane_qm6.hpp: qm6_condensed_strain, on the mean-plane
// displacements of the warping links), i.e. exactly the strain whose energy is K_l's membrane
// part, so that the membrane energy is the sum of squares 1/2 int t |eps_L + eps_N|_C^2 dA.
// (With the compatible bilinear strain in the coupling term instead, the energy would be
// 1/2 |eps_L + eps_N|^2 - 1/2 |eps_I|^2, unbounded below for large w: a spurious limit point,
// which stopped the delta wing near 0.1 psi; test VonKarmanElement.MembraneEnergyIsASumOfSquares.)
// Force and tangent are its exact first and second derivatives (tested against central
// differences).
#include "structure_node/core/element_frame.hpp"
#include "structure_node/core/element_types.hpp"
#include "structure_node/core/material.hpp"

namespace aero::structure {

/// Element-frame internal force f_l [N, N m] and tangent K_t (when != nullptr) at the
/// element-frame displacements q_l (24, DOF order of shell_element.hpp). Returns Pi [J].
double von_karman_element(const ElementFrame& frame0, const Mat24& K_local, const ShellMaterial& m, const Vec24& q_l,
                          Vec24& f_l, Mat24* K_t);

}  // namespace aero::structure
