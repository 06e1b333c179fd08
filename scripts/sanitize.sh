#!/usr/bin/env bash
# The default test set (ctest -LE long: unit, verification, integration, with the three nodes they
# launch) built with AddressSanitizer + UndefinedBehaviorSanitizer (-DAEROELASTIC_SANITIZE=ON) in
# its own build folder, and run there. Any report ends the reporting process non-zero, so the test
# that triggered it fails; leaks inside the uninstrumented third-party libraries are suppressed by
# tests/sanitizers/lsan.supp (each entry says why).
#
#   scripts/sanitize.sh [--build-dir DIR] [--jobs N] [--build-only] [--group G]... [--only REGEX]
#                       [--list] [CTEST_ARGS...]
#
#   --build-dir DIR   the sanitizer build (default build-asan)
#   --jobs N          build and test jobs (default: the number of cores)
#   --build-only      configure and build, run nothing
#   --no-build        run the tests of the build as it is (e.g. after building only some targets)
#   --group G         one named part of the default set (repeatable, run in the order given; the
#                     README's "Build options" says how long each takes):
#                       unit          -L unit
#                       integration   -L integration (the node processes, run.sh, restart,
#                                     two hosts, MPI ranks, install, sweep)
#                       verification  -L verification without the heavy ones
#                       heavy         the heaviest verification tests (plunge, temporal order,
#                                     dual time, deforming-grid uniform streams, Newton-Krylov,
#                                     the wing Newton tests, mode shapes, the MPI block checks)
#   --only REGEX      the default-set tests whose names match REGEX (ctest -R REGEX -LE long)
#   --list            print the tests selected, run nothing
#   CTEST_ARGS        replace the default selection "-LE long"
#
# Every process's ASan/LSan report is also written to BUILD/sanitizer-reports/asan.PID (a report
# of a node that a test kills or whose exit code it does not look at is not lost); the script ends
# non-zero when a run leaves one there. UBSan (gcc 12) writes to the process's stderr only.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$here/build-asan"
jobs=$(nproc)
build_only=0
no_build=0
list_only=0
groups=()
ctest_args=()
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
while (($#)); do
  case $1 in
    --build-dir) build=$(realpath -m "$2"); shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --build-only) build_only=1; shift ;;
    --no-build) no_build=1; shift ;;
    --group)
      case ${2-} in
        unit | integration | verification | heavy) groups+=("$2") ;;
        *) echo "sanitize.sh: --group takes unit, integration, verification or heavy, not '${2-}'" >&2; exit 2 ;;
      esac
      shift 2 ;;
    --only) groups+=("only:${2?--only needs a regular expression}"); shift 2 ;;
    --list) list_only=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) ctest_args+=("$1"); shift ;;
  esac
done
if ((${#groups[@]} && ${#ctest_args[@]})); then
  echo "sanitize.sh: give either --group/--only or ctest arguments, not both" >&2; exit 2
fi

# The heaviest verification tests of the default set: 20-150 s each in the default build, 18-30x
# that here (README "Build options").
heavy='^(ReducedFrequencies/TheodorsenPlunge\.|TemporalOrder\.|SubiterationConvergence\.DualTime|DeformingGrid\.UniformStreamPreservedOnStronglyDeformingGrid|NewtonKrylov\.ConvergesFasterPerResidualEvaluation|ModifiedNewton\.(CoupledWingSteps|LargeAmplitudeFreeVibrationOfTheWing)|MappingModeShapes\.|fluid_mpi_(reference|blocks_np[0-9]+)$)'
selection() {  # sel=(the ctest arguments of group $1)
  case $1 in
    unit) sel=(-L unit) ;;
    integration) sel=(-L integration) ;;
    verification) sel=(-L verification -E "$heavy") ;;
    heavy) sel=(-LE long -R "$heavy") ;;
    only:*) sel=(-LE long -R "${1#only:}") ;;
  esac
}

# -O1: the sanitizers find the same defects, and an -O2 build of the Eigen-heavy files takes many
# times longer. assert()s are on (no -DNDEBUG).
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DAEROELASTIC_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    ${CCACHE_DIR:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache}
fi
grep -q '^AEROELASTIC_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "sanitize.sh: $build is not a -DAEROELASTIC_SANITIZE=ON build" >&2; exit 2; }
((list_only || no_build)) || cmake --build "$build" -j "$jobs"
((build_only)) && exit 0

reports="$build/sanitizer-reports"
mkdir -p "$reports"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:log_path=$reports/asan${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
((${#groups[@]} || ${#ctest_args[@]})) || ctest_args=(-LE long)
cd "$build"
if ((list_only)); then
  if ((${#groups[@]})); then
    for g in "${groups[@]}"; do
      selection "$g"
      ctest -N "${sel[@]}"
    done
  else
    ctest -N "${ctest_args[@]}"
  fi
  exit 0
fi
stamp=$(mktemp "$reports/.start.XXXXXX")
trap 'rm -f "$stamp"' EXIT
# The numerics run 10-30 times slower here: the tests with a TIMEOUT get ten times it from CMake
# (tests/CMakeLists.txt, AERO_TIMEOUT_*), those without one ten times CTest's default of 1500 s.
status=0
if ((${#groups[@]})); then
  for g in "${groups[@]}"; do
    selection "$g"
    echo "sanitize.sh: ${g}: ctest ${sel[*]}"
    ctest --output-on-failure --timeout 15000 -j "$jobs" "${sel[@]}" || status=1
  done
else
  ctest --output-on-failure --timeout 15000 -j "$jobs" "${ctest_args[@]}" || status=1
fi
found=$(find "$reports" -name 'asan.*' -newer "$stamp" | sort)
if [ -n "$found" ]; then
  echo "sanitize.sh: sanitizer reports of this run (first lines of each):" >&2
  for f in $found; do
    echo "== $f" >&2
    grep -m3 -E 'ERROR|SUMMARY|#0 ' "$f" >&2 || true
  done
  status=1
fi
exit $status
