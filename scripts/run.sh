#!/usr/bin/env bash
# Launches the three nodes (fluid_node, structure_node, coupler_node) on one case, over loopback
# DDS, after setting up (scripts/setup.sh) when the executables are missing.
#
#   scripts/run.sh [CASE.toml] [--out DIR] [--structure MODEL] [--q-psi Q] [--set SEC.KEY=VALUE ...]
#                  [--fluid-ranks N]
#   scripts/run.sh --restart RUN_DIR --from-step K [--no-postprocess]
#   scripts/run.sh --continue-from OLD_RUN --from-step K [--out NEW] [--q-psi Q] [--set SEC.KEY=VALUE ...]
#
# Every run gets a fresh DDS domain id and run id (the DDS partition), so runs side by side never
# meet. The coupler's progress lines (every [coupler] progress_interval steps) show on the
# terminal as the run goes; each node's full log is in the run folder. Ctrl-C stops the run after
# the current step (summary.json "stopped", exit 130); when one node fails the others are stopped
# and this script exits with the failing node's code and message (summary.json "failed",
# failed_node; docs/exit_codes.md). When the run completed, scripts/postprocess.sh runs on the run
# folder (growth rate / LCO into summary.json, plots); its failure is the exit status.
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
script=run.sh
# shellcheck source=locate.sh
. "$here/scripts/locate.sh"
bin=$aero_bin
# shellcheck source=launch_lib.sh
. "$here/scripts/launch_lib.sh"
# shellcheck source=mpi_lib.sh
. "$here/scripts/mpi_lib.sh"

launch_help() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"
  launch_usage_options
}

# One node on this host, over the loopback profile (the nodes' default); the fluid node on
# --fluid-ranks MPI ranks under mpirun (rank 0 is its DDS participant).
start_node() {
  local n=$1 log=$2
  shift 2
  if [ "$n" = fluid_node ] && ((fluid_ranks > 1)); then
    mpi_local_command "$fluid_ranks" || exit 2
    setsid "${mpi_cmd[@]}" "$bin/$n" "$@" >"$log" 2>&1 &
  else
    setsid "$bin/$n" "$@" >"$log" 2>&1 &
  fi
}

launch_parse "$@"
launch_prepare
launch_start
launch_wait
launch_finish
