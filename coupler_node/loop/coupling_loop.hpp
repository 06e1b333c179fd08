#pragma once
// The coupler's time-stepping loop (docs/coupling.md section 5): for each time step n+1,
//   x_0 = predictor                                   (structure interface translations [m])
//   for k = 1, 2, ...:
//     d_f = H_sf x_k                                  (map to the fluid points, consistent)
//     p_f = FLUID(d_f)                                (pressure jump at the fluid points [Pa])
//     p_s = H_fs p_f                                  (map to the structure nodes, consistent)
//     x~_k = STRUCTURE(p_s)                           (structure interface translations [m])
//     decide(criterion, k, |x~_k - x_k|)              (converged / max reached / not finite)
//     x_{k+1} = acceleration(x_k, x~_k)
//   COMMIT; predictor <- x~_k; history line; CHECKPOINT every checkpoint_interval steps
// A restart (docs/coupling.md section 6) continues from a CouplingLoopState taken after a
// committed step: a new loop given it by restore() computes what the old one would have.
// It knows nothing of DDS or files: the two solvers and the commit/checkpoint are the
// `CoupledSolvers` callbacks (the bus implements them with the DDS exchanges; the tests with an
// analytic model), and what happens is reported to a `LoopObserver` (the run folder's files).
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <vector>

#include "coupler_node/core/acceleration/acceleration.hpp"
#include "coupler_node/core/acceleration/iqn_ils.hpp"
#include "coupler_node/core/acceleration/predictor.hpp"
#include "coupler_node/core/convergence/convergence_criterion.hpp"
#include "coupler_node/core/mapping/interface_mapping.hpp"
#include "common/error/failure.hpp"

namespace aero::coupler {

/// What the fluid returns for one subiteration.
struct FluidAnswer {
  Eigen::VectorXd pressure_jump_pa;  ///< p_lower - p_upper at each fluid point [Pa] (nf)
  double residual = 0.0;             ///< the fluid's own subiteration residual [-] (reported)
  int iterations = 0;                ///< the fluid's pseudo-time iterations [-] (reported)
};

/// What the structure returns for one subiteration.
struct StructureAnswer {
  Eigen::VectorXd translation_m;  ///< (ux0, uy0, uz0, ux1, ...) at each structure node [m] (3 ns)
  double residual = 0.0;          ///< the structure's Newton residual [-] (reported)
  int newton_iterations = 0;      ///< Newton iterations of this solve [-]
};

/// The two solvers and the step bookkeeping, as seen by the loop. Each may throw; the loop
/// lets the exception through (the caller aborts the run).
struct CoupledSolvers {
  /// Fluid subiteration (step, k, t) with the fluid-point translations d_f (nf x 3) [m].
  std::function<FluidAnswer(int step, int subiteration, double time_s, const Eigen::MatrixXd& d_fluid_m)> fluid;
  /// Structure subiteration (step, k, t) with the pressure jump at the structure nodes (ns) [Pa].
  std::function<StructureAnswer(int step, int subiteration, double time_s, const Eigen::VectorXd& p_structure_pa)>
      structure;
  /// Both nodes commit their state of the last subiteration of `step`.
  std::function<void(int step, double time_s)> commit;
  /// Both nodes write a checkpoint after `step` (may be empty when checkpoint_interval is 0).
  /// Called after the step's history line (LoopObserver::on_step), with state() at that step.
  std::function<void(int step, double time_s)> checkpoint;
};

enum class AccelerationKind { kConstant,
                              kAitken,
                              kIqnIls };
enum class OnMaxSubiterations { kContinue,
                                kStop };

struct LoopOptions {
  double dt_s = 1.0e-4;            ///< time step [s]
  ConvergenceCriterion criterion;  ///< tolerances [-], [m]; min/max subiterations
  OnMaxSubiterations on_max = OnMaxSubiterations::kContinue;
  AccelerationKind acceleration = AccelerationKind::kIqnIls;
  double relaxation = 0.5;              ///< omega (constant), omega_0 (Aitken, IQN-ILS) [-]
  double aitken_max_relaxation = 10.0;  ///< |omega| bound of Aitken [-]
  int iqn_reuse_steps = 2;              ///< [-]
  double iqn_filter_epsilon = 1.0e-6;   ///< [-]
  int iqn_max_columns = 100;            ///< [-]
  int predictor_order = 1;              ///< 0, 1, 2
  int checkpoint_interval = 0;          ///< [steps]; 0: never
};

/// One subiteration, for iterations.log.
struct SubiterationRecord {
  int step = 0, subiteration = 0;
  double time_s = 0.0;
  ResidualNorms norms;  ///< interface residual |x~ - x| [m], [-]
  SubiterationDecision decision = SubiterationDecision::kContinue;
  double fluid_residual = 0.0;
  int fluid_iterations = 0;
  double structure_residual = 0.0;
  int newton_iterations = 0;
};

/// One committed step, for history.csv and the progress line.
struct StepRecord {
  int step = 0;
  double time_s = 0.0;
  Eigen::Vector3d tip_displacement_m = Eigen::Vector3d::Zero();  ///< trailing-edge tip node [m]
  int subiterations = 0;
  bool converged = false;       ///< false: max subiterations reached, continued
  ResidualNorms norms;          ///< of the last subiteration
  double fluid_residual = 0.0;  ///< of the last subiteration
  int newton_iterations = 0;    ///< sum over the step's subiterations
  int fluid_iterations = 0;     ///< the fluid's Newton-like subiterations, summed over the step
  bool checkpointed = false;
  double mapping_s = 0.0;  ///< wall time of the step's mappings [s] (step_timing.hpp)
};

class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  virtual void on_subiteration(const SubiterationRecord& r) = 0;
  virtual void on_step(const StepRecord& r) = 0;
};

