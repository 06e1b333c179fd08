// Modified Newton with factorization reuse (newton_statics.hpp, NewtonOptions::reuse_factorization):
// the converged answers are those of full Newton to within the Newton tolerance, the refresh rule
// re-forms the tangent when the kept one stops contracting, and a run restarted from a checkpoint
// repeats the uninterrupted run bitwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <Eigen/Eigenvalues>

#include "structure_node/core/modal_analysis.hpp"
#include "structure_node/core/newmark.hpp"
#include "structure_node/core/structural_stepper.hpp"
#include "tests/structure/coarse_wing.hpp"

using namespace aero::structure;

namespace {

using test::coarse_wing;

/// The coarse wing with the co-rotational model and its assembled mass matrix (what a
/// StructuralStepper needs).
struct CorotationalWing {
  CorotationalWing() : base(coarse_wing()), model(base, ModelKind::corotational), M(base.make_matrix()) {
    base.assemble_mass(M);
  }
  LinearShellModel base;
  NonlinearShellModel model;  // refers to base
  SparseMatrix M;
};

// The loads of a coupled step as the global subiterations deliver them: the step's pressure jump
// p0 (1 - x / c_r) sin(2 pi f t), p0 = 2000 Pa, f = 28 Hz (the coarse case's flutter mode),
// approached as p (1 + 1e-2 10^(1-k)) in subiterations k = 1, 2, 3.
struct CoupledLoads {
  explicit CoupledLoads(const LinearShellModel& m) : shape(m.mesh().n_nodes()) {
    for (int v = 0; v < m.mesh().n_nodes(); ++v) shape(v) = 1.0 - m.mesh().nodes_m[v].x() / 0.381;
  }
  [[nodiscard]] Eigen::VectorXd at(int step, int k) const {
    const double p = 2000.0 * std::sin(2.0 * M_PI * 28.0 * step * kDt);
    return p * (1.0 + 1e-2 * std::pow(10.0, 1 - k)) * shape;
  }
  static constexpr double kDt = 4.0e-4;  ///< [s]
  static constexpr int kSubiterations = 3;
  Eigen::VectorXd shape;
};

struct Counts {
  long subiterations = 0, iterations = 0, factorizations = 0;
};

/// Runs `steps` coupled steps on `stepper`; returns the committed translations of every step.
std::vector<Eigen::VectorXd> run(StructuralStepper& stepper, const CoupledLoads& loads, int first, int last, Counts& c) {
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd t, r;
  for (int step = first; step <= last; ++step) {
    for (int k = 1; k <= CoupledLoads::kSubiterations; ++k) {
      const StepStatus s = stepper.subiterate(CoupledLoads::kDt, loads.at(step, k));
      ++c.subiterations;
      c.iterations += s.newton_iterations;
      c.factorizations += s.factorizations;
    }
    stepper.commit();
    stepper.nodal_motion(t, r);
    out.push_back(t);
  }
  return out;
}

double max_abs(const std::vector<Eigen::VectorXd>& h) {
  double m = 0.0;
  for (const auto& x : h) m = std::max(m, x.cwiseAbs().maxCoeff());
  return m;
}

double max_diff(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return m;
}

}  // namespace

