#!/usr/bin/env bash
# Launches the three nodes (fluid_node, structure_node, coupler_node) on one case, over loopback
# DDS, after setting up (scripts/setup.sh) when the executables are missing.
#
#   scripts/run.sh [CASE.toml] [--out DIR] [--structure MODEL] [--q-psi Q] [--set SEC.KEY=VALUE ...]
#
#   CASE.toml         case file (default configs/delta_wing_coarse.toml)
#   --out DIR         run folder (default runs/<case name>-<date>-<time>); per-node logs
#                     <node>.log and the resolved configurations land there
#   --structure M     structural model: corotational | von-karman | linear  (structure.model)
#   --q-psi Q         free-stream dynamic pressure [psi]  (case.dynamic_pressure_psi)
#   --set S.K=V       any other case-file override, passed to all three nodes
#   AEROELASTIC_BIN   environment: folder of the executables (default build/bin)
#
# Every run gets a fresh DDS domain id and run id (the DDS partition), so runs side by side never
# meet. Ctrl-C stops all three; when one node fails the others are stopped and this script
# exits non-zero with the failing node's message.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="${AEROELASTIC_BIN:-$here/build/bin}"
case_file="$here/configs/delta_wing_coarse.toml"
out=""
overrides=()

while (($#)); do
  case "$1" in
    --out) out=$2; shift ;;
    --structure) overrides+=(--set "structure.model=\"$2\""); shift ;;
    --q-psi) overrides+=(--set "case.dynamic_pressure_psi=$2"); shift ;;
    --set) overrides+=(--set "$2"); shift ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    --*) echo "run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) case_file=$1 ;;
  esac
  shift
done

if [ ! -f "$case_file" ]; then
  echo "run.sh: case file '$case_file' not found (give e.g. configs/delta_wing_coarse.toml)" >&2
  exit 2
fi
case_file=$(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file")

nodes=(fluid_node structure_node coupler_node)
for n in "${nodes[@]}"; do
  if [ ! -x "$bin/$n" ]; then
    echo "run.sh: $bin/$n missing: setting up (scripts/setup.sh)"
    "$here/scripts/setup.sh" || { echo "run.sh: setup failed" >&2; exit 1; }
    break
  fi
done

case_name=$(sed -n 's/^[[:space:]]*name[[:space:]]*=[[:space:]]*"\([^"]*\)".*/\1/p' "$case_file" | head -1)
stamp=$(date +%Y%m%d-%H%M%S)
[ -n "$out" ] || out="$here/runs/${case_name:-run}-$stamp"
mkdir -p "$out" || { echo "run.sh: cannot create $out" >&2; exit 1; }
out=$(cd "$out" && pwd)

# A fresh domain (1..200) and run id per run.
domain=$(( (RANDOM + $$) % 200 + 1 ))
run_id="${case_name:-run}-$stamp-$$"
common=(--config "$case_file" --domain "$domain" --run-id "$run_id" --run-dir "$out" "${overrides[@]}")

echo "run.sh: case $case_file, run folder $out, DDS domain $domain, run id $run_id"
declare -A pid
for n in "${nodes[@]}"; do
  "$bin/$n" "${common[@]}" >"$out/$n.log" 2>&1 &
  pid[$n]=$!
done

stop_all() {
  for n in "${nodes[@]}"; do kill -TERM "${pid[$n]}" 2>/dev/null; done
  sleep 1
  for n in "${nodes[@]}"; do kill -KILL "${pid[$n]}" 2>/dev/null; done
  wait 2>/dev/null
}
trap 'echo "run.sh: interrupted: stopping the nodes"; stop_all; exit 130' INT TERM

# Wait for the first node to end; if it failed, stop the others and report it.
status=0
remaining=("${nodes[@]}")
while ((${#remaining[@]})); do
  wait -n "${pid[@]}" 2>/dev/null
  still=()
  for n in "${remaining[@]}"; do
    if kill -0 "${pid[$n]}" 2>/dev/null; then still+=("$n"); continue; fi
    wait "${pid[$n]}"; rc=$?
    if ((rc != 0)) && ((status == 0)); then
      status=$rc
      msg=$(grep -m1 "^$n: error:" "$out/$n.log" || true)
      if [ -z "$msg" ]; then
        if ((rc > 128)); then msg="killed by signal $((rc - 128))"; else msg=$(tail -n 1 "$out/$n.log"); fi
      fi
      echo "run.sh: $n failed (exit $rc): $msg" >&2
      echo "run.sh: logs in $out" >&2
      # Give the others a few seconds (a liveliness lease) to notice and exit, then stop them.
      for _ in $(seq 50); do
        alive=0
        for m in "${nodes[@]}"; do kill -0 "${pid[$m]}" 2>/dev/null && alive=1; done
        ((alive)) || break
        sleep 0.1
      done
      stop_all
      exit "$status"
    fi
  done
  remaining=("${still[@]}")
done
echo "run.sh: all three nodes finished cleanly; logs and results in $out"
grep -h "passed\|summary" "$out"/coupler_node.log 2>/dev/null | tail -n 3
exit 0
