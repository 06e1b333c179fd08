#!/bin/sh
# fluid_node --forced-motion --restart: 8 steps in one run versus 4 steps, then --restart from that
# run's fluid_checkpoint.bin up to 8 steps. Reference: the uninterrupted run; the restart must
# continue identically, so the final checkpoints are byte-for-byte equal and the force history
# rows of steps 5..8 are the same text (10 significant digits). A checkpoint of another case
# (other amplitude) is refused, naming the file.
# Usage: forced_restart.sh FLUID_NODE CONFIG WORKDIR
set -u
node=$1; cfg=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
small="--set case.surface_points_chord=11 --set case.surface_points_span=9 --set fluid.grid_points=[27,19,21] --set fluid.wall_spacing_c=0.03 --set fluid.steady_max_iterations=20 --set fluid.forced_motion=\"pitch\" --set fluid.forced_amplitude=0.5 --set fluid.forced_steps_per_period=16 --set fluid.subiterations=2"
run() { # run DIR PERIODS [extra]
  d=$1; p=$2; shift 2
  # shellcheck disable=SC2086
  OMP_NUM_THREADS=1 "$node" --config "$cfg" --forced-motion --run-dir "$work/$d" $small --set fluid.forced_periods=$p "$@" \
    > "$work/$d.log" 2>&1
}
run full 0.5 || { echo "full run failed"; cat "$work/full.log"; exit 1; }
run half 0.25 || { echo "half run failed"; cat "$work/half.log"; exit 1; }
run cont 0.5 --restart "$work/half/fluid_checkpoint.bin" || { echo "restart failed"; cat "$work/cont.log"; exit 1; }
cmp "$work/full/fluid_checkpoint.bin" "$work/cont/fluid_checkpoint.bin" || { echo "final checkpoints differ"; exit 1; }
tail -n 4 "$work/full/force_history.csv" > "$work/full_tail.csv"
tail -n +2 "$work/cont/force_history.csv" > "$work/cont_rows.csv"
cmp "$work/full_tail.csv" "$work/cont_rows.csv" || { echo "force history of steps 5..8 differs"; exit 1; }
if run other 0.5 --restart "$work/half/fluid_checkpoint.bin" --set fluid.forced_amplitude=0.4; then
  echo "a checkpoint of another case was accepted"; exit 1
fi
grep -q "half/fluid_checkpoint.bin" "$work/other.log" || { echo "error does not name the file:"; cat "$work/other.log"; exit 1; }
echo "forced-motion restart ok: final checkpoints identical"
