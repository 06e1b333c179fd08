#!/usr/bin/env python3
"""The study's figures in the manner of Attar & Gordnier's Figs. 3 and 4 and its grid-convergence table.

    scripts/lco_figures.py [--csv FILE] [--out DIR] [--table FILE]

--csv FILE    the points (default docs/data/lco_points.csv, the runs of docs/results.md), header
              grid,model,q_psi,amplitude_mm,spread_mm,frequency_hz,settings,dt_ms
              ('#' lines are comments; amplitude 0 marks the flutter onset, drawn on the amplitude
              figures only)
--out DIR     where the figures go (default docs/img):
                lco_amplitude.png        LCO amplitude [mm] against q [psi] (the paper's Fig. 3)
                lco_frequency.png        LCO frequency [Hz] against q [psi] (the paper's Fig. 4)
                lco_amplitude_onset.png  amplitude against q / q_onset (q_onset: the coarse grid's)
--table FILE  the grid-convergence table (default docs/data/grid_convergence.csv), one line per
              point computed on two grids with the same model, q, settings and time step

Grid error of a point computed on the coarse and the medium grid (Roache, "Quantification of
uncertainty in computational fluid dynamics", Annu. Rev. Fluid Mech. 29, 1997, the grid
convergence index for two grids): with the refinement ratio r = (N_medium / N_coarse)^(1/3) of the
fluid grids' node counts and the scheme's formal order p = 2, the Richardson estimate is
f_R = f_m + (f_m - f_c) / (r^p - 1) and GCI = F_s |f_m - f_c| / (r^p - 1) with the safety factor
F_s = 3 that two grids call for (the observed order needs three). The medium points are drawn
with +- GCI (amplitude and frequency); points without a coarse partner with the same settings,
and the coarse ones, with the spread of their last five cycles (mostly smaller than the symbols).
Where a (grid, model, q) was run with several settings, the line goes through the "large" one.
Needs gnuplot (scripts/setup.sh installs gnuplot-nox). Exit status: 0 written, 2 bad arguments or
a table that is not as above, 3 gnuplot missing or failed.
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

HEADER = ["grid", "model", "q_psi", "amplitude_mm", "spread_mm", "frequency_hz", "settings", "dt_ms"]
# Fluid grid node counts (configs/delta_wing_<grid>.toml, [fluid] grid_points).
GRID_NODES = {"coarse": 41 * 31 * 45, "medium": 71 * 55 * 81, "baseline": 141 * 109 * 161}
FORMAL_ORDER = 2.0  # second order in space (central differences, docs/fluid.md)
SAFETY_FACTOR = 3.0  # Roache 1997: two grids
MODELS = ["corotational", "von-karman"]
GRIDS = ["coarse", "medium", "baseline"]


def fail(msg, code=2):
    print("lco_figures.py: " + msg, file=sys.stderr)
    sys.exit(code)


def parse_args(argv):
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    opts = {"csv": os.path.join(here, "docs/data/lco_points.csv"), "out": os.path.join(here, "docs/img"),
            "table": os.path.join(here, "docs/data/grid_convergence.csv")}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("-h", "--help"):
            print(__doc__.strip())
            sys.exit(0)
        if a in ("--csv", "--out", "--table"):
            if i + 1 >= len(argv):
                fail(a + " needs a value")
            opts[a[2:]] = argv[i + 1]
            i += 2
            continue
        fail("unknown argument '" + a + "' (see --help)")
    return opts


def read_points(path):
    if not os.path.isfile(path):
        fail("--csv " + path + ": no such file")
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#") and l.strip()]
    rows = list(csv.reader(lines))
    if not rows or rows[0] != HEADER:
        fail(path + ": header " + (",".join(rows[0]) if rows else "(none)") + ", expected " + ",".join(HEADER))
    points = []
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != len(HEADER):
            fail("%s: data line %d has %d fields, expected %d" % (path, n, len(r), len(HEADER)))
        p = dict(zip(HEADER, r))
        if p["grid"] not in GRID_NODES or p["model"] not in MODELS:
            fail("%s: data line %d: grid '%s' or model '%s' unknown (grids %s, models %s)" %
                 (path, n, p["grid"], p["model"], "/".join(GRIDS), "/".join(MODELS)))
        try:
            for k in ("q_psi", "amplitude_mm", "spread_mm", "dt_ms"):
                p[k] = float(p[k])
            p["frequency_hz"] = float(p["frequency_hz"]) if p["frequency_hz"] else math.nan
        except ValueError as e:
            fail("%s: data line %d: %s" % (path, n, e))
        points.append(p)
    return points


def grid_convergence(points):
    """Two-grid Richardson estimates and GCI (module docstring) for each medium point with a coarse partner."""
    r = (GRID_NODES["medium"] / GRID_NODES["coarse"]) ** (1.0 / 3.0)
    denom = r ** FORMAL_ORDER - 1.0
    out = []
    for m in points:
        if m["grid"] != "medium" or m["amplitude_mm"] == 0:
            continue
        for c in points:
            if (c["grid"] == "coarse" and c["model"] == m["model"] and c["q_psi"] == m["q_psi"] and
                    c["settings"] == m["settings"] and c["dt_ms"] == m["dt_ms"] and c["amplitude_mm"] > 0):
                row = {"model": m["model"], "q_psi": m["q_psi"], "settings": m["settings"], "r": r}
                for key, name in (("amplitude_mm", "amplitude"), ("frequency_hz", "frequency")):
                    fc, fm = c[key], m[key]
                    row[name + "_coarse"] = fc
                    row[name + "_medium"] = fm
                    row[name + "_richardson"] = fm + (fm - fc) / denom
                    row[name + "_gci"] = SAFETY_FACTOR * abs(fm - fc) / denom
                m["gci_amplitude"] = row["amplitude_gci"]
                m["gci_frequency"] = row["frequency_gci"]
                out.append(row)
    return out


def write_table(path, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("# Written by scripts/lco_figures.py from %s: two-grid Richardson estimate and GCI\n"
                "# (Roache 1997; p = %g assumed, F_s = %g), r = (N_medium / N_coarse)^(1/3)\n" %
                ("the points table", FORMAL_ORDER, SAFETY_FACTOR))
        f.write("model,q_psi,settings,r,amplitude_coarse_mm,amplitude_medium_mm,amplitude_richardson_mm,"
                "amplitude_gci_mm,frequency_coarse_hz,frequency_medium_hz,frequency_richardson_hz,frequency_gci_hz\n")
        for w in sorted(rows, key=lambda w: (w["model"], w["q_psi"])):
            f.write("%s,%g,%s,%.4f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n" % (
                w["model"], w["q_psi"], w["settings"], w["r"], w["amplitude_coarse"], w["amplitude_medium"],
                w["amplitude_richardson"], w["amplitude_gci"], w["frequency_coarse"], w["frequency_medium"],
                w["frequency_richardson"], w["frequency_gci"]))
    os.replace(tmp, path)
    print("wrote " + path)


def drawn(points, grid, model):
    """The points of one line, by q; where a q was run with several settings, the large-amplitude
    settings' point is drawn (the table keeps both)."""
    by_q = {}
    for p in points:
        if p["grid"] == grid and p["model"] == model:
            old = by_q.get(p["q_psi"])
            if old is None or (p["settings"] == "large" and old["settings"] != "large"):
                by_q[p["q_psi"]] = p
    return [by_q[q] for q in sorted(by_q)]


