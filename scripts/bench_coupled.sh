#!/usr/bin/env bash
# Where the time of a coupled run goes: runs CASE for N steps with scripts/run.sh (no
# post-processing) and prints the per-step wall-time breakdown from the run's timing.csv
# (docs/performance.md): fluid subiterations, grid motion and metrics, the structure's Newton
# (assembly, factorization, solves), the nodes' commits and checkpoints, mapping, DDS transport,
# the coupler, and the time each node waited.
#
#   scripts/bench_coupled.sh [CASE.toml] [--steps N] [--skip K] [--out DIR] [--set S.K=V ...]
#   scripts/bench_coupled.sh --table RUN_DIR [--skip K]     (the table of an existing run folder)
#
#   CASE.toml   default configs/delta_wing_coarse.toml
#   --steps N   steps to run ([coupler] steps; default 20)
#   --skip K    leading steps left out of the means (default 1: the first step carries start-up
#               costs such as first touches of memory)
#   --out DIR   run folder (default: a fresh folder under runs/bench_coupled-<date>-<time>)
#   --set ...   any case-file override, passed to the three nodes (also --structure, --q-psi)
# The table: mean ms per step and % of the step's wall time; rows marked "overlaps" are a node's
# idle time (the scheme is sequential), not part of the sum. The load average before and after
# is printed with it: on a shared machine the wall times grow with the load. Exit status: that of
# the run.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
steps=20
skip=1
table_dir=""
out=""
args=()
while (($#)); do
  case "$1" in
    --steps) steps=$2; shift ;;
    --skip) skip=$2; shift ;;
    --table) table_dir=$2; shift ;;
    --out) out=$2; shift ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) args+=("$1") ;;
  esac
  shift
done
command -v jq > /dev/null 2>&1 ||
  { echo "bench_coupled.sh: jq not found: it reads summary.json (scripts/setup.sh installs it)" >&2; exit 2; }
for v in "$steps" "$skip"; do
  [[ "$v" =~ ^[0-9]+$ ]] || { echo "bench_coupled.sh: '$v' is not a whole number (--steps, --skip)" >&2; exit 2; }
done

table() {
  local dir=$1
  if [ ! -s "$dir/timing.csv" ]; then
    echo "bench_coupled.sh: $dir/timing.csv missing or empty (a coupled run of this tool writes it)" >&2
    return 2
  fi
  # The case's members of summary.json, as they are written there (jq: a JSON parser).
  jq -r 'to_entries[] | select(.key | IN("case", "mapping", "fluid_points", "structure_nodes", "structure_model", "status"))
         | "  \"\(.key)\": \(.value | tojson)"' "$dir/summary.json" 2>/dev/null
  awk -F, -v skip="$skip" '
    NR == 1 { for (i = 1; i <= NF; ++i) name[i] = $i; n = NF; next }
    $1 + 0 > skip { for (i = 2; i <= n; ++i) sum[i] += $i; ++rows }
    { last = $1 }
    END {
      if (rows == 0) { print "bench_coupled.sh: no step after the first " skip " in timing.csv" > "/dev/stderr"; exit 2 }
      label["fluid_flow_s"] = "fluid subiterations"; label["fluid_grid_s"] = "fluid grid motion and metrics"
      label["fluid_other_s"] = "fluid other (pressure, copies)"; label["structure_assembly_s"] = "structure Newton: assembly"
      label["structure_factorization_s"] = "structure Newton: factorization"; label["structure_solve_s"] = "structure Newton: solves"
      label["structure_other_s"] = "structure other (Newmark, motion)"; label["commit_s"] = "commit and checkpoints (nodes)"
      label["mapping_s"] = "mapping"; label["transport_s"] = "DDS transport"; label["coupler_s"] = "coupler"
      label["fluid_wait_s"] = "fluid waiting"; label["structure_wait_s"] = "structure waiting"
      wall = sum[2] / rows
      printf "  steps %d..%d (%d steps; the first %d left out)\n", skip + 1, last, rows, skip
      printf "  %-36s %11s %7s\n", "per step", "ms", "%"
      for (i = 3; i <= n; ++i) {
        if (!(name[i] in label)) continue
        v = sum[i] / rows
        share = wall > 0 ? 100 * v / wall : 0
        note = name[i] ~ /wait/ ? "  (overlaps the rows above)" : ""
        printf "  %-36s %11.3f %7.2f%s\n", label[name[i]], 1e3 * v, share, note
        if (name[i] ~ /transport|coupler/) io += v
      }
      printf "  %-36s %11.3f %7.2f\n", "step (wall)", 1e3 * wall, 100
      for (i = 3; i <= n; ++i) c[name[i]] = sum[i]
      subs = c["subiterations"] > 0 ? c["subiterations"] : 1
      printf "  per step: %.2f subiterations, %.2f Newton iterations, %.2f factorizations\n", c["subiterations"] / rows, c["newton_iterations"] / rows, c["factorizations"] / rows
      printf "  per subiteration: %.2f Newton iterations, %.2f factorizations\n", c["newton_iterations"] / subs, c["factorizations"] / subs
      share = wall > 0 ? 100 * io / wall : 0
      printf "  transport + coupler: %.2f %% of the step\n", share
    }' "$dir/timing.csv"
}

if [ -n "$table_dir" ]; then
  table "$table_dir"
  exit $?
fi
[ -n "$out" ] || out="$here/runs/bench_coupled-$(date +%Y%m%d-%H%M%S)"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
"$here/scripts/run.sh" "${args[@]}" --set "coupler.steps=$steps" --out "$out" --no-postprocess
rc=$?
echo "bench_coupled.sh: $out ($(nproc) cores; load average $load_before before the run, $(cut -d' ' -f1-3 /proc/loadavg) after)"
table "$out" || exit $?
exit $rc
