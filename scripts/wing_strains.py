#!/usr/bin/env python3
"""The largest membrane and bending strains of the wing over a coupled run's written steps.

usage: scripts/wing_strains.py RUN_DIR [--from-step N] [--to-step N] [--min-y-over-b F] [--json OUT.json]

Reads the deformed-wing files RUN_DIR/structure_step_<n>.vtu ([structure] vtk_interval > 0; e.g.
every step over one LCO cycle after a restart) and, from RUN_DIR/structure_node.resolved.toml,
the plate thickness t, the root chord c_r and the semispan b. Per element the files carry
(structure_node/core/surface_strain.hpp, at the element's centre, in its frame e1 along the mean
xi edge, i.e. about chordwise on the matched mesh):
  membrane_strain   the Green-Lagrange mid-surface strain (E_xx, E_yy, gamma_xy) [-];
  curvature_per_m   kappa = (w_,xx, w_,yy, 2 w_,xy) [1/m], so the bending strain at the faces
                    z = +-t/2 is -+ (t/2) kappa (Kirchhoff-Love);
  surface_strain_equivalent  the von Mises equivalent strain of E - z kappa, the larger face.
Printed: for the membrane strain, the bending strain (t/2) kappa and the total at the faces, the
largest principal magnitude |e_1,2| = |(e_xx + e_yy)/2 +- sqrt(((e_xx - e_yy)/2)^2 + (gamma_xy/2)^2)|
over every element and step, with the step, the element and where its centre sits on the
undeformed wing (x / c_r, y / b); and the largest equivalent strain. --min-y-over-b F leaves out
the elements whose centre is nearer the root than y = F b (e.g. to see the strains away from the
clamped root, whose trailing-edge corner carries the largest bending strain). Standard library only (no
numpy, no ParaView). Exit status 0 done, 1 no files or a file without the fields, 2 bad arguments.
"""
import glob
import json
import math
import os
import re
import sys
import tomllib
import xml.etree.ElementTree as ET


def fail(message, code=1):
    sys.stderr.write("wing_strains.py: " + message + "\n")
    sys.exit(code)


def read_vtu(path):
    """Points [m], displacement [m], connectivity and the three strain cell fields of one file."""
    try:
        piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
    except ET.ParseError as e:
        fail("%s: not a readable VTU file (%s)" % (path, e))
    if piece is None:
        fail(path + ": no UnstructuredGrid piece")

    def values(parent, name, comps):
        node = piece.find(parent)
        arr = None
        if node is not None:
            for a in node.findall("DataArray"):
                if name is None or a.get("Name") == name:
                    arr = a
                    break
        if arr is None:
            fail("%s: no %s field %s" % (path, parent, name or "(points)"))
        flat = [float(v) for v in (arr.text or "").split()]
        if len(flat) % comps:
            fail("%s: %s has %d values, not a multiple of %d" % (path, name, len(flat), comps))
        return [flat[i:i + comps] for i in range(0, len(flat), comps)]

    points = values("Points", None, 3)
    disp = values("PointData", "displacement", 3)
    conn = [int(v[0]) for v in values("Cells", "connectivity", 1)]
    offsets = [int(v[0]) for v in values("Cells", "offsets", 1)]
    cells, start = [], 0
    for end in offsets:
        cells.append(conn[start:end])
        start = end
    fields = {name: values("CellData", name, comps) for name, comps in
              (("membrane_strain", 3), ("curvature_per_m", 3), ("surface_strain_equivalent", 1))}
    for name, v in fields.items():
        if len(v) != len(cells):
            fail("%s: %s has %d entries for %d elements" % (path, name, len(v), len(cells)))
    return points, disp, cells, fields


def principal(e):
    """Principal values of the plane strain (e_xx, e_yy, gamma_xy)."""
    mean = 0.5 * (e[0] + e[1])
    radius = math.hypot(0.5 * (e[0] - e[1]), 0.5 * e[2])
    return mean + radius, mean - radius


