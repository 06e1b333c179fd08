#!/usr/bin/env python3
"""The project's own headers are included by their path from the repository root
("fluid_node/core/euler_solver.hpp"), the one include directory every target has (CMakeLists.txt).

  scripts/include_root.py --check [FILE...]   names each #include "..." that is not a path from
                                              the root; exit 1 if any (0: all are)
  scripts/include_root.py --apply [FILE...]   rewrites them in place

Without FILE, the C++ files git tracks. An include is rewritten to the root path of the file the
compiler found before: the including file's own folder first (also for "../x/y.hpp"), then the
folders that targets used to add as include directories (OLD_INCLUDE_DIRS). An include that names
no file of the tree (a generated header such as "aero_bus.h", a system header written with
quotes) is left as it is; one that two of those folders could mean is reported, not guessed.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
# The folders that target_include_directories named before the one include root.
OLD_INCLUDE_DIRS = ["common", "idl", "fluid_node", "fluid_node/core", "fluid_node/io",
                    "structure_node", "structure_node/core", "structure_node/io", "coupler_node"]
INCLUDE = re.compile(r'^(\s*#\s*include\s*")([^"]+)(".*)$')
SUFFIXES = (".cpp", ".hpp", ".h", ".c", ".cc")


def tracked_files():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return [f for f in out.splitlines() if f.endswith(SUFFIXES)]


def is_file(rel):
    return os.path.isfile(os.path.join(ROOT, rel))


def root_path(includer, name):
    """(path from the root, None) or (None, why not) or (None, None) when the include is not ours."""
    here = os.path.dirname(includer)
    own = os.path.normpath(os.path.join(here, name))
    if not own.startswith("..") and is_file(own):
        return own, None
    if is_file(name):
        return name, None
    found = sorted({os.path.normpath(os.path.join(d, name)) for d in OLD_INCLUDE_DIRS
                    if is_file(os.path.join(d, name))})
    if len(found) == 1:
        return found[0], None
    if len(found) > 1:
        return None, "could be " + " or ".join(found)
    return None, None


def main(argv):
    if not argv or argv[0] not in ("--check", "--apply"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    apply = argv[0] == "--apply"
    files = [os.path.relpath(os.path.abspath(f), ROOT) for f in argv[1:]] or tracked_files()
    wrong = 0
    unresolved = 0
    for f in files:
        path = os.path.join(ROOT, f)
        with open(path, encoding="utf-8") as fh:
            lines = fh.read().split("\n")
        changed = False
        for i, line in enumerate(lines):
            m = INCLUDE.match(line)
            if not m:
                continue
            name = m.group(2)
            target, why = root_path(f, name)
            if why:
                print(f'{f}:{i + 1}: #include "{name}" {why}: write the path from the repository root',
                      file=sys.stderr)
                unresolved += 1
            elif target and target != name:
                wrong += 1
                if apply:
                    lines[i] = m.group(1) + target + m.group(3)
                    changed = True
                else:
                    print(f'{f}:{i + 1}: #include "{name}" -> "{target}"')
        if changed:
            with open(path, "w", encoding="utf-8") as fh:
                fh.write("\n".join(lines))
    if apply:
        print(f"include_root.py: {wrong} includes rewritten from the repository root", file=sys.stderr)
        return 1 if unresolved else 0
    if wrong or unresolved:
        print(f"include_root.py: {wrong + unresolved} includes are not paths from the repository root "
              f"(scripts/include_root.py --apply rewrites them)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