TEST(ModifiedNewton, CoupledWingStepsAgreeWithFullNewtonWithinTheTolerance) {
  // Reference: full Newton held to a tolerance far below the default one (force 1e-13 relative,
  // round-off floor 1e1 eps instead of 1e3 eps). Full Newton at the default tolerances, modified
  // Newton, and modified Newton with warm-started subiterations must each stay within 1e-5 of the
  // largest displacement of it over 40 steps: a tenth of the coupler's default relative
  // tolerance (1e-4), so that what the coupled iteration sees of the structure is its answer,
  // not the way Newton got there.
  const CorotationalWing wing;
  const LinearShellModel& base = wing.base;
  const NonlinearShellModel& model = wing.model;
  const SparseMatrix& M = wing.M;
  const CoupledLoads loads(base);
  const int steps = 40;

  NewtonOptions tight;
  tight.force_tol = 1e-13;
  tight.roundoff_factor = 1e1;
  NewtonOptions full;  // the defaults: a factorization every iteration
  NewtonOptions modified;
  modified.reuse_factorization = true;
  NewtonOptions warm = modified;
  warm.warm_start = true;

  Counts c_ref, c_full, c_mod, c_warm;
  StructuralStepper s_ref(model, M, 0.0, 0.0, tight), s_full(model, M, 0.0, 0.0, full),
      s_mod(model, M, 0.0, 0.0, modified), s_warm(model, M, 0.0, 0.0, warm);
  const auto ref = run(s_ref, loads, 1, steps, c_ref);
  const auto h_full = run(s_full, loads, 1, steps, c_full);
  const auto h_mod = run(s_mod, loads, 1, steps, c_mod);
  const auto h_warm = run(s_warm, loads, 1, steps, c_warm);
  const double scale = max_abs(ref);
  const double e_full = max_diff(h_full, ref) / scale, e_mod = max_diff(h_mod, ref) / scale,
               e_warm = max_diff(h_warm, ref) / scale;
  const auto per_sub = [](const Counts& c, long n) { return static_cast<double>(n) / static_cast<double>(c.subiterations); };
  std::printf("max |u| %.4e m; relative to the tight reference: full Newton %.2e, modified %.2e, warm-started %.2e\n",
              scale, e_full, e_mod, e_warm);
  std::printf("per subiteration (iterations / factorizations): full %.2f / %.2f, modified %.2f / %.3f, "
              "warm-started %.2f / %.3f\n",
              per_sub(c_full, c_full.iterations), per_sub(c_full, c_full.factorizations), per_sub(c_mod, c_mod.iterations),
              per_sub(c_mod, c_mod.factorizations), per_sub(c_warm, c_warm.iterations),
              per_sub(c_warm, c_warm.factorizations));
  EXPECT_GT(scale, 1e-3);  // the wing moves (millimetres)
  EXPECT_LT(e_full, 1e-5);
  EXPECT_LT(e_mod, 1e-5);
  EXPECT_LT(e_warm, 1e-5);
  // Full Newton factors at every iteration; modified Newton at most once a step on average here
  // (the tangent of this 320-element wing ages within a step), a quarter of full Newton's.
  EXPECT_EQ(c_full.factorizations, c_full.iterations);
  EXPECT_LE(c_mod.factorizations, steps);
  EXPECT_LE(c_warm.factorizations, steps);
  EXPECT_LT(4 * c_warm.factorizations, c_full.factorizations);
  EXPECT_LT(c_warm.iterations, c_mod.iterations);
}

TEST(ModifiedNewton, RestartFromACheckpointRepeatsTheUninterruptedRunBitwise) {
  // The kept factorization is not in the checkpoint: the stepper drops it once its state is
  // checkpointed, so that the run goes on exactly as a new process restarted from the file.
  const CorotationalWing wing;
  const LinearShellModel& base = wing.base;
  const NonlinearShellModel& model = wing.model;
  const SparseMatrix& M = wing.M;
  const CoupledLoads loads(base);
  NewtonOptions o;
  o.reuse_factorization = true;
  o.warm_start = true;
  Counts c;
  StructuralStepper a(model, M, 0.0, 0.0, o);
  run(a, loads, 1, 6, c);
  const DynamicState saved = a.committed();  // what the node writes to its checkpoint
  a.checkpointed();
  const auto tail_a = run(a, loads, 7, 12, c);
  StructuralStepper b(model, M, 0.0, 0.0, o);
  b.restore(saved);
  const auto tail_b = run(b, loads, 7, 12, c);
  for (std::size_t i = 0; i < tail_a.size(); ++i)
    EXPECT_TRUE(tail_a[i] == tail_b[i]) << "step " << 7 + i << ": max |diff| " << (tail_a[i] - tail_b[i]).cwiseAbs().maxCoeff();
}

