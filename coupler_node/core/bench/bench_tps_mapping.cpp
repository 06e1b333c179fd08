// Cost of the interface mappings (coupler_core, mapping/) for the paper's sizes: 3600 structural
// nodes (60 x 60 on the wing) to the 15369 = 141 x 109 fluid surface points, and 3600 -> 3600
// (a second, non-coincident 60 x 60 distribution).
// Dense thin-plate spline (thin_plate_spline.hpp): build + factor (Phi, QR of P, Cholesky of
// Q2^T Phi Q2: n^3/3 flops), the interpolation matrix H^T (2 n^2 m flops), one consistent map of
// 6 components with H (a product) or on the fly (fit + evaluate), the conservative map on the fly.
// Partition-of-unity TPS (partition_of_unity.hpp): the whole InterfaceMapping construction in
// both of the coupler's directions (Arg 0: 3600 -> 15369, Arg 2: 15369 -> 3600), one consistent
// and one conservative map of 6 components, and (BM_PuAgainstDenseTps) its difference from the
// dense TPS on smooth fields at the full size. Google Benchmark; run:
//   build/bin/bench_tps_mapping            (OMP_NUM_THREADS sets the threads)
//   build/bin/bench_tps_mapping --benchmark_filter=Pu    (the partition of unity alone)
#include <benchmark/benchmark.h>

#include <cmath>

#include "coupler_node/core/mapping/interface_mapping.hpp"
#include "coupler_node/core/mapping/planar_frame.hpp"
#include "coupler_node/core/mapping/thin_plate_spline.hpp"
#include "common/geometry/wing_planform.hpp"

namespace {

using namespace aero::coupler;

PointMatrix wing_points(int n_chord, int n_span, double chord_clustering) {
  const aero::geometry::CroppedDeltaPlanform planform;
  const aero::geometry::SurfaceDistribution dist{n_chord, n_span, chord_clustering, 0.5};
  const auto pts = aero::geometry::wing_surface_points(planform, dist);
  PointMatrix p(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    p.row(static_cast<Eigen::Index>(i)) << pts[i].x_m, pts[i].y_m, 0.0;
  }
  return p;
}

struct Case {
  PointMatrix source, target;  // Arg 2 (partition of unity only): the 15369 fluid points are the source
  PlanarFrame frame;
  Eigen::MatrixX2d source_plane, target_plane;
  Eigen::MatrixXd fields;  // 6 smooth components on the source points
};

const Case& get_case(int target_kind) {
  static Case cases[3];
  static bool ready[3] = {false, false, false};
  Case& c = cases[target_kind];
  if (!ready[target_kind]) {
    c.source = target_kind == 2 ? wing_points(141, 109, 0.5) : wing_points(60, 60, 0.5);
    c.target = target_kind == 0 ? wing_points(141, 109, 0.5) : target_kind == 1 ? wing_points(60, 60, 0.3)
                                                                                : wing_points(60, 60, 0.5);
    c.frame = fit_planar_frame(c.source, "structure");
    c.source_plane = c.frame.to_plane(c.source);
    c.target_plane = c.frame.to_plane(c.target);
    c.fields.resize(c.source.rows(), 6);
    for (Eigen::Index i = 0; i < c.source.rows(); ++i) {
      const double x = c.source(i, 0), y = c.source(i, 1);
      for (int f = 0; f < 6; ++f) c.fields(i, f) = std::sin((f + 1) * x) * std::cos(3.0 * y);
    }
    ready[target_kind] = true;
  }
  return c;
}

void set_label(benchmark::State& state, const Case& c) {
  state.SetLabel(std::to_string(c.source.rows()) + " -> " + std::to_string(c.target.rows()));
}

/// Accuracy check at the benchmark's size: a linear field (a rigid motion's displacement is one)
/// must be reproduced exactly, to round-off [m]; then the label.
void linear_field_check(benchmark::State& state, const InterfaceMapping& m, const Case& c) {
  const Eigen::MatrixXd lin_s = (0.01 + 0.05 * c.source.col(0).array() - 0.2 * c.source.col(1).array()).matrix();
  const Eigen::MatrixXd lin_t = (0.01 + 0.05 * c.target.col(0).array() - 0.2 * c.target.col(1).array()).matrix();
  state.counters["linear_max_err_m"] = (m.map_consistent(lin_s) - lin_t).cwiseAbs().maxCoeff();
  set_label(state, c);
}

void BM_TpsBuildFactor(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ThinPlateSpline tps(c.source_plane);
    benchmark::DoNotOptimize(tps.size());
  }
  set_label(state, c);
}

void BM_TpsInterpolationMatrix(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  const ThinPlateSpline tps(c.source_plane);
  for (auto _ : state) {
    Eigen::MatrixXd ht = tps.interpolation_matrix_transpose(c.target_plane);
    benchmark::DoNotOptimize(ht.data());
  }
  set_label(state, c);
}

void BM_MappingBuildTotal(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  MappingOptions o;
  o.method = MappingMethod::kThinPlateSpline;
  for (auto _ : state) {
    InterfaceMapping m(c.source, c.target, o);
    benchmark::DoNotOptimize(m.target_size());
  }
  set_label(state, c);
}

