#!/usr/bin/env bash
# tests/scripts/test_bench_table.sh SOURCE_DIR: scripts/bench_coupled.sh --table on a synthetic
# run folder (NOT solver output): a timing.csv of three steps, and a summary.json on one line whose
# "mapping" holds commas. Expected: the case's members printed whole, as JSON values, in the
# file's order (read with jq, not by matching lines); the means over steps 2..3 (the first left
# out): wall (1.0 + 3.0) / 2 = 2 s = 2000 ms, fluid subiterations (0.5 + 1.5) / 2 = 1000 ms, 50 %.
set -uo pipefail
src=$1
dir=$(mktemp -d /tmp/aero_bench_table_XXXXXX)
fail() { echo "FAILED: $*" >&2; echo "(kept: $dir)" >&2; exit 1; }
{
  echo "step,wall_s,fluid_flow_s,fluid_grid_s,fluid_other_s,structure_assembly_s,structure_factorization_s,structure_solve_s,structure_other_s,commit_s,mapping_s,transport_s,coupler_s,fluid_wait_s,structure_wait_s,subiterations,newton_iterations,factorizations"
  echo "1,9.0,8.0,0,0,0,0,0,0,0,0,0,0,0,0,10,10,10"
  echo "2,1.0,0.5,0,0,0,0,0,0,0,0,0,0,0,0,4,6,6"
  echo "3,3.0,1.5,0,0,0,0,0,0,0,0,0,0,0,0,6,8,8"
} > "$dir/timing.csv"
echo '{"case":"delta_wing_coarse","run_id":"r-1","status":"completed","structure_model":"von-karman","mapping":"structure -> fluid: identity mapping, coincident: 357 points; fluid -> structure: identity","fluid_points":357,"structure_nodes":357}' \
  > "$dir/summary.json"
"$src/scripts/bench_coupled.sh" --table "$dir" > "$dir/out.txt" 2>&1 || { cat "$dir/out.txt"; fail "bench_coupled.sh --table: exit $?"; }
expected='  "case": "delta_wing_coarse"
  "status": "completed"
  "structure_model": "von-karman"
  "mapping": "structure -> fluid: identity mapping, coincident: 357 points; fluid -> structure: identity"
  "fluid_points": 357
  "structure_nodes": 357'
[ "$(head -6 "$dir/out.txt")" = "$expected" ] || { cat "$dir/out.txt"; fail "the summary.json members"; }
grep -q '^  steps 2..3 (2 steps; the first 1 left out)$' "$dir/out.txt" || { cat "$dir/out.txt"; fail "steps"; }
grep -Eq '^  fluid subiterations +1000\.000 +50\.00$' "$dir/out.txt" || { cat "$dir/out.txt"; fail "fluid row"; }
grep -Eq '^  step \(wall\) +2000\.000 +100\.00$' "$dir/out.txt" || { cat "$dir/out.txt"; fail "wall row"; }
rm -rf "$dir"
