#!/usr/bin/env bash
# tests/sweep/test_lco_study_retry.sh BIN_DIR STANDIN SOURCE_DIR: scripts/lco_study.sh retries a
# point whose run failed in a way a restart can cure, from its newest checkpoint, and only that.
# The analytic stand-ins (tests/coupler_bus/standin_node.cpp, NOT solvers) behind the fluid_node
# and structure_node names; 30 steps a point, a checkpoint every 5; faults chosen by the point's
# run folder (its q):
#   q = 2.0: the structure node is killed (SIGKILL) at step 12 on its first launch only: run.sh
#            exits 137, the driver continues the point from its checkpoint of step 10 (retry 1 of
#            2) and it completes with 30 whole steps;
#   q = 2.5: the fluid reports a NaN pressure at step 4 (a failed solution, exit 1 from the
#            stand-in): not retried, one launch;
#   q = 3.0: the structure node is killed at step 7 on every launch: retried twice from step 5,
#            then "failed" with its retries used up (DIR/.../linear-q3.0.retries: used=2,
#            last_exit=137).
# A second call without options leaves q = 2.0 ("completed earlier") and q = 2.5 (named as a
# failure a restart would repeat) alone and does not run q = 3.0 again; a third with
# --retries 3 gives q = 3.0 one more launch. Exit status 1 (some point failed) each time.
set -uo pipefail
bin=$1
standin=$2
src=$3
dir=$(mktemp -d /tmp/aero_study_retry_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $dir)" >&2; exit 1; }
mkdir -p "$dir/bin"
for t in coupler_node postprocess run_summary; do ln -s "$bin/$t" "$dir/bin/$t"; done
wrapper() {  # name, role arguments, the case statement choosing the fault by the run folder
  cat > "$dir/bin/$1" <<WRAPPER
#!/usr/bin/env bash
run=""; prev=""
for a; do [ "\$prev" = --run-dir ] && run=\$a; prev=\$a; done
extra=()
case "\$run" in
$3
esac
exec "$standin" $2 "\${extra[@]}" "\$@"
WRAPPER
  chmod +x "$dir/bin/$1"
}
wrapper structure_node "--role structure --memory 0.5" '
  *-q2.0) [ -e "$run.killed" ] || { : > "$run.killed"; extra=(--die-at-step 12); } ;;
  *-q3.0) extra=(--die-at-step 7) ;;'
wrapper fluid_node "--role fluid" '
  *-q2.5) extra=(--nan-at-step 4) ;;'
export AEROELASTIC_BIN=$dir/bin OMP_NUM_THREADS=1
study=$dir/study
plan=(--models linear --q-psi "2.0 2.5 3.0" --checkpoint-interval 5
  --set coupler.mode=coupled --set coupler.dt_s=1.0e-3 --set coupler.relative_tolerance=1.0e-9
  --set coupler.absolute_tolerance_m=1.0e-18 --set coupler.max_subiterations=30 --set coupler.steps=30
  --set coupler.liveliness_lease_s=2.0)
p=$study/linear/linear-q
status() { jq -r '.status' "$1/summary.json" 2>/dev/null || echo missing; }
lines() { grep -c -- "$1" "$study/study.log"; }

"$src/scripts/lco_study.sh" "$study" "${plan[@]}" > "$dir/call1.log" 2>&1
rc=$?
((rc == 1)) || { cat "$dir/call1.log"; fail "first call: exit $rc, not 1 (some point failed)"; }
cat "$study/study.log"
# q = 2.0: killed once, retried from step 10, completed.
grep -q "linear q = 2.0 psi: failed (exit 137, " "$study/study.log" || fail "q = 2.0: no failure with exit 137 logged"
grep -q "linear q = 2.0 psi: retry 1 of 2 (exit 137: a node lost, killed or stopped" "$study/study.log" ||
  fail "q = 2.0: no retry logged"
grep -q "linear q = 2.0 psi: continues from its checkpoint of step 10 (was 'failed')" "$study/study.log" ||
  fail "q = 2.0: not continued from its checkpoint of step 10"
