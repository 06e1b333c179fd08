#!/usr/bin/env bash
# Flutter-onset and LCO sweep: one coupled run (scripts/run.sh) per dynamic pressure, then a table.
#
#   scripts/flutter_sweep.sh [CASE.toml] --q-psi "Q1 Q2 ..." [--structure MODEL] [--out DIR]
#                            [--jobs N] [--set SEC.KEY=VALUE ...]
#
#   CASE.toml      case file (default configs/delta_wing_coarse.toml)
#   --q-psi LIST   dynamic pressures [psi], space separated, e.g. "1.5 2.0 2.5 3.0"
#   --structure M  corotational | von-karman | linear (default: the case file's [structure] model)
#   --out DIR      sweep folder (default runs/sweep-<model>-<date>-<time>); one run folder per q,
#                  DIR/<model>-q<Q>, each with history.csv, summary.json and plots
#   --jobs N       runs at once (default 1; every run uses its own DDS domain and run id)
#   --set S.K=V    any other case-file override, passed to every run
#   --table-only   run nothing: tabulate the runs already in --out DIR (e.g. after adding runs)
#
# Writes DIR/sweep.csv, one line per q:
#   model, q_psi, status, response (limit-cycle | flutter | stable | inconclusive),
#   growth_rate_per_s, frequency_Hz, damping_ratio, growth_window_start_s, growth_window_end_s,
#   lco_amplitude_mm, lco_amplitude_uncertainty_mm, lco_frequency_Hz, lco_settled, wall_time_s, run_dir
# (growth rate and frequency: matrix pencil of the TE tip z over the linear part of the run,
# before the amplitude levels off, docs/coupling.md section 4; LCO, for the runs that level off:
# half peak to peak over the last cycles); DIR/onset.txt: the flutter-onset dynamic pressure by
# linear interpolation of the growth rate between the two bracketing q (the first sign change
# from decay to growth), or why there is none; and with gnuplot the plots
#   DIR/amplitude_frequency.png  LCO amplitude [mm] and frequency [Hz] against q, onset marked
#   DIR/growth_rate.png          growth rate [1/s] against q, with the onset
# Exit status: 0 all runs completed; 1 some run failed (the table says which); 2 bad arguments.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

case_file="$here/configs/delta_wing_coarse.toml"
q_list=""
model=""
out=""
jobs=1
table_only=0
overrides=()
while (($#)); do
  case "$1" in
    --q-psi) q_list=$2; shift ;;
    --structure) model=$2; shift ;;
    --out) out=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --set) overrides+=(--set "$2"); shift ;;
    --table-only) table_only=1 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    --*) echo "flutter_sweep.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) case_file=$1 ;;
  esac
  shift
done
command -v jq > /dev/null 2>&1 ||
  { echo "flutter_sweep.sh: jq not found: it reads each run's summary.json (scripts/setup.sh installs it)" >&2; exit 2; }
if [ -z "$q_list" ]; then
  echo "flutter_sweep.sh: give the dynamic pressures, e.g. --q-psi \"1.5 2.0 2.5\" (see --help)" >&2
  exit 2
fi
for q in $q_list; do
  if ! [[ $q =~ ^[0-9]+([.][0-9]+)?$ ]]; then
    echo "flutter_sweep.sh: --q-psi: '$q' is not a positive number [psi]" >&2
    exit 2
  fi
done
if ! [[ $jobs =~ ^[1-9][0-9]*$ ]]; then
  echo "flutter_sweep.sh: --jobs: '$jobs' is not a positive integer" >&2
  exit 2
fi
if [ ! -f "$case_file" ]; then
  echo "flutter_sweep.sh: case file '$case_file' not found" >&2
  exit 2
fi
if [ -z "$model" ]; then
  model=$(sed -n '/^\[structure\]/,/^\[/ s/^[[:space:]]*model[[:space:]]*=[[:space:]]*"\([^"]*\)".*/\1/p' "$case_file" | head -1)
  model=${model:-corotational}
fi
# shellcheck source=locate.sh
. "$here/scripts/locate.sh"
[ -n "$out" ] || out="$aero_runs/sweep-$model-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out" || { echo "flutter_sweep.sh: cannot create $out" >&2; exit 1; }
out=$(cd "$out" && pwd)
echo "flutter_sweep.sh: $model, q = [$q_list] psi, case $case_file, sweep folder $out"

run_one() {
  local q=$1 dir="$out/$model-q$1"
  local t0=$SECONDS
  "$here/scripts/run.sh" "$case_file" --structure "$model" --q-psi "$q" --out "$dir" --no-postprocess \
    "${overrides[@]}" > "$dir.run.log" 2>&1
  local rc=$?
  [ -f "$dir/history.csv" ] && "$here/scripts/postprocess.sh" "$dir" >> "$dir.run.log" 2>&1
  echo "flutter_sweep.sh: q = $q psi finished (exit $rc, $((SECONDS - t0)) s); log $dir.run.log"
  return $rc
}

failed=0
running=0
((table_only)) && q_run="" || q_run=$q_list
for q in $q_run; do
  mkdir -p "$out/$model-q$q"
  run_one "$q" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || failed=1
  running=$((running - 1))
done

# A top-level member of summary.json as text ("" when absent; "missing" without the file,
# "unreadable" when it is not a JSON object).
json_top() {
  local file=$1 key=$2
  [ -f "$file" ] || { echo "missing"; return; }
  jq -r --arg k "$key" 'if type == "object" then (.[$k] // "" | tostring) else error("not an object") end' \
    "$file" 2>/dev/null || echo "unreadable"
}
# The figures of a run: the second line of its response.csv (scripts/postprocess.sh).
figures() {
  local f=$1/response.csv
  if [ -f "$f" ]; then sed -n 2p "$f"; else echo "none,nan,nan,nan,nan,nan,nan,nan,nan,false"; fi
}

