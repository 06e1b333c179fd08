#pragma once
// The coarse delta wing of configs/delta_wing_coarse.toml for the structure tests: matched 21 x 17
// mesh, 320 elements, the steel plate of the case (E 30e6 psi, nu 0.25, t 0.035 in, rho 0.283
// lbm/in^3), clamped root.
#include "common/geometry/wing_planform.hpp"
#include "structure_node/core/linear_shell_model.hpp"

namespace aero::structure::test {

inline LinearShellModel coarse_wing() {
  const aero::geometry::CroppedDeltaPlanform planform;
  const aero::geometry::SurfaceDistribution dist{21, 17, 0.5, 0.5};
  return LinearShellModel::clamped(matched_wing_mesh(planform, dist), ShellMaterial{2.0684271e11, 0.25, 8.89e-4, 7833.49},
                                   {});
}

}  // namespace aero::structure::test
