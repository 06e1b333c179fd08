#!/usr/bin/env bash
# The coupled run with the fluid node on 2 MPI ranks against 1 (scripts/run.sh --fluid-ranks):
# the coupler and the structure node are unchanged and cannot tell; the histories must agree to
# the tolerance the fluid subiterations leave (below).
#
#   coupled_ranks.sh SOURCE_DIR BIN_DIR WORK_DIR
#
# The small coupled case of tests/integration/test_coupled_run.cpp (25 x 19 x 21 fluid grid,
# 11 x 9 wing points, q = 2 psi, 4e-4 s steps, released in the first bending mode), 12 steps, with
# converged fluid subiterations: up to 40 a global subiteration until the surface load changes by
# at most 1e-7 of itself ([fluid] subiteration_tolerance), and global subiterations until the
# coupler's relative tolerance of 1e-8 (at most 40). The two fluid runs then solve the same
# equations (the owned nodes' equations are the single block's, docs/fluid.md "Parallel (MPI)")
# to within those tolerances,
# so the TE tip histories must agree to 1e-6 of the largest |u_z| and the lift histories to 1e-6
# of the largest |C_L| (the issue's bound for converged subiterations); the measured differences
# are printed. Then the 2-rank run restarted from its checkpoint of step 6, on 2 ranks (must
# repeat the uninterrupted run to 1e-10, the restart tolerance of the coupled tests) and on 1 rank
# (within 1e-6).
set -uo pipefail
src=$1 bin=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
common=(--no-postprocess --set 'coupler.mode="coupled"' --set case.surface_points_chord=11 --set case.surface_points_span=9
  --set 'fluid.grid_points=[25,19,21]' --set fluid.threads=1 --set case.dynamic_pressure_psi=2.0
  --set coupler.steps=12 --set coupler.dt_s=4.0e-4 --set 'coupler.acceleration="aitken"'
  --set fluid.subiterations_per_exchange=40 --set fluid.subiteration_tolerance=1.0e-7
  --set coupler.max_subiterations=40 --set coupler.relative_tolerance=1.0e-8
  --set 'coupler.on_max_subiterations="continue"'
  --set 'structure.initial_condition="first_bending_mode"' --set structure.initial_velocity_m_s=0.05
  --set coupler.checkpoint_interval=6 --set fluid.vtk_interval=6)
export AEROELASTIC_BIN=$bin OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
for r in 1 2; do
  if ! "$src/scripts/run.sh" "$src/configs/delta_wing_coarse.toml" --out "$work/ranks$r" --fluid-ranks "$r" "${common[@]}" \
      >"$work/ranks$r.out" 2>&1; then
    echo "FAIL: the run with the fluid on $r rank(s) failed:"
    tail -n 30 "$work/ranks$r.out" "$work/ranks$r/fluid_node.log"
    exit 1
  fi
done
grep -q "MPI ranks, decomposition" "$work/ranks2/fluid_node.log" || { echo "FAIL: the 2-rank fluid node did not run decomposed"; exit 1; }
# The flow output: on one rank flow_step_<n>.vts; on two a piece a rank and the .pvts that joins
# them, which flow.pvd names (the pieces' values: fluid_mpi_pvts_np*).
for f in ranks1/flow_step_000012.vts ranks2/flow_step_000012.pvts ranks2/flow_step_000012_0.vts ranks2/flow_step_000012_1.vts; do
  [ -s "$work/$f" ] || { echo "FAIL: no $f"; exit 1; }
done
[ ! -e "$work/ranks2/flow_step_000012.vts" ] || { echo "FAIL: the 2-rank run wrote a whole-grid .vts too"; exit 1; }
grep -q 'file="flow_step_000012.pvts"' "$work/ranks2/flow.pvd" || { echo "FAIL: ranks2/flow.pvd does not name the .pvts:"; cat "$work/ranks2/flow.pvd"; exit 1; }
echo "ok: VTK output: 1 rank flow_step_000012.vts, 2 ranks flow_step_000012.pvts of 2 pieces, named by flow.pvd"
# Restarts from the 2-rank run's checkpoint of step 6 (one file, gathered on rank 0): on 2 ranks
# it must repeat the uninterrupted run (the same blocks get the same arrays back), on 1 rank it
# must work and agree within the tolerance above.
for r in 2 1; do
  cp -r "$work/ranks2" "$work/restart$r"
  if ! "$src/scripts/run.sh" --restart "$work/restart$r" --from-step 6 --fluid-ranks "$r" --no-postprocess \
      >"$work/restart$r.out" 2>&1; then
    echo "FAIL: the restart from step 6 with the fluid on $r rank(s) failed:"
    tail -n 30 "$work/restart$r.out" "$work/restart$r/fluid_node.restart-6.log"
    exit 1
  fi
done
grep "MPI ranks, decomposition" "$work/ranks2/fluid_node.log" | sed 's/^.*fluid: /fluid: /'
python3 - "$work" <<'PY'
import csv, sys
def rows(path, col):
    with open(path) as f:
        return [float(r[col]) for r in csv.DictReader(f)]
w = sys.argv[1]
ok = True
for a, b, what, tol in (("ranks1", "ranks2", "2 ranks - 1 rank", 1e-6),
                        ("ranks2", "restart2", "restarted at step 6 on 2 ranks - uninterrupted on 2", 1e-10),
                        ("ranks2", "restart1", "restarted at step 6 on 1 rank - uninterrupted on 2", 1e-6)):
    for name, file, col in (("TE tip u_z", "history.csv", "tip_uz_m"), ("C_L", "fluid_history.csv", "cl")):
        x, y = rows(f"{w}/{a}/{file}", col), rows(f"{w}/{b}/{file}", col)
        if len(x) != len(y) or len(x) != 12:
            print(f"FAIL: {file}: {len(x)} rows in {a}, {len(y)} in {b}"); ok = False; continue
        scale = max(abs(v) for v in x)
        d = max(abs(p - q) for p, q in zip(x, y)) / scale
        good = d <= tol
        ok = ok and good
        print(f"{'ok  ' if good else 'FAIL'}: {name}: {what}: largest difference {d:.2e} of the largest |value| {scale:.4e} (<= {tol:g})")
sys.exit(0 if ok else 1)
PY