def main(argv):
    args = argv[1:]
    opts = {"--from-step": None, "--to-step": None, "--json": None, "--min-y-over-b": None}
    pos = []
    i = 0
    while i < len(args):
        if args[i] in opts:
            if i + 1 >= len(args):
                fail(args[i] + " needs a value", 2)
            opts[args[i]] = args[i + 1]
            i += 2
        elif args[i].startswith("-"):
            fail("unknown option " + args[i] + " (usage: wing_strains.py RUN_DIR [--from-step N] [--to-step N] "
                 "[--min-y-over-b F] [--json OUT])", 2)
        else:
            pos.append(args[i])
            i += 1
    if len(pos) != 1:
        fail("usage: wing_strains.py RUN_DIR [--from-step N] [--to-step N] [--min-y-over-b F] [--json OUT.json]", 2)
    run_dir = pos[0]
    try:
        lo = int(opts["--from-step"]) if opts["--from-step"] else 0
        hi = int(opts["--to-step"]) if opts["--to-step"] else sys.maxsize
        min_y = float(opts["--min-y-over-b"]) if opts["--min-y-over-b"] else -1.0
    except ValueError as e:
        fail("bad step: " + str(e), 2)
    cfg_path = os.path.join(run_dir, "structure_node.resolved.toml")
    if not os.path.isfile(cfg_path):
        fail(cfg_path + " not found (give the folder of a coupled run)")
    with open(cfg_path, "rb") as f:
        cfg = tomllib.load(f)
    try:
        t = float(cfg["structure"]["thickness_m"])
        cr = float(cfg["case"]["root_chord_m"])
        b = float(cfg["case"]["semispan_m"])
        model = cfg["structure"]["model"]
        q_psi = float(cfg["case"]["dynamic_pressure_psi"])
    except KeyError as e:
        fail(cfg_path + ": no key " + str(e))

    files = []
    for p in glob.glob(os.path.join(run_dir, "structure_step_*.vtu")):
        m = re.search(r"structure_step_(\d+)\.vtu$", p)
        if m and lo <= int(m.group(1)) <= hi:
            files.append((int(m.group(1)), p))
    files.sort()
    if not files:
        fail("%s: no structure_step_<n>.vtu in steps %d..%s (run with [structure] vtk_interval > 0)" %
             (run_dir, lo, "end" if hi == sys.maxsize else hi))

    best = {}

    def offer(kind, value, step, element, centre, detail):
        if kind not in best or value > best[kind]["value"]:
            best[kind] = {"value": value, "step": step, "element": element, "x_over_cr": centre[0] / cr,
                          "y_over_b": centre[1] / b, **detail}

    centres = None
    for step, path in files:
        points, disp, cells, fields = read_vtu(path)
        if centres is None:  # undeformed element centres: deformed points minus the displacement
            ref = [[p[c] - d[c] for c in range(3)] for p, d in zip(points, disp)]
            centres = [[sum(ref[v][c] for v in cell) / len(cell) for c in range(3)] for cell in cells]
        for e, cell in enumerate(cells):
            if centres[e][1] < min_y * b:
                continue
            mem = fields["membrane_strain"][e]
            kap = fields["curvature_per_m"][e]
            bend = [0.5 * t * k for k in kap]
            top = [m - s for m, s in zip(mem, bend)]  # z = +t/2
            bottom = [m + s for m, s in zip(mem, bend)]
            offer("membrane", max(abs(v) for v in principal(mem)), step, e, centres[e],
                  {"components": mem})
            offer("bending", max(abs(v) for v in principal(bend)), step, e, centres[e],
                  {"components": bend, "curvature_per_m": kap})
            offer("surface", max(abs(v) for v in principal(top) + principal(bottom)), step, e, centres[e],
                  {"top": top, "bottom": bottom})
            offer("equivalent", fields["surface_strain_equivalent"][e][0], step, e, centres[e], {})

    labels = {"membrane": "membrane strain E (mid-surface, principal)",
              "bending": "bending strain (t/2) kappa (principal)",
              "surface": "total strain at a face E -+ (t/2) kappa (principal)",
              "equivalent": "equivalent strain at a face (surface_strain_equivalent)"}
    if not best:
        fail("no element has its centre at y / b >= %g" % min_y)
    print("wing_strains.py: %s (%s, q = %.2f psi): %d files, steps %d..%d, t = %.4g m, %d elements%s" %
          (run_dir, model, q_psi, len(files), files[0][0], files[-1][0], t, len(centres),
           ", those with y / b >= %g" % min_y if min_y > 0.0 else ""))
    for kind in ("membrane", "bending", "surface", "equivalent"):
        r = best[kind]
        extra = ""
        if "components" in r:
            extra = "  (e_xx, e_yy, gamma_xy) = (%.3e, %.3e, %.3e)" % tuple(r["components"])
        print("  largest %-58s %.3e at step %d, element %d, x/c_r = %.3f, y/b = %.3f%s" %
              (labels[kind], r["value"], r["step"], r["element"], r["x_over_cr"], r["y_over_b"], extra))
    if opts["--json"]:
        out = {"run_dir": os.path.abspath(run_dir), "model": model, "q_psi": q_psi, "thickness_m": t,
               "min_y_over_b": max(min_y, 0.0),
               "steps": [files[0][0], files[-1][0]], "files": len(files), "largest": best}
        with open(opts["--json"] + ".tmp", "w") as f:
            json.dump(out, f, indent=1)
        os.replace(opts["--json"] + ".tmp", opts["--json"])


if __name__ == "__main__":
    main(sys.argv)
