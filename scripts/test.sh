#!/usr/bin/env bash
# Sets up (installs packages, configures, builds) if needed, then runs the default test set:
# every test except those labelled `long`.
#
#   scripts/test.sh              default set (unit, fast verification, integration)
#   scripts/test.sh -L long      only the long verification runs (any ctest arguments pass through)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh"
cd "$here/build"
jobs=$(nproc)
if (($#)); then
  ctest --output-on-failure -j "$jobs" "$@"
else
  ctest --output-on-failure -j "$jobs" -LE long
fi
