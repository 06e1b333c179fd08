#include "structure_node/core/material.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aero::structure {

double ShellMaterial::flexural_rigidity_nm() const {
  const double t = thickness_m;
  return youngs_modulus_pa * t * t * t / (12.0 * (1.0 - poisson_ratio * poisson_ratio));
}

void ShellMaterial::validate() const {
  auto fail = [](const char* what, double v, const char* need) {
    std::ostringstream o;
    o << "shell material: " << what << " = " << v << " is invalid; it must be " << need;
    throw std::invalid_argument(o.str());
  };
  if (!std::isfinite(youngs_modulus_pa) || youngs_modulus_pa <= 0.0) fail("Young's modulus E [Pa]", youngs_modulus_pa, "> 0");
  if (!std::isfinite(poisson_ratio) || poisson_ratio <= -1.0 || poisson_ratio >= 0.5)
    fail("Poisson's ratio nu [-]", poisson_ratio, "in (-1, 0.5)");
  if (!std::isfinite(thickness_m) || thickness_m <= 0.0) fail("thickness t [m]", thickness_m, "> 0");
  if (!std::isfinite(density_kg_m3) || density_kg_m3 <= 0.0) fail("density rho [kg/m^3]", density_kg_m3, "> 0");
}

Eigen::Matrix3d plane_stress_matrix(const ShellMaterial& m) {
  const double nu = m.poisson_ratio;
  const double c = m.youngs_modulus_pa / (1.0 - nu * nu);
  Eigen::Matrix3d C;
  C << c, c * nu, 0.0, c * nu, c, 0.0, 0.0, 0.0, c * 0.5 * (1.0 - nu);
  return C;
}

}  // namespace aero::structure
