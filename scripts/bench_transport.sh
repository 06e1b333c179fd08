#!/usr/bin/env bash
# Median and 95th-percentile round-trip time of one coupling exchange of baseline size over
# loopback DDS: a Displacement of 141 x 109 points out (translation + rotation), the
# SurfacePressure back, between two processes. Builds the benchmark first if needed.
#
#   scripts/bench_transport.sh [--build-dir DIR] [bench_transport options: --exchanges N --points N ...]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$here/build"
if [ "${1:-}" = "--build-dir" ]; then build=$2; shift 2; fi
if [ ! -f "$build/CMakeCache.txt" ]; then "$here/scripts/setup.sh" --no-build --build-dir "$build"; cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release; fi
cmake --build "$build" --target bench_transport -j 2 >/dev/null
exec "$build/bin/bench_transport" "$@"
