#!/usr/bin/env python3
"""The study's figures in the manner of Attar & Gordnier's Figs. 3 and 4 and its grid-convergence table.

    scripts/lco_figures.py [--csv FILE] [--out DIR] [--table FILE] [--table3 FILE]

--csv FILE    the points (default docs/data/lco_points.csv, the runs of docs/results.md), header
              grid,model,q_psi,amplitude_mm,spread_mm,frequency_hz,settings,dt_ms
              ('#' lines are comments; amplitude 0 marks the flutter onset, drawn on the amplitude
              figures only; grid: coarse, medium, fine or baseline, below)
--out DIR     where the figures go (default docs/img):
                lco_amplitude.png        LCO amplitude [mm] against q [psi] (the paper's Fig. 3)
                lco_frequency.png        LCO frequency [Hz] against q [psi] (the paper's Fig. 4)
                lco_amplitude_onset.png  amplitude against q / q_onset (q_onset: the coarse grid's)
--table FILE  the two-grid table (default docs/data/grid_convergence.csv), one line per point
              computed on two neighbouring grids of the family (coarse/medium, medium/fine) with
              the same model, q, settings and time step
--table3 FILE the three-grid table (default docs/data/grid_convergence_three_grid.csv), one line
              per point computed on all three grids with the same model, q, settings and time step

Grid error of a point computed on two grids (Roache, "Quantification of uncertainty in computational
fluid dynamics", Annu. Rev. Fluid Mech. 29, 1997, the grid convergence index for two grids): with
the refinement ratio r = (N_fine / N_coarse)^(1/3) of the fluid grids' node counts and the
scheme's formal order p = 2, the Richardson estimate is f_R = f_f + (f_f - f_c) / (r^p - 1) and
GCI = F_s |f_f - f_c| / (r^p - 1) with the safety factor F_s = 3 that two grids call for.

Three grids (Celik et al., "Procedure for estimation and reporting of uncertainty due to
discretization in CFD applications", J. Fluids Eng. 130, 078001, 2008, eqs. 3-6; grids 1 fine,
2 medium, 3 coarse; eps21 = f2 - f1, eps32 = f3 - f2, s = sign(eps32 / eps21)): the observed
order p solves p = |ln|eps32 / eps21| + ln((r21^p - s) / (r32^p - s))| / ln r21 (fixed-point
iteration from the formal order), the extrapolated value is f_ext = (r21^p f1 - f2) / (r21^p - 1),
and GCI_fine = 1.25 |f1 - f2| / (r21^p_used - 1) with p_used = min(p, 2): the observed order, but
never credited above the formal one. Where the convergence is oscillatory (s < 0), divergent
(|eps21| >= |eps32|: the convergence ratio R = eps21 / eps32 of Stern et al., J. Fluids Eng. 123,
2001, outside (-1, 1)), p < 0.5, or eps21 or eps32 is zero (no order to observe), the row says so
("oscillatory", "divergent", "p < 0.5", "no change", or "no order" where the order equation has
no fixed point) and its GCI is the two-grid one of the two
finest grids (F_s = 3, p = 2). (With this family's ratios, r21 = 1.99 and r32 = 1.77, |R| >= 1 also
holds for a convergent sequence of an order below about 0.3, below the 0.5 trusted anyway.)

The grid family (Richardson needs one: every grid the one below refined by about the same ratio in
every direction): coarse 41 x 31 x 45 (first normal spacing 2e-3 root chords), medium 71 x 55 x 81
(1e-3), fine 141 x 109 x 161 (5e-4: configs/delta_wing_baseline.toml with `--set
fluid.wall_spacing_c=5.0e-4`). The paper's baseline grid has the fine grid's node counts but a first
spacing of 5e-5, ten times finer at the wall than the family's next member; its points ("baseline")
are drawn but enter no Richardson estimate.

A medium or fine point with a partner on the next coarser grid (the same model, q, settings
and time step) is drawn with +- its GCI (amplitude and frequency; for a fine point the
three-grid one where all three grids exist); the other points with the spread of their last five
cycles (mostly smaller than the symbols). Where a (grid, model, q) was run with several settings,
the line goes through the "large" one.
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
GRID_NODES = {"coarse": 41 * 31 * 45, "medium": 71 * 55 * 81, "fine": 141 * 109 * 161,
              "baseline": 141 * 109 * 161}
FORMAL_ORDER = 2.0  # second order in space (central differences, docs/fluid.md)
SAFETY_FACTOR = 3.0  # Roache 1997: two grids
SAFETY_FACTOR_THREE = 1.25  # Roache 1997, Celik et al. 2008: three grids, observed order
MIN_ORDER = 0.5  # below it an observed order is not trusted (the row says "p < 0.5")
MODELS = ["corotational", "von-karman"]
FAMILY = ["coarse", "medium", "fine"]  # refined alike: the grids of a Richardson estimate
GRIDS = FAMILY + ["baseline"]  # the paper's grid: the fine grid's nodes, 5e-5 at the wall


def fail(msg, code=2):
    print("lco_figures.py: " + msg, file=sys.stderr)
    sys.exit(code)


def parse_args(argv):
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    opts = {"csv": os.path.join(here, "docs/data/lco_points.csv"), "out": os.path.join(here, "docs/img"),
            "table": os.path.join(here, "docs/data/grid_convergence.csv"),
            "table3": os.path.join(here, "docs/data/grid_convergence_three_grid.csv")}
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("-h", "--help"):
            print(__doc__.strip())
            sys.exit(0)
        if a in ("--csv", "--out", "--table", "--table3"):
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


def ratio(coarse, fine):
    """The refinement ratio of two fluid grids, r = (N_fine / N_coarse)^(1/3)."""
    return (GRID_NODES[fine] / GRID_NODES[coarse]) ** (1.0 / 3.0)


def partner(points, p, grid):
    """The point of `grid` with p's model, q, settings and time step, or None."""
    for c in points:
        if (c["grid"] == grid and c["model"] == p["model"] and c["q_psi"] == p["q_psi"] and
                c["settings"] == p["settings"] and c["dt_ms"] == p["dt_ms"] and c["amplitude_mm"] > 0):
            return c
    return None