namespace {

// A hardening spring field on a small clamped plate: r(q) = K0 q + beta q^3 (component-wise) -
// lambda f, tangent K0 + 3 beta diag(q^2), f the load of a 1000 Pa pressure; beta scaled so that
// the cubic term is `cubic` times the linear one at the linear deflection of lambda = 1. An
// iterate with some |q_i| above q_limit cannot be evaluated (it throws, as a co-rotational element
// beyond 90 degrees does).
struct HardeningSprings {
  explicit HardeningSprings(double cubic) : base(plate()), model(base, ModelKind::linear), K0(base.make_matrix()) {
    base.assemble_stiffness(K0);
    n = model.n_free();
    f = base.pressure_load(1000.0);
    SpdSolver lin;
    lin.analyze(K0);
    lin.factorize(K0);
    q_linear = lin.solve(f);
    const double qmax = q_linear.cwiseAbs().maxCoeff();
    beta = cubic * (K0 * q_linear).cwiseAbs().maxCoeff() / (qmax * qmax * qmax);
  }
  static LinearShellModel plate() {
    ShellMesh mesh = rectangle_mesh(0.3, 0.2, 6, 4);
    for (int j = 0; j <= 4; ++j) mesh.clamped_nodes.push_back(j * 7);
    return LinearShellModel::clamped(mesh, ShellMaterial{2.07e11, 0.25, 8.89e-4, 7833.0}, {});
  }
  NewtonSolver::Scale residual(const Eigen::VectorXd& q, Eigen::VectorXd& r, SparseMatrix* K) const {
    if (q.cwiseAbs().maxCoeff() > q_limit) throw std::runtime_error("spring field: an iterate beyond its range");
    r = K0 * q + beta * q.array().cube().matrix() - lambda * f;
    if (K) {
      *K = K0;
      for (int i = 0; i < n; ++i) K->coeffRef(i, i) += 3.0 * beta * q(i) * q(i);
    }
    // Round-off scale of r: the sum of the magnitudes of its terms.
    return NewtonSolver::Scale{lambda * f.norm(), (K0 * q).cwiseAbs().sum() + beta * q.array().cube().abs().sum()};
  }
  struct Result {
    Eigen::VectorXd q;
    NewtonReport rep;
  };
  /// Solves at load factor `lam` from q (updated).
  Result solve_at(NewtonSolver& solver, Eigen::VectorXd& q, double lam) {
    lambda = lam;
    ShellState s = model.initial_state();
    const NewtonReport rep = solver.solve(
        s, [&](const ShellState&, Eigen::VectorXd& r, SparseMatrix* K) { return residual(q, r, K); }, &q);
    return Result{q, rep};
  }
  /// Solves at load factor `from` from rest, then at `to` from there: a solver whose kept tangent
  /// (modified Newton) is then the one of `from`.
  Result continuation(NewtonSolver& solver, double from, double to) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    solve_at(solver, q, from);
    return solve_at(solver, q, to);
  }
  /// Expects x's residual, evaluated afresh, within the tolerance, and x within the bound of the
  /// full-Newton answer `full` (tolerance_at).
  void expect_within_tolerance_of(const Result& full, const Result& x) const {
    const auto [tau, bound] = tolerance_at(full.q);
    Eigen::VectorXd r;
    residual(x.q, r, nullptr);
    EXPECT_LE(r.norm(), tau);
    EXPECT_LE((x.q - full.q).norm(), bound);
    std::printf("|r| = %.3e N (tau %.3e), |q - q_full| = %.3e m (bound %.3e)\n", r.norm(), tau, (x.q - full.q).norm(),
                bound);
  }
  /// The force tolerance at q: tau = 1e-8 |lambda f| + 1e3 eps sum|terms|, and the bound
  /// 2 tau / lambda_min(K_t) on the distance of two answers that meet it.
  std::pair<double, double> tolerance_at(const Eigen::VectorXd& q) const {
    Eigen::VectorXd r;
    SparseMatrix Kt = K0;
    const NewtonSolver::Scale sc = residual(q, r, &Kt);
    const double tau = 1e-8 * sc.external + 1e3 * std::numeric_limits<double>::epsilon() * sc.magnitude;
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(Kt)).eigenvalues().minCoeff();
    return {tau, 2.0 * tau / lambda_min};
  }

  LinearShellModel base;
  NonlinearShellModel model;
  SparseMatrix K0;
  int n = 0;
  Eigen::VectorXd f, q_linear;
  double beta = 0.0, lambda = 1.0;
  double q_limit = std::numeric_limits<double>::infinity();
};

}  // namespace

