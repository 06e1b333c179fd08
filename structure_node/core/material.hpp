#pragma once
// Isotropic linear elastic shell material: Young's modulus, Poisson's ratio, thickness, density.
#include <Eigen/Core>

namespace aero::structure {

struct ShellMaterial {
  double youngs_modulus_pa = 0.0;  ///< E [Pa]
  double poisson_ratio = 0.0;      ///< nu [-], in (-1, 0.5)
  double thickness_m = 0.0;        ///< t [m]
  double density_kg_m3 = 0.0;      ///< rho [kg/m^3]

  /// Shear modulus G = E / (2 (1 + nu)) [Pa].
  [[nodiscard]] double shear_modulus_pa() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)); }
  /// Plate flexural rigidity D = E t^3 / (12 (1 - nu^2)) [N m].
  [[nodiscard]] double flexural_rigidity_nm() const;
  /// Throws std::invalid_argument naming the value when E <= 0, nu outside (-1, 0.5), t <= 0 or
  /// rho <= 0 (or any value is not finite).
  void validate() const;
};

/// Plane-stress elasticity matrix C [Pa] relating (eps_xx, eps_yy, gamma_xy) to
/// (sig_xx, sig_yy, tau_xy):  C = E/(1-nu^2) [[1, nu, 0], [nu, 1, 0], [0, 0, (1-nu)/2]].
Eigen::Matrix3d plane_stress_matrix(const ShellMaterial& m);

}  // namespace aero::structure
