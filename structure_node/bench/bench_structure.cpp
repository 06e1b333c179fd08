// Speed of the linear shell model on the paper's baseline wing: 61 x 61 matched mesh, 3600
// elements, 21960 free DOFs. Targets (issue 3): assembly + factorization < 20 ms, ten modes < 1 s,
// one core.
#include <benchmark/benchmark.h>

#include "geometry/wing_planform.hpp"
#include "linear_shell_model.hpp"
#include "linear_solver.hpp"
#include "modal_analysis.hpp"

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

}  // namespace

BENCHMARK_MAIN();