TEST(ModifiedNewton, RefreshReformsAStaleTangentAndFindsFullNewtonsAnswer) {
  // The hardening springs (cubic term equal to the linear one at lambda = 1), solved at lambda =
  // 1, then at lambda = 4 from that solution: the tangent kept from lambda = 1 is too soft for
  // lambda = 4, modified Newton's contraction falls below the refresh ratio and the tangent is
  // re-formed; the answer is full Newton's to within the tolerance.
  HardeningSprings p(1.0);
  NewtonOptions o;
  NewtonSolver full(p.model, o);
  o.reuse_factorization = true;
  NewtonSolver modified(p.model, o);
  o.refresh_ratio = 0.999999;  // the ratio rule refreshes only when |r| grows (the safeguard once)
  o.max_iterations = 200;
  NewtonSolver never(p.model, o);
  const auto rf = p.continuation(full, 1.0, 4.0), rm = p.continuation(modified, 1.0, 4.0),
             rn = p.continuation(never, 1.0, 4.0);
  ASSERT_TRUE(rf.rep.converged && rm.rep.converged && rn.rep.converged) << rm.rep.failure << rn.rep.failure;
  std::printf("lambda 4 from lambda 1: full Newton %d iterations, %d factorizations; modified %d, %d; "
              "never refreshed %d, %d\n",
              rf.rep.iterations, rf.rep.factorizations, rm.rep.iterations, rm.rep.factorizations, rn.rep.iterations,
              rn.rep.factorizations);
  EXPECT_GE(rm.rep.factorizations, 1) << "the stale tangent is refreshed";
  EXPECT_LT(rm.rep.factorizations, rf.rep.factorizations);
  // Near 1 only a growing residual refreshes: never more often than at 0.5. (The iterations are
  // not ordered here: since an increment that fails the ratio is taken back and the tangent
  // re-formed at its start, 0.5 refreshes once, at the first iterate after the start, far from the answer, and
  // contracts at about 0.43 from there, 20 iterations, while near 1 the refresh comes later and
  // closer, 14; when the refresh came after the increment, at its end, they took 23 iterations
  // with 5 factorizations and 33 with 1.)
  EXPECT_LE(rn.rep.factorizations, rm.rep.factorizations);
  // Converged to the same tolerance: each answer's residual, evaluated afresh, meets it, and two
  // answers with |r| <= tau differ by at most 2 tau / lambda_min(K_t).
  p.expect_within_tolerance_of(rf, rm);
  p.expect_within_tolerance_of(rf, rn);
}

TEST(ModifiedNewton, ASlowButSteadyContractionIsRefreshedBeforeTheIterationsRunOut) {
  // The hardening springs solved at lambda = 1, then at lambda = 1.7 from there: the tangent kept
  // from lambda = 1 contracts |r| steadily under the refresh ratio 0.5, so the ratio rule never
  // refreshes it and the eight orders of the force test take about 20 iterations. With a budget
  // of 15 iterations that solve would fail (the von Karman coarse wing in free vibration at 31 mm
  // ran out of its 25 iterations this way, at a contraction of 0.47, where full Newton needs 4);
  // the projection of the iterations still needed at the observed contraction refreshes the
  // tangent in time, and the answer is full Newton's to within the tolerance.
  HardeningSprings p(1.0);
  NewtonOptions o;
  NewtonSolver full(p.model, o);
  o.reuse_factorization = true;
  o.max_iterations = 200;
  NewtonSolver generous(p.model, o);
  o.max_iterations = 15;
  NewtonSolver tight(p.model, o);
  const auto rf = p.continuation(full, 1.0, 1.7), rg = p.continuation(generous, 1.0, 1.7),
             rt = p.continuation(tight, 1.0, 1.7);
  ASSERT_TRUE(rf.rep.converged && rg.rep.converged && rt.rep.converged) << rg.rep.failure << rt.rep.failure;
  std::printf("lambda 1.7 from lambda 1: full Newton %d iterations, %d factorizations; modified with 200 iterations "
              "%d, %d; with 15: %d, %d\n",
              rf.rep.iterations, rf.rep.factorizations, rg.rep.iterations, rg.rep.factorizations, rt.rep.iterations,
              rt.rep.factorizations);
  // The case is what it claims: with iterations to spare the ratio rule never refreshes, and the
  // solve takes more than the tight budget.
  ASSERT_EQ(rg.rep.factorizations, 0);
  ASSERT_GT(rg.rep.iterations, 15);
  EXPECT_GE(rt.rep.factorizations, 1);
  p.expect_within_tolerance_of(rf, rt);
}