/// Everything the loop carries from one committed step to the next (a restart file's content):
/// a loop restored with it continues bitwise as the loop it was taken from.
struct CouplingLoopState {
  int step = 0;                                               ///< the last committed step [-]
  AccelerationKind acceleration = AccelerationKind::kIqnIls;  ///< of the loop it came from
  Eigen::VectorXd committed;                                  ///< that step's interface translations (3 ns) [m]
  std::vector<Eigen::VectorXd> predictor_history;             ///< converged steps, newest first (<= 3) [m]
  double aitken_omega = 0.0;                                  ///< Aitken's last factor [-] (each step restarts from omega_0)
  IqnReuseColumns iqn;                                        ///< IQN-ILS reuse columns (empty for the others)
  long total_subiterations = 0;
  int steps_done = 0, unconverged_steps = 0, max_subiterations_used = 0;
};

/// Thrown when the coupled solution diverged (non-finite residual) or, with on_max = kStop,
/// when a step did not converge within max_subiterations. The message names the step and the
/// residuals.
class CouplingFailure : public Failure {
 public:
  explicit CouplingFailure(const std::string& what) : Failure(ExitCode::numerical, what) {}
};

/// The acceleration named by `options` (throws std::invalid_argument on bad parameters).
std::unique_ptr<Acceleration> make_acceleration(const LoopOptions& options);

/// Index of the trailing-edge tip node: the largest y (the tip), and among the nodes within
/// 1e-9 of the span of it, the largest x (the trailing edge). Throws on an empty mesh.
Eigen::Index trailing_edge_tip(const PointMatrix& points);

class CouplingLoop {
 public:
  /// structure_to_fluid: consistent map ns -> nf; fluid_to_structure: consistent map nf -> ns.
  /// The references must outlive the loop. x0_m: the interface translations of the initial state
  /// (3 ns) [m], e.g. zero for the undeformed wing. Throws std::invalid_argument on bad options
  /// or mismatched sizes.
  CouplingLoop(const LoopOptions& options, const InterfaceMapping& structure_to_fluid,
               const InterfaceMapping& fluid_to_structure, Eigen::Index tip_node, const Eigen::VectorXd& x0_m,
               CoupledSolvers solvers, LoopObserver* observer);

  /// Runs time step `step` (1-based, t = step dt) to its commit and returns its record.
  StepRecord run_step(int step);
  /// Runs steps first..last.
  void run(int first_step, int last_step);

  /// The state after the last committed step (or the initial state before any).
  [[nodiscard]] CouplingLoopState state() const;
  /// Continues from `s` (taken from a loop of the same options and meshes): the next step to
  /// run is s.step + 1. Throws std::invalid_argument naming what does not fit (sizes, kind).
  void restore(const CouplingLoopState& s);
  /// The last committed step (0 before any).
  [[nodiscard]] int last_step() const { return last_step_; }

  [[nodiscard]] const Acceleration& acceleration() const { return *acceleration_; }
  [[nodiscard]] long total_subiterations() const { return total_subiterations_; }
  [[nodiscard]] int steps_done() const { return steps_done_; }
  [[nodiscard]] int unconverged_steps() const { return unconverged_steps_; }
  [[nodiscard]] int max_subiterations_used() const { return max_used_; }
  /// The fluid's and the structure's inner iterations summed over the steps run by this loop
  /// object (not carried across a restart) [-].
  [[nodiscard]] long fluid_iterations_run() const { return fluid_iterations_run_; }
  [[nodiscard]] long newton_iterations_run() const { return newton_iterations_run_; }
  [[nodiscard]] int steps_run() const { return steps_run_; }
  /// The committed interface translations of the last step (3 ns) [m].
  [[nodiscard]] const Eigen::VectorXd& committed() const { return committed_; }

 private:
  LoopOptions options_;
  const InterfaceMapping& s2f_;
  const InterfaceMapping& f2s_;
  Eigen::Index tip_;
  CoupledSolvers solvers_;
  LoopObserver* observer_;
  std::unique_ptr<Acceleration> acceleration_;
  Predictor predictor_;
  Eigen::VectorXd committed_;
  long total_subiterations_ = 0;
  int steps_done_ = 0, unconverged_steps_ = 0, max_used_ = 0;
  int last_step_ = 0;
  long fluid_iterations_run_ = 0, newton_iterations_run_ = 0;
  int steps_run_ = 0;
};

const char* to_string(SubiterationDecision d);

}  // namespace aero::coupler
