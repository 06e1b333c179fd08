#!/usr/bin/env bash
# tests/scripts/test_wing_strains.sh SOURCE_DIR: scripts/wing_strains.py on a synthetic run folder:
# two elements (unit squares side by side in a wing of c_r = 2 m, b = 4 m, t = 0.01 m), two steps,
# with strains chosen so that each maximum is known by hand:
#   membrane  step 2, element 1: (0, 0, gamma = 4e-3): principal +-2e-3 (larger than element 0's
#             1.5e-3 of step 1); centre (1.5, 0.5) m -> x / c_r = 0.75, y / b = 0.125;
#   bending   step 1, element 0: kappa = (0.3, -0.1, 0) 1/m: (t/2) kappa = (1.5e-3, -5e-4, 0);
#             centre (0.5, 0.5) m, displaced by 1 m in z (the centre is the undeformed one);
#   face      step 1, element 0: E = (1.5e-3, 0, 0) -+ (1.5e-3, -5e-4, 0): 3e-3 at the bottom face;
#   equivalent the largest surface_strain_equivalent of the files, 7e-3 (step 2, element 0);
# and --min-y-over-b 0.2 leaves out both elements (exit 1, named).
set -uo pipefail
src=$1
dir=$(mktemp -d /tmp/aero_wing_strains_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $dir)" >&2; exit 1; }
cat > "$dir/structure_node.resolved.toml" << 'TOML'
[case]
root_chord_m = 2.0
semispan_m = 4.0
dynamic_pressure_psi = 5.46
[structure]
model = "corotational"
thickness_m = 0.01
TOML
# vtu STEP DZ MEMBRANE0 MEMBRANE1 CURVATURE0 CURVATURE1 EQUIVALENT0 EQUIVALENT1
vtu() {
  cat > "$dir/structure_step_$(printf %06d "$1").vtu" << VTU
<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="6" NumberOfCells="2">
      <PointData>
        <DataArray type="Float64" Name="displacement" NumberOfComponents="3" format="ascii">
0 0 $2 0 0 $2 0 0 $2 0 0 $2 0 0 $2 0 0 $2
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Float64" Name="membrane_strain" NumberOfComponents="3" format="ascii">
$3 $4
        </DataArray>
        <DataArray type="Float64" Name="curvature_per_m" NumberOfComponents="3" format="ascii">
$5 $6
        </DataArray>
        <DataArray type="Float64" Name="surface_strain_equivalent" NumberOfComponents="1" format="ascii">
$7 $8
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 $2 1 0 $2 2 0 $2 0 1 $2 1 1 $2 2 1 $2
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int32" Name="connectivity" format="ascii">
0 1 4 3 1 2 5 4
        </DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">
4 8
        </DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">
9 9
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
VTU
}
vtu 1 1.0 "1.5e-3 0 0" "1e-3 0 0" "0.3 -0.1 0" "0 0 0" 3e-3 1e-3
vtu 2 0.0 "0 0 0" "0 0 4e-3" "0.1 0 0" "0 0 0.2" 7e-3 2e-3

python3 "$src/scripts/wing_strains.py" "$dir" --json "$dir/s.json" > "$dir/log" 2>&1 || { cat "$dir/log"; fail "wing_strains.py"; }
cat "$dir/log"
python3 - "$dir/s.json" << 'PY' || fail "the maxima: $(cat "$dir/s.json")"
import json, sys
s = json.load(open(sys.argv[1]))["largest"]
def near(a, b): return abs(a - b) < 1e-12
m, b, f, e = s["membrane"], s["bending"], s["surface"], s["equivalent"]
assert near(m["value"], 2e-3) and m["step"] == 2 and m["element"] == 1, m
assert near(m["x_over_cr"], 0.75) and near(m["y_over_b"], 0.125), m
assert near(b["value"], 1.5e-3) and b["step"] == 1 and b["element"] == 0, b
assert near(b["x_over_cr"], 0.25) and near(b["y_over_b"], 0.125), b
assert near(f["value"], 3e-3) and f["step"] == 1 and f["element"] == 0, f
assert near(e["value"], 7e-3) and e["step"] == 2 and e["element"] == 0, e
PY
python3 "$src/scripts/wing_strains.py" "$dir" --min-y-over-b 0.2 > "$dir/log2" 2>&1
rc=$?
((rc == 1)) && grep -q "no element has its centre at y / b >= 0.2" "$dir/log2" || { cat "$dir/log2"; fail "--min-y-over-b 0.2: exit $rc"; }
python3 "$src/scripts/wing_strains.py" "$dir" --to-step 0 > "$dir/log3" 2>&1
rc=$?
((rc == 1)) && grep -q "no structure_step_<n>.vtu in steps 0..0" "$dir/log3" || { cat "$dir/log3"; fail "--to-step 0: exit $rc"; }
rm -rf "$dir"
