#!/usr/bin/env bash
# tests/paraview/test_paraview.sh BIN_DIR SOURCE_DIR: a coupled run of the coarse case, 6 steps
# with the flow and the wing written every 2 steps, then scripts/paraview_snapshot.py under
# pvpython (offscreen, scripts/pvpython_offscreen.sh). Checks: flow.pvd and wing.pvd list the three files of each series with
# their physical times (2, 4, 6 x 0.4 ms); pvpython opens them, finds every field
# (paraview_snapshot.py exits 1 otherwise) and writes a PNG. Exit 77 (skipped) when pvpython or
# xvfb-run is not installed.
set -uo pipefail
bin=$1
src=$2
command -v pvpython > /dev/null 2>&1 || { echo "pvpython not installed (scripts/setup.sh --paraview): skipped"; exit 77; }
command -v xvfb-run > /dev/null 2>&1 || { echo "xvfb-run not installed (scripts/setup.sh --paraview): skipped"; exit 77; }
out=$(mktemp -d /tmp/aero_paraview_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(run folder kept: $out)" >&2; exit 1; }

AEROELASTIC_BIN=$bin "$src/scripts/run.sh" --out "$out/run" --no-postprocess --set coupler.steps=6 \
  --set fluid.steady_max_iterations=30 --set coupler.max_subiterations=3 \
  --set fluid.vtk_interval=2 --set structure.vtk_interval=2 > "$out/run.log" 2>&1 || { cat "$out/run.log"; fail "run.sh"; }
for series in flow wing; do
  n=$(grep -c "<DataSet " "$out/run/$series.pvd")
  [ "$n" -eq 3 ] || fail "$series.pvd lists $n files, expected 3"
done
grep -q 'timestep="0.0024" group="" part="0" file="flow_step_000006.vts"' "$out/run/flow.pvd" || fail "flow.pvd: step 6 at 0.0024 s"
grep -q 'timestep="0.0008" group="" part="0" file="structure_step_000002.vtu"' "$out/run/wing.pvd" || fail "wing.pvd: step 2 at 0.0008 s"
[ -f "$out/run/structure_modes.vtu" ] || fail "no structure_modes.vtu"
timeout 600 "$src/scripts/pvpython_offscreen.sh" "$src/scripts/paraview_snapshot.py" "$out/run" "$out/snapshot.png" > "$out/pv.log" 2>&1 ||
  { cat "$out/pv.log"; fail "paraview_snapshot.py"; }
size=$(stat -c %s "$out/snapshot.png" 2>/dev/null || echo 0)
((size > 20000)) || { cat "$out/pv.log"; fail "snapshot.png is $size bytes"; }
grep "paraview_snapshot.py:" "$out/pv.log"
rm -rf "$out"
