#!/usr/bin/env bash
# tests/paraview/test_flow_field.sh BIN_DIR SOURCE_DIR [MPI]: scripts/flow_field.py and
# scripts/wing_strains.py on a tiny run folder: the integration tests' small case (11 x 9 wing
# points, 25 x 19 x 21 grid) at rest in the steady flow of alpha = 0, which for the flat wing is
# the uniform free stream, 3 coupled steps with the flow and the wing written every step.
# Checks:
#  1. flow_field.py writes its 8 pictures, the sequence of steps 1, 2, 3 and the summary, and
#     the C_p it computes from the pressure and the free stream of the resolved configuration
#     (q = 2 psi, M = 0.87, T = 270 K) is zero everywhere: |C_p| < 1e-6 (the node writes 9
#     significant digits; a wrong p_inf, e.g. gamma or the psi conversion, gives 1e-3 or more),
#     and equals the node's own cp field;
#  2. wing_strains.py finds no strain (no load, no motion: below 1e-12) and exits 0;
#  3. with MPI = ON (the build has MPI), the same run with the fluid on 2 ranks, whose flow is
#     flow_step_<n>.pvts (a piece a rank, no whole .vts): flow_field.py reads the .pvts (the
#     C_p pictures only) and its summary holds as on one process: C_p zero and equal to the
#     node's, the free stream that of the one-process run (before, flow_field.py found no flow
#     file there).
# Exit 77 (skipped) when pvpython or xvfb-run is not installed (scripts/setup.sh --paraview).
set -uo pipefail
bin=$1
src=$2
mpi=${3:-OFF}
command -v pvpython > /dev/null 2>&1 || { echo "pvpython not installed (scripts/setup.sh --paraview): skipped"; exit 77; }
command -v xvfb-run > /dev/null 2>&1 || { echo "xvfb-run not installed (scripts/setup.sh --paraview): skipped"; exit 77; }
out=$(mktemp -d /tmp/aero_flow_field_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $out)" >&2; exit 1; }

AEROELASTIC_BIN=$bin OMP_NUM_THREADS=1 "$src/scripts/run.sh" --out "$out/run" --no-postprocess \
  --set case.surface_points_chord=11 --set case.surface_points_span=9 --set "fluid.grid_points=[25,19,21]" \
  --set fluid.threads=1 --set coupler.steps=3 --set case.dynamic_pressure_psi=2.0 \
  --set structure.initial_condition=rest --set fluid.vtk_interval=1 --set structure.vtk_interval=1 \
  > "$out/run.log" 2>&1 || { cat "$out/run.log"; fail "run.sh"; }

# Small pictures (500 pixels wide): software rendering is what takes the time on a loaded machine.
timeout 1000 "$src/scripts/pvpython_offscreen.sh" "$src/scripts/flow_field.py" "$out/run" "$out/pics" --prefix tiny \
  --sequence 3 --width 500 \
  > "$out/pv.log" 2>&1 || { cat "$out/pv.log"; fail "flow_field.py"; }
# A PNG (signature) of the width asked for (IHDR: bytes 17-20, big-endian) and with content.
png_width() { od -An -tu1 -j16 -N4 "$1" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 }'; }
for name in cp_up vortex_up q_up mach_up cp_down vortex_down q_down mach_down vortex_sequence; do
  png=$out/pics/tiny_$name.png
  size=$(stat -c %s "$png" 2> /dev/null || echo 0)
  ((size > 3000)) || { cat "$out/pv.log"; fail "$png is $size bytes"; }
  [ "$(head -c 4 "$png" | tail -c 3)" = PNG ] || fail "$png is not a PNG"
  want=500                                   # --width; the C_p picture 4/5 of it, the sequence 3/4
  case $name in cp_*) want=400 ;; vortex_sequence) want=375 ;; esac
  [ "$(png_width "$png")" -eq "$want" ] || fail "$png is $(png_width "$png") pixels wide, not $want"
