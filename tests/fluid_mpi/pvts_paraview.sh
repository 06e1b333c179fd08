#!/usr/bin/env bash
# tests/fluid_mpi/pvts_paraview.sh SOURCE_DIR DIR: pvts_paraview.py under pvpython (offscreen,
# scripts/pvpython_offscreen.sh) on fluid_mpi_vtk_check's files in DIR. Exit 77 (skipped) when
# pvpython or xvfb-run is not installed (scripts/setup.sh --paraview).
set -uo pipefail
src=$1 dir=$2
for tool in pvpython xvfb-run; do
  command -v "$tool" > /dev/null 2>&1 || { echo "$tool not installed (scripts/setup.sh --paraview): skipped"; exit 77; }
done
exec timeout 280 "$src/scripts/pvpython_offscreen.sh" "$src/tests/fluid_mpi/pvts_paraview.py" "$dir"
