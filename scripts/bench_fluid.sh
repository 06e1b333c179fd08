#!/usr/bin/env bash
# Fluid core benchmark (Google Benchmark binary fluid_bench, tests/fluid/bench_fluid.cpp) on the
# medium delta wing grid (71 x 55 x 81): us per grid point per Newton-like subiteration with 1 and
# 2 threads, the pieces (right-hand side, each sweep, update + BCs), bytes per point, and the grid
# motion + metric update of a deforming-grid subiteration.
#
#   scripts/bench_fluid.sh [BUILD_DIR]
#       the whole benchmark of this tree (default build dir: build)
#   scripts/bench_fluid.sh --against REV [--pairs N] [--min-time S] [--threads "1 2"] [--wait POLICY] [BUILD_DIR]
#       side-by-side comparison of BM_Subiteration with the benchmark of git revision REV: REV's
#       tree is exported (git archive, no worktree) to /tmp/bench_fluid_<commit>/src and its
#       fluid_bench built beside it (kept for the next call); then N pairs (default 5) of runs,
#       each pair one process of each binary per thread count, in alternating order (ABBA), so
#       that the load of a shared machine falls on both alike. Prints per pair and the medians of
#       the wall and process-CPU us/pt/subiteration and the speed-up REV / this tree (the median
#       of the per-pair ratios). Absolute times move 20-40 % between machines and with load:
#       compare only figures of the same call. --wait passive (OMP_WAIT_POLICY; default active)
#       makes idle threads sleep instead of spin, so that the process CPU time of a 2-thread run
#       is the work of both threads: its ratio to the 1-thread CPU time shows how much each
#       thread slows the other (memory bandwidth), even on a machine too loaded for wall times.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
against="" pairs=5 min_time=1 threads="1 2" wait=active build="$here/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --against) against="$2"; shift 2 ;;
    --pairs) pairs="$2"; shift 2 ;;
    --min-time) min_time="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --wait) wait="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "bench_fluid.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) build="$1"; shift ;;
  esac
done
case "$wait" in active|passive) ;; *) echo "bench_fluid.sh: --wait active or passive (got $wait)" >&2; exit 2 ;; esac
export OMP_PROC_BIND=close OMP_WAIT_POLICY="$wait"
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "bench_fluid.sh: $build is not a configured build folder (cmake -S . -B $build -DCMAKE_BUILD_TYPE=Release)" >&2
  exit 2
fi
cmake --build "$build" --target fluid_bench -j2 >/dev/null

if [ -z "$against" ]; then
  exec "$build/bin/fluid_bench" --benchmark_min_time="$min_time" --benchmark_counters_tabular=true
fi

# --- the revision to compare with -------------------------------------------------------------
commit=$(git -C "$here" rev-parse --verify "$against^{commit}" 2>/dev/null) ||
  { echo "bench_fluid.sh: --against $against is not a revision of $here" >&2; exit 2; }
ref="/tmp/bench_fluid_${commit:0:12}"
if [ ! -x "$ref/build/bin/fluid_bench" ]; then
  rm -rf "$ref"
  mkdir -p "$ref/src"
  git -C "$here" archive "$commit" | tar -x -C "$ref/src"
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  native=$(sed -n 's/^AEROELASTIC_NATIVE:BOOL=//p' "$build/CMakeCache.txt")
  echo "building fluid_bench of ${commit:0:12} in $ref/build ..." >&2
  cmake -S "$ref/src" -B "$ref/build" -DCMAKE_BUILD_TYPE=Release -DAEROELASTIC_NATIVE="${native:-ON}" \
    "${launcher[@]}" >"$ref/configure.log" 2>&1 || { echo "bench_fluid.sh: configure failed, see $ref/configure.log" >&2; exit 1; }
  cmake --build "$ref/build" --target fluid_bench -j2 >"$ref/build.log" 2>&1 ||
    { echo "bench_fluid.sh: build failed, see $ref/build.log" >&2; exit 1; }
fi

# --- interleaved pairs ------------------------------------------------------------------------
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # run BINARY THREADS TAG PAIR: one process, its counters appended to $out/rows
  local json="$out/$3_$2_$4.json"
  OMP_NUM_THREADS="$2" "$1" --benchmark_filter="^BM_Subiteration/$2/" --benchmark_min_time="$min_time" \
    --benchmark_format=json >"$json" 2>/dev/null
  python3 - "$json" "$3" "$2" "$4" >>"$out/rows" <<'EOF'
import json, sys
b = json.load(open(sys.argv[1]))["benchmarks"][0]
print(sys.argv[2], sys.argv[3], sys.argv[4], b["wall_us_per_pt"], b["cpu_us_per_pt"], b["bytes_per_pt"])
EOF
}
echo "fluid_bench BM_Subiteration, medium grid; REV = ${commit:0:12} ($against), NEW = this tree ($build); OMP_WAIT_POLICY=$wait"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((p = 1; p <= pairs; ++p)); do
  for t in $threads; do
    if ((p % 2)); then
      run "$ref/build/bin/fluid_bench" "$t" REV "$p"; run "$build/bin/fluid_bench" "$t" NEW "$p"
    else
      run "$build/bin/fluid_bench" "$t" NEW "$p"; run "$ref/build/bin/fluid_bench" "$t" REV "$p"
    fi
  done
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out/rows" "$threads" <<'EOF'
import statistics as st, sys
rows = [l.split() for l in open(sys.argv[1])]
threads = sys.argv[2].split()
print(f"{'pair':>4} {'thr':>3} {'REV wall':>9} {'NEW wall':>9} {'ratio':>6} {'REV cpu':>9} {'NEW cpu':>9} {'ratio':>6}   [us/pt/subiteration]")
res = {}
for t in threads:
    rev = {r[2]: r for r in rows if r[0] == "REV" and r[1] == t}
    new = {r[2]: r for r in rows if r[0] == "NEW" and r[1] == t}
    rw, nw, rc, nc, qw, qc = [], [], [], [], [], []
    for p in sorted(rev, key=int):
        a, b = rev[p], new[p]
        rw.append(float(a[3])); nw.append(float(b[3])); rc.append(float(a[4])); nc.append(float(b[4]))
        qw.append(rw[-1] / nw[-1]); qc.append(rc[-1] / nc[-1])
        print(f"{p:>4} {t:>3} {rw[-1]:9.4f} {nw[-1]:9.4f} {qw[-1]:6.2f} {rc[-1]:9.4f} {nc[-1]:9.4f} {qc[-1]:6.2f}")
    res[t] = (st.median(rw), st.median(nw), st.median(qw), st.median(rc), st.median(nc), st.median(qc),
              float(rev[p][5]), float(new[p][5]))
print("medians:")
for t, (rw, nw, qw, rc, nc, qc, rb, nb) in res.items():
    print(f"  {t} thread(s): wall REV {rw:.4f}  NEW {nw:.4f} us/pt  speed-up {qw:.2f}x   "
          f"cpu REV {rc:.4f}  NEW {nc:.4f} us/pt  speed-up {qc:.2f}x   memory REV {rb:.1f}  NEW {nb:.1f} B/pt")
if "1" in res and "2" in res:
    for tag, i, c in (("REV", 0, 3), ("NEW", 1, 4)):
        print(f"  {tag} two-thread speed-up over one thread (wall medians): {res['1'][i] / res['2'][i]:.2f}x; "
              f"CPU time of both threads / one thread: {res['2'][c] / res['1'][c]:.3f}")
EOF
