#!/usr/bin/env bash
# scripts/postprocess.sh RUN_DIR [postprocess options]
#
# Response analysis of a coupled run (docs/coupling.md section 5): reads RUN_DIR/history.csv,
# computes with build/bin/postprocess the growth/decay rate and frequency (matrix pencil over a
# window) and, once settled, the LCO amplitude (half peak to peak of the trailing-edge tip z) and
# frequency with their uncertainties; merges them into RUN_DIR/summary.json (member
# "postprocess", atomic write); then plots with gnuplot:
#   RUN_DIR/history.png        TE tip z displacement [m] against time [s], with its envelope
#   RUN_DIR/subiterations.png  subiterations per step and the interface residual
# Options (passed to the tool; `build/bin/postprocess --help`):
#   --signal COLUMN  --window T0 T1 [s]  --cycles N  --settled-tolerance X  --max-samples N
# Environment:
#   AEROELASTIC_BIN          folder of the executables (default build/bin)
#   AEROELASTIC_POSTPROCESS  the postprocess executable itself (overrides AEROELASTIC_BIN)
# Exit status: 0 done; 2 bad arguments or a missing/malformed history.csv; 3 gnuplot failed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  [ $# -lt 1 ] && exit 2 || exit 0
fi
run_dir="$1"
shift
tool="${AEROELASTIC_POSTPROCESS:-${AEROELASTIC_BIN:-$here/build/bin}/postprocess}"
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
# The signal column the tool analysed (default tip_uz_m) for the plot label.
signal=tip_uz_m
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  [ "${args[$i]}" = "--signal" ] && signal="${args[$((i + 1))]}"
done
gnuplot <<GNUPLOT || { echo "postprocess.sh: gnuplot failed" >&2; exit 3; }
set terminal pngcairo size 1200,700 noenhanced
set datafile separator ","
set key autotitle columnhead
set grid
set output "$run_dir/history.png"
set title "$run_dir: trailing-edge tip displacement ($signal) and envelope"
set xlabel "time t [s]"
set ylabel "$signal [m]"
plot "$run_dir/history.csv" using "time_s":"$signal" with lines lw 1 lc rgb "#1f77b4" title "$signal", \
     "< awk -F, 'NR == 1 || \$3 == 1' '$run_dir/envelope.csv'" using 1:2 with lines lw 2 lc rgb "#d62728" title "upper envelope (local maxima)", \
     "< awk -F, 'NR == 1 || \$3 == 0' '$run_dir/envelope.csv'" using 1:2 with lines lw 2 lc rgb "#2ca02c" title "lower envelope (local minima)"
set output "$run_dir/subiterations.png"
set title "$run_dir: coupling subiterations per step and interface residual"
set ylabel "subiterations [-]"
set y2label "relative residual |r|/|x~| [-]"
set logscale y2
set y2tics
plot "$run_dir/history.csv" using "time_s":"subiterations" with steps title "subiterations", \
     "$run_dir/history.csv" using "time_s":(column("residual_rel") > 0 ? column("residual_rel") : 1/0) axes x1y2 with lines title "residual (last subiteration)"
GNUPLOT
echo "plots: $run_dir/history.png, $run_dir/subiterations.png"
