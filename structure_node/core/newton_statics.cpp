#include "newton_statics.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace aero::structure {

namespace {
constexpr double kStagnationFactor = 10.0;  // largest |r| / tolerance accepted as round-off stagnation

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

NewtonSolver::NewtonSolver(const NonlinearShellModel& model, NewtonOptions options)
    : model_(model), opt_(options), K_(model.base().make_matrix()) {}

NewtonReport NewtonSolver::solve(ShellState& s, const Residual& residual, Eigen::VectorXd* accumulated) {
  NewtonReport rep = iterate(s, residual, accumulated);
  if (!rep.converged) factor_.drop();  // it may come from a wild iterate
  return rep;
}

NewtonReport NewtonSolver::iterate(ShellState& s, const Residual& residual, Eigen::VectorXd* accumulated) {
  NewtonReport rep;
  Eigen::VectorXd r(model_.n_free()), dq;
  double e0 = 0.0, e_last = 0.0, rn_prev = std::numeric_limits<double>::infinity();
  const bool reuse = opt_.reuse_factorization;
  for (int it = 0;; ++it) {
    // Full Newton, or no factorization kept: the tangent is assembled with the residual.
    bool refresh = !reuse || !factor_.held();
    auto t0 = Clock::now();
    NewtonSolver::Scale sc = residual(s, r, refresh ? &K_ : nullptr);
    rep.assembly_s += seconds_since(t0);
    const double floor = opt_.roundoff_factor * std::numeric_limits<double>::epsilon() * sc.magnitude;
    const double scale = opt_.force_tol * sc.external + floor;
    const double rn = r.norm();
    rep.iterations = it;
    rep.residual_n = rn;
    rep.force_scale = sc.external;
    if (!std::isfinite(rn)) {
      rep.failure = "the residual is not finite (NaN or Inf)";
      return rep;
    }
    const bool force_ok = rn <= scale;
    const bool energy_ok = it > 0 && e_last <= opt_.energy_tol * std::max(e0, e_scale_);
    // Full Newton: at the round-off floor nothing more can be gained (the energy norm is then
    // round-off too), and a starting point within the force tolerance is taken as it is.
    // Modified Newton converges linearly, so a residual just inside the (floor-dominated) force
    // tolerance still leaves a sizeable error: it is held to both tests, and a starting point is
    // only taken when it meets the force test without the floor. The exception is a state at rest
    // to round-off: when the forces that drive the step (external and inertial, sc.external) are
    // themselves below the floor, as in the first steps of a run released from rest in a uniform
    // flow, the energy norm is round-off that no iteration reduces, and a residual at the floor is
    // all that can be had (full Newton accepts it too).
    const bool at_rest = sc.external <= floor && rn <= floor;
    const bool done = reuse ? force_ok && (energy_ok || at_rest || (it == 0 && rn <= opt_.force_tol * sc.external))
                            : force_ok && (it == 0 || energy_ok || rn <= floor);
    if (done) {
      rep.converged = true;
      return rep;
    }
    // Stagnation at round-off: the increments are below the energy tolerance, the residual has
    // stopped decreasing (it falls quadratically while there is accuracy to gain) and it is within
    // kStagnationFactor of the force tolerance. The floor estimate above can miss the round-off of
    // large cancelling terms (von Karman membrane forces of the baseline wing near 1 psi: |r|
    // wanders at 8e-8 N with |dq.r| 1e-18 J, 1e-3 of its tolerance, against a 7.5e-8 N tolerance).
    if (energy_ok && it >= 2 && rn >= 0.5 * rn_prev && rn <= kStagnationFactor * scale) {
      rep.converged = true;
      rep.stagnated = true;
      return rep;
    }
    if (it == opt_.max_iterations) {
      std::ostringstream o;
      o << "no convergence in " << it << " iterations (|r| = " << rn << " N, tolerance " << scale
        << " N)";
      rep.failure = o.str();
      return rep;
    }
    // Modified Newton's refresh rule: the kept tangent contracts too slowly (or not at all) here.
    // The first two iterations of a solve are not judged: from a new starting point (a time
    // step's predictor) the first increment's residual reflects the step's nonlinearity more than
    // the tangent's age (on the wing the next iteration converges either way:
    // BM_CoupledStructureStep).
    if (!refresh && it >= 2 && !force_ok && rn > opt_.refresh_ratio * rn_prev) {
      refresh = true;
      t0 = Clock::now();
      sc = residual(s, r, &K_);  // the same residual, now with its tangent
      rep.assembly_s += seconds_since(t0);
    }
    rn_prev = rn;
    if (refresh) {
      t0 = Clock::now();
      ++rep.factorizations;
      const bool ok = factor_.factorize(K_, opt_.tangent == TangentKind::symmetric);
      rep.factorization_s += seconds_since(t0);
      if (!ok) {
        rep.failure = "UMFPACK factorization of the tangent failed (singular?)";
        return rep;
      }
    }
    t0 = Clock::now();
    factor_.solve(r, dq);
    dq = -dq;
    rep.solve_s += seconds_since(t0);
    const double e = std::abs(dq.dot(r));
    if (it == 0) {
      e0 = e;
      e_scale_ = std::max(e_scale_, e);
    }
    e_last = e;
    model_.apply_increment(s, dq);
    if (accumulated) *accumulated += dq;
  }
}

std::vector<StaticStep> solve_static_path(const NonlinearShellModel& model, const LoadCase& load,
                                          const std::vector<double>& targets, const NewtonOptions& newton,
                                          const LoadStepping& stepping) {
  NewtonSolver solver(model, newton);
  const bool load_stiffness = newton.tangent == TangentKind::consistent;
  const bool has_nodal = load.nodal.size() == model.n_free();
  Eigen::VectorXd fp(model.n_free()), fi(model.n_free());
  double lambda = 0.0;
  auto residual = [&](const ShellState& s, Eigen::VectorXd& r, SparseMatrix* K) {
    double magnitude = 0.0;
    model.internal_force(s, fi, K, newton.tangent, &magnitude);
    r = fi;
    if (has_nodal) r -= lambda * load.nodal;
    double scale = has_nodal ? std::abs(lambda) * load.nodal.norm() : 0.0;
    if (load.pressure_pa != 0.0) {
      model.pressure_force(s, lambda * load.pressure_pa, fp, load_stiffness ? K : nullptr);
      r -= fp;
      scale = std::max(scale, fp.norm());
    }
    return NewtonSolver::Scale{scale, magnitude};
  };

  std::vector<StaticStep> out;
  ShellState s = model.initial_state();
  double done = 0.0, inc = stepping.max_increment;
  int total_iterations = 0, successes = 0;
  for (const double target : targets) {
    while (done < target) {
      const double step = std::min(inc, target - done);
      ShellState trial = s;
      lambda = done + step;
      NewtonReport rep;
      try {
        rep = solver.solve(trial, residual);
      } catch (const std::runtime_error& e) {  // e.g. an element rotated beyond its frame
        solver.drop_factorization();
        rep.converged = false;
        rep.failure = e.what();
      }
      if (rep.converged) {
        s = std::move(trial);
        done = lambda;
        total_iterations += rep.iterations;
        if (++successes >= 2) inc = std::min(stepping.max_increment, 2.0 * inc);
        continue;
      }
      successes = 0;
      inc = 0.5 * step;
      if (inc < stepping.min_increment) {
        std::ostringstream o;
        o << "static solution failed: " << rep.failure << " at load factor " << lambda
          << " with the step cut to below " << stepping.min_increment << "; last converged load factor " << done;
        throw StaticFailure(o.str(), done);
      }
    }
    out.push_back({done, s, total_iterations});
  }
  return out;
}

}  // namespace aero::structure