table="$out/sweep.csv"
{
  echo "model,q_psi,status,response,growth_rate_per_s,frequency_Hz,damping_ratio,growth_window_start_s,growth_window_end_s,lco_amplitude_mm,lco_amplitude_uncertainty_mm,lco_frequency_Hz,lco_settled,wall_time_s,run_dir"
  for q in $q_list; do
    d="$out/$model-q$q"
    echo "$model,$q,$(json_top "$d/summary.json" status),$(figures "$d"),$(json_top "$d/summary.json" wall_time_s),$model-q$q"
  done
} > "$table.tmp" && mv "$table.tmp" "$table"

# Onset: the first bracket (in increasing q) where the growth rate of the linear part of the
# response (the matrix pencil over the window before the amplitude levels off, postprocess.sh)
# goes from < 0 to > 0; linear interpolation between the two runs.
sort -t, -k2,2g <(tail -n +2 "$table") | awk -F, '
  $3 == "completed" && $5 != "nan" { n++; q[n] = $2; s[n] = $5 }
  END {
    for (i = 2; i <= n; i++)
      if (s[i - 1] < 0 && s[i] > 0) {
        qo = q[i - 1] + (q[i] - q[i - 1]) * (-s[i - 1]) / (s[i] - s[i - 1]);
        printf "flutter onset q = %.4g psi (linear interpolation of the growth rate between q = %s psi, sigma = %s 1/s, and q = %s psi, sigma = %s 1/s)\n", qo, q[i - 1], s[i - 1], q[i], s[i];
        exit
      }
    if (n == 0) print "no completed run with a growth rate: no onset estimate";
    else if (s[1] > 0) printf "every run grows (lowest q = %s psi has sigma = %s 1/s): onset lies below; add lower q\n", q[1], s[1];
    else printf "every run decays (highest q = %s psi has sigma = %s 1/s): onset lies above; add higher q\n", q[n], s[n];
  }' > "$out/onset.txt"
onset=$(sed -n 's/^flutter onset q = \([0-9.eE+-]*\) psi.*/\1/p' "$out/onset.txt")

# The plots: LCO amplitude and frequency against q; growth rate against q with the onset.
if command -v gnuplot > /dev/null 2>&1; then
  sorted="$out/.sweep_sorted.csv"
  n_lco=$(awk -F, 'NR > 1 && $4 == "limit-cycle"' "$table" | wc -l)
  { head -1 "$table"; tail -n +2 "$table" | sort -t, -k2,2g; } > "$sorted"
  # The same q axis on every panel, a little wider than the swept range.
  xrange=$(tail -n +2 "$sorted" | awk -F, 'NR == 1 { lo = $2 } { hi = $2 }
    END { m = (hi > lo ? 0.05 * (hi - lo) : 0.1); printf "[%g:%g]", lo - m, hi + m }')
  gnuplot <<GNUPLOT || echo "flutter_sweep.sh: gnuplot failed: no plots" >&2
set terminal pngcairo size 1000,900 noenhanced font ",11"
set datafile separator ","
set datafile missing "nan"
set grid
set key top left opaque box
set xrange $xrange
onset = "$onset"
set output "$out/amplitude_frequency.png"
set multiplot layout 2,1 title "$(basename "$case_file" .toml), $model structure: limit cycles against dynamic pressure"
if (onset ne "") { set arrow 1 from real(onset), graph 0 to real(onset), graph 1 nohead dt 2 lc rgb "#d62728"; set label 1 sprintf("onset %.3g psi", real(onset)) at real(onset), graph 0.5 offset 0.5,0 tc rgb "#d62728" }
set ylabel "LCO amplitude, TE tip [mm]"
set xlabel ""
if ($n_lco > 0) {
  plot "$sorted" using 2:(strcol(4) eq "limit-cycle" ? column(10) : 1/0):(column(11)) with yerrorlines pt 7 lw 2 lc rgb "#1f77b4" title "LCO amplitude (half peak to peak)"
} else {
  set label 3 "no run of this sweep reached a limit cycle (runs too short, or below the onset)" at graph 0.5, 0.5 center
  set yrange [0:1]
  plot 2 notitle
  unset label 3
  set yrange [*:*]
}
set ylabel "frequency [Hz]"
set xlabel "dynamic pressure q [psi]"
plot "$sorted" using 2:(strcol(4) eq "limit-cycle" ? column(12) : 1/0) with linespoints pt 7 lw 2 lc rgb "#1f77b4" title "LCO frequency", \
     "$sorted" using 2:6 with linespoints pt 6 lw 1 dt 2 lc rgb "#2ca02c" title "frequency of the linear part (matrix pencil)"
unset multiplot
set terminal pngcairo size 1000,600 noenhanced font ",11"
set output "$out/growth_rate.png"
set title "$(basename "$case_file" .toml), $model structure: growth rate of the linear part against dynamic pressure"
set ylabel "growth rate sigma [1/s]"
set arrow 2 from graph 0, first 0 to graph 1, first 0 nohead lc rgb "#000000"
plot "$sorted" using 2:5 with linespoints pt 7 lw 2 lc rgb "#1f77b4" title "growth rate (> 0: flutter)"
GNUPLOT
  rm -f "$sorted"
  plots=" $out/amplitude_frequency.png $out/growth_rate.png"
else
  echo "flutter_sweep.sh: gnuplot not installed (scripts/setup.sh installs gnuplot-nox): no plots" >&2
  plots=""
fi

column -s, -t "$table" 2>/dev/null || cat "$table"
cat "$out/onset.txt"
echo "flutter_sweep.sh: table $table, onset $out/onset.txt${plots:+, plots$plots}"
exit $failed