void BM_ApplyConsistentMatrix(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  MappingOptions o;
  o.method = MappingMethod::kThinPlateSpline;
  const InterfaceMapping m(c.source, c.target, o);
  for (auto _ : state) {
    Eigen::MatrixXd out = m.map_consistent(c.fields);
    benchmark::DoNotOptimize(out.data());
  }
  linear_field_check(state, m, c);
}

void BM_ApplyConsistentOnTheFly(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  const ThinPlateSpline tps(c.source_plane);
  for (auto _ : state) {
    Eigen::MatrixXd out = tps.evaluate(tps.fit(c.fields), c.target_plane);
    benchmark::DoNotOptimize(out.data());
  }
  set_label(state, c);
}

void BM_ApplyConservativeOnTheFly(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  const ThinPlateSpline tps(c.source_plane);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Ones(c.target.rows(), 6);
  for (auto _ : state) {
    Eigen::MatrixXd out = tps.apply_transpose(c.target_plane, g);
    benchmark::DoNotOptimize(out.data());
  }
  set_label(state, c);
}

MappingOptions pu_options() {
  MappingOptions o;
  o.method = MappingMethod::kPartitionOfUnity;
  return o;
}

void pu_counters(benchmark::State& state, const InterfaceMapping& m) {
  // The partition of unity's own figures: storage of H [MB], entries, patches.
  state.counters["H_MB"] = static_cast<double>(m.partition_of_unity_stats().bytes) / 1048576.0;
  state.counters["H_nonzeros"] = static_cast<double>(m.partition_of_unity_stats().nonzeros);
  state.counters["patches"] = static_cast<double>(m.partition_of_unity_stats().patches);
  state.counters["points_per_patch"] = m.partition_of_unity_stats().mean_points_per_patch;
}

void BM_PuBuildTotal(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    InterfaceMapping m(c.source, c.target, pu_options());
    benchmark::DoNotOptimize(m.target_size());
  }
  const InterfaceMapping m(c.source, c.target, pu_options());
  pu_counters(state, m);
  set_label(state, c);
}

void BM_PuApplyConsistent(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  const InterfaceMapping m(c.source, c.target, pu_options());
  for (auto _ : state) {
    Eigen::MatrixXd out = m.map_consistent(c.fields);
    benchmark::DoNotOptimize(out.data());
  }
  linear_field_check(state, m, c);
}

void BM_PuApplyConservative(benchmark::State& state) {
  const Case& c = get_case(static_cast<int>(state.range(0)));
  const InterfaceMapping m(c.source, c.target, pu_options());
  const Eigen::MatrixXd g = Eigen::MatrixXd::Ones(c.target.rows(), 6);
  for (auto _ : state) {
    Eigen::MatrixXd out = m.map_conservative(g);
    benchmark::DoNotOptimize(out.data());
  }
  set_label(state, c);
}

void BM_PuAgainstDenseTps(benchmark::State& state) {
  // One dense TPS and one PU mapping of the 6 smooth fields sin((f+1) x) cos(3 y) of the source
  // (|f| <= 1), 3600 -> 15369: the largest difference between the two, and each one's largest
  // error against the exact fields at the targets. Slow (the dense build, about 15 s of CPU).
  const Case& c = get_case(0);
  MappingOptions dense;
  dense.method = MappingMethod::kThinPlateSpline;
  Eigen::MatrixXd exact(c.target.rows(), 6);
  for (Eigen::Index i = 0; i < c.target.rows(); ++i)
    for (int f = 0; f < 6; ++f) exact(i, f) = std::sin((f + 1) * c.target(i, 0)) * std::cos(3.0 * c.target(i, 1));
  double diff = 0.0, e_dense = 0.0, e_pu = 0.0;
  for (auto _ : state) {
    const InterfaceMapping md(c.source, c.target, dense), mp(c.source, c.target, pu_options());
    const Eigen::MatrixXd vd = md.map_consistent(c.fields), vp = mp.map_consistent(c.fields);
    diff = (vd - vp).cwiseAbs().maxCoeff();
    e_dense = (vd - exact).cwiseAbs().maxCoeff();
    e_pu = (vp - exact).cwiseAbs().maxCoeff();
  }
  state.counters["max_pu_minus_dense"] = diff;
  state.counters["max_err_dense"] = e_dense;
  state.counters["max_err_pu"] = e_pu;
  set_label(state, c);
}

// Argument: 0 = 3600 -> 15369 (141 x 109), 1 = 3600 -> 3600, 2 = 15369 -> 3600 (partition of unity).
BENCHMARK(BM_TpsBuildFactor)->Arg(0)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TpsInterpolationMatrix)->Arg(0)->Arg(1)->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MappingBuildTotal)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApplyConsistentMatrix)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApplyConsistentOnTheFly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApplyConservativeOnTheFly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PuBuildTotal)->Arg(0)->Arg(2)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PuApplyConsistent)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PuApplyConservative)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PuAgainstDenseTps)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
