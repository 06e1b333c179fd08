#pragma once
// The flat four-node shell element, six DOFs a node: QM6 membrane with drilling penalty
// (membrane_qm6.hpp) + DKQ bending (plate_dkq.hpp), uncoupled in the element frame (flat facet);
// membrane-bending coupling of curved shells arises from the facets' orientations in assembly.
//
// Warped quads: the element is formed on the projection of its nodes to the mean plane
// (element_frame.hpp) and connected to the actual nodes by rigid links of length h_a along e3
// (the warping correction of MacNeal, "A simple quadrilateral shell element", Comput. Struct. 8,
// 1978; also Taylor, IJNME 1987):  u_projected = u_actual - h_a (theta x e3), so rigid motions of a
// warped element stay strain-free.
//
// Call order for one element (what part 2's co-rotation reuses): frame = flat_element_frame(X);
// K_l = shell_local_stiffness(frame, ...) (element frame, with the warping links);
// K_g = to_global(frame, K_l). Internal force in the element frame: f_l = K_l u_l.
#include "structure_node/core/element_frame.hpp"
#include "structure_node/core/element_types.hpp"
#include "structure_node/core/material.hpp"

namespace aero::structure {

enum class MassKind { consistent,
                      lumped };

struct ShellElementOptions {
  double drilling_factor = 1.0e-3;  ///< alpha in gamma = alpha G t of the drilling penalty [-]
  MassKind mass = MassKind::consistent;
};

/// Stiffness of the flat element in the element frame, 24 x 24, including the warping links.
Mat24 shell_local_stiffness(const ElementFrame& frame, const ShellMaterial& m, const ShellElementOptions& opt);

/// Mass in the element frame, 24 x 24 [kg, kg m, kg m^2].
/// consistent: rho t int N_a N_b dA on u, v, w (bilinear N) and rotary inertia
///   rho t^3/12 int (beta_x^2 + beta_y^2) dA with the DKQ rotation fields; the drilling rotation
///   gets rho t^3/12 int N_a N_b dA so that M is positive definite.
/// lumped: row sums int N_a dA times rho t (translations) and rho t^3/12 (each rotation), diagonal.
Mat24 shell_local_mass(const ElementFrame& frame, const ShellMaterial& m, MassKind kind);

/// Element-frame -> global: K_g = T^T K_l T with T = diag(R, ..., R) (8 blocks of 3).
Mat24 to_global(const ElementFrame& frame, const Mat24& K_local);
/// Global element vector -> element frame: u_l = T u_g.
Vec24 to_local(const ElementFrame& frame, const Vec24& u_global);

/// Index of the membrane DOF (u, v, theta_z) slot s = 0..2 of node a in the 24-vector.
constexpr int membrane_dof(int a, int s) { return 6 * a + (s == 2 ? 5 : s); }
/// Index of the bending DOF (w, theta_x, theta_y) slot s = 0..2 of node a in the 24-vector.
constexpr int bending_dof(int a, int s) { return 6 * a + 2 + s; }

}  // namespace aero::structure
