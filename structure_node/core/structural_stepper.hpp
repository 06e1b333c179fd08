#pragma once
// The structure's side of a partitioned coupling, free of any transport: what the bus node does
// on the coupler's commands (docs/protocol.md), so that it can be tested alone.
//   subiterate(dt, p)  solve step n+1 from the committed state n under the pressure jump p at the
//                      mesh nodes [Pa] (following the surface); any number of times per step
//   commit()           the last subiteration's state becomes the committed state
//   committed()/restore(d)  the committed state, to be saved and restored exactly (the node
//                      writes it to its checkpoint file; the core does no file I/O)
// With full Newton from the committed state, identical loads give bitwise identical answers.
// Two options make a subiteration depend on the ones before it in the step, within the Newton
// tolerance: modified Newton (NewtonOptions::reuse_factorization: it starts from the
// factorization the previous solve ended with) and NewtonOptions::warm_start (it starts from the
// previous subiteration's answer). After checkpointed() or restore() the next subiteration
// factors the tangent at the committed state and Newton's convergence test starts with no
// remembered energy scale, so a run restarted from a checkpoint repeats the uninterrupted run
// exactly.
// Throws std::runtime_error when Newton fails or the solution is not finite (the bus node then
// reports the failure and the coupler aborts).
#include <string>

#include "structure_node/core/newmark.hpp"

namespace aero::structure {

struct StepStatus {
  int newton_iterations = 0;
  double residual_n = 0.0;       ///< final force residual [N]
  int factorizations = 0;        ///< numeric factorizations of the tangent [-]
  double assembly_s = 0.0;       ///< wall time of Newton's residual and tangent assembly [s]
  double factorization_s = 0.0;  ///< of its factorizations [s]
  double solve_s = 0.0;          ///< of its triangular solves [s]
};

class StructuralStepper {
 public:
  /// `M`: the assembled mass matrix (pattern of the model). v0: initial velocity (free DOFs) or
  /// nullptr for rest.
  /// `scheme`: the time integration (newmark.hpp; average-acceleration Newmark by default).
  StructuralStepper(const NonlinearShellModel& model, const SparseMatrix& M, double rayleigh_alpha,
                    double rayleigh_beta, NewtonOptions newton, const Eigen::VectorXd* v0 = nullptr,
                    TimeIntegration scheme = TimeIntegration::average_acceleration());

  StepStatus subiterate(double dt_s, const Eigen::VectorXd& pressure_jump_pa);
  void commit();
  /// Makes `d` (a committed state of this model, e.g. read from a checkpoint) the committed state.
  /// Throws std::invalid_argument when its sizes are not this model's.
  void restore(const DynamicState& d);
  /// Call once the committed state is checkpointed: forgets the kept factorization and Newton's
  /// energy scale (neither is in the checkpoint), so that the run goes on exactly as one
  /// restored from it would.
  void checkpointed() { newmark_.forget_newton_history(); }

  /// Node displacements (3 a node, global) [m] and rotation vectors (3 a node) [rad] of the last
  /// subiteration (or of the committed state before any).
  void nodal_motion(Eigen::VectorXd& translation_m, Eigen::VectorXd& rotation_rad) const;
  [[nodiscard]] const DynamicState& committed() const { return committed_; }
  [[nodiscard]] const DynamicState& trial() const { return trial_; }

 private:
  const NonlinearShellModel& model_;
  NewmarkIntegrator newmark_;
  DynamicState committed_, trial_;
  Eigen::VectorXd increment_;  ///< trial_'s Newmark increment over committed_ (free DOFs)
  bool follower_stiffness_, warm_start_;
  bool trial_of_this_step_ = false;  ///< trial_ is an answer of the step being subiterated
};

}  // namespace aero::structure
