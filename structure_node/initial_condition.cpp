#include "structure_node/initial_condition.hpp"

#include <cmath>

#include "common/log/log.hpp"
#include "structure_node/core/modal_analysis.hpp"

namespace aero::structure {

InitialCondition initial_condition(const config::StructureSection& s, const LinearShellModel& model,
                                   const SparseMatrix& M) {
  InitialCondition ic;
  if (s.initial_condition == "rest") {
    log::info("initial condition: at rest, undeformed");
    return ic;
  }
  // first_bending_mode: the lowest eigenpair of K phi = omega^2 M phi (shift below zero: K - sigma M
  // is positive definite), phi^T M phi = 1.
  SparseMatrix K = model.make_matrix();
  model.assemble_stiffness(K);
  const Modes modes = lowest_modes(K, M, 1, -1.0);
  ic.mode = modes.phi.col(0);
  ic.mode_frequency_hz = modes.frequencies_hz()[0];
  const DofMap& dofs = model.dofs();
  double peak = 0.0;
  for (int v = 0; v < model.mesh().n_nodes(); ++v) {
    const int e = dofs.equation(v, 2);
    if (e >= 0 && std::abs(ic.mode(e)) > std::abs(peak)) {
      peak = ic.mode(e);
      ic.max_node = v;
    }
  }
  if (peak == 0.0) throw std::runtime_error("first_bending_mode: the lowest mode has no transverse motion");
  const Eigen::Vector3d x = model.mesh().nodes_m[ic.max_node];
  log::info("initial condition: velocity in the lowest mode of the linear model, ", ic.mode_frequency_hz,
            " Hz, largest transverse velocity ", s.initial_velocity_m_s, " m/s at node ", ic.max_node, " (", x.x(),
            ", ", x.y(), ", ", x.z(), ") m");
  if (s.initial_velocity_m_s == 0.0) {
    log::warn("[structure] initial_condition = \"first_bending_mode\" with initial_velocity_m_s = 0: starting at rest");
    return ic;
  }
  ic.v0 = (s.initial_velocity_m_s / peak) * ic.mode;
  return ic;
}

}  // namespace aero::structure