TEST(ModifiedNewton, SafeguardHalvesAnIncrementThatLeavesTheElementsRange) {
  // Strongly hardening springs (cubic term 10 times the linear one at the linear deflection):
  // full Newton's first increment from rest is the linear deflection q_lin, 4.7 times the
  // answer's largest component. With the springs' range limited to 0.6 q_lin the first trial
  // cannot be evaluated (as a co-rotational element beyond 90 degrees); the safeguard halves it
  // and Newton goes on to the answer of the unlimited springs (within the tolerance bound).
  HardeningSprings p(10.0);
  NewtonOptions o;
  NewtonSolver unlimited(p.model, o);
  Eigen::VectorXd q_ref = Eigen::VectorXd::Zero(p.n);
  const auto ref = p.solve_at(unlimited, q_ref, 1.0);
  ASSERT_TRUE(ref.rep.converged) << ref.rep.failure;
  const double qmax_lin = p.q_linear.cwiseAbs().maxCoeff(), qmax = q_ref.cwiseAbs().maxCoeff();
  std::printf("largest |q|: linear %.4e m, answer %.4e m (ratio %.2f)\n", qmax_lin, qmax, qmax_lin / qmax);
  ASSERT_GT(0.6 * qmax_lin, 1.2 * qmax) << "the range limit must lie between the answer and the first increment";
  p.q_limit = 0.6 * qmax_lin;

  NewtonOptions none = o;
  none.max_backtracks = 0;
  NewtonSolver without(p.model, none), with(p.model, o);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(p.n), q1 = q0;
  const auto r0 = p.solve_at(without, q0, 1.0);
  EXPECT_FALSE(r0.rep.converged);
  EXPECT_NE(r0.rep.failure.find("beyond its range"), std::string::npos) << r0.rep.failure;
  const auto r1 = p.solve_at(with, q1, 1.0);
  ASSERT_TRUE(r1.rep.converged) << r1.rep.failure;
  std::printf("with the safeguard: %d iterations, %d backtracks (reference %d iterations)\n", r1.rep.iterations,
              r1.rep.backtracks, ref.rep.iterations);
  EXPECT_GE(r1.rep.backtracks, 1);
  EXPECT_LE((q1 - q_ref).norm(), p.tolerance_at(q_ref).second);
}

