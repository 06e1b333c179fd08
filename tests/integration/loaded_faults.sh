#!/usr/bin/env bash
# The three kill tests (IntegrationFaults.Killed*) REPS times in a row with one CPU-bound process
# on each core beside them, then the worst detection time of each pair (kill -> survivor exited).
# The evidence that detection holds under load (docs/protocol.md, "Failures").
#
#   tests/integration/loaded_faults.sh [REPS (default 50)] [BUILD_DIR (default build)] [FILTER]
#
# FILTER (a --gtest_filter of integration_tests, default 'IntegrationFaults.Killed*') repeats other
# tests under the same load, e.g. 'IntegrationFaults.ANodeWithAnotherConfigurationIsRefused'.
#
# Prints the load average after each repetition, one line per pair (n, mean, worst [s]) and the
# number of failed repetitions; exits 1 if any failed. Takes about 12 s a repetition on a 2-core
# machine.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
reps=${1:-50}
build=${2:-$here/build}
filter=${3:-IntegrationFaults.Killed*}
exe="$build/bin/integration_tests"
[ -x "$exe" ] || { echo "loaded_faults.sh: $exe missing (cmake --build $build --target integration_tests)" >&2; exit 2; }
out=$(mktemp)
busy=()
for _ in $(seq "$(nproc)"); do (while :; do :; done) & busy+=($!); done
trap 'kill "${busy[@]}" 2>/dev/null; rm -f "$out" "$out.rep"' EXIT
failed=0
for r in $(seq "$reps"); do
  if ! "$exe" --gtest_filter="$filter" >"$out.rep" 2>&1; then
    failed=$((failed + 1))
    grep -B2 -A12 'Failure$' "$out.rep" | head -60 >&2  # what failed, with the node's log
  fi
  cat "$out.rep" >>"$out"
  echo "loaded_faults.sh: repetition $r of $reps done ($failed failed; load average $(cut -d' ' -f1-3 /proc/loadavg))"
done
echo "loaded_faults.sh: $reps repetitions with $(nproc) busy loops beside them; $failed failed"
awk '/^fault-detection: .* killed at / { k = $2 " killed -> " $8; n[k]++; s[k] += $10; if ($10 > m[k]) m[k] = $10 }
     END { for (k in n) printf "  %-36s n = %3d  mean %.3f s  worst %.3f s\n", k, n[k], s[k] / n[k], m[k] }' "$out" | sort
((failed == 0))
