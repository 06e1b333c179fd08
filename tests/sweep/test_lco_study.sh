#!/usr/bin/env bash
# tests/sweep/test_lco_study.sh BIN_DIR SOURCE_DIR: scripts/lco_study.sh keeps its state in its
# folder and resumes. The integration tests' small case (11 x 9 wing points, 25 x 19 x 21 grid),
# co-rotational, q = 2.0 and 2.5 psi, 200 steps, a checkpoint every 10:
#  1. SIGTERM to the driver while the first point runs: the driver exits 130, the run stops
#     cleanly (summary.json "stopped");
#  2. the same command without options continues it from its last checkpoint and runs the second
#     point; a second call changes nothing (both "completed earlier");
#  3. the second point made to look like a run on a lost machine (summary.json "running", the
#     checkpoints after step 100 gone): the driver continues it from step 100, and its history
#     equals the uninterrupted one to 1e-10 relative (the restart is exact:
#     tests/coupler_bus/test_coupled_restart.cpp);
#  4. a call with another plan exits 2 naming the recorded value; a second driver on the folder
#     exits 3.
# The runs have the driver's 10 s lease (--lease; the plan sets none).
set -uo pipefail
bin=$1
src=$2
dir=$(mktemp -d /tmp/aero_study_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $dir)" >&2; exit 1; }
export AEROELASTIC_BIN=$bin OMP_NUM_THREADS=1
study=$dir/study
plan=(--models corotational --q-psi "2.0 2.5" --checkpoint-interval 10
  --set case.surface_points_chord=11 --set case.surface_points_span=9 --set "fluid.grid_points=[25,19,21]"
  --set fluid.threads=1 --set coupler.steps=200)
p1=$study/corotational/corotational-q2.0 p2=$study/corotational/corotational-q2.5
status() { jq -r '.status' "$1/summary.json" 2>/dev/null || echo missing; }

# 1. Stopped while the first point runs.
"$src/scripts/lco_study.sh" "$study" "${plan[@]}" > "$dir/call1.log" 2>&1 &
driver=$!
for _ in $(seq 1 600); do
  [ -f "$p1/checkpoints/coupler_node_step_000020.bin" ] && break
  kill -0 "$driver" 2> /dev/null || break
  sleep 0.5
done
[ -f "$p1/checkpoints/coupler_node_step_000020.bin" ] || { cat "$dir/call1.log"; fail "no checkpoint of step 20 in $p1"; }
kill -TERM "$driver"
wait "$driver"
rc=$?
((rc == 130)) || { cat "$dir/call1.log"; fail "the stopped driver exited $rc, not 130"; }
[ "$(status "$p1")" = stopped ] || fail "q = 2.0 after SIGTERM: summary.json '$(status "$p1")', not 'stopped'"

# 2. Continued from the folder alone.
"$src/scripts/lco_study.sh" "$study" > "$dir/call2.log" 2>&1 || { cat "$dir/call2.log"; fail "second call"; }
grep -q "corotational q = 2.0 psi: continues from its checkpoint of step [1-9][0-9]* (was 'stopped')" "$study/study.log" ||
  { cat "$study/study.log"; fail "q = 2.0 not continued from its checkpoint"; }
for p in "$p1" "$p2"; do
  [ "$(status "$p")" = completed ] || fail "$p: '$(status "$p")' after the second call"
  [ "$(wc -l < "$p/history.csv")" -eq 201 ] || fail "$p/history.csv has not 200 steps"
done
# The driver's lease for long runs (--lease, default 10 s) where the plan does not set one.
grep -qx "liveliness_lease_s = 10.0" "$p1/coupler_node.resolved.toml" || fail "q = 2.0: not the study's 10 s lease"
cp "$p2/history.csv" "$dir/uninterrupted.csv"
"$src/scripts/lco_study.sh" "$study" > "$dir/call3.log" 2>&1 || { cat "$dir/call3.log"; fail "third call"; }
[ "$(grep -c "completed earlier" "$dir/call3.log")" -eq 2 ] || { cat "$dir/call3.log"; fail "a completed point ran again"; }
[ -s "$study/lco_study.csv" ] && [ "$(wc -l < "$study/lco_study.csv")" -eq 3 ] || fail "lco_study.csv: not a header and two points"

# 3. A lost machine: "running", checkpoints after step 100 gone.
jq '.status = "running"' "$p2/summary.json" > "$p2/summary.json.tmp" && mv "$p2/summary.json.tmp" "$p2/summary.json"
for k in 110 120 130 140 150 160 170 180 190 200; do rm -f "$p2"/checkpoints/*_step_000$k.bin; done
"$src/scripts/lco_study.sh" "$study" > "$dir/call4.log" 2>&1 || { cat "$dir/call4.log"; fail "fourth call"; }
grep -q "corotational q = 2.5 psi: continues from its checkpoint of step 100 (was 'running')" "$study/study.log" ||
  { cat "$study/study.log"; fail "q = 2.5 not continued from step 100"; }
[ "$(status "$p2")" = completed ] || fail "q = 2.5: '$(status "$p2")' after the restart"
paste -d, "$dir/uninterrupted.csv" "$p2/history.csv" | awk -F, -v n="$(head -1 "$p2/history.csv" | awk -F, '{ print NF }')" '
  NR > 1 { for (c = 2; c <= 5; c++) { a = $c; b = $(c + n); d = a - b; if (d < 0) d = -d;
           s = (a < 0 ? -a : a); if (s < 1e-12) s = 1e-12; if (d / s > m) m = d / s } }
  END { printf "largest relative difference of the restarted history: %.3g\n", m; exit !(m <= 1e-10) }' ||
  fail "the restarted history differs from the uninterrupted one"

# 4. Another plan; a second driver.
"$src/scripts/lco_study.sh" "$study" --q-psi "3.0" > "$dir/call5.log" 2>&1
rc=$?
((rc == 2)) && grep -q "holds a study with --q-psi '2.0 2.5', not '3.0'" "$dir/call5.log" ||
  { cat "$dir/call5.log"; fail "another plan: exit $rc"; }
exec 8> "$study/.lock"
flock 8
"$src/scripts/lco_study.sh" "$study" > "$dir/call6.log" 2>&1
rc=$?
((rc == 3)) || { cat "$dir/call6.log"; fail "a second driver: exit $rc, not 3"; }
exec 8>&-
rm -rf "$dir"
echo "lco_study.sh: stopped, continued, resumed after a lost machine (exact), plans and locks checked"
