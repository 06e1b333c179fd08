#!/usr/bin/env bash
# Benchmark of the fluid solver on MPI ranks against OpenMP threads (docs/fluid.md, "Parallel
# (MPI)"): wall and process CPU time per subiteration of the coupled step on one grid, 1 and 2
# ranks of one thread against 1 and 2 threads of one process, and 2 ranks x 2 threads, and 2 ranks
# with the work of the code before (every line of a 3-layer extended box through the line
# kernels); then the model of a subiteration on 64 and 512 ranks from the decomposition's halo
# sizes and line-pass work (this grid, the baseline 141x109x161 and a grid of 4x its nodes,
# 224x173x256).
#
#   scripts/bench_fluid_mpi.sh [--grid NIxNJxNK] [--subiterations N] [--latency S] [--bandwidth B_PER_S]
#
# Defaults: the medium grid 71x55x81, 20 subiterations, a typical cluster interconnect of 2 us
# latency and 10 GB/s per rank (InfiniBand EDR/HDR class). The machine's load average is printed
# with the figures: on a shared machine they are only as good as that.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=locate.sh
. "$here/scripts/locate.sh"
# shellcheck source=mpi_lib.sh
. "$here/scripts/mpi_lib.sh"
grid=71x55x81 subits=20 latency=2e-6 bandwidth=1e10
while (($#)); do
  case "$1" in
    --grid) grid=$2; shift ;;
    --subiterations) subits=$2; shift ;;
    --latency) latency=$2; shift ;;
    --bandwidth) bandwidth=$2; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "bench_fluid_mpi.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
IFS=x read -r ni nj nk <<<"$grid"
bench=$aero_bin/fluid_mpi_bench
[ -x "$bench" ] || { echo "bench_fluid_mpi.sh: $bench missing (build with MPI: scripts/setup.sh)" >&2; exit 2; }
wall() { awk '/wall per subiteration/ { print $4 }'; }
cpu() { awk '/CPU per subiteration/ { print $4 }'; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A t c
for cfg in "1 1" "1 2" "2 1" "2 2" "2 1 3 all"; do
  read -r ranks threads overlap lines <<<"$cfg"
  key="$ranks x $threads${overlap:+ (every line of 3 layers: the work before)}"
  if ((ranks == 1)); then
    out=$(OMP_NUM_THREADS=$threads "$bench" run "$ni" "$nj" "$nk" "$subits")
  else
    OMP_NUM_THREADS=$threads mpi_local_command "$ranks"
    out=$("${mpi_cmd[@]}" "$bench" run "$ni" "$nj" "$nk" "$subits" ${overlap:+"$overlap" "$lines"})
  fi
  echo "$out"
  t["$key"]=$(wall <<<"$out")
  c["$key"]=$(cpu <<<"$out")
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
t1=${t["1 x 1"]}
echo
# CPU: process time of all ranks and threads a subiteration; CPU / wall: the cores the run had
# (below ranks x threads: the machine's other processes held the rest).
echo "| ranks x threads | wall per subiteration [s] | CPU per subiteration [s] | cores had (CPU / wall) | speed-up | efficiency |"
echo "|---|---|---|---|---|---|"
for k in "1 x 1" "1 x 2" "2 x 1" "2 x 2" "2 x 1 (every line of 3 layers: the work before)"; do
  awk -v k="$k" -v t="${t[$k]}" -v c="${c[$k]}" -v t1="$t1" 'BEGIN { split(k, a, " x "); p = a[1] * substr(a[2], 1, 1);
    printf "| %s | %.4f | %.4f | %.2f | %.2f | %.0f %% |\n", k, t, c, c / t, t1 / t, 100 * t1 / t / p }'
done
echo
echo "Model (latency $latency s, bandwidth $bandwidth B/s per rank; T1 = $t1 s per subiteration measured on this grid, scaled by size):"
for g in "$ni $nj $nk" "141 109 161" "224 173 256"; do  # the grid, the baseline, 4x the baseline's nodes
  read -r a b c <<<"$g"
  # T1 of grid g: the measured one scaled by the node count.
  t1g=$(awk -v t="$t1" -v n0="$((ni * nj * nk))" -v n="$((a * b * c))" 'BEGIN { printf "%.6g", t * n / n0 }')
  for p in 64 512; do "$bench" model "$a" "$b" "$c" "$p" "$latency" "$bandwidth" "$t1g" || true; done
done
