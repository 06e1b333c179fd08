#!/usr/bin/env bash
# scripts/postprocess.sh RUN_DIR [postprocess options]
#
# Response analysis of a coupled run (docs/coupling.md section 5): reads RUN_DIR/history.csv,
# prints with build/bin/postprocess the verdict ("limit cycle: 4.48 +- 0.02 mm at 33.61 Hz
# (settled)", "flutter: growing at +22.9 1/s at 31.3 Hz", "stable: decaying at -17.7 1/s at
# 24.8 Hz"), the growth/decay rate and frequency (matrix pencil over the linear part of the
# history, before the amplitude levels off, or the window given) and the LCO amplitude (half
# peak to peak of the trailing-edge tip z) and frequency with their uncertainties; merges them
# into RUN_DIR/summary.json ("verdict" and "postprocess", atomic write) and RUN_DIR/response.csv;
# then plots with gnuplot:
#   RUN_DIR/history.png        TE tip z displacement [mm] against time [s], with its envelope, the
#                              window of the growth-rate fit shaded, the verdict and the LCO
#                              amplitude written on it, titled with the case, q and the model
#   RUN_DIR/subiterations.png  subiterations per step and the interface residual
# A continuation (summary.json "continued_from" {step K}, scripts/run.sh --continue-from) is
# analysed over its own steps, those after K; history.png shows the whole history with a line at K.
# Options (passed to the tool; `build/bin/postprocess --help`):
#   --signal COLUMN  --window T0 T1 [s]  --cycles N  --settled-tolerance X  --max-samples N
# Environment:
#   AEROELASTIC_BIN          folder of the executables (default build/bin, or PREFIX/bin installed)
#   AEROELASTIC_POSTPROCESS  the postprocess executable itself (overrides AEROELASTIC_BIN)
# Exit status: 0 done; 2 bad arguments or a missing/malformed history.csv; 3 gnuplot failed;
# 6 an output could not be written (disk full: no PNG or summary.json is left half-written).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,24p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  [ $# -lt 1 ] && exit 2 || exit 0
fi
run_dir="$1"
shift
# shellcheck source=locate.sh
. "$here/scripts/locate.sh"
tool="${AEROELASTIC_POSTPROCESS:-$aero_bin/postprocess}"
if [ ! -x "$tool" ]; then
  echo "postprocess.sh: $tool not found: build it (cmake --build build --target postprocess)" >&2
  exit 2
fi
if [ ! -d "$run_dir" ]; then
  echo "postprocess.sh: $run_dir is not a folder (give the run folder of a coupled run)" >&2
  exit 2
fi

"$tool" "$run_dir" "$@" || exit $?

if ! command -v gnuplot > /dev/null 2>&1; then
  echo "postprocess.sh: gnuplot not installed (scripts/setup.sh installs gnuplot-nox): no plots" >&2
  exit 3
fi
# The signal column the tool analysed (default tip_uz_m); a displacement [m] is drawn in mm.
signal=tip_uz_m
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  [ "${args[$i]}" = "--signal" ] && signal="${args[$((i + 1))]}"
done
scale=1; unit="$signal"
case "$signal" in
  tip_uz_m) scale=1000; unit="TE tip z [mm]" ;;
  *_m) scale=1000; unit="${signal%_m} [mm]" ;;
esac
# The plots go to temporary files in the run folder and are renamed over the PNGs only when
# complete (a PNG ends with its IEND chunk): a full disk leaves no truncated or empty PNG.
tmp_history="$run_dir/.history.png.tmp.$$"
tmp_subiterations="$run_dir/.subiterations.png.tmp.$$"
trap 'rm -f "$tmp_history" "$tmp_subiterations"' EXIT
complete_png() { [ -s "$1" ] && [ "$(tail -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "49454e44ae426082" ]; }
gnuplot <<GNUPLOT || { echo "postprocess.sh: gnuplot failed" >&2; exit 3; }
load "$run_dir/plot_labels.gp"
set terminal pngcairo size 1200,700 noenhanced font ",11"
set datafile separator ","
set grid
set key top right opaque box
set output "$tmp_history"
set title sprintf("%s\ntrailing-edge tip displacement", case_title)
set xlabel "time t [s]"
set ylabel "$unit"
# The window of the growth-rate fit, shaded; the verdict in the top left corner.
set object 1 rect from window_start_s, graph 0 to window_end_s, graph 1 behind fc rgb "#e8eef8" fs solid 1.0 noborder
set label 1 window_label at window_start_s, graph 0.03 offset 0.5, 0 tc rgb "#4060a0"
set label 2 verdict at graph 0.01, graph 0.96 left front font ",13" tc rgb "#000000"
if (is_limit_cycle) {
  lco_hi = $scale * (lco_mean + lco_amplitude); lco_lo = $scale * (lco_mean - lco_amplitude)
  set arrow 1 from graph 0, first lco_hi to graph 1, first lco_hi nohead dt 2 lw 1.5 lc rgb "#9467bd" front
  set arrow 2 from graph 0, first lco_lo to graph 1, first lco_lo nohead dt 2 lw 1.5 lc rgb "#9467bd" front
}
# A continuation (summary.json "continued_from"): the steps before it are the run it continued;
# the analysis is of the steps after it.
if (exists("continued_at_s")) {
  set arrow 3 from continued_at_s, graph 0 to continued_at_s, graph 1 nohead dt 3 lw 1.5 lc rgb "#606060" front
  set label 3 "continued from here" at continued_at_s, graph 0.9 offset 0.5, 0 left front tc rgb "#606060"
}
set offsets 0, 0, graph 0.12, graph 0.05
plot "$run_dir/history.csv" using "time_s":(column("$signal") * $scale) with lines lw 1 lc rgb "#1f77b4" title "$unit", \
     "< awk -F, 'NR > 1 && \$3 == 1' '$run_dir/envelope.csv'" using 1:(\$2 * $scale) with lines lw 2 lc rgb "#d62728" title "upper envelope (maxima)", \
     "< awk -F, 'NR > 1 && \$3 == 0' '$run_dir/envelope.csv'" using 1:(\$2 * $scale) with lines lw 2 lc rgb "#2ca02c" title "lower envelope (minima)"
unset object 1
unset label 1
unset label 2
unset arrow 1
unset arrow 2
unset arrow 3
unset label 3
set offsets 0, 0, 0, 0
set output "$tmp_subiterations"
set title sprintf("%s\ncoupling subiterations per step and interface residual", case_title)
set ylabel "subiterations [-]"
set y2label "relative residual |r|/|x~| [-]"
set logscale y2
set y2tics
set key autotitle columnhead
plot "$run_dir/history.csv" using "time_s":"subiterations" with steps title "subiterations", \
     "$run_dir/history.csv" using "time_s":(column("residual_rel") > 0 ? column("residual_rel") : 1/0) axes x1y2 with lines title "residual (last subiteration)"
GNUPLOT
for plot in history subiterations; do
  tmp="$run_dir/.$plot.png.tmp.$$"
  if ! complete_png "$tmp"; then
    echo "postprocess.sh: $run_dir/$plot.png could not be written completely (disk full?); the previous plots, if any, are left as they were" >&2
    exit 6
  fi
done
sync "$tmp_history" "$tmp_subiterations" 2>/dev/null || true
mv -f "$tmp_history" "$run_dir/history.png" && mv -f "$tmp_subiterations" "$run_dir/subiterations.png" ||
  { echo "postprocess.sh: cannot rename the plots into $run_dir" >&2; exit 6; }
echo "plots: $run_dir/history.png, $run_dir/subiterations.png"
