#!/usr/bin/env bash
# Fluid core benchmark: us per grid point per subiteration on the medium delta wing grid with 1
# and 2 threads, the pieces (right-hand side, each sweep, update + BCs), bytes per point, and the
# grid motion + metric update of a deforming-grid subiteration (BM_GridMotionAndMetrics, BM_MetricsOnly).
# Usage: scripts/bench_fluid.sh [build-dir]     (default: build)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
cmake --build "$build" --target fluid_bench -j2 >/dev/null
export OMP_PROC_BIND=close OMP_WAIT_POLICY=active
"$build/bin/fluid_bench" --benchmark_min_time=2 --benchmark_counters_tabular=true
