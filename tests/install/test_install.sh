#!/usr/bin/env bash
# tests/install/test_install.sh BUILD_DIR: cmake --install BUILD_DIR into a temporary prefix and
# check, from a folder outside the source tree with AEROELASTIC_BIN unset, that
#   - PREFIX/bin has the three nodes, postprocess and run_summary; PREFIX/share/aeroelastic-lco has the
#     scripts, the case files, README.md and docs/;
#   - the installed scripts/run.sh runs the installed default case with the installed
#     executables (3 steps, short steady start) into ./runs of the current folder;
#   - the installed scripts/postprocess.sh gives the verdict of a synthetic limit cycle.
# Exit 0 when all hold; otherwise the first failure is printed.
set -uo pipefail
build=$1
prefix=$(mktemp -d /tmp/aero_install_XXXXXX)
work=$(mktemp -d /tmp/aero_install_work_XXXXXX)
trap 'rm -rf "$prefix" "$work"' EXIT
unset AEROELASTIC_BIN AEROELASTIC_POSTPROCESS
fail() { echo "FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || { cat "$work/install.log"; fail "cmake --install"; }
share=$prefix/share/aeroelastic-lco
for f in bin/fluid_node bin/structure_node bin/coupler_node bin/postprocess bin/run_summary; do
  [ -x "$prefix/$f" ] || fail "$prefix/$f not installed"
done
for f in scripts/run.sh scripts/postprocess.sh scripts/flutter_sweep.sh scripts/locate.sh \
         configs/delta_wing_coarse.toml README.md docs/configuration.md; do
  [ -e "$share/$f" ] || fail "$share/$f not installed"
done
[ -x "$share/scripts/run.sh" ] || fail "$share/scripts/run.sh is not executable"
[ ! -e "$share/CMakeLists.txt" ] || fail "the source tree's CMakeLists.txt was installed"

cd "$work" || fail "cd $work"
# A short coupled run of the installed default case: the executables must come from PREFIX/bin.
"$share/scripts/run.sh" --no-postprocess --set coupler.steps=3 --set fluid.steady_max_iterations=30 \
  --set coupler.max_subiterations=3 > run.log 2>&1 || { cat run.log; fail "installed run.sh"; }
run_dir=$(ls -d "$work"/runs/delta_wing_coarse-* 2>/dev/null | head -1)
[ -n "$run_dir" ] || { cat run.log; fail "no run folder under ./runs"; }
[ "$(jq -r .status "$run_dir/summary.json")" = completed ] || { cat run.log; fail "summary.json not completed"; }
[ "$(wc -l < "$run_dir/history.csv")" -eq 4 ] || fail "history.csv does not hold 3 steps"
grep -q "step 3 of 3 (100 %)" run.log || { cat run.log; fail "no progress line for step 3"; }

# The installed post-processing on a synthetic settled limit cycle (4 mm at 25 Hz).
mkdir -p lco
awk 'BEGIN { print "step,time_s,tip_ux_m,tip_uy_m,tip_uz_m,subiterations,converged,residual_abs_m,residual_rel,fluid_residual,newton_iterations";
             for (k = 1; k <= 2000; k++) { t = k * 5e-4; printf "%d,%.17g,0,0,%.17g,3,1,1e-10,1e-6,1e-5,6\n", k, t, 4e-3 * cos(2 * 3.141592653589793 * 25 * t) } }' > lco/history.csv
"$share/scripts/postprocess.sh" lco > post.log 2>&1
rc=$?
# 3: gnuplot missing (the figures are written before the plots)
((rc == 0 || rc == 3)) || { cat post.log; fail "installed postprocess.sh exit $rc"; }
grep -q '^limit cycle: 4.000 +- 0.000 mm at 25.00 Hz (settled)$' post.log || { cat post.log; fail "verdict"; }
[ "$(jq -r .verdict lco/summary.json)" = "limit cycle: 4.000 +- 0.000 mm at 25.00 Hz (settled)" ] ||
  fail "summary.json has no verdict"
echo "installed into $prefix: run.sh ran the default case (3 steps) with $prefix/bin; postprocess.sh: $(head -1 post.log)"