TEST(ModifiedNewton, SafeguardReformsAKeptTangentWhoseIncrementDiverges) {
  // The strongly hardening springs solved at lambda = 0.05 (nearly linear: the kept tangent is
  // about K0), then at lambda = 1 from there. The kept tangent's first increment is about the
  // linear deflection, 4.7 times the answer, where the cubic term raises |r| to far above its
  // starting value: the safeguard takes it back and re-forms the tangent at the starting point.
  // Without it (backtrack_ratio infinite) modified Newton takes the overshoot; both end at full
  // Newton's answer, the safeguarded solve (full Newton after the backtrack) with fewer
  // iterations (measured: 8 iterations with 1 backtrack and 7 factorizations, against 11 and 4;
  // before a kept tangent's increment that fails the refresh ratio was taken back, 9 and 9
  // against 35 and 11).
  HardeningSprings p(10.0);
  NewtonOptions o;
  NewtonSolver full(p.model, o);
  o.reuse_factorization = true;
  NewtonSolver guarded(p.model, o);
  NewtonOptions loose = o;
  loose.backtrack_ratio = std::numeric_limits<double>::infinity();
  loose.max_iterations = 200;
  NewtonSolver unguarded(p.model, loose);
  Eigen::VectorXd qf = Eigen::VectorXd::Zero(p.n), qg = qf, qu = qf;
  p.solve_at(full, qf, 0.05);
  p.solve_at(guarded, qg, 0.05);
  p.solve_at(unguarded, qu, 0.05);
  const auto rf = p.solve_at(full, qf, 1.0), rg = p.solve_at(guarded, qg, 1.0), ru = p.solve_at(unguarded, qu, 1.0);
  ASSERT_TRUE(rf.rep.converged && rg.rep.converged) << rg.rep.failure;
  std::printf("lambda 1 from lambda 0.05: full %d iterations; safeguarded %d iterations, %d backtracks, %d "
              "factorizations; unguarded %s, %d iterations, %d factorizations\n",
              rf.rep.iterations, rg.rep.iterations, rg.rep.backtracks, rg.rep.factorizations,
              ru.rep.converged ? "converged" : "failed", ru.rep.iterations, ru.rep.factorizations);
  EXPECT_GE(rg.rep.backtracks, 1);
  EXPECT_EQ(ru.rep.backtracks, 0);
  EXPECT_LE((qg - qf).norm(), p.tolerance_at(qf).second);
  if (ru.rep.converged) {
    EXPECT_LT(rg.rep.iterations, ru.rep.iterations);
  }
}

TEST(ModifiedNewton, AWingAtRestUnderRoundOffLoadsStaysAtRest) {
  // A run released from rest (initial_condition = "rest") sees at its first steps the pressure
  // jump of a uniform flow: round-off, here 1e-12 of the coupled loads' shape (1e-12 Pa). Every
  // force of the step (external, inertial, internal) is then below the round-off floor of the
  // force test, so there is nothing for Newton to resolve: modified Newton accepts the state as
  // full Newton does (in at most a few iterations) and the wing stays at rest to round-off.
  const CorotationalWing wing;
  const LinearShellModel& base = wing.base;
  const NonlinearShellModel& model = wing.model;
  const SparseMatrix& M = wing.M;
  const CoupledLoads loads(base);
  for (const bool reuse : {false, true}) {
    NewtonOptions o;
    o.reuse_factorization = reuse;
    o.warm_start = reuse;
    StructuralStepper stepper(model, M, 0.0, 0.0, o);
    Eigen::VectorXd t, r;
    for (int step = 1; step <= 3; ++step) {
      for (int k = 1; k <= CoupledLoads::kSubiterations; ++k) {
        StepStatus s;
        ASSERT_NO_THROW(s = stepper.subiterate(CoupledLoads::kDt, 1e-12 * loads.shape))
            << (reuse ? "modified" : "full") << " Newton, step " << step << ", subiteration " << k;
        EXPECT_LE(s.newton_iterations, 3) << (reuse ? "modified" : "full") << " Newton, step " << step;
      }
      stepper.commit();
      stepper.nodal_motion(t, r);
      EXPECT_LT(t.cwiseAbs().maxCoeff(), 1e-15) << "step " << step << ": the wing stays at rest [m]";
    }
  }
}

