#!/usr/bin/env bash
# tests/sweep/test_sweep_table.sh BIN_DIR SOURCE_DIR: three synthetic run folders of a sweep
# (NOT solver output): q = 1.5 psi y = 1e-4 e^{-17.7 t} sin(2 pi 24.8 t); 1.75 psi
# 1e-5 e^{1.85 t} sin(2 pi 31.4 t); 2.0 psi a Stuart-Landau growth (sigma 22.9 /s, A = 4.48 mm,
# from 0.0448 mm) at 31.3 Hz; 1000 steps of 0.4 ms each, with the coupler's summary.json.
# scripts/postprocess.sh analyses each, then scripts/flutter_sweep.sh --table-only tabulates.
# Expected: responses stable / flutter / limit-cycle; the onset by linear interpolation between
# 1.5 and 1.75 psi of the fitted rates, 1.5 + 0.25 * 17.7 / (17.7 + 1.85) = 1.726 psi (to the 4
# digits printed); the two plots written when gnuplot is there.
set -uo pipefail
bin=$1
src=$2
dir=$(mktemp -d /tmp/aero_sweep_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $dir)" >&2; exit 1; }
export AEROELASTIC_BIN=$bin
for spec in "1.5 -17.7 24.8" "1.75 1.85 31.4" "2.0 22.9 31.3"; do
  set -- $spec
  run=$dir/corotational-q$1
  mkdir -p "$run"
  awk -v s="$2" -v f="$3" 'BEGIN {
    print "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations,converged,residual_abs_m,residual_rel,fluid_residual,newton_iterations";
    pi = 3.141592653589793; A = 4.48e-3; a0 = 4.48e-5;
    for (k = 1; k <= 1000; k++) {
      t = k * 4e-4;
      if (s > 10) a = A / sqrt(1 + (A * A / (a0 * a0) - 1) * exp(-2 * s * t));
      else if (s > 0) a = 1e-5 * exp(s * t); else a = 1e-4 * exp(s * t);
      printf "%d,%.17g,0,0,%.17g,5,1,1e-10,1e-5,1e-5,6\n", k, t, a * sin(2 * pi * f * t) } }' > "$run/history.csv"
  printf '{\n  "case": "delta_wing_coarse",\n  "status": "completed",\n  "structure_model": "corotational",\n  "dynamic_pressure_pa": %s,\n  "wall_time_s": 600.5\n}\n' \
    "$(awk -v q="$1" 'BEGIN { print q * 6894.757 }')" > "$run/summary.json"
  "$src/scripts/postprocess.sh" "$run" > "$run.post.log" 2>&1
  rc=$?
  ((rc == 0 || rc == 3)) || { cat "$run.post.log"; fail "postprocess.sh $run: exit $rc"; }
  # q = 1.75: summary.json on one line (flutter_sweep.sh reads JSON, not the coupler's layout)
  if [ "$1" = 1.75 ]; then jq -c . "$run/summary.json" > "$run/s.tmp" && mv "$run/s.tmp" "$run/summary.json"; fi
done
"$src/scripts/flutter_sweep.sh" --q-psi "1.5 1.75 2.0" --out "$dir" --table-only > "$dir/sweep.log" 2>&1 ||
  { cat "$dir/sweep.log"; fail "flutter_sweep.sh --table-only"; }
col() { awk -F, -v q="$1" -v c="$2" '$2 == q { print $c }' "$dir/sweep.csv"; }
[ "$(col 1.5 4)" = stable ] || fail "q = 1.5: response '$(col 1.5 4)'"
[ "$(col 1.75 4)" = flutter ] || fail "q = 1.75: response '$(col 1.75 4)'"
[ "$(col 2.0 4)" = limit-cycle ] || fail "q = 2.0: response '$(col 2.0 4)'"
for q in 1.5 1.75 2.0; do
  [ "$(col $q 3)" = completed ] || fail "q = $q: status '$(col $q 3)' (summary.json's status)"
  [ "$(col $q 14)" = 600.5 ] || fail "q = $q: wall_time_s '$(col $q 14)' (summary.json's wall_time_s)"
done
grep -q "^flutter onset q = 1.726 psi " "$dir/onset.txt" || { cat "$dir/onset.txt"; fail "onset"; }
if command -v gnuplot > /dev/null 2>&1; then
  for p in amplitude_frequency.png growth_rate.png; do
    [ "$(stat -c %s "$dir/$p" 2>/dev/null || echo 0)" -gt 10000 ] || { cat "$dir/sweep.log"; fail "$p not drawn"; }
  done
fi
cat "$dir/onset.txt"
rm -rf "$dir"
