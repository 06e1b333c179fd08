#!/usr/bin/env bash
# The default test set (ctest -LE long: unit, verification, integration, with the three nodes they
# launch) built with AddressSanitizer + UndefinedBehaviorSanitizer (-DAEROELASTIC_SANITIZE=ON) in
# its own build folder, and run there. Any report ends the reporting process non-zero, so the test
# that triggered it fails; leaks inside the uninstrumented third-party libraries are suppressed by
# tests/sanitizers/lsan.supp (each entry says why).
#
#   scripts/sanitize.sh [--build-dir DIR] [--jobs N] [--build-only] [CTEST_ARGS...]
#
#   --build-dir DIR   the sanitizer build (default build-asan)
#   --jobs N          build and test jobs (default: the number of cores)
#   --build-only      configure and build, run nothing
#   CTEST_ARGS        replace the default selection "-LE long"
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$here/build-asan"
jobs=$(nproc)
build_only=0
ctest_args=()
while (($#)); do
  case $1 in
    --build-dir) build=$(realpath -m "$2"); shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --build-only) build_only=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) ctest_args+=("$1"); shift ;;
  esac
done

# -O1: the sanitizers find the same defects, and an -O2 build of the Eigen-heavy files takes many
# times longer. assert()s are on (no -DNDEBUG).
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DAEROELASTIC_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    ${CCACHE_DIR:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache}
fi
grep -q '^AEROELASTIC_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "sanitize.sh: $build is not a -DAEROELASTIC_SANITIZE=ON build" >&2; exit 2; }
cmake --build "$build" -j "$jobs"
((build_only)) && exit 0

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
((${#ctest_args[@]})) || ctest_args=(-LE long)
cd "$build"
# The numerics run 10-30 times slower here: the tests with a TIMEOUT get ten times it from CMake
# (tests/CMakeLists.txt, AERO_TIMEOUT_*), those without one ten times CTest's default of 1500 s.
ctest --output-on-failure --timeout 15000 -j "$jobs" "${ctest_args[@]}"