[ "$(status "${p}2.0")" = completed ] || fail "q = 2.0: '$(status "${p}2.0")' after its retry"
[ "$(wc -l < "${p}2.0/history.csv")" -eq 31 ] || fail "q = 2.0: history.csv has not a header and 30 steps"
awk -F, 'NR > 1 && $1 != NR - 1 { exit 1 }' "${p}2.0/history.csv" || fail "q = 2.0: history.csv steps not 1..30 in order"
grep -qx "liveliness_lease_s = 2.0" "${p}2.0/coupler_node.resolved.toml" || fail "q = 2.0: the plan's --set of the lease did not win"
# q = 2.5: a failed solution, not retried.
[ "$(lines "linear q = 2.5 psi: starts")" -eq 1 ] || fail "q = 2.5 launched more than once"
grep -q "linear q = 2.5 psi: not retried: exit 1 is a failure a restart would repeat" "$study/study.log" ||
  fail "q = 2.5: not named as a failure a restart would repeat"
[ "$(status "${p}2.5")" = failed ] || fail "q = 2.5: '$(status "${p}2.5")', not failed"
# q = 3.0: killed on every launch: two retries, then failed.
[ "$(lines "linear q = 3.0 psi: continues from its checkpoint of step 5 ")" -eq 2 ] || fail "q = 3.0: not retried twice from step 5"
grep -q "linear q = 3.0 psi: not retried: its 2 of 2 retries are used up" "$study/study.log" || fail "q = 3.0: retries not used up"
[ "$(status "${p}3.0")" = failed ] || fail "q = 3.0: '$(status "${p}3.0")', not failed"
[ "$(cat "${p}3.0.retries")" = "$(printf 'used=2\nlast_exit=137')" ] || fail "q = 3.0: retry record '$(cat "${p}3.0.retries")'"

# A second call: nothing runs.
n_before=$(wc -l < "$study/study.log")
"$src/scripts/lco_study.sh" "$study" > "$dir/call2.log" 2>&1
rc=$?
((rc == 1)) || { cat "$dir/call2.log"; fail "second call: exit $rc, not 1"; }
[ "$(wc -l < "$study/study.log")" -eq "$n_before" ] || { cat "$study/study.log"; fail "the second call ran a point"; }
grep -q "linear q = 2.0 psi: completed earlier" "$dir/call2.log" || { cat "$dir/call2.log"; fail "q = 2.0 not completed earlier"; }
grep -q "linear q = 2.5 psi: failed earlier (.*; exit 1, which a restart would repeat); delete " "$dir/call2.log" ||
  { cat "$dir/call2.log"; fail "q = 2.5 not named as a failure a restart would repeat"; }
grep -q "linear q = 3.0 psi: failed earlier (.*; exit 137, its 2 retries used up: a larger --retries continues it)" \
  "$dir/call2.log" || { cat "$dir/call2.log"; fail "q = 3.0 not named with its retries used up"; }

# A third call with one retry more: q = 3.0 once more, from its newest checkpoint.
"$src/scripts/lco_study.sh" "$study" --retries 3 > "$dir/call3.log" 2>&1
rc=$?
((rc == 1)) || { cat "$dir/call3.log"; fail "third call: exit $rc, not 1"; }
grep -q "linear q = 3.0 psi: failed earlier (exit 137), retry 3 of 3" "$study/study.log" || { cat "$study/study.log"; fail "q = 3.0: no third retry"; }
[ "$(lines "linear q = 3.0 psi: continues from its checkpoint of step 5 ")" -eq 3 ] || fail "q = 3.0: not continued a third time"
[ "$(lines "linear q = 2.5 psi: starts")" -eq 1 ] || fail "q = 2.5 launched again"
"$src/scripts/lco_study.sh" "$study" --retries x > "$dir/call4.log" 2>&1
rc=$?
((rc == 2)) && grep -q -- "--retries: 'x' is not a count >= 0" "$dir/call4.log" || { cat "$dir/call4.log"; fail "--retries x: exit $rc"; }
rm -rf "$dir"
echo "lco_study.sh: a killed point retried from its checkpoint and completed; a failed solution not retried; retries bounded, recorded and resumed"
