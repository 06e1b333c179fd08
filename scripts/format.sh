#!/usr/bin/env bash
# The C++ style of the tree, .clang-format at the top of the repository (clang-format from
# scripts/setup.sh). Only the files git tracks (or those named) are looked at.
#
#   scripts/format.sh                 check: names each file clang-format would change and how many
#                                     lines, exit 1 if any (0: the tree is formatted)
#   scripts/format.sh --apply         rewrites those files in place
#   scripts/format.sh [--apply] FILE...   only these files
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

apply=0
if [[ "${1:-}" == "--apply" ]]; then
  apply=1
  shift
elif [[ "${1:-}" == -* ]]; then
  echo "usage: scripts/format.sh [--apply] [FILE...]" >&2
  exit 2
fi
if ! command -v clang-format > /dev/null; then
  echo "format.sh: clang-format is not installed: run scripts/setup.sh (it installs the Debian package clang-format)" >&2
  exit 2
fi

if (($#)); then
  files=()
  for f in "$@"; do
    case "$f" in
      *.cpp | *.hpp | *.h | *.c | *.cc) files+=("$f") ;;
      *) echo "format.sh: $f: not a C++ source (.cpp .hpp .h .c .cc): skipped" >&2 ;;
    esac
  done
else
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.c' '*.cc')
fi

changed_files=0
changed_lines=0
for f in "${files[@]}"; do
  if [[ ! -f "$f" ]]; then
    echo "format.sh: $f: no such file" >&2
    exit 2
  fi
  if ((apply)); then
    before=$(cksum < "$f")
    clang-format -i --style=file "$f"
    [[ "$(cksum < "$f")" == "$before" ]] || { echo "formatted $f"; changed_files=$((changed_files + 1)); }
  else
    # Lines of the file that the formatted text replaces ("<" lines of diff).
    n=$(clang-format --style=file "$f" | diff "$f" - | grep -c '^<' || true)
    if ((n > 0)); then
      echo "$f: $n line(s) would change"
      changed_files=$((changed_files + 1))
      changed_lines=$((changed_lines + n))
    fi
  fi
done

if ((apply)); then
  echo "format.sh: $changed_files file(s) formatted"
  exit 0
fi
if ((changed_files > 0)); then
  echo "format.sh: $changed_files of ${#files[@]} file(s) not formatted, $changed_lines line(s) would change (scripts/format.sh --apply)"
  exit 1
fi
echo "format.sh: all ${#files[@]} file(s) already formatted"