done
json=$out/pics/tiny_flow_field.json
python3 - "$json" << 'PY' || fail "flow_field.py's summary: $(cat "$json")"
import json, sys
s = json.load(open(sys.argv[1]))
c = s["checks"]
assert c["cp_abs_max_field"] < 1e-6, "C_p of the uniform stream: %g" % c["cp_abs_max_field"]
assert c["cp_minus_node_cp_abs_max"] < 1e-6, c
fs = s["free_stream"]
# q = 2 psi = 13789.514 Pa; p = q / (0.7 M^2), M = 0.87; U = M sqrt(1.4 287.05 270).
assert abs(fs["q_pa"] - 13789.514) < 1e-3 and abs(fs["p_pa"] - 13789.514 / (0.7 * 0.87**2)) < 1e-3, fs
assert abs(fs["u_m_s"] - 0.87 * (1.4 * 287.05 * 270.0) ** 0.5) < 1e-9, fs
assert set(s["instants"]) == {"up", "down"}, s["instants"]
assert s["sequence"]["steps"] == [1, 2, 3], s["sequence"]
for name in ("upper", "lower"):
    for i in s["instants"].values():
        assert abs(i["surfaces"][name]["cp_min"]["value"]) < 1e-6, i["surfaces"]
print("flow_field.py summary checked: largest |C_p| %.2g" % c["cp_abs_max_field"])
PY
grep "flow_field.py: up" "$out/pv.log"

python3 "$src/scripts/wing_strains.py" "$out/run" --json "$out/strains.json" > "$out/strains.log" 2>&1 ||
  { cat "$out/strains.log"; fail "wing_strains.py"; }
python3 -c "
import json, sys
s = json.load(open('$out/strains.json'))
assert s['files'] == 3, s
for k, v in s['largest'].items():
    assert v['value'] < 1e-12, (k, v)  # round-off of a load of 1e-10 Pa
" || fail "wing_strains.py at rest: $(cat "$out/strains.json")"
cat "$out/strains.log"

if [ "$mpi" = ON ]; then
  AEROELASTIC_BIN=$bin OMP_NUM_THREADS=1 "$src/scripts/run.sh" --out "$out/run2" --no-postprocess --fluid-ranks 2 \
    --set case.surface_points_chord=11 --set case.surface_points_span=9 --set "fluid.grid_points=[25,19,21]" \
    --set fluid.threads=1 --set coupler.steps=3 --set case.dynamic_pressure_psi=2.0 \
    --set structure.initial_condition=rest --set fluid.vtk_interval=1 \
    > "$out/run2.log" 2>&1 || { cat "$out/run2.log"; fail "run.sh --fluid-ranks 2"; }
  for n in 1 2 3; do
    f=$(printf 'flow_step_%06d' "$n")
    [ -s "$out/run2/$f.pvts" ] && [ -s "$out/run2/${f}_1.vts" ] || fail "run2: no $f.pvts with its pieces"
    [ ! -e "$out/run2/$f.vts" ] || fail "run2: a whole $f.vts on 2 ranks"
  done
  timeout 1000 "$src/scripts/pvpython_offscreen.sh" "$src/scripts/flow_field.py" "$out/run2" "$out/pics2" --prefix tiny2 \
    --pictures cp --width 500 > "$out/pv2.log" 2>&1 || { cat "$out/pv2.log"; fail "flow_field.py on the .pvts of 2 ranks"; }
  for name in cp_up cp_down; do
    png=$out/pics2/tiny2_$name.png
    size=$(stat -c %s "$png" 2> /dev/null || echo 0)
    ((size > 3000)) || { cat "$out/pv2.log"; fail "$png is $size bytes"; }
  done
  python3 - "$out/pics2/tiny2_flow_field.json" "$json" << 'PY' || fail "flow_field.py's summary on 2 ranks: $(cat "$out/pics2/tiny2_flow_field.json")"
import json, sys
s, one = (json.load(open(p)) for p in sys.argv[1:3])
c = s["checks"]
assert c["cp_abs_max_field"] < 1e-6, "C_p of the uniform stream on 2 ranks: %g" % c["cp_abs_max_field"]
assert c["cp_minus_node_cp_abs_max"] < 1e-6, c
assert s["free_stream"] == one["free_stream"], (s["free_stream"], one["free_stream"])
assert set(s["instants"]) == {"up", "down"}, s["instants"]
print("flow_field.py on the 2-rank .pvts checked: largest |C_p| %.2g" % c["cp_abs_max_field"])
PY
fi
rm -rf "$out"
