#!/usr/bin/env bash
# scripts/pvpython_offscreen.sh SCRIPT.py [ARGS...]: runs pvpython on a private virtual X server
# (Debian's ParaView renders through X; scripts/setup.sh --paraview installs pvpython and
# xvfb-run), e.g.
#   scripts/pvpython_offscreen.sh scripts/paraview_snapshot.py RUN_DIR RUN_DIR/snapshot.png
# The display number is drawn at random, and the run is tried again on another one when pvpython
# cannot connect to its server ("bad X server connection", seen now and then with xvfb-run -a
# as well on the loaded shared machine); up to five tries. Exit status: pvpython's; 2 when
# pvpython or xvfb-run is missing.
set -uo pipefail
for tool in pvpython xvfb-run; do
  command -v "$tool" > /dev/null 2>&1 ||
    { echo "pvpython_offscreen.sh: $tool not installed (scripts/setup.sh --paraview installs ParaView)" >&2; exit 2; }
done
log=$(mktemp /tmp/pvpython_offscreen_XXXXXX.log)
trap 'rm -f "$log"' EXIT
rc=1
for try in 1 2 3 4 5; do
  display=$((300 + RANDOM % 600))
  xvfb-run -n "$display" -s "-screen 0 1600x1000x24 -nolisten tcp" pvpython "$@" > "$log" 2>&1
  rc=$?
  if ((rc != 0)) && grep -q "bad X server connection" "$log" && ((try < 5)); then
    echo "pvpython_offscreen.sh: no connection to virtual display :$display, trying another" >&2
    continue
  fi
  break
done
# pvpython's own output, without the stack trace lines of its crash handler.
grep -v -E '^\s*[0-9]+\s+0x[0-9a-f]+ ' "$log"
exit $rc
