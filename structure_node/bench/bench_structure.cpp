// Speed of the linear shell model on the paper's baseline wing: 61 x 61 matched mesh, 3600
// elements, 21960 free DOFs. Targets (issue 3): assembly + factorization < 20 ms, ten modes < 1 s,
// one core.
#include <benchmark/benchmark.h>

#include "geometry/wing_planform.hpp"
#include "linear_shell_model.hpp"
#include "linear_solver.hpp"
#include "modal_analysis.hpp"
#include "newton_statics.hpp"
#include "corotational_element.hpp"
#include "rotation.hpp"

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

// One co-rotational element: internal force and consistent tangent (issue 4).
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
// internal force and tangent, CHOLMOD factorization, solve (issue 4 target: < 30 ms, one core).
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

}  // namespace

BENCHMARK_MAIN();
