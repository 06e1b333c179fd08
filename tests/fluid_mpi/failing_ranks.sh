#!/usr/bin/env bash
# A fluid node on 2 MPI ranks whose flow fails (the paper's uniform subiteration step, 20 x dt,
# diverges at the coupled step: docs/fluid.md "Subiterations at the coupled time step") fails
# the run cleanly: rank 0 sends FAILED naming the global grid node and the rank, MPI_Abort ends
# both ranks, the coupler stops the run naming fluid_node, run.sh exits with the numerical code 4
# (docs/exit_codes.md) and nothing is left running.
#
#   failing_ranks.sh SOURCE_DIR BIN_DIR WORK_DIR
set -uo pipefail
src=$1 bin=$2 work=$3
rm -rf "$work"
export AEROELASTIC_BIN=$bin OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
"$src/scripts/run.sh" "$src/configs/delta_wing_coarse.toml" --out "$work" --fluid-ranks 2 --no-postprocess \
  --set 'fluid.grid_points=[25,19,21]' --set case.surface_points_chord=11 --set case.surface_points_span=9 \
  --set coupler.steps=5 --set structure.initial_velocity_m_s=20 --set 'structure.model="linear"' \
  --set fluid.subiteration_cfl=0 --set fluid.dt_subiteration_ratio=20 >"$work.out" 2>&1
rc=$?
fail=0
[ "$rc" -eq 4 ] || { echo "FAIL: run.sh exit $rc, expected 4 (numerical)"; fail=1; }
grep -q 'fluid_node failed at step 1 .*at node (.*) .* on rank [01]' "$work.out" ||
  { echo "FAIL: the coupler's message does not name fluid_node, the grid node and the rank:"; tail -n 5 "$work.out"; fail=1; }
sleep 1
pgrep -f -- "bin/fluid_node .*$work" >/dev/null 2>&1 && { echo "FAIL: a fluid_node rank of the run is left"; fail=1; }
grep 'fluid_node failed' "$work.out" | head -1
((fail)) || echo "ok  : FAILED from rank 0 with the node and the rank, MPI_Abort, exit 4"
exit $fail