def plot(points, out, q_onset):
    if shutil.which("gnuplot") is None:
        fail("gnuplot not found (scripts/setup.sh installs gnuplot-nox)", 3)
    os.makedirs(out, exist_ok=True)
    tmp = tempfile.mkdtemp()
    try:
        series = []
        for grid in GRIDS:
            for model in MODELS:
                pts = drawn(points, grid, model)
                if not pts:
                    continue
                f = os.path.join(tmp, "%s_%s.dat" % (grid, model))
                with open(f, "w") as d:
                    for p in pts:
                        ea = max(p["spread_mm"], p.get("gci_amplitude", 0.0))
                        ef = p.get("gci_frequency", 0.0)
                        fr = p["frequency_hz"] if p["amplitude_mm"] > 0 else math.nan
                        d.write("%g %g %g %s %g\n" % (p["q_psi"], p["amplitude_mm"], ea,
                                                      "NaN" if math.isnan(fr) else "%g" % fr, ef))
                lc = 1 if model == "corotational" else 2
                dash, pt = {"coarse": (2, 6), "medium": (1, 7), "baseline": (1, 5)}[grid]
                series.append((f, "lc %d dt %d pt %d ps 1.2 lw 1.5" % (lc, dash, pt), "%s, %s grid" % (model, grid)))
        figures = [
            ("lco_amplitude.png", "dynamic pressure q [psi]", "LCO amplitude, TE tip z [mm]", "1:2:3"),
            ("lco_frequency.png", "dynamic pressure q [psi]", "LCO frequency [Hz]", "1:4:5"),
        ]
        if q_onset:
            figures.append(("lco_amplitude_onset.png", "q / q_onset (q_onset = %.3f psi, coarse grid)" % q_onset,
                            "LCO amplitude, TE tip z [mm]", "($1/%.6f):2:3" % q_onset))
        for name, xl, yl, cols in figures:
            path = os.path.join(out, name)
            clauses = ", ".join("'%s' using %s with yerrorlines %s title '%s'" % (f, cols, st, t) for f, st, t in series)
            script = ("set terminal pngcairo noenhanced size 900,600 font ',11'\nset output '%s'\nset datafile missing 'NaN'\n"
                      "set grid\nset key top left\nset xlabel '%s'\nset ylabel '%s'\nplot %s\n" % (path, xl, yl, clauses))
            r = subprocess.run(["gnuplot"], input=script, text=True, capture_output=True)
            if r.returncode != 0:
                fail("gnuplot failed on %s: %s" % (path, r.stderr.strip()), 3)
            print("wrote " + path)
    finally:
        shutil.rmtree(tmp)


def main():
    opts = parse_args(sys.argv[1:])
    points = read_points(opts["csv"])
    rows = grid_convergence(points)
    onset = [p["q_psi"] for p in points if p["grid"] == "coarse" and p["amplitude_mm"] == 0]
    plot(points, opts["out"], sum(onset) / len(onset) if onset else None)
    write_table(opts["table"], rows)


if __name__ == "__main__":
    main()