def two_grid(fc, ff, r):
    """Roache's two-grid Richardson estimate and GCI (module docstring) of a coarse and a fine value."""
    denom = r ** FORMAL_ORDER - 1.0
    return ff + (ff - fc) / denom, SAFETY_FACTOR * abs(ff - fc) / denom


def observed_order(f1, f2, f3, r21, r32):
    """Celik et al. 2008, eqs. 3-4: (p, s) of fine/medium/coarse values f1, f2, f3, or (None, note)."""
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0 or e32 == 0:
        return None, "no change"
    if abs(e21) >= abs(e32):
        # The convergence ratio R = eps21 / eps32 (Stern et al., J. Fluids Eng. 123, 2001): the
        # finest pair differs at least as much as the coarsest; the absolute value in eq. 3 would
        # hide that and return a positive order.
        return None, "divergent"
    s = 1.0 if e32 / e21 > 0 else -1.0
    p = FORMAL_ORDER
    for _ in range(200):
        arg = (r21 ** p - s) / (r32 ** p - s)
        if arg <= 0:
            return None, "no order"
        p_new = abs(math.log(abs(e32 / e21)) + math.log(arg)) / math.log(r21)
        if abs(p_new - p) < 1e-12:
            return p_new, ("oscillatory" if s < 0 else "")
        p = p_new
    return None, "no order"  # the fixed-point iteration did not settle


def grid_convergence(points):
    """Two-grid rows for each pair of neighbouring grids and three-grid rows where all three exist
    (module docstring); sets gci_amplitude / gci_frequency on each point that has a row (its error bar)."""
    pairs, triples = [], []
    for f in points:
        if f["amplitude_mm"] == 0 or f["grid"] not in FAMILY[1:]:
            continue
        coarser = FAMILY[FAMILY.index(f["grid"]) - 1]
        c = partner(points, f, coarser)
        if c is None:
            continue
        r = ratio(coarser, f["grid"])
        row = {"grids": coarser + "/" + f["grid"], "model": f["model"], "q_psi": f["q_psi"],
               "settings": f["settings"], "dt_ms": f["dt_ms"], "r": r}
        for key, name in (("amplitude_mm", "amplitude"), ("frequency_hz", "frequency")):
            row[name + "_coarse"], row[name + "_fine"] = c[key], f[key]
            row[name + "_richardson"], row[name + "_gci"] = two_grid(c[key], f[key], r)
            f["gci_" + name] = row[name + "_gci"]
        pairs.append(row)
    for f1 in points:
        if f1["grid"] != "fine" or f1["amplitude_mm"] == 0:
            continue
        f2 = partner(points, f1, "medium")
        f3 = partner(points, f2, "coarse") if f2 else None
        if f3 is None:
            continue
        r21, r32 = ratio("medium", "fine"), ratio("coarse", "medium")
        row = {"model": f1["model"], "q_psi": f1["q_psi"], "settings": f1["settings"], "dt_ms": f1["dt_ms"],
               "r21": r21, "r32": r32}
        for key, name in (("amplitude_mm", "amplitude"), ("frequency_hz", "frequency")):
            v1, v2, v3 = f1[key], f2[key], f3[key]
            p, note = observed_order(v1, v2, v3, r21, r32)
            if p is not None and note == "" and p < MIN_ORDER:
                note = "p < %g" % MIN_ORDER
            row[name + "_values"] = (v3, v2, v1)
            row[name + "_p"] = p
            row[name + "_note"] = note
            if p is not None and note == "":
                pu = min(p, FORMAL_ORDER)
                row[name + "_extrapolated"] = (r21 ** p * v1 - v2) / (r21 ** p - 1.0)
                row[name + "_gci"] = SAFETY_FACTOR_THREE * abs(v1 - v2) / (r21 ** pu - 1.0)
            else:
                row[name + "_extrapolated"], row[name + "_gci"] = two_grid(v2, v1, r21)
            f1["gci_" + name] = row[name + "_gci"]
        triples.append(row)
    return pairs, triples


