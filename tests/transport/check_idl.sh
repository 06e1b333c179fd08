#!/usr/bin/env bash
# Checks that idl/aero_bus.idl is standard IDL that DDS implementations other than Cyclone's
# idlc accept (docs/protocol.md, "Monitoring a run from another DDS tool").
#
#   check_idl.sh case FILE.idl        no two identifiers differ only in case (OMG IDL 4.2,
#                                     7.2.3: identifiers are case-insensitive, so `Header header;`
#                                     collides). Stricter than the rule, which is per scope: any
#                                     two spellings of one word anywhere in the file are refused.
#   check_idl.sh fastddsgen FILE.idl  eProsima's fastddsgen (Debian package fastddsgen) parses it
#                                     and generates its types without an error. Exit 77 (skipped)
#                                     when fastddsgen is not installed.
set -uo pipefail
mode=${1:?mode: case | fastddsgen}
idl=${2:?IDL file}
[ -f "$idl" ] || { echo "check_idl.sh: $idl not found" >&2; exit 2; }

case "$mode" in
  case)
    # Comments out (// to the end of the line, /* ... */), then every word, each spelling once.
    words=$(sed -e 's://.*$::' "$idl" | tr '\n' ' ' | sed -e 's:/\*[^*]*\*\+\([^/*][^*]*\*\+\)*/::g' |
      grep -oE '[A-Za-z_][A-Za-z0-9_]*' | sort -u)
    clashes=$(echo "$words" | awk '{ l = tolower($0); if (l in seen) print seen[l] " / " $0; else seen[l] = $0 }')
    if [ -n "$clashes" ]; then
      echo "check_idl.sh: $idl: identifiers that differ only in case (IDL identifiers are case-insensitive," \
           "OMG IDL 4.2 section 7.2.3; rename one of each pair):" >&2
      echo "$clashes" | sed 's/^/  /' >&2
      exit 1
    fi
    echo "check_idl.sh: $idl: $(echo "$words" | wc -l) distinct words, none differs from another only in case"
    ;;
  fastddsgen)
    if ! command -v fastddsgen >/dev/null 2>&1; then
      echo "check_idl.sh: fastddsgen is not installed (Debian package fastddsgen; scripts/setup.sh installs it): skipped"
      exit 77
    fi
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
    log=$(fastddsgen -replace -d "$out" "$idl" 2>&1)
    rc=$?
    echo "$log"
    # A rejected definition: "error: Illegal identifier ..." and exit 1; warnings (e.g. @topic
    # "not supported. Ignoring") are fine.
    if ((rc != 0)) || echo "$log" | grep -qi 'error'; then
      echo "check_idl.sh: fastddsgen rejects $idl (exit $rc): see the errors above" >&2
      exit 1
    fi
    if ! ls "$out"/*.h >/dev/null 2>&1; then
      echo "check_idl.sh: fastddsgen generated no header from $idl" >&2
      exit 1
    fi
    echo "check_idl.sh: fastddsgen accepts $idl (generated: $(cd "$out" && ls | tr '\n' ' '))"
    ;;
  *) echo "check_idl.sh: unknown mode '$mode' (case | fastddsgen)" >&2; exit 2 ;;
esac
