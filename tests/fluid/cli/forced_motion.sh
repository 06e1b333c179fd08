#!/bin/sh
# fluid_node --forced-motion on a tiny grid: the run folder gets force_history.csv (one row per
# step plus header) and a checkpoint; a mode motion without a mode file fails with a message
# naming the key. Usage: forced_motion.sh FLUID_NODE CONFIG WORKDIR
set -u
node=$1; cfg=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
small="--set case.surface_points_chord=11 --set case.surface_points_span=9 --set fluid.grid_points=[27,19,21] --set fluid.wall_spacing_c=0.03 --set fluid.steady_max_iterations=20"
# shellcheck disable=SC2086
OMP_NUM_THREADS=1 "$node" --config "$cfg" --forced-motion --run-dir "$work/run" $small \
  --set fluid.forced_motion=\"pitch\" --set fluid.forced_amplitude=0.5 --set fluid.forced_periods=0.25 \
  --set fluid.forced_steps_per_period=16 --json "$work/out.json" || { echo "forced run failed"; exit 1; }
rows=$(wc -l < "$work/run/force_history.csv")
[ "$rows" -eq 5 ] || { echo "force_history.csv has $rows lines, expected 5"; exit 1; }
[ -s "$work/run/fluid_checkpoint.bin" ] || { echo "no checkpoint"; exit 1; }
jq -e 'has("reduced_frequency") and has("cl") and has("steps")' "$work/out.json" > /dev/null || { echo "json incomplete"; exit 1; }
# shellcheck disable=SC2086
if OMP_NUM_THREADS=1 "$node" --config "$cfg" --forced-motion --run-dir "$work/run2" $small \
   --set fluid.forced_motion=\"mode\" > "$work/err.txt" 2>&1; then
  echo "mode motion without a mode file was accepted"; exit 1
fi
grep -q "forced_mode_file" "$work/err.txt" || { echo "error does not name forced_mode_file:"; cat "$work/err.txt"; exit 1; }
echo "forced-motion CLI ok"
