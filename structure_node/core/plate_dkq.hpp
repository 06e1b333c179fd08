#pragma once
// Bending part of the flat shell: the discrete Kirchhoff quadrilateral (DKQ) of Batoz & Tahar,
// "Evaluation of a new quadrilateral thin plate bending element", IJNME 18 (1982) 1655-1677.
//
// Element-frame bending DOFs (w_a, theta_x,a, theta_y,a), a = 0..3, [m, rad, rad].
// Normal rotations beta_x = theta_y = -w_x, beta_y = -theta_x = -w_y (Batoz & Tahar, eq. 2).
// beta_x, beta_y are interpolated with the eight-node serendipity functions over the corners and the
// edge midpoints k (eq. 6); the midpoint values are eliminated by the discrete Kirchhoff constraints
// along each edge i -> j of length l, tangent s = (C, S), normal n = (S, -C) (eqs. 8-10):
//   w cubic along the edge and gamma_sz = w_s + beta_s = 0 at the corners and the midpoint:
//     beta_s,k = -3 (w_j - w_i) / (2 l) - (beta_s,i + beta_s,j) / 4
//   beta_n linear along the edge:  beta_n,k = (beta_n,i + beta_n,j) / 2,
// which is the explicit H_x, H_y of eq. 12 written through the edge transformation.
// Curvatures kappa = (beta_x,x, beta_y,y, beta_x,y + beta_y,x); K = int B^T D_b B dA on 2 x 2 Gauss points.
#include "structure_node/core/element_types.hpp"

namespace aero::structure {

/// The DKQ rotation interpolation of one element: beta_x(xi, eta) = N8(xi, eta) Ax q,
/// beta_y = N8 Ay q, with q the 12 bending DOFs and N8 the serendipity functions (corners 0..3,
/// midpoints of edges 01, 12, 23, 30).
struct DkqInterpolation {
  Eigen::Matrix<double, 8, 12> Ax;  ///< beta_x at the 8 serendipity nodes [rad per DOF]
  Eigen::Matrix<double, 8, 12> Ay;  ///< beta_y at the 8 serendipity nodes
};

DkqInterpolation dkq_interpolation(const QuadXY& xy);

/// Serendipity functions and their natural derivatives at (xi, eta).
void serendipity8(double xi, double eta, Eigen::Matrix<double, 1, 8>& N, Eigen::Matrix<double, 2, 8>& dN_nat);

/// DKQ bending stiffness in the element frame, 12 x 12. Db = t^3/12 C [N m].
Mat12 dkq_stiffness(const QuadXY& xy, const Eigen::Matrix3d& Db);

/// DKQ curvature matrix B (3 x 12) at (xi, eta): kappa = B q [1/m].
Eigen::Matrix<double, 3, 12> dkq_curvature_matrix(const QuadXY& xy, const DkqInterpolation& h, double xi, double eta);

}  // namespace aero::structure
