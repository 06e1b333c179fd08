#pragma once
// The structure's initial condition from [structure] initial_condition:
//   rest                at rest, undeformed
//   first_bending_mode  undeformed, with a velocity in the shape of the lowest vibration mode of
//                       the linear model (the paper's start of the LCO runs: Attar & Gordnier
//                       2005, "an initial velocity in the first bending mode"), scaled so that the
//                       largest nodal transverse velocity |v_z| is |initial_velocity_m_s|, +z at
//                       that node when it is positive, -z when negative (the mirrored release).
#include <string>

#include <Eigen/Core>

#include "common/config/structure_section.hpp"
#include "structure_node/core/linear_shell_model.hpp"

namespace aero::structure {

struct InitialCondition {
  Eigen::VectorXd v0;              ///< initial velocity over the free DOFs [m/s, rad/s]; empty: at rest
  Eigen::VectorXd mode;            ///< first_bending_mode: the mass-normalised mode shape (free DOFs)
  double mode_frequency_hz = 0.0;  ///< its frequency [Hz]
  int max_node = -1;               ///< the node of the largest |v_z|
  [[nodiscard]] const Eigen::VectorXd* velocity() const { return v0.size() ? &v0 : nullptr; }
};

/// Builds the initial condition of `s` for `model` with mass matrix `M` (pattern of the model);
/// logs the mode's frequency. Throws std::runtime_error when the modal solve fails.
InitialCondition initial_condition(const config::StructureSection& s, const LinearShellModel& model,
                                   const SparseMatrix& M);

}  // namespace aero::structure
