#!/bin/sh
# fluid_node --steady stops at [fluid] steady_residual_floor when the flow is steady to round-off:
# the zero-thickness plate at alpha = 0 is the free stream exactly (residual ~1e-15 from the
# first iteration, so a drop of 8 orders can never happen); at alpha = 2 deg it must iterate.
# Usage: steady_floor.sh FLUID_NODE CONFIG WORKDIR
set -u
node=$1; cfg=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
small="--set case.surface_points_chord=11 --set case.surface_points_span=9 --set fluid.grid_points=[27,19,21] --set fluid.wall_spacing_c=0.03 --set fluid.steady_max_iterations=300 --set fluid.write_vtk=false"
# shellcheck disable=SC2086
OMP_NUM_THREADS=1 "$node" --config "$cfg" --steady --alpha-deg 0 --run-dir "$work/a0" $small > "$work/a0.log" 2>&1 ||
  { echo "alpha 0 run failed"; cat "$work/a0.log"; exit 1; }
grep -q "steady run 1 iterations" "$work/a0.log" || { echo "alpha 0 did not stop at the floor:"; cat "$work/a0.log"; exit 1; }
grep -q "WARN" "$work/a0.log" && { echo "alpha 0 warned although steady to round-off:"; cat "$work/a0.log"; exit 1; }
# shellcheck disable=SC2086
OMP_NUM_THREADS=1 "$node" --config "$cfg" --steady --alpha-deg 2 --run-dir "$work/a2" $small \
  --set fluid.steady_max_iterations=20 > "$work/a2.log" 2>&1 || { echo "alpha 2 run failed"; cat "$work/a2.log"; exit 1; }
grep -q "steady run 20 iterations" "$work/a2.log" || { echo "alpha 2 stopped early:"; cat "$work/a2.log"; exit 1; }
echo "steady floor ok"
