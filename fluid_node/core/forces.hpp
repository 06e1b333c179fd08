#pragma once
// Surface pressure and integrated aerodynamic coefficients on the wall boundaries.
#include <vector>

#include "fluid_node/core/block_decomposition.hpp"

#include "fluid_node/core/euler_solver.hpp"

namespace aero::fluid {

/// Reference quantities for the coefficients (non-dimensional: root chord or airfoil chord = 1).
struct ForceReference {
  double area = 1.0;                                   ///< reference area S [c^2]
  double length = 1.0;                                 ///< reference length for the moment [c]
  std::array<double, 3> moment_point{0.25, 0.0, 0.0};  ///< moment reference point [c]
};

/// Force and moment coefficients: C_L and C_D in the x-z plane with respect to the free-stream
/// direction (alpha), C_m the pitching moment about +y (nose up positive), all over q_inf S.
struct ForceCoefficients {
  double cl = 0, cd = 0, cm = 0;
  std::array<double, 3> cf{0, 0, 0};  ///< force coefficient vector in x, y, z
};

/// Integrates p - p_inf over every slip-wall face patch and both faces of the wing slot
/// (quadrilateral vector areas, corner-averaged pressure).
ForceCoefficients integrate_forces(const EulerSolver& s, const ForceReference& ref);

/// The nodes integrate_forces reads (state and coordinates): the slip-wall face patches and the two
/// wing slot planes over the planform, as index boxes of g. A decomposed grid gathers only these
/// for the forces.
std::vector<IndexBox> force_surface_boxes(const StructuredGrid& g);

/// Pressure coefficient Cp = (p - p_inf) / q_inf on the wing slot planes, j-major over the
/// planform nodes (index (j - j0) * (i1 - i0 + 1) + (i - i0)), same order as wing_surface_points.
struct SlotSurfacePressure {
  int n_chord = 0, n_span = 0;
  std::vector<double> cp_lower, cp_upper;
  /// Pressure jump (lower minus upper) divided by q_inf: Cp_lower - Cp_upper.
  [[nodiscard]] std::vector<double> jump() const;
};
SlotSurfacePressure slot_surface_pressure(const EulerSolver& s);

/// Generalized aerodynamic force of a wing-surface shape phi (a structural mode, 3 values per
/// wing-surface point in the j-major order of wing_surface_points, in any unit):
///   Q = sum over both slot faces and their quads of f_quad . phi_quad,
/// f_quad = (p - p_inf) A_quad the pressure force on the body (non-dimensional: p / (rho U^2),
/// A / c_r^2, as integrate_forces), phi_quad the mean of phi at the quad's four corners. Equals the
/// integral of the pressure jump (lower minus upper) times phi_z over the planform for a flat wing.
/// Multiply by rho_inf U_inf^2 c_r^2 for [N x unit of phi]. Throws std::invalid_argument without a
/// slot or with a wrong size.
double generalized_force(const EulerSolver& s, const std::vector<double>& phi);

/// Reference area of the wing slot planform (sum of the lower-plane face areas) [c_r^2].
double slot_planform_area(const StructuredGrid& g);

}  // namespace aero::fluid