def write_atomically(path, text):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
    print("wrote " + path)


def write_table(path, rows):
    text = ("# Written by scripts/lco_figures.py from the points table: two-grid Richardson estimate and GCI\n"
            "# (Roache 1997; p = %g assumed, F_s = %g), r = (N_fine / N_coarse)^(1/3)\n" % (FORMAL_ORDER, SAFETY_FACTOR))
    text += ("grids,model,q_psi,settings,dt_ms,r,amplitude_coarse_mm,amplitude_fine_mm,amplitude_richardson_mm,"
             "amplitude_gci_mm,frequency_coarse_hz,frequency_fine_hz,frequency_richardson_hz,frequency_gci_hz\n")
    for w in sorted(rows, key=lambda w: (w["grids"], w["model"], w["q_psi"], w["settings"], w["dt_ms"])):
        text += "%s,%s,%g,%s,%g,%.4f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n" % (
            w["grids"], w["model"], w["q_psi"], w["settings"], w["dt_ms"], w["r"], w["amplitude_coarse"],
            w["amplitude_fine"], w["amplitude_richardson"], w["amplitude_gci"], w["frequency_coarse"],
            w["frequency_fine"], w["frequency_richardson"], w["frequency_gci"])
    write_atomically(path, text)


def write_table3(path, rows):
    text = ("# Written by scripts/lco_figures.py from the points table: three-grid observed order p, extrapolated\n"
            "# value and GCI_fine (Celik et al. 2008; F_s = %g, p_used = min(p, %g)); a note (oscillatory,\n"
            "# divergent, p < %g, no change, no order) means no order is trusted and the GCI is the two-grid one of the two finest grids\n" %
            (SAFETY_FACTOR_THREE, FORMAL_ORDER, MIN_ORDER))
    cols = ["model", "q_psi", "settings", "dt_ms", "r21", "r32"]
    for name, unit in (("amplitude", "mm"), ("frequency", "hz")):
        cols += [name + s + "_" + unit for s in ("_coarse", "_medium", "_fine")]
        cols += [name + "_observed_order", name + "_extrapolated_" + unit, name + "_gci_" + unit, name + "_note"]
    text += ",".join(cols) + "\n"
    for w in sorted(rows, key=lambda w: (w["model"], w["q_psi"], w["settings"], w["dt_ms"])):
        fields = [w["model"], "%g" % w["q_psi"], w["settings"], "%g" % w["dt_ms"], "%.4f" % w["r21"], "%.4f" % w["r32"]]
        for name in ("amplitude", "frequency"):
            fields += ["%.2f" % v for v in w[name + "_values"]]
            fields += ["" if w[name + "_p"] is None else "%.3f" % w[name + "_p"],
                       "%.2f" % w[name + "_extrapolated"], "%.2f" % w[name + "_gci"], w[name + "_note"]]
        text += ",".join(fields) + "\n"
    write_atomically(path, text)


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
                dash, pt = {"coarse": (2, 6), "medium": (1, 7), "fine": (1, 5), "baseline": (4, 9)}[grid]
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
    pairs, triples = grid_convergence(points)
    onset = [p["q_psi"] for p in points if p["grid"] == "coarse" and p["amplitude_mm"] == 0]
    plot(points, opts["out"], sum(onset) / len(onset) if onset else None)
    write_table(opts["table"], pairs)
    write_table3(opts["table3"], triples)


if __name__ == "__main__":
    main()
