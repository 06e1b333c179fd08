#pragma once
// Element-independent co-rotational (EICR) formulation of the flat shell element: Rankin &
// Nour-Omid, "The use of projectors to improve finite element performance", Comput. Struct. 30
// (1988); Nour-Omid & Rankin, "Finite rotation analysis and consistent linearization using
// projectors", CMAME 93 (1991); Felippa & Haugen, "A unified formulation of small-strain
// corotational finite elements: I. Theory", CMAME 194 (2005).
//
// For each element:
//  - The co-rotated frame C_n follows the element's rigid motion: it is the same best-fit frame as
//    the undeformed one (element_frame.hpp: origin at the centroid, e3 along d13 x d24, e1 along
//    the mean of edges 1-2 and 4-3), built on the current node positions x_a. The construction is
//    rotation-equivariant, so a rigid motion moves it rigidly.
//  - Deformational displacements in that frame (Felippa & Haugen, Eqs. 4.3-4.6):
//      u_d,a = R_c (x_a - c) - X_a^0            (X_a^0 node a in the undeformed element frame)
//      theta_d,a = log(R_c R_a R_0^T)           (R_a the nodal rotation, R_0 the undeformed frame)
//  - Internal energy of the small-strain element (shell_element.hpp: QM6 + DKQ, with its warping links):
//      Pi = 1/2 d^T K_l d,  f_l = K_l d.
//  - Global internal force f = B^T f_l with B = dd/dq, q = (du_a, dphi_a) the global translations
//    and spatial rotation increments (R_a <- exp(dphi_a) R_a). B contains what Felippa & Haugen
//    factor as H P T: the projector P filtering the rigid motions (B r = 0 for every infinitesimal
//    rigid motion r, tested), the frame transformation T and the rotation-log Jacobian H.
//  - Consistent tangent K = df/dq along the multiplicative update (Felippa & Haugen Eq. 5.11):
//      K = B^T K_l B                         material stiffness
//        + sum_i f_l,i d^2 d_i / dq^2        stress stiffening: the K_GR, K_GP and K_M terms
//        - 1/2 [m_a]x on each node's rotation block,
//    the last from the non-commutativity of successive spatial rotations (m_a the internal
//    moment at node a, global); it is what makes K the exact derivative of f along R <- exp(dphi) R
//    (the central-difference test) and vanishes from the assembled tangent at equilibrium without
//    applied moments.
// The first and second derivatives of d are exact (to round-off): the chain rule through the frame
// spin psi (a 9-variable jet of the frame construction) and, node by node, the rotation log
// (a 3-variable jet), see corotational_element.cpp; corotational_element_jets differentiates the
// whole kinematics with 12- and 15-variable jets (jet.hpp) instead and is the tests' oracle.
#include <array>

#include "structure_node/core/element_frame.hpp"
#include "structure_node/core/element_types.hpp"

namespace aero::structure {

/// Current configuration of one element: node positions (rows) [m] and nodal rotation matrices.
struct CorotationalNodes {
  QuadXYZ x;
  std::array<Eigen::Matrix3d, 4> R;
};

/// Deformational displacements d (24, element-frame DOF order of shell_element.hpp) [m, rad].
/// Throws std::runtime_error when a deformational rotation exceeds 90 degrees (the element frame
/// can no longer represent the element: refine the mesh).
Vec24 corotational_deformation(const ElementFrame& frame0, const CorotationalNodes& nodes);

/// Internal force (global frame) [N, N m] and, when K != nullptr, the consistent tangent.
/// K_local: the small-strain element stiffness in the undeformed element frame. Returns the
/// strain energy 1/2 d^T K_l d [J].
/// spin_correction = false leaves out the -1/2 [m_a]x terms: K is then the symmetric part of the
/// consistent tangent (for the CHOLMOD solves; exact at equilibrium without applied moments).
double corotational_element(const ElementFrame& frame0, const Mat24& K_local, const CorotationalNodes& nodes,
                            Vec24& f, Mat24* K, Mat24* B = nullptr, bool spin_correction = true);

/// The same element with every derivative from second-order jets over all 12 + 3 variables
/// (the straightforward implementation, about ten times slower): the oracle of the tests.
double corotational_element_jets(const ElementFrame& frame0, const Mat24& K_local, const CorotationalNodes& nodes,
                                 Vec24& f, Mat24* K, Mat24* B = nullptr, bool spin_correction = true);

}  // namespace aero::structure
