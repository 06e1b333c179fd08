#!/usr/bin/env python3
"""Structural mode shape -> fluid_node forced_mode_file.

Reads structure_node --modal output (structure_modes.vtu, ASCII VTK XML, matched mesh: node
v = j_span * n_chord + i_chord, the order of geometry::wing_surface_points) and writes the CSV
that [fluid] forced_mode_file expects: header, then rows i_chord,j_span,dx_m,dy_m,dz_m for every
wing-surface point. The shape is scaled so that the largest |dz| is 1 m (the modal amplitude of
fluid_node --forced-motion is then the largest transverse deflection in metres), sign chosen so
that this largest deflection is positive.

usage: mode_vtu_to_csv.py structure_modes.vtu MODE N_CHORD OUT.csv
"""
import re
import sys


def data_array(text, name):
    m = re.search(r'<DataArray[^>]*Name="%s"[^>]*>(.*?)</DataArray>' % re.escape(name), text, re.S)
    if not m:
        sys.exit("mode_vtu_to_csv: no DataArray '%s' in the file (run structure_node --modal N with N >= the mode)" % name)
    return [float(v) for v in m.group(1).split()]


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    path, mode, nc, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    text = open(path).read()
    pts = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', text, re.S)
    if not pts:
        sys.exit("mode_vtu_to_csv: %s has no <Points>" % path)
    xyz = [float(v) for v in pts.group(1).split()]
    d = data_array(text, "mode_%d_displacement" % mode)
    n = len(xyz) // 3
    if len(d) != 3 * n or n % nc != 0:
        sys.exit("mode_vtu_to_csv: %d points, %d displacement values, not a matched mesh with %d chordwise points"
                 % (n, len(d), nc))
    ns = n // nc
    # Matched mesh check: y constant along each chordwise row, increasing with j.
    for j in range(ns):
        ys = [xyz[3 * (j * nc + i) + 1] for i in range(nc)]
        if max(ys) - min(ys) > 1e-9 or (j > 0 and ys[0] <= xyz[3 * ((j - 1) * nc) + 1]):
            sys.exit("mode_vtu_to_csv: node order is not the matched wing mesh (j-major rows of constant y); "
                     "use [structure] mesh = \"matched\"")
    zmax = max(range(n), key=lambda v: abs(d[3 * v + 2]))
    s = 1.0 / d[3 * zmax + 2]
    with open(out, "w") as f:
        f.write("i_chord,j_span,dx_m,dy_m,dz_m\n")
        for v in range(n):
            f.write("%d,%d,%.12e,%.12e,%.12e\n" % (v % nc, v // nc, s * d[3 * v], s * d[3 * v + 1], s * d[3 * v + 2]))
    print("mode %d: %d x %d points, scaled by %.6e (largest |dz| at i=%d j=%d) -> %s" % (mode, nc, ns, s, zmax % nc, zmax // nc, out))


if __name__ == "__main__":
    main()
