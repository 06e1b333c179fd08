// Speed of the linear shell model on the paper's baseline wing: 61 x 61 matched mesh, 3600
// elements, 21960 free DOFs. Targets (docs/structure.md, "Speed"): assembly + factorization < 20 ms,
// ten modes < 1 s, one core.
#include <benchmark/benchmark.h>

#include <cmath>

#include "common/geometry/wing_planform.hpp"
#include "structure_node/core/linear_shell_model.hpp"
#include "structure_node/core/linear_solver.hpp"
#include "structure_node/core/modal_analysis.hpp"
#include "structure_node/core/newton_statics.hpp"
#include "structure_node/core/corotational_element.hpp"
#include "structure_node/core/rotation.hpp"
#include "structure_node/core/structural_stepper.hpp"

using namespace aero::structure;

namespace {

const LinearShellModel& baseline_wing() {
  static const LinearShellModel model = [] {
    aero::geometry::CroppedDeltaPlanform pf;
    aero::geometry::SurfaceDistribution d{61, 61, 0.5, 0.5};
    const ShellMaterial steel{2.0684271e11, 0.25, 8.89e-4, 7833.49};
    return LinearShellModel::clamped(matched_wing_mesh(pf, d), steel, {});
  }();
  return model;
}

void BM_ElementStiffness(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  for (auto _ : state) {
    Mat24 K = to_global(m.frames()[17], shell_local_stiffness(m.frames()[17], m.material(), m.options()));
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_ElementStiffness);

void BM_AssembleStiffness(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  SparseMatrix K = m.make_matrix();
  for (auto _ : state) {
    m.assemble_stiffness(K);
    benchmark::DoNotOptimize(K.valuePtr());
  }
  state.counters["elements"] = m.mesh().n_elements();
  state.counters["dofs"] = m.dofs().n_free();
}
BENCHMARK(BM_AssembleStiffness)->Unit(benchmark::kMillisecond);

void BM_Factorize(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  SparseMatrix K = m.make_matrix();
  m.assemble_stiffness(K);
  SpdSolver solver;
  solver.analyze(K);  // symbolic analysis once (the pattern never changes)
  for (auto _ : state) solver.factorize(K);
}
BENCHMARK(BM_Factorize)->Unit(benchmark::kMillisecond);

void BM_AssembleAndFactorize(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  SparseMatrix K = m.make_matrix();
  m.assemble_stiffness(K);
  SpdSolver solver;
  solver.analyze(K);
  for (auto _ : state) {
    m.assemble_stiffness(K);
    solver.factorize(K);
  }
}
BENCHMARK(BM_AssembleAndFactorize)->Unit(benchmark::kMillisecond);

void BM_TenModes(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  SparseMatrix K = m.make_matrix(), M = m.make_matrix();
  m.assemble_stiffness(K);
  m.assemble_mass(M);
  for (auto _ : state) {
    Modes modes = lowest_modes(K, M, 10, -1.0);
    benchmark::DoNotOptimize(modes.omega2.data());
  }
}
BENCHMARK(BM_TenModes)->Unit(benchmark::kMillisecond);

// An equilibrium state of the wing for the Newton-iteration benchmark: the co-rotational static
// solution under 0.1 psi (689.5 Pa), where the tangent is positive definite.
ShellState deformed_wing(const NonlinearShellModel& nl) {
  LoadCase load;
  load.pressure_pa = 689.4757;
  return solve_static_path(nl, load, {1.0}, {}, {}).back().state;
}

// One co-rotational element: internal force and consistent tangent (corotational_element.hpp;
// Felippa & Haugen 2005).
void BM_CorotationalElement(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const ElementFrame& f0 = m.frames()[17];
  const Mat24 Kl = shell_local_stiffness(f0, m.material(), m.options());
  CorotationalNodes n;
  n.x = m.mesh().element_nodes(17);
  for (int a = 0; a < 4; ++a) {
    n.x(a, 2) += 0.001 * a;
    n.R[a] = rotation_exp(Eigen::Vector3d(0.01 * a, -0.02, 0.003));
  }
  Vec24 f;
  Mat24 K;
  for (auto _ : state) {
    corotational_element(f0, Kl, n, f, &K);
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_CorotationalElement)->Unit(benchmark::kMicrosecond);

// The same element differentiated by 12- and 15-variable jets (the implementation before the
// chain-rule kinematics; the tests' oracle).
void BM_CorotationalElementJets(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const ElementFrame& f0 = m.frames()[17];
  const Mat24 Kl = shell_local_stiffness(f0, m.material(), m.options());
  CorotationalNodes n;
  n.x = m.mesh().element_nodes(17);
  for (int a = 0; a < 4; ++a) {
    n.x(a, 2) += 0.001 * a;
    n.R[a] = rotation_exp(Eigen::Vector3d(0.01 * a, -0.02, 0.003));
  }
  Vec24 f;
  Mat24 K;
  for (auto _ : state) {
    corotational_element_jets(f0, Kl, n, f, &K);
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_CorotationalElementJets)->Unit(benchmark::kMicrosecond);

// Assembly alone: internal force and symmetric tangent of the 3600-element co-rotational wing.
void BM_CorotationalAssembly(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const NonlinearShellModel nl(m, ModelKind::corotational);
  const ShellState s = deformed_wing(nl);
  SparseMatrix K = m.make_matrix();
  Eigen::VectorXd f(nl.n_free());
  for (auto _ : state) {
    nl.internal_force(s, f, &K);
    benchmark::DoNotOptimize(K.valuePtr());
  }
}
BENCHMARK(BM_CorotationalAssembly)->Unit(benchmark::kMillisecond);

// One Newton iteration of the co-rotational model on the 3600-element wing: assembly of the
// internal force and tangent, CHOLMOD factorization, solve (target < 30 ms, one core: docs/structure.md,
// "Speed of part 2").
void BM_CorotationalNewtonIteration(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const NonlinearShellModel nl(m, ModelKind::corotational);
  const ShellState s = deformed_wing(nl);
  SparseMatrix K = m.make_matrix();
  Eigen::VectorXd f(nl.n_free()), dq;
  nl.internal_force(s, f, &K);
  SpdSolver solver;
  solver.analyze(K);
  for (auto _ : state) {
    nl.internal_force(s, f, &K);
    solver.factorize(K);
    dq = solver.solve(f);
    benchmark::DoNotOptimize(dq.data());
  }
}
BENCHMARK(BM_CorotationalNewtonIteration)->Unit(benchmark::kMillisecond);

// The internal force alone (no tangent) of the 3600-element co-rotational wing: what a modified
// Newton iteration assembles.
void BM_CorotationalResidualOnly(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const NonlinearShellModel nl(m, ModelKind::corotational);
  const ShellState s = deformed_wing(nl);
  Eigen::VectorXd f(nl.n_free());
  for (auto _ : state) {
    nl.internal_force(s, f, nullptr);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_CorotationalResidualOnly)->Unit(benchmark::kMillisecond);

// One modified-Newton iteration on the same wing: the internal force and a solve with a kept
// factorization (the tangent is neither assembled nor factored).
void BM_CorotationalModifiedNewtonIteration(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const NonlinearShellModel nl(m, ModelKind::corotational);
  const ShellState s = deformed_wing(nl);
  SparseMatrix K = m.make_matrix();
  Eigen::VectorXd f(nl.n_free()), dq;
  nl.internal_force(s, f, &K);
  SpdSolver solver;
  solver.analyze(K);
  solver.factorize(K);
  for (auto _ : state) {
    nl.internal_force(s, f, nullptr);
    solver.solve_into(f, dq);
    benchmark::DoNotOptimize(dq.data());
  }
}
BENCHMARK(BM_CorotationalModifiedNewtonIteration)->Unit(benchmark::kMillisecond);

// The structure's part of a coupled time step on the 3600-element co-rotational wing: a Newmark
// step of dt = 0.4 ms (the coarse case's) solved three times, as three global subiterations do,
// for pressure jumps that converge to the step's load p(x, t) = p0 (1 - x / c_r) sin(2 pi 28 Hz t),
// p0 = 2000 Pa (iterate k: p (1 + 1e-2 10^(1-k))), then committed. One benchmark iteration is one
// time step from rest on. Arg 0: full Newton (a factorization every iteration), 1: modified
// Newton with factorization reuse ([structure] newton_reuse_factorization), 2: and each
// subiteration started from the previous one's answer ([structure] subiteration_warm_start; 2 is
// the default of the case files).
void BM_CoupledStructureStep(benchmark::State& state) {
  const LinearShellModel& m = baseline_wing();
  const NonlinearShellModel nl(m, ModelKind::corotational);
  SparseMatrix M = m.make_matrix();
  m.assemble_mass(M);
  NewtonOptions newton;
  newton.reuse_factorization = state.range(0) >= 1;
  newton.warm_start = state.range(0) == 2;
  StructuralStepper stepper(nl, M, 0.0, 0.0, newton);
  const double dt = 4.0e-4, p0 = 2000.0, f_hz = 28.0, c_r = 0.381;
  const int n = m.mesh().n_nodes();
  Eigen::VectorXd shape(n), p(n);
  for (int v = 0; v < n; ++v) shape(v) = 1.0 - m.mesh().nodes_m[v].x() / c_r;
  long steps = 0, subiterations = 0, iterations = 0, factorizations = 0;
  for (auto _ : state) {
    ++steps;
    const double load = p0 * std::sin(2.0 * 3.14159265358979 * f_hz * steps * dt);
    for (int k = 1; k <= 3; ++k) {
      p = load * (1.0 + 1e-2 * std::pow(10.0, 1 - k)) * shape;
      const StepStatus st = stepper.subiterate(dt, p);
      ++subiterations;
      iterations += st.newton_iterations;
      factorizations += st.factorizations;
    }
    stepper.commit();
  }
  state.counters["newton_per_sub"] = static_cast<double>(iterations) / static_cast<double>(subiterations);
  state.counters["factorizations_per_sub"] = static_cast<double>(factorizations) / static_cast<double>(subiterations);
}
BENCHMARK(BM_CoupledStructureStep)->Arg(0)->Arg(1)->Arg(2)->Iterations(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