namespace {

/// A velocity in the shape of the wing's lowest mode (linear model), scaled so that its largest
/// DOF velocity is v_max [m/s or rad/s: the largest is a rotation rate].
Eigen::VectorXd first_mode_velocity(const CorotationalWing& wing, double v_max) {
  SparseMatrix K = wing.base.make_matrix();
  wing.base.assemble_stiffness(K);
  const Modes modes = lowest_modes(K, wing.M, 1, -1.0);
  const Eigen::VectorXd v0 = modes.phi.col(0);
  return v0 * (v_max / v0.cwiseAbs().maxCoeff());
}

/// The wing released with velocity v0, no loads, `steps` steps of dt [s] with full Newton (reuse =
/// false) or modified Newton with warm starts (the node's defaults): the trailing-edge tip's z of
/// every committed step [m], its largest |z|, the range of the total energy (kinetic + strain)
/// [J] and the Newton counts. A step that throws is a test failure and ends the run.
struct FreeVibration {
  std::vector<double> z;
  double z_max = 0.0, e_min = 1e300, e_max = 0.0;
  long iterations = 0, factorizations = 0;
};
FreeVibration free_vibration(const CorotationalWing& wing, const Eigen::VectorXd& v0, bool reuse, int steps, double dt,
                             TimeIntegration scheme) {
  NewtonOptions o;
  o.reuse_factorization = reuse;
  o.warm_start = reuse;
  StructuralStepper stepper(wing.model, wing.M, 0.0, 0.0, o, &v0, scheme);
  NewmarkIntegrator energy(wing.model, wing.M, 0.0, 0.0, o);
  const int tip = wing.base.mesh().n_nodes() - 1;
  const Eigen::VectorXd p = Eigen::VectorXd::Zero(wing.base.mesh().n_nodes());
  FreeVibration out;
  Eigen::VectorXd t, r;
  for (int step = 1; step <= steps; ++step) {
    StepStatus s;
    EXPECT_NO_THROW(s = stepper.subiterate(dt, p)) << (reuse ? "modified" : "full") << " Newton, step " << step;
    if (::testing::Test::HasFailure()) return out;
    out.iterations += s.newton_iterations;
    out.factorizations += s.factorizations;
    stepper.commit();
    stepper.nodal_motion(t, r);
    out.z.push_back(t(3 * tip + 2));
    out.z_max = std::max(out.z_max, std::abs(t(3 * tip + 2)));
    const double e = energy.kinetic_energy(stepper.committed()) + energy.strain_energy(stepper.committed());
    out.e_min = std::min(out.e_min, e);
    out.e_max = std::max(out.e_max, e);
  }
  return out;
}

/// Largest |z_a - z_b| of two tip histories [m].
double largest_difference(const FreeVibration& a, const FreeVibration& b) {
  double diff = 0.0;
  for (std::size_t i = 0; i < a.z.size(); ++i) diff = std::max(diff, std::abs(a.z[i] - b.z[i]));
  return diff;
}

}  // namespace

TEST(ModifiedNewton, LargeAmplitudeFreeVibrationOfTheWing) {
  // The coarse wing released in its first mode with a tip velocity that carries it to about
  // 100 mm (43 % of the semispan) without loads, 0.4 ms steps (the coupled step) for 0.04 s, past
  // the first extreme. The step's first increment from the committed state stretches the
  // membrane (|r| grows 4-5 times): modified Newton switches to full Newton for the rest of such a
  // solve, and the tangent it factors from then on is the one at the current iterate. (Before
  // that was so, the switched solve factored the tangent of its starting point once more and
  // diverged at step 1, an element beyond 90 degrees.) Both variants complete, agree within the
  // Newton tolerance and conserve the energy to 1 % (average-acceleration Newmark conserves the
  // energy of a linear system exactly; for a nonlinear one it does not in general, Simo &
  // Tarnow, ZAMP 43 (1992): measured 0.17 % here over 0.04 s).
  const CorotationalWing wing;
  // Largest DOF velocity 80 (a rotation rate, rad/s).
  const Eigen::VectorXd v0 = first_mode_velocity(wing, 80.0);
  const auto scheme = TimeIntegration::average_acceleration();
  const FreeVibration full = free_vibration(wing, v0, false, 100, 4.0e-4, scheme),
                      modified = free_vibration(wing, v0, true, 100, 4.0e-4, scheme);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const double diff = largest_difference(full, modified);
  std::printf("largest tip z %.4f m; modified - full Newton: %.2e of it; energy %.5f .. %.5f J (full), "
              "iterations / factorizations a step: full %.2f / %.2f, modified %.2f / %.2f\n",
              full.z_max, diff / full.z_max, full.e_min, full.e_max, full.iterations / 100.0,
              full.factorizations / 100.0, modified.iterations / 100.0, modified.factorizations / 100.0);
  EXPECT_GT(full.z_max, 0.08);
  EXPECT_LT(diff, 1e-5 * full.z_max);
  EXPECT_LT(full.e_max - full.e_min, 0.01 * full.e_max);
  EXPECT_LT(modified.e_max - modified.e_min, 0.01 * modified.e_max);
}

