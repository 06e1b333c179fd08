#!/usr/bin/env bash
# Median and 95th-percentile round-trip time of one coupling exchange of baseline size over
# loopback DDS: a Displacement of 141 x 109 points out (translation + rotation), the
# SurfacePressure back, between two processes (coupler_node and fluid_node sides). Builds the
# benchmark first if needed.
#
#   scripts/bench_transport.sh [--build-dir DIR] [--secure] [bench_transport options: --exchanges N --points N ...]
#
#   --secure   with DDS Security (scripts/make_security.sh: authenticated participants, data
#              encrypted, messages signed), made afresh in a temporary folder for a fresh
#              domain and run id; the figure to compare with the same command without --secure
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$here/build"
secure=0
args=()
while (($#)); do
  case "$1" in
    --build-dir) build=$2; shift ;;
    --secure) secure=1 ;;
    *) args+=("$1") ;;
  esac
  shift
done
if [ ! -f "$build/CMakeCache.txt" ]; then "$here/scripts/setup.sh" --no-build --build-dir "$build"; cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release; fi
cmake --build "$build" --target bench_transport -j 2 >/dev/null
if ((secure)); then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  domain=$((200 + $$ % 30))
  run_id="bench-secure-$$"
  "$here/scripts/make_security.sh" "$tmp" --domain "$domain" --run-id "$run_id" --days 1 --nodes "coupler_node fluid_node" >/dev/null
  "$build/bin/bench_transport" --domain "$domain" --run-id "$run_id" --security "$tmp/security" "${args[@]}"
else
  exec "$build/bin/bench_transport" "${args[@]}"
fi
