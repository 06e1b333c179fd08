// Google Benchmark of the fluid core on the medium delta wing grid (71 x 55 x 81, 31 x 29 wing
// points): microseconds per grid point per Newton-like subiteration (right-hand side, three
// implicit sweeps, update, boundary conditions, positivity check) with 1 and 2 OpenMP threads,
// the pieces separately, and bytes of solver memory per grid point.
//   scripts/bench_fluid.sh     (builds and runs this binary)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <time.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "fluid_node/core/deforming_flow.hpp"
#include "fluid_node/core/euler_solver.hpp"
#include "fluid_node/core/grid_generation.hpp"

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

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall-clock and process-CPU (all threads) microseconds per grid point per call; on a loaded
// machine the CPU figure divided by the thread count is the better estimate of the unloaded time.
struct PerPoint {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double c0 = process_cpu_seconds();
};

void set_counters(benchmark::State& st, const EulerSolver& s, const PerPoint& t) {
  const double np = static_cast<double>(s.grid().points());
  const double n = static_cast<double>(st.iterations());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t.t0).count();
  st.counters["wall_us_per_pt"] = 1e6 * wall / (n * np);
  st.counters["cpu_us_per_pt"] = 1e6 * (process_cpu_seconds() - t.c0) / (n * np);
  st.counters["bytes_per_pt"] = static_cast<double>(s.bytes_allocated()) / np;
}

void BM_Subiteration(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  s.begin_step();
  PerPoint t;
  for (auto _ : st) benchmark::DoNotOptimize(s.subiteration(0.01, 0.01));
  set_counters(st, s, t);
}

// Newton-Krylov subiteration (SubiterationMethod::gmres) with m = range(1) Krylov vectors and no
// early stop: m + 1 residual evaluations and m factored-operator applications, plus the Krylov
// vector operations; compare with BM_Subiteration (one of each). The counter evals_per_subit
// is the residual evaluations per call.
void BM_SubiterationGmres(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  static std::unique_ptr<EulerSolver> s;
  if (!s) s = std::make_unique<EulerSolver>(medium_solver());
  SchemeParameters& p = s->mutable_parameters();
  p.subiteration_method = SubiterationMethod::gmres;
  p.krylov_dimension = static_cast<int>(st.range(1));
  p.krylov_forcing = 0.0;
  s->begin_step();
  PerPoint t;
  for (auto _ : st) benchmark::DoNotOptimize(s->subiteration(0.01, 0.01));
  set_counters(st, *s, t);
  st.counters["evals_per_subit"] = s->krylov_statistics().residual_evaluations;
}

void BM_Residual(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  PerPoint t;
  for (auto _ : st) s.compute_residual(0.01, s.step_phi());
  set_counters(st, s, t);
}

void BM_Sweep(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  const int d = static_cast<int>(st.range(1));
  s.compute_residual(0.01, s.step_phi());
  s.scale_residual(0.0, 0.01, s.step_phi());
  PerPoint t;
  for (auto _ : st) s.implicit_sweep(d);
  set_counters(st, s, t);
}

void BM_UpdateAndBoundaryConditions(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& s = medium_solver();
  s.compute_residual(0.01, s.step_phi());
  s.scale_residual(0.0, 0.01, s.step_phi());
  for (int d = 0; d < 3; ++d) s.implicit_sweep(d);
  PerPoint t;
  for (auto _ : st) {
    s.begin_step();  // restores U^p = U^n so that the same Delta U can be applied again (a copy, included)
    s.update();
    s.apply_boundary_conditions();
    s.check_positivity();
  }
  set_counters(st, s, t);
}

// Grid motion of one subiteration of a coupled step: algebraic deformation with its Jacobian
// check, grid velocities, and the metric update (spatial, time metrics, GCL term). Compare with
// BM_Subiteration (target: below 20% of it).
DeformingGridFlow& medium_flow() {
  static std::unique_ptr<DeformingGridFlow> f;
  if (!f) {
    const auto& s = medium_solver();
    f = std::make_unique<DeformingGridFlow>(s, AlgebraicGridMotion(s.grid(), *s.grid().slot, 1.0), 0.01);
    f->begin_step();
  }
  return *f;
}

void BM_GridMotionAndMetrics(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& f = medium_flow();
  std::vector<double> d(3 * static_cast<std::size_t>(f.motion().surface_points()), 0.0);
  for (std::size_t p = 2; p < d.size(); p += 3) d[p] = 0.01;
  PerPoint t;
  for (auto _ : st) benchmark::DoNotOptimize(f.move_grid(d).min_jinv);
  set_counters(st, f.solver(), t);
}

void BM_MetricsOnly(benchmark::State& st) {
  omp_set_num_threads(static_cast<int>(st.range(0)));
  auto& f = medium_flow();
  PerPoint t;
  for (auto _ : st) f.solver().update_metrics(f.grid_velocity());
  set_counters(st, f.solver(), t);
}

BENCHMARK(BM_GridMotionAndMetrics)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MetricsOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Subiteration)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SubiterationGmres)->ArgsProduct({{1, 2}, {5}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Residual)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Sweep)->ArgsProduct({{1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UpdateAndBoundaryConditions)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