TEST(ModifiedNewton, AKeptTangentsIncrementThatHardlyContractsIsTakenBack) {
  // The coarse wing released in its first mode with a largest DOF velocity of 160 rad/s (a tip
  // velocity that carries it past 150 mm, two thirds of the semispan), no loads,
  // generalized-alpha with rho_inf = 0.5 and 0.2 ms steps (the 5.46 psi coupled case at half its
  // step), 40 steps. In step 1 the tangent formed at rest takes |r| from 2725 to 3568 N (the
  // linearised step stretches the membrane, 1.3 times: under backtrack_ratio, so the solve stays
  // modified Newton); that tangent, kept, is far softer than the current one in the tip
  // rotations (the lowest eigenvalues of K_0 are 0.07 to 0.1 N m/rad, rotations of the tip
  // nodes), and its next increment, 270 times the one of the tangent formed there, lowers |r| only
  // to 3249 N. When that increment was taken (and the tangent refreshed after it, at its end), the
  // fresh increment from there was 10.6 (m and rad) and an element went beyond 90 degrees: step 1
  // failed, where full Newton converges in 3 iterations (the coupled 0.2 ms runs at 5.46 psi
  // stopped this way at step 202). Taken back, with the tangent re-formed at its start, the solve
  // converges (measured: 6 iterations, 2 factorizations, 1 increment taken back); the run, to
  // 154 mm, agrees with full Newton on the same equations (the reference) within 1e-5 of the
  // largest tip deflection, the bound of LargeAmplitudeFreeVibrationOfTheWing (measured 2.8e-8;
  // full Newton 3.12 iterations a step, modified 9.30 with 1.68 factorizations).
  const CorotationalWing wing;
  const Eigen::VectorXd v0 = first_mode_velocity(wing, 160.0);
  constexpr int kSteps = 40;
  constexpr double kDt = 2.0e-4;  // [s]
  const auto scheme = TimeIntegration::generalized_alpha(0.5);
  // Step 1 alone: the increment is taken back (what failed before).
  {
    NewtonOptions o;
    o.reuse_factorization = true;
    NewmarkIntegrator integrator(wing.model, wing.M, 0.0, 0.0, o, scheme);
    DynamicState next;
    const NewtonReport rep = integrator.step(integrator.initial(&v0), kDt, {}, next);
    std::printf("step 1, modified Newton: %s, %d iterations, %d factorizations, %d increments taken back for a "
                "refresh before them\n",
                rep.converged ? "converged" : rep.failure.c_str(), rep.iterations, rep.factorizations,
                rep.refreshes_before);
    ASSERT_TRUE(rep.converged) << rep.failure;
    EXPECT_GE(rep.refreshes_before, 1);
  }
  const FreeVibration full = free_vibration(wing, v0, false, kSteps, kDt, scheme),
                      modified = free_vibration(wing, v0, true, kSteps, kDt, scheme);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const double diff = largest_difference(full, modified), z_max = full.z_max;
  std::printf("largest tip z %.4f m; modified - full Newton: %.2e of it; iterations / factorizations a step: full "
              "%.2f / %.2f, modified %.2f / %.2f\n",
              z_max, diff / z_max, full.iterations / double(kSteps), full.factorizations / double(kSteps),
              modified.iterations / double(kSteps), modified.factorizations / double(kSteps));
  EXPECT_GT(z_max, 0.05);
  EXPECT_LT(diff, 1e-5 * z_max);
}
