# Where the executables and the run folders are (sourced by the scripts, not run), for both
# layouts the scripts live in:
#   a source tree   $here = the repository: executables in $here/build/bin (scripts/setup.sh
#                   builds them), runs in $here/runs;
#   an installation $here = PREFIX/share/aeroelastic-lco (cmake --install build --prefix PREFIX):
#                   executables in PREFIX/bin, runs in ./runs (the current folder: PREFIX may not
#                   be writable).
# AEROELASTIC_BIN, when set, names the folder of the executables in either layout.
# Sets: aero_installed (1 for an installation), aero_bin, aero_runs.
if [ -f "$here/CMakeLists.txt" ]; then
  aero_installed=0
  aero_bin="${AEROELASTIC_BIN:-$here/build/bin}"
  aero_runs="$here/runs"
else
  aero_installed=1
  aero_bin="${AEROELASTIC_BIN:-$(cd "$here/../../bin" 2>/dev/null && pwd || echo "$here/../../bin")}"
  aero_runs="$PWD/runs"
fi
