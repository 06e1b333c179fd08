#!/usr/bin/env python3
"""Amplitude and phase of the generalized aerodynamic force of a forced mode motion.

Reads force_history.csv of `fluid_node --forced-motion` with forced_motion = "mode" and
forced_history = "sine" (q(t) = A sin(omega t)), fits y = m + a sin(omega t) + b cos(omega t) by
least squares over the last FIT periods (whole periods; the start-up transient is discarded), for
the column generalized_force_nm and for cl, and prints the amplitude per unit modal amplitude
|y_1| / A and the phase of y relative to q(t) [deg] (positive: the force leads the motion).

usage: gaf_fit.py force_history.csv STEPS_PER_PERIOD [FIT=1]
"""
import csv
import math
import sys


def solve3(A, r):
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(A)
    out = []
    for c in range(3):
        m = [[r[a] if e == c else A[a][e] for e in range(3)] for a in range(3)]
        out.append(det(m) / d)
    return out


def fit(t, y, w):
    A = [[0.0] * 3 for _ in range(3)]
    r = [0.0] * 3
    for tn, yn in zip(t, y):
        b = (1.0, math.sin(w * tn), math.cos(w * tn))
        for a in range(3):
            r[a] += b[a] * yn
            for c in range(3):
                A[a][c] += b[a] * b[c]
    m, s, c = solve3(A, r)
    return m, math.hypot(s, c), math.degrees(math.atan2(c, s))


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    spp = int(sys.argv[2])
    nfit = int(sys.argv[3]) if len(sys.argv) == 4 else 1
    if "generalized_force_nm" not in rows[0]:
        sys.exit("gaf_fit: %s has no generalized_force_nm column (forced_motion must be \"mode\")" % sys.argv[1])
    if len(rows) < nfit * spp:
        sys.exit("gaf_fit: %d steps, fewer than %d periods of %d steps" % (len(rows), nfit, spp))
    if len(rows) < (nfit + 1) * spp:
        print("note: no whole period before the fit window in this file (a --restart continuation?): "
              "make sure the start-up transient lies in the earlier run")
    t = [float(r["time_s"]) for r in rows]
    q = [float(r["q"]) for r in rows]
    dt = t[1] - t[0]
    w = 2.0 * math.pi / (spp * dt)
    sel = slice(len(rows) - nfit * spp, len(rows))
    tq = t[sel]
    _, qa, qp = fit(tq, q[sel], w)
    for col in ("generalized_force_nm", "cl"):
        m, a, p = fit(tq, [float(r[col]) for r in rows][sel], w)
        print("%s: mean %.6e, amplitude per unit modal amplitude %.6e, phase %.2f deg (relative to q)"
              % (col, m, a / qa, p - qp))
    print("q: amplitude %.6e, frequency %.4f Hz" % (qa, w / (2 * math.pi)))


if __name__ == "__main__":
    main()
