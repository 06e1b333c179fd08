// Google Benchmark of the fluid core on the medium delta wing grid (71 x 55 x 81, 31 x 29 wing
// points): microseconds per grid point per Newton-like subiteration (right-hand side, three
// implicit sweeps, update, boundary conditions, positivity check) with 1 and 2 OpenMP threads,
// the pieces separately, and bytes of solver memory per grid point.
//   scripts/bench_fluid.sh     (builds and runs this binary)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>

#include "euler_solver.hpp"
#include "grid_generation.hpp"

namespace {

using namespace aero::fluid;

EulerSolver& medium_solver() {
  static std::unique_ptr<EulerSolver> s;
  if (!s) {
    DeltaWingGridSpec spec;
    spec.n = {71, 55, 81};
    spec.surface.n_chord = 31;
    spec.surface.n_span = 29;
    spec.wall_spacing = 1e-3;
    s = std::make_unique<EulerSolver>(make_delta_wing_grid(spec), SchemeParameters{}, FreeStream{0.87, 2.0 * M_PI / 180.0});
    s->apply_boundary_conditions();
    for (int it = 0; it < 20; ++it) s->steady_iteration(5.0);  // a developed, non-uniform flow
    s->set_time_levels_from_state();
    s->commit();
  }
  return *s;
}

void set_counters(benchmark::State& st, const EulerSolver& s) {
  const double np = static_cast<double>(s.grid().points());
  st.counters["us_per_point"] = benchmark::Counter(np * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["bytes_per_point"] = static_cast<double>(s.bytes_allocated()) / np;
  st.counters["points"] = np;
}

void BM_Subiteration(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  s.begin_step();
  for (auto _ : st) benchmark::DoNotOptimize(s.subiteration(0.01, 0.01));
  set_counters(st, s);
}

void BM_Residual(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  for (auto _ : st) s.compute_residual(0.01);
  set_counters(st, s);
}

void BM_Sweep(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  const int d = static_cast<int>(st.range(1));
  s.compute_residual(0.01);
  s.scale_residual(0.0, 0.01);
  for (auto _ : st) s.implicit_sweep(d);
  set_counters(st, s);
}

void BM_UpdateAndBoundaryConditions(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  s.compute_residual(0.01);
  s.scale_residual(0.0, 0.01);
  for (int d = 0; d < 3; ++d) s.implicit_sweep(d);
  for (auto _ : st) {
    s.update();
    s.apply_boundary_conditions();
    s.check_positivity();
  }
  set_counters(st, s);
}

BENCHMARK(BM_Subiteration)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Residual)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sweep)->ArgsProduct({{1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UpdateAndBoundaryConditions)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
