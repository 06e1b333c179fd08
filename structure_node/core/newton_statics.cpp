#include "structure_node/core/newton_statics.hpp"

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
  Eigen::VectorXd& r = r_;
  Eigen::VectorXd& dq = dq_;
  r.resize(model_.n_free());
  double e0 = 0.0, e_last = 0.0, rn_prev = std::numeric_limits<double>::infinity();
  const bool reuse = opt_.reuse_factorization;
  NewtonSolver::Scale sc;
  // One residual evaluation at `at` (with the tangent into K_ when asked). The starting point is
  // the caller's: an element failure there propagates. A trial iterate that an element cannot
  // evaluate (a deformational rotation beyond 90 degrees) or whose residual is not finite is
  // reported through `invalid` instead, for the safeguard below.
  const auto evaluate = [&](const ShellState& at, bool with_tangent, bool trial, std::string& invalid) {
    const auto t0 = Clock::now();
    invalid.clear();
    try {
      sc = residual(at, r, with_tangent ? &K_ : nullptr);
    } catch (const std::runtime_error& e) {
      if (!trial) throw;
      invalid = e.what();
    }
    rep.assembly_s += seconds_since(t0);
    const double rn = invalid.empty() ? r.norm() : std::numeric_limits<double>::infinity();
    if (invalid.empty() && !std::isfinite(rn)) invalid = "the residual is not finite (NaN or Inf)";
    return rn;
  };
  const auto factorize = [&]() {
    const auto t0 = Clock::now();
    ++rep.factorizations;
    const bool ok = factor_.factorize(K_, opt_.tangent == TangentKind::symmetric);
    rep.factorization_s += seconds_since(t0);
    if (!ok) rep.failure = "UMFPACK factorization of the tangent failed (singular?)";
    return ok;
  };
  const auto newton_increment = [&]() {
    const auto t0 = Clock::now();
    factor_.solve(r, dq);
    dq = -dq;
    rep.solve_s += seconds_since(t0);
  };

  std::string invalid;
  bool full_newton = false;                  // modified Newton gave up on its kept tangent in this solve (safeguard)
  bool refresh = !reuse || !factor_.held();  // the tangent at s is to be factored
  bool tangent_at_s = refresh;               // K_ holds the tangent at s
  double rn = evaluate(s, refresh, false, invalid);
  for (int it = 0;; ++it) {
    const double floor = opt_.roundoff_factor * std::numeric_limits<double>::epsilon() * sc.magnitude;
    const double scale = opt_.force_tol * sc.external + floor;
    rep.iterations = it;
    rep.residual_n = rn;
    rep.force_scale = sc.external;
    if (!invalid.empty()) {
      rep.failure = invalid;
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
    // flow, the energy norm is round-off that no iteration reduces; a residual within the floor
    // that has stopped falling (from the second increment on) is then all that can be had. (A
    // small but real motion also has its forces below the floor here, 0.02 N against 0.01 N for
    // 4 um of the integration tests' wing, but its residual still falls linearly: it is held to
    // the energy test, CoupledRun.StructuralModelsAgreeAtSmallAmplitude.)
    const bool stalled = it >= 2 && rn >= 0.5 * rn_prev;  // |r| no longer falling
    const bool at_rest = sc.external <= floor && rn <= floor && stalled;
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
    if (energy_ok && stalled && rn <= kStagnationFactor * scale) {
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
    // Modified Newton's refresh rule, for what the safeguard below has let through: a fresh
    // tangent's increment that contracted |r| by less than the ratio (the next one is then full
    // Newton's from the new iterate), or a steady but slow contraction. (A kept tangent's
    // increment that contracts |r| by less than the ratio is taken back by the safeguard, which
    // re-forms the tangent at the iterate before it.) The first increment of a solve is not
    // judged: from a new starting point (a time step's predictor) its residual reflects the
    // step's nonlinearity more than the tangent's age (on the wing the next iteration converges
    // either way: BM_CoupledStructureStep).
    // A contraction under the ratio can still be too slow for the iterations left: at 0.47, a
    // tangent kept from far away needs 25 iterations for eight orders (free vibration of the
    // coarse wing, von Karman, 31 mm: the solve ran out of iterations where full Newton needs 4).
    // So the tangent is also refreshed when, at the last increment's contraction rho, the force
    // test would take more iterations, ln(scale / |r|) / ln(rho), than max_iterations leaves.
    if (!refresh && it >= 2 && !force_ok) {
      const double rho = rn / rn_prev;
      const double needed = rho < 1.0 ? std::log(scale / rn) / std::log(rho) : std::numeric_limits<double>::infinity();
      if (rho > opt_.refresh_ratio || needed > opt_.max_iterations - it) refresh = true;
    }
    if (refresh && !tangent_at_s) {
      rn = evaluate(s, true, false, invalid);  // the same residual, now with its tangent
      tangent_at_s = true;
    }
    if (refresh && !factorize()) return rep;
    newton_increment();
    double dq_r = std::abs(dq.dot(r));

    // The safeguard (newton_statics.hpp; a backtracking line search on |r|, Crisfield 1991,
    // Sec. 9.5; Dennis & Schnabel, "Numerical Methods for Unconstrained Optimization and
    // Nonlinear Equations", 1983, Sec. 6.3). A trial the elements cannot evaluate is taken back
    // and halved; one of a kept tangent that raises |r| above backtrack_ratio times is taken back
    // and the tangent re-formed at the iterate before (the rest of the solve is then full Newton).
    // Far from the answer the linearised increment of a large rotation step can carry an element
    // beyond its co-rotational frame's range, and a stale tangent's increment diverge outright
    // (the 5.46 psi wing, docs/structure.md).
    // A kept tangent's increment after the first of a solve that contracts |r| by less than
    // refresh_ratio (and does not meet the force test) is taken back too, and the tangent
    // re-formed at the iterate before it, where full Newton would form it: the refresh rule's
    // verdict on that increment, applied before the increment is taken rather than after. A
    // kept tangent can be far softer than the current one in a few directions (the coarse
    // wing's tip rotations: 0.07 to 0.1 N m/rad in K_0, against the membrane-stretched
    // tangent of a step's first iterate); its increment then barely lowers |r| (0.9 times)
    // and carries the state along those directions to where even the fresh tangent's
    // increment diverges (the coarse wing at 0.2 ms: an element beyond 90 degrees;
    // docs/structure.md, "The 0.2 ms steps"), while the tangent formed at the iterate before
    // converges.
    bool from_kept = !refresh;
    double fraction = 1.0;
    bool trial_tangent = false;
    for (;;) {
      trial_ = s;
      model_.apply_increment(trial_, fraction == 1.0 ? dq : (fraction * dq).eval());
      if (accumulated) {
        accumulated_before_ = *accumulated;
        *accumulated += fraction * dq;
      }
      trial_tangent = !reuse || full_newton;  // full Newton assembles the tangent with every residual
      const double rn_trial = evaluate(trial_, trial_tangent, true, invalid);
      const bool diverging = invalid.empty() && from_kept && rn_trial > opt_.backtrack_ratio * rn;
      const bool too_little = invalid.empty() && from_kept && it >= 1 && rn_trial > opt_.refresh_ratio * rn &&
                              rn_trial > scale;
      if (invalid.empty() && !diverging && !too_little) {
        // A fresh tangent's first increment of a solve that raises |r| this much is accepted
        // (full Newton's does, in a strongly nonlinear step: the linearised step from the
        // predictor stretches the membrane), but a kept tangent would not get far from there
        // (5.46 psi: the next increment accepted at a contraction of 1.27, then an indefinite
        // tangent), so the rest of the solve is full Newton.
        if (it == 0 && rn_trial > opt_.backtrack_ratio * rn) full_newton = true;
        std::swap(s, trial_);
        rn_prev = rn;
        rn = rn_trial;
        break;
      }
      if (accumulated) *accumulated = accumulated_before_;
      if (too_little && !diverging) {  // re-form the tangent at the iterate before; modified Newton goes on with it
        ++rep.refreshes_before;
        rn = evaluate(s, true, false, invalid);
        if (!factorize()) return rep;
        newton_increment();
        dq_r = std::abs(dq.dot(r));
        from_kept = false;
        continue;
      }
      if (rep.backtracks == opt_.max_backtracks) {
        std::ostringstream o;
        o << (invalid.empty() ? "the residual grows" : invalid) << " (after " << rep.backtracks
          << " backtracking steps of iteration " << it + 1 << ")";
        rep.failure = o.str();
        return rep;
      }
      ++rep.backtracks;
      if (from_kept) {
        rn = evaluate(s, true, false, invalid);  // re-form the tangent where the iterate was good
        if (!factorize()) return rep;
        newton_increment();
        dq_r = std::abs(dq.dot(r));
        from_kept = false;
        full_newton = true;
        continue;
      }
      fraction *= 0.5;
    }
    const double e = fraction * dq_r;
    if (it == 0) {
      e0 = e;
      e_scale_ = std::max(e_scale_, e);
    }
    e_last = e;
    refresh = !reuse || full_newton;
    tangent_at_s = trial_tangent;  // (a solve switched to full Newton at this increment assembles it next)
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
