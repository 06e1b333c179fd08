#include "coupler_node/loop/coupling_loop.hpp"

#include <cmath>
#include <sstream>

#include "common/timing/timing_record.hpp"

#include "coupler_node/core/acceleration/aitken_relaxation.hpp"
#include "coupler_node/core/acceleration/constant_relaxation.hpp"
#include "coupler_node/core/acceleration/iqn_ils.hpp"

namespace aero::coupler {

const char* to_string(SubiterationDecision d) {
  switch (d) {
    case SubiterationDecision::kContinue: return "continue";
    case SubiterationDecision::kConverged: return "converged";
    case SubiterationDecision::kMaxReached: return "max-reached";
    case SubiterationDecision::kNotFinite: return "not-finite";
  }
  return "?";
}

std::unique_ptr<Acceleration> make_acceleration(const LoopOptions& o) {
  switch (o.acceleration) {
    case AccelerationKind::kConstant: return std::make_unique<ConstantRelaxation>(o.relaxation);
    case AccelerationKind::kAitken: return std::make_unique<AitkenRelaxation>(o.relaxation, o.aitken_max_relaxation);
    case AccelerationKind::kIqnIls:
      return std::make_unique<IqnIls>(
          IqnIlsOptions{o.relaxation, o.iqn_reuse_steps, o.iqn_filter_epsilon, o.iqn_max_columns});
  }
  throw std::invalid_argument("make_acceleration: unknown acceleration kind");
}

Eigen::Index trailing_edge_tip(const PointMatrix& p) {
  if (p.rows() == 0) throw std::invalid_argument("trailing_edge_tip: the structure interface mesh has no nodes");
  const double y_max = p.col(1).maxCoeff();
  const double span = std::max(y_max - p.col(1).minCoeff(), 1e-300);
  Eigen::Index best = -1;
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    if (p(i, 1) >= y_max - 1e-9 * span && (best < 0 || p(i, 0) > p(best, 0))) best = i;
  return best;
}

CouplingLoop::CouplingLoop(const LoopOptions& options, const InterfaceMapping& structure_to_fluid,
                           const InterfaceMapping& fluid_to_structure, Eigen::Index tip_node,
                           const Eigen::VectorXd& x0_m, CoupledSolvers solvers, LoopObserver* observer)
    : options_(options),
      s2f_(structure_to_fluid),
      f2s_(fluid_to_structure),
      tip_(tip_node),
      solvers_(std::move(solvers)),
      observer_(observer),
      acceleration_(make_acceleration(options)),
      predictor_(options.predictor_order),
      committed_(x0_m) {
  options_.criterion.validate();
  if (!(options_.dt_s > 0.0)) throw std::invalid_argument("CouplingLoop: dt_s must be > 0");
  const Eigen::Index ns = s2f_.source_size();
  if (f2s_.target_size() != ns || f2s_.source_size() != s2f_.target_size())
    throw std::invalid_argument("CouplingLoop: the two mappings do not join the same meshes");
  if (x0_m.size() != 3 * ns)
    throw std::invalid_argument("CouplingLoop: initial translations have " + std::to_string(x0_m.size()) +
                                " entries, expected 3 x " + std::to_string(ns));
  if (tip_ < 0 || tip_ >= ns) throw std::invalid_argument("CouplingLoop: tip node out of range");
  if (!solvers_.fluid || !solvers_.structure || !solvers_.commit)
    throw std::invalid_argument("CouplingLoop: fluid, structure and commit callbacks are required");
  if (options_.checkpoint_interval > 0 && !solvers_.checkpoint)
    throw std::invalid_argument("CouplingLoop: checkpoint_interval > 0 needs a checkpoint callback");
  predictor_.push_converged(committed_);
}

StepRecord CouplingLoop::run_step(int step) {
  const Eigen::Index ns = s2f_.source_size(), nf = s2f_.target_size();
  const double t = step * options_.dt_s;
  const ConvergenceCriterion& crit = options_.criterion;
  using RowMajor3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

  Eigen::VectorXd x = predictor_.predict();
  Eigen::VectorXd x_tilde;
  acceleration_->begin_step();
  StepRecord rec;
  rec.step = step;
  rec.time_s = t;
  SubiterationDecision decision = SubiterationDecision::kContinue;
  for (int k = 1;; ++k) {
    // Structure -> fluid: consistent mapping of the translations (nodes x (ux, uy, uz)).
    auto t_map = timing::Clock::now();
    const Eigen::MatrixXd d_f = s2f_.map_consistent(Eigen::Map<const RowMajor3>(x.data(), ns, 3));
    rec.mapping_s += timing::seconds_since(t_map);
    FluidAnswer fa = solvers_.fluid(step, k, t, d_f);
    if (fa.pressure_jump_pa.size() != nf)
      throw std::runtime_error("step " + std::to_string(step) + ", subiteration " + std::to_string(k) + ": the fluid sent " +
                               std::to_string(fa.pressure_jump_pa.size()) + " pressures, expected " + std::to_string(nf));
    // Fluid -> structure: consistent mapping of the pressure jump.
    t_map = timing::Clock::now();
    const Eigen::VectorXd p_s = f2s_.map_consistent(fa.pressure_jump_pa);
    rec.mapping_s += timing::seconds_since(t_map);
    StructureAnswer sa = solvers_.structure(step, k, t, p_s);
    if (sa.translation_m.size() != 3 * ns)
      throw std::runtime_error("step " + std::to_string(step) + ", subiteration " + std::to_string(k) +
                               ": the structure sent " + std::to_string(sa.translation_m.size()) +
                               " translations, expected " + std::to_string(3 * ns));
    x_tilde = std::move(sa.translation_m);
    const ResidualNorms norms = residual_norms(x, x_tilde);
    decision = decide(crit, k, norms, fa.residual);

    SubiterationRecord sr{step, k, t, norms, decision, fa.residual, fa.iterations, sa.residual, sa.newton_iterations};
    if (observer_) observer_->on_subiteration(sr);
    rec.subiterations = k;
    rec.norms = norms;
    rec.fluid_residual = fa.residual;
    rec.newton_iterations += sa.newton_iterations;
    rec.fluid_iterations += fa.iterations;
    if (decision != SubiterationDecision::kContinue) break;
    x = acceleration_->next(x, x_tilde);
  }

  std::ostringstream what;
  what << "step " << step << " (t = " << t << " s): interface residual after " << rec.subiterations
       << " subiterations |r|_rms = " << rec.norms.absolute_rms << " m, relative " << rec.norms.relative
       << " (tolerances " << crit.absolute_tolerance_m << " m, " << crit.relative_tolerance << ")";
  if (decision == SubiterationDecision::kNotFinite)
    throw CouplingFailure("the coupled solution diverged at " + what.str() + ": the residual is not finite");
  if (decision == SubiterationDecision::kMaxReached) {
    if (options_.on_max == OnMaxSubiterations::kStop)
      throw CouplingFailure(what.str() +
                            ": not converged within max_subiterations; stopping as [coupler] on_max_subiterations = "
                            "\"stop\" asks (raise max_subiterations, loosen the tolerances, or set it to \"continue\")");
    ++unconverged_steps_;
  }
  rec.converged = decision == SubiterationDecision::kConverged;

  solvers_.commit(step, t);
  acceleration_->end_step();
  committed_ = x_tilde;
  predictor_.push_converged(committed_);
  rec.tip_displacement_m = committed_.segment<3>(3 * tip_);
  total_subiterations_ += rec.subiterations;
  max_used_ = std::max(max_used_, rec.subiterations);
  fluid_iterations_run_ += rec.fluid_iterations;
  newton_iterations_run_ += rec.newton_iterations;
  ++steps_run_;
  ++steps_done_;
  last_step_ = step;
  // The history line first, then the checkpoint: a checkpoint of step n implies history up to n.
  rec.checkpointed = options_.checkpoint_interval > 0 && step % options_.checkpoint_interval == 0;
  if (observer_) observer_->on_step(rec);
  if (rec.checkpointed) solvers_.checkpoint(step, t);
  return rec;
}

CouplingLoopState CouplingLoop::state() const {
  CouplingLoopState s;
  s.step = last_step_;
  s.acceleration = options_.acceleration;
  s.committed = committed_;
  s.predictor_history.assign(predictor_.history().begin(), predictor_.history().end());
  if (const auto* a = dynamic_cast<const AitkenRelaxation*>(acceleration_.get())) s.aitken_omega = a->last_omega();
  if (const auto* q = dynamic_cast<const IqnIls*>(acceleration_.get())) s.iqn = q->reuse_columns();
  s.total_subiterations = total_subiterations_;
  s.steps_done = steps_done_;
  s.unconverged_steps = unconverged_steps_;
  s.max_subiterations_used = max_used_;
  return s;
}

void CouplingLoop::restore(const CouplingLoopState& s) {
  const Eigen::Index n = 3 * s2f_.source_size();
  const auto fail = [](const std::string& what) { throw std::invalid_argument("CouplingLoop::restore: " + what); };
  if (s.acceleration != options_.acceleration) fail("the state is of another acceleration kind");
  if (s.step < 0) fail("negative step");
  if (s.committed.size() != n)
    fail("committed translations have " + std::to_string(s.committed.size()) + " entries, expected " +
         std::to_string(n));
  if (s.predictor_history.empty() || s.predictor_history.size() > 3)
    fail("predictor history of " + std::to_string(s.predictor_history.size()) + " steps (1 to 3)");
  for (const auto& x : s.predictor_history)
    if (x.size() != n) fail("a predictor step has " + std::to_string(x.size()) + " entries, expected " + std::to_string(n));
  if (s.iqn.size >= 0 && s.iqn.size != n)
    fail("IQN-ILS columns of size " + std::to_string(s.iqn.size) + ", expected " + std::to_string(n));
  predictor_.restore(std::deque<Eigen::VectorXd>(s.predictor_history.begin(), s.predictor_history.end()));
  committed_ = s.committed;
  if (auto* a = dynamic_cast<AitkenRelaxation*>(acceleration_.get())) a->restore_last_omega(s.aitken_omega);
  if (auto* q = dynamic_cast<IqnIls*>(acceleration_.get())) q->restore_reuse_columns(s.iqn);
  total_subiterations_ = s.total_subiterations;
  steps_done_ = s.steps_done;
  unconverged_steps_ = s.unconverged_steps;
  max_used_ = s.max_subiterations_used;
  last_step_ = s.step;
}

void CouplingLoop::run(int first_step, int last_step) {
  for (int s = first_step; s <= last_step; ++s) run_step(s);
}

}  // namespace aero::coupler
