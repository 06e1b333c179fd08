#!/usr/bin/env pvpython
"""Flow-field pictures of a coupled run at the top of its upstroke and of its downstroke (ParaView).

usage: scripts/pvpython_offscreen.sh scripts/flow_field.py RUN_DIR OUT_DIR [--prefix P]
           [--up-step N] [--down-step N] [--stations X,X,...] [--cuts Y,Y] [--q-level Q]
           [--width W] [--pictures cp,vortex,q,mach] [--cp-range LO,HI] [--omega-max W]
           [--mach-max M] [--sequence K]
       (pvpython on a virtual X server; scripts/setup.sh --paraview installs pvpython and xvfb-run)

RUN_DIR is a coupled run with the flow written at the steps to draw ([fluid] vtk_interval, e.g.
1 over one LCO cycle after a restart: docs/results.md, "The flow field at 5.46 psi"). A step's
flow is flow_step_<n>.vts (the fluid on one process) or flow_step_<n>.pvts (on several MPI ranks:
one .vts piece a rank, joined by ParaView's parallel reader; the newer file where a restart left
both). The two instants are the steps with a flow file where the trailing-edge tip z of
RUN_DIR/history.csv is largest ("up": the top of the upstroke) and smallest ("down": the top of
the downstroke), unless --up-step / --down-step name them. The free stream comes from
RUN_DIR/fluid_node.resolved.toml ([case] mach, static_temperature_k, gamma, gas_constant,
dynamic_pressure_psi; SI): p_inf = q_inf / (gamma M^2 / 2), U_inf = M sqrt(gamma R T).

Computed here from each flow file (pressure_pa, velocity_m_s, mach and the grid, SI):
  C_p = (p - p_inf) / q_inf;
  the velocity gradient du/dx = (du/dxi)(dx/dxi)^-1 with derivatives along the grid lines by
  central differences, one-sided (first order) at the block faces and on the two sides of the
  wing slot, as fluid_node/core/flow_diagnostics.hpp does (so |curl u| here equals the node's
  vorticity_magnitude_per_s, checked every run);
  the axial vorticity omega_x c_r / U_inf and the Q-criterion (Hunt, Wray & Moin 1988)
  Q = (|Omega|^2 - |S|^2) / 2, S and Omega the symmetric and antisymmetric parts of du/dx,
  as Q c_r^2 / U_inf^2.
The wing is the slot between the k-planes k_l = n_k / 2 - 1 (lower surface) and k_l + 1 (upper)
over i = (n_i - n_chord) / 2 ... + n_chord - 1, j = 0 ... n_span - 1 (the generated grid,
fluid_node/core/grid_generation.cpp; checked against the root chord).

Writes to OUT_DIR, for I = up and down:
  P_cp_I.png      C_p on the upper and lower surface in planform coordinates, with the sonic
                  line M = 1 of the surface Mach number;
  P_vortex_I.png  omega_x c_r / U_inf on cross-flow planes x / c_r = --stations (default 0.25,
                  0.5, 0.75, 0.9), seen from behind, with the wing's section;
  P_q_I.png       an iso-surface Q c_r^2 / U_inf^2 = --q-level (default 50) coloured by
                  omega_x c_r / U_inf, with the deformed wing;
  P_mach_I.png    the Mach number on spanwise cuts y / b = --cuts (default 0.35, 0.7) with the
                  sonic line, seen from the root side;
with --sequence K (K >= 2), P_vortex_sequence.png: the planes of P_vortex (3/4 of --width
wide) at K written steps evenly spread over the half cycle between the two instants (the
paper's Fig. 8: the vortex fading on one side and forming on the other); and
P_flow_field.json: the two instants, per surface the lowest C_p and the largest Mach number and
where, per cut the supersonic extent, and the checks (largest |C_p| of the whole field, largest
difference to the node's own cp field and to its vorticity magnitude, relative to the largest
of that or U_inf / c_r). The colour scales are common to the two instants: C_p from the lowest
to the highest surface value, omega_x c_r / U_inf within +- the 99.5th percentile of |omega_x|
near the wing, Mach from 0 to the largest value near the wing; --cp-range, --omega-max and
--mach-max fix them (e.g. the same scales for two runs). --width: the pictures' width in pixels
(default 1400; the C_p picture 4/5 of it, the sequence 3/4). P defaults to the run folder's
name. Exit status 0 done, 1 a file or field missing or a check failed, 2 bad arguments.
"""
import glob
import json
import math
import os
import re
import sys
import tomllib

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
from vtkmodules.vtkIOXML import vtkXMLPStructuredGridReader, vtkXMLStructuredGridReader, vtkXMLUnstructuredGridReader

PA_PER_PSI = 6894.757  # common/units.hpp


def fail(message, code=1):
    sys.stderr.write("flow_field.py: " + message + "\n")
    sys.exit(code)


# ---------------------------------------------------------------------------------------------
# The run folder: free stream, wing indices, instants.


class Case:
    def __init__(self, run_dir):
        path = os.path.join(run_dir, "fluid_node.resolved.toml")
        if not os.path.isfile(path):
            fail(path + " not found (give the folder of a coupled run)")
        with open(path, "rb") as f:
            cfg = tomllib.load(f)
        try:
            c, fl, st = cfg["case"], cfg["fluid"], cfg["structure"]
            self.name = c["name"]
            self.mach = float(c["mach"])
            self.gamma = float(c["gamma"])
            self.gas_constant = float(c["gas_constant"])
            self.temperature_k = float(c["static_temperature_k"])
            self.q_psi = float(c["dynamic_pressure_psi"])
            self.root_chord_m = float(c["root_chord_m"])
            self.semispan_m = float(c["semispan_m"])
            self.n_chord = int(c["surface_points_chord"])
            self.n_span = int(c["surface_points_span"])
            self.grid_points = [int(n) for n in fl["grid_points"]]
            self.model = st["model"]
            self.dt_s = float(cfg["coupler"]["dt_s"])
        except KeyError as e:
            fail(path + ": no key " + str(e))
        self.q_pa = self.q_psi * PA_PER_PSI
        self.p_inf = self.q_pa / (0.5 * self.gamma * self.mach**2)
        self.u_inf = self.mach * math.sqrt(self.gamma * self.gas_constant * self.temperature_k)
        self.i_le = (self.grid_points[0] - self.n_chord) // 2
        self.k_lower = self.grid_points[2] // 2 - 1

    def grid_text(self):
        return " x ".join(str(n) for n in self.grid_points)


def tip_history(run_dir):
    path = os.path.join(run_dir, "history.csv")
    if not os.path.isfile(path):
        fail(path + " not found")
    with open(path) as f:
        header = f.readline().strip().split(",")
        if "step" not in header or "tip_uz_m" not in header:
            fail(path + ": no step and tip_uz_m columns")
        s, z = header.index("step"), header.index("tip_uz_m")
        rows = [line.strip().split(",") for line in f if line.strip()]
    return {int(r[s]): float(r[z]) for r in rows}


def flow_files(run_dir):
    """Step -> its flow file: flow_step_<n>.vts (one process) or flow_step_<n>.pvts (several
    ranks; not the pieces flow_step_<n>_<rank>.vts), the newer where both exist."""
    out = {}
    for p in glob.glob(os.path.join(run_dir, "flow_step_*.vts")) + glob.glob(os.path.join(run_dir, "flow_step_*.pvts")):
        m = re.search(r"flow_step_(\d+)\.p?vts$", p)
        if not m:
            continue
        step = int(m.group(1))
        if step not in out or os.path.getmtime(p) > os.path.getmtime(out[step]):
            out[step] = p
    return out


# ---------------------------------------------------------------------------------------------
# Derived fields (numpy, arrays indexed [k, j, i]).


class Flow:
    """One flow file with C_p, the velocity gradient, omega_x and Q (non-dimensional)."""

    def __init__(self, path, case):
        reader = vtkXMLPStructuredGridReader() if path.endswith(".pvts") else vtkXMLStructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        g = reader.GetOutput()
        dims = [0, 0, 0]
        g.GetDimensions(dims)
        if list(dims) != case.grid_points:
            fail("%s: grid of %s nodes, the case's is %s" % (path, dims, case.grid_points))
        ni, nj, nk = dims
        self.dims = dims
        pd = g.GetPointData()

        def field(name, comps):
            a = pd.GetArray(name)
            if a is None:
                fail(path + ": no point field " + name)
            v = vtk_to_numpy(a).astype(float)
            return v.reshape((nk, nj, ni) + ((comps,) if comps > 1 else ()))

        self.x = vtk_to_numpy(g.GetPoints().GetData()).astype(float).reshape(nk, nj, ni, 3)
        self.p = field("pressure_pa", 1)
        self.u = field("velocity_m_s", 3)
        self.mach = field("mach", 1)
        self.cp_node = field("cp", 1)
        self.vort_node = field("vorticity_magnitude_per_s", 1)
        self.cp = (self.p - case.p_inf) / case.q_pa
        self.check_wing(case, path)
        grad = self.velocity_gradient(case)  # [k, j, i, a, b] = du_a / dx_b [1/s]
        scale = case.root_chord_m / case.u_inf
        wx = grad[..., 2, 1] - grad[..., 1, 2]
        wy = grad[..., 0, 2] - grad[..., 2, 0]
        wz = grad[..., 1, 0] - grad[..., 0, 1]
        self.vort = np.sqrt(wx * wx + wy * wy + wz * wz)
        self.omega_x = wx * scale
        sym = 0.5 * (grad + np.swapaxes(grad, -1, -2))
        anti = 0.5 * (grad - np.swapaxes(grad, -1, -2))
        self.q = 0.5 * (np.sum(anti * anti, axis=(-1, -2)) - np.sum(sym * sym, axis=(-1, -2))) * scale * scale

    def check_wing(self, case, path):
        """The slot indices of the generated grid: the root section's ends at x = 0 and c_r."""
        kl, i0, nc = case.k_lower, case.i_le, case.n_chord
        root = self.x[kl, 0, i0:i0 + nc, 0]
        tol = 1e-6 * case.root_chord_m + 1e-9
        if abs(root[0]) > tol or abs(root[-1] - case.root_chord_m) > tol:
            fail("%s: the wing's root section is not at i = %d..%d of k = %d (x = %g .. %g m; a grid_file grid?)" %
                 (path, i0, i0 + nc - 1, kl, root[0], root[-1]))

    def velocity_gradient(self, case):
        x, u = self.x, self.u
        kl, i0, i1, j1 = case.k_lower, case.i_le, case.i_le + case.n_chord, case.n_span

        def d_index(f, axis):
            d = np.gradient(f, axis=axis, edge_order=1)
            if axis == 0:  # not across the slot on the planform: one-sided on its two planes
                d[kl, :j1, i0:i1] = f[kl, :j1, i0:i1] - f[kl - 1, :j1, i0:i1]
                d[kl + 1, :j1, i0:i1] = f[kl + 2, :j1, i0:i1] - f[kl + 1, :j1, i0:i1]
            return d

        # J[..., c, d] = dx_c / dxi_d with xi = (i, j, k) = array axes (2, 1, 0).
        axes = (2, 1, 0)
        jac = np.stack([d_index(x, a) for a in axes], axis=-1)
        dudxi = np.stack([d_index(u, a) for a in axes], axis=-1)
        return np.einsum("...ad,...db->...ab", dudxi, np.linalg.inv(jac))

    def surface(self, case, side):
        """(x, y, z) [m], C_p and Mach of the wing's lower (side 0) or upper (side 1) slot plane."""
        k = case.k_lower + side
        sl = (k, slice(0, case.n_span), slice(case.i_le, case.i_le + case.n_chord))
        return self.x[sl], self.cp[sl], self.mach[sl]


def planform_points(run_dir, case, flow):
    """The undeformed (x, y) of the wing-surface points [m], from structure_mesh.vtu where the
    structural mesh is the matched one (its nodes are the surface points, same order); else the
    deformed (x, y) of the flow's surface."""
    path = os.path.join(run_dir, "structure_mesh.vtu")
    deformed = flow.surface(case, 1)[0][..., :2]
    if os.path.isfile(path):
        r = vtkXMLUnstructuredGridReader()
        r.SetFileName(path)
        r.Update()
        pts = vtk_to_numpy(r.GetOutput().GetPoints().GetData()).astype(float)
        if pts.shape[0] == case.n_chord * case.n_span:
            xy = pts[:, :2].reshape(case.n_span, case.n_chord, 2)
            if np.max(np.abs(xy[0] - deformed[0])) < 1e-6 * case.root_chord_m:  # the clamped root
                return xy, "planform x, y (undeformed)"
    return deformed, "x, y of the deformed wing (seen from above)"


# ---------------------------------------------------------------------------------------------
# Numbers for the summary.


def extremum(values, xy, case, largest):
    idx = np.unravel_index(np.argmax(values) if largest else np.argmin(values), values.shape)
    return {"value": float(values[idx]), "x_over_cr": float(xy[idx][0] / case.root_chord_m),
            "y_over_b": float(xy[idx][1] / case.semispan_m)}


def surface_summary(flow, case, xy):
    out = {}
    for side, name in ((1, "upper"), (0, "lower")):
        _, cp, mach = flow.surface(case, side)
        out[name] = {"cp_min": extremum(cp, xy, case, False), "cp_max": extremum(cp, xy, case, True),
                     "mach_max": extremum(mach, xy, case, True),
                     "supersonic_points": int(np.count_nonzero(mach > 1.0)), "points": int(mach.size)}
    return out


def cut_summary(flow, case, xy, y_over_b):
    """Supersonic extent on the grid's j plane whose wing section is nearest y / b on the
    planform (xy: the wing's points in planform coordinates), above and below the wing, within
    0.6 c_r of it. (The pictures cut the deformed grid with the plane y = y / b b instead.)"""
    j = int(np.argmin(np.abs(xy[:, 0, 1] - y_over_b * case.semispan_m)))
    out = {"j": j, "y_over_b": float(xy[j, 0, 1] / case.semispan_m)}
    for name, ks in (("above", range(case.k_lower + 1, case.grid_points[2])), ("below", range(0, case.k_lower + 1))):
        ks = list(ks)
        m = flow.mach[ks, j, :]
        xs = flow.x[ks, j, :, 0] / case.root_chord_m
        zs = flow.x[ks, j, :, 2]
        wing_z = flow.x[case.k_lower, j, case.i_le:case.i_le + case.n_chord, 2]
        near = np.abs(zs - np.mean(wing_z)) < 0.6 * case.root_chord_m
        sup = (m > 1.0) & near
        entry = {"mach_max": float(np.max(np.where(near, m, 0.0))), "supersonic_nodes": int(np.count_nonzero(sup))}
        if np.any(sup):
            entry["x_over_cr_range"] = [float(np.min(xs[sup])), float(np.max(xs[sup]))]
        out[name] = entry
    return out


# ---------------------------------------------------------------------------------------------
# Rendering.


def structured(points, dims, arrays):
    """A vtkStructuredGrid of points [..., 3] (i fastest) with the named point arrays."""
    g = vtkStructuredGrid()
    g.SetDimensions(*dims)
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points.reshape(-1, 3)), deep=True))
    g.SetPoints(pts)
    for name, values in arrays.items():
        a = numpy_to_vtk(np.ascontiguousarray(values.reshape(-1)).astype(float), deep=True)
        a.SetName(name)
        g.GetPointData().AddArray(a)
    return g


class Renderer:
    def __init__(self, pv, width):
        self.pv = pv
        self.width = width

    def source(self, data):
        src = self.pv.TrivialProducer()
        src.GetClientSideObject().SetOutput(data)
        src.UpdatePipeline()
        return src

    def view(self, height):
        pv = self.pv
        v = pv.CreateRenderView()
        v.ViewSize = [self.width, height]
        if hasattr(v, "UseColorPaletteForBackground"):
            v.UseColorPaletteForBackground = 0
        v.Background = [1.0, 1.0, 1.0]
        v.OrientationAxesVisibility = 0
        v.CameraParallelProjection = 1
        return v

    def colour(self, display, view, name, lo, hi, title, preset, location="Lower Center", label_format="%.1f"):
        pv = self.pv
        pv.ColorBy(display, ("POINTS", name))
        lut = pv.GetColorTransferFunction(name)
        lut.ApplyPreset(preset, True)
        lut.RescaleTransferFunction(lo, hi)
        if hasattr(lut, "AutomaticRescaleRangeMode"):
            lut.AutomaticRescaleRangeMode = "Never"
        display.SetScalarBarVisibility(view, True)
        bar = pv.GetScalarBar(lut, view)
        bar.Title = title
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
        bar.TitleFontSize = bar.LabelFontSize = 14
        bar.WindowLocation = location
        bar.AutomaticLabelFormat = 0
        bar.LabelFormat = bar.RangeLabelFormat = label_format
        if location in ("Lower Center", "Upper Center"):
            bar.Orientation = "Horizontal"
            bar.ScalarBarLength = 0.4
        else:
            bar.ScalarBarLength = 0.5
        return lut

    def title(self, view, text, size=15):
        t = self.pv.Text(Text=text)
        d = self.pv.Show(t, view)
        d.Color = [0.0, 0.0, 0.0]
        d.FontSize = size
        d.WindowLocation = "Upper Center"
        return t

    def label(self, view, text, position, height):
        """3D text in the plane of the camera's picture, lower-left corner at `position` [m]."""
        pv = self.pv
        t = pv.a3DText(Text=text)
        tr = pv.Transform(Input=t)
        tr.Transform.Scale = [height, height, height]
        tr.Transform.Translate = list(position)
        tr.Transform.Rotate = list(getattr(self, "label_rotation", [0.0, 0.0, 0.0]))
        d = pv.Show(tr, view)
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = [0.0, 0.0, 0.0]
        return tr

    def line(self, src, view, width=2.0, colour=(0.0, 0.0, 0.0)):
        d = self.pv.Show(src, view)
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = list(colour)
        d.LineWidth = width
        return d

    def save(self, view, path, height):
        self.pv.SaveScreenshot(path, view, ImageResolution=[view.ViewSize[0], height], CompressionLevel="9")
        self.pv.Delete(view)


def instant_text(case, flow_step, tip_m, which):
    what = {"up": "top of the upstroke", "down": "top of the downstroke"}[which]
    return "%s, q = %.2f psi, %s, grid %s: step %d (t = %.4f s), %s, TE tip z = %+.1f mm" % (
        case.name, case.q_psi, case.model, case.grid_text(), flow_step, flow_step * case.dt_s, what, 1000.0 * tip_m)


def render_cp(r, case, flow, xy, xy_text, text, cp_range, path):
    """Upper and lower surface C_p side by side (lower panel shifted by -1.35 b in y)."""
    pv = r.pv
    b = case.semispan_m
    shift = 1.35 * b
    height = int(r.width * 0.62)
    v = r.view(height)
    v.ViewSize = [int(0.8 * r.width), height]
    for side, name, dy in ((1, "upper surface", 0.0), (0, "lower surface", -shift)):
        _, cp, mach = flow.surface(case, side)
        pts = np.zeros(cp.shape + (3,))
        pts[..., 0] = xy[..., 0]
        pts[..., 1] = xy[..., 1] + dy
        src = r.source(structured(pts, [case.n_chord, case.n_span, 1], {"C_p": cp, "surface_mach": mach}))
        d = pv.Show(src, v)
        r.colour(d, v, "C_p", cp_range[0], cp_range[1], "C_p = (p - p_inf) / q_inf  [-]", "Cool to Warm",
                 "Lower Right Corner")
        sonic = pv.Contour(Input=src, ContourBy=["POINTS", "surface_mach"], Isosurfaces=[1.0])
        r.line(sonic, v, 3.0)
        iso = pv.Contour(Input=src, ContourBy=["POINTS", "C_p"],
                         Isosurfaces=[float(c) for c in np.arange(-3.0, 3.01, 0.2)])
        r.line(iso, v, 1.0, (0.35, 0.35, 0.35))
        r.label(v, name, [0.0, dy + 1.02 * b, 0.0], 0.045 * b)
    r.label(v, "flow ->", [-0.25 * case.root_chord_m, 0.4 * b, 0.0], 0.05 * b)
    r.label(v, "black: sonic line M = 1 (surface Mach); grey: Cp every 0.2; " + xy_text,
            [-0.25 * case.root_chord_m, -shift - 0.18 * b, 0.0], 0.035 * b)
    r.title(v, text + "\nC_p of the upper and lower wing surface, q_inf = %.0f Pa, p_inf = %.0f Pa, U_inf = %.1f m/s" %
            (case.q_pa, case.p_inf, case.u_inf))
    cx = 0.55 * case.root_chord_m
    v.CameraFocalPoint = [cx, 0.5 * b - 0.5 * shift, 0.0]
    v.CameraPosition = [cx, 0.5 * b - 0.5 * shift, 10.0]
    v.CameraViewUp = [0.0, 1.0, 0.0]
    v.CameraParallelScale = 1.45 * b
    r.save(v, path, height)


def wing_polydata(r, case, flow):
    """The deformed wing (upper slot plane) as a surface."""
    xs, cp, _ = flow.surface(case, 1)
    return r.source(structured(xs, [case.n_chord, case.n_span, 1], {"C_p": cp}))


def field_source(r, case, flow):
    ni, nj, nk = flow.dims
    return r.source(structured(flow.x, [ni, nj, nk], {"omega_x": flow.omega_x, "Q": flow.q, "mach": flow.mach}))


def render_vortex(r, case, rows, stations, w_max, text, path):
    """omega_x on cross-flow planes x = s c_r, seen from behind (y to the right, z up), the
    stations side by side; rows: (flow, grid source, row label or None), one row of panels each
    (row n moved down by n panel heights)."""
    pv = r.pv
    b, c = case.semispan_m, case.root_chord_m
    half = 0.55 * c  # z extent above and below the wing's root plane
    width_panel = 1.45 * b
    row_height = 2.0 * half + 0.12 * c
    labelled = any(label for _, _, label in rows)
    left = 1.45 * b if labelled else 0.0  # room for the row labels
    bottom = -(len(rows) - 1) * row_height - half
    scale = 0.5 * (half + 0.1 * c - bottom + 0.15 * c) * (1.4 if len(rows) == 1 else 1.1)  # half the view height
    if len(rows) == 1:
        width, height = r.width, int(0.47 * r.width)
    else:  # a tall picture, 3/4 as wide, its height from the panels' extent
        content = (len(stations) - 1) * width_panel + 1.35 * b + left
        width = int(0.75 * r.width)
        height = int(width * 2.0 * scale / (1.06 * content))
    v = r.view(height)
    v.ViewSize = [width, height]
    r.label_rotation = [90.0, 0.0, 90.0]  # text in the y-z plane, read from +x
    for row, (flow, grid, label) in enumerate(rows):
        wing = wing_polydata(r, case, flow)
        dz = -row * row_height
        for n, s in enumerate(stations):
            cut = pv.Slice(Input=grid)
            cut.SliceType = "Plane"
            cut.SliceType.Origin = [s * c, 0.0, 0.0]
            cut.SliceType.Normal = [1.0, 0.0, 0.0]
            box = pv.Clip(Input=cut)
            box.ClipType = "Box"
            box.ClipType.Position = [s * c - 0.01, 0.0, -half]
            box.ClipType.Length = [0.02, 1.35 * b, 2.0 * half]
            if hasattr(box, "Invert"):
                box.Invert = 1
            section = pv.Slice(Input=wing)
            section.SliceType = "Plane"
            section.SliceType.Origin = [s * c, 0.0, 0.0]
            section.SliceType.Normal = [1.0, 0.0, 0.0]
            # Panel n moved along y (and to x = 0 so that all panels lie in one plane).
            shift = [-s * c, n * width_panel, dz]
            for src, is_line in ((box, False), (section, True)):
                moved = pv.Transform(Input=src)
                moved.Transform.Translate = shift
                if is_line:
                    r.line(moved, v, 4.0 if len(rows) == 1 else 3.0)
                else:
                    d = pv.Show(moved, v)
                    r.colour(d, v, "omega_x", -w_max, w_max, "axial vorticity omega_x c_r / U_inf  [-]",
                             "Blue Orange (divergent)", label_format="%.0f")
            if row == 0:
                r.label(v, "x / c_r = %.2f" % s, [0.0, n * width_panel + 0.05 * b, half + 0.03 * c], 0.07 * b)
        if label:
            r.label(v, label, [0.0, -left, dz - 0.03 * c], 0.055 * b)
    r.label(v, "seen from behind: root at the left of each panel, y from 0 to 1.35 b, z within +-%.2f c_r; "
            "black: the wing's section" % (half / c), [0.0, -left, bottom - 0.12 * c], 0.05 * b)
    r.title(v, text + "\nleading-edge vortex: axial vorticity on cross-flow planes")
    mid_y = 0.5 * ((len(stations) - 1) * width_panel + 1.35 * b - left)
    mid_z = 0.5 * (half + 0.1 * c + bottom - 0.15 * c)
    v.CameraFocalPoint = [0.0, mid_y, mid_z]
    v.CameraPosition = [10.0, mid_y, mid_z]
    v.CameraViewUp = [0.0, 0.0, 1.0]
    v.CameraParallelScale = scale
    r.save(v, path, height)
    r.label_rotation = [0.0, 0.0, 0.0]


def render_q(r, case, flow, grid, q_level, w_max, text, path):
    """An iso-surface of Q near the wing, coloured by omega_x, with the deformed wing, seen from
    behind, outboard and slightly above."""
    pv = r.pv
    b, c = case.semispan_m, case.root_chord_m
    height = int(r.width * 0.62)
    v = r.view(height)
    v.CameraParallelProjection = 0
    near = pv.Clip(Input=grid)
    near.ClipType = "Box"
    near.ClipType.Position = [-0.1 * c, 0.0, -0.7 * c]
    near.ClipType.Length = [1.4 * c, 1.3 * b, 1.4 * c]
    if hasattr(near, "Invert"):
        near.Invert = 1
    iso = pv.Contour(Input=near, ContourBy=["POINTS", "Q"], Isosurfaces=[q_level], ComputeScalars=0)
    iso.UpdatePipeline()
    cells = iso.GetDataInformation().GetNumberOfCells()
    wing = wing_polydata(r, case, flow)
    dw = pv.Show(wing, v)
    dw.ColorArrayName = ["POINTS", ""]
    dw.AmbientColor = dw.DiffuseColor = [0.6, 0.6, 0.6]
    dw.Opacity = 0.55  # the vortex on the far side shows through
    edges = pv.FeatureEdges(Input=pv.ExtractSurface(Input=wing))
    r.line(edges, v, 2.0)
    if cells > 0:
        di = pv.Show(iso, v)
        r.colour(di, v, "omega_x", -w_max, w_max, "omega_x c_r / U_inf on the iso-surface  [-]",
                 "Blue Orange (divergent)", label_format="%.0f")
    r.title(v, text + "\nvortex cores: iso-surface Q c_r^2 / U_inf^2 = %g%s (x from -0.1 to 1.3 c_r, y to 1.3 b)" %
            (q_level, "" if cells > 0 else ": empty"))
    xs, _, _ = flow.surface(case, 1)
    zc = float(np.mean(xs[..., 2]))
    v.CameraFocalPoint = [0.55 * c, 0.55 * b, zc]
    v.CameraPosition = [0.55 * c + 2.0 * c, 0.55 * b + 1.7 * c, zc + 0.45 * c]
    v.CameraViewUp = [0.0, 0.0, 1.0]
    v.CameraViewAngle = 24.0
    r.save(v, path, height)
    return int(cells)


def render_mach(r, case, flow, grid, cuts, m_max, text, path):
    """Mach number on spanwise cuts y = f b with the sonic line, seen from the root side (x to the
    right, z up), stacked (cut n moved down by n times the panel height)."""
    pv = r.pv
    b, c = case.semispan_m, case.root_chord_m
    half = 0.6 * c
    panel = 2.0 * half + 0.25 * c
    height = int(r.width * 0.34 * len(cuts) + 0.12 * r.width)
    v = r.view(height)
    wing = wing_polydata(r, case, flow)
    r.label_rotation = [90.0, 0.0, 0.0]  # text in the x-z plane, read from -y
    for n, f in enumerate(cuts):
        y = f * b
        cut = pv.Slice(Input=grid)
        cut.SliceType = "Plane"
        cut.SliceType.Origin = [0.5 * c, y, 0.0]
        cut.SliceType.Normal = [0.0, 1.0, 0.0]
        box = pv.Clip(Input=cut)
        box.ClipType = "Box"
        box.ClipType.Position = [-0.35 * c, y - 0.01, -half]
        box.ClipType.Length = [1.9 * c, 0.02, 2.0 * half]
        if hasattr(box, "Invert"):
            box.Invert = 1
        sonic = pv.Contour(Input=box, ContourBy=["POINTS", "mach"], Isosurfaces=[1.0])
        section = pv.Slice(Input=wing)
        section.SliceType = "Plane"
        section.SliceType.Origin = [0.5 * c, y, 0.0]
        section.SliceType.Normal = [0.0, 1.0, 0.0]
        shift = [0.0, -y, -n * panel]
        for src, kind in ((box, "field"), (sonic, "sonic"), (section, "wing")):
            moved = pv.Transform(Input=src)
            moved.Transform.Translate = shift
            if kind == "field":
                d = pv.Show(moved, v)
                r.colour(d, v, "mach", 0.0, m_max, "Mach number  [-]", "Jet", "Lower Center")
            elif kind == "sonic":
                r.line(moved, v, 3.0, (1.0, 1.0, 1.0))
            else:
                r.line(moved, v, 4.0)
        r.label(v, "y / b = %.2f" % f, [-0.33 * c, 0.0, -n * panel + half - 0.12 * c], 0.06 * c)
    r.label(v, "seen from the root side, flow from left to right; white: sonic line M = 1; black: the wing's section",
            [-0.33 * c, 0.0, -(len(cuts) - 1) * panel - half - 0.12 * c], 0.04 * c)
    r.title(v, text + "\nlocal Mach number on spanwise cuts")
    zc = -0.5 * (len(cuts) - 1) * panel - 0.05 * c
    v.CameraFocalPoint = [0.6 * c, 0.0, zc]
    v.CameraPosition = [0.6 * c, -10.0, zc]
    v.CameraViewUp = [0.0, 0.0, 1.0]
    v.CameraParallelScale = 0.5 * (len(cuts) * panel + 0.35 * c)
    r.save(v, path, height)
    r.label_rotation = [0.0, 0.0, 0.0]


# ---------------------------------------------------------------------------------------------


def parse(argv):
    opts = {"prefix": None, "up-step": None, "down-step": None, "stations": "0.25,0.5,0.75,0.9",
            "cuts": "0.35,0.7", "q-level": "50", "width": "1400",
            "pictures": "cp,vortex,q,mach", "cp-range": None, "omega-max": None, "mach-max": None,
            "sequence": "0"}
    pos = []
    i = 1
    while i < len(argv):
        a = argv[i]
        if a.startswith("--"):
            key = a[2:]
            if key not in opts or i + 1 >= len(argv):
                fail("unknown option or missing value: " + a + "\n" + __doc__.split("\n\n")[1], 2)
            opts[key] = argv[i + 1]
            i += 2
        else:
            pos.append(a)
            i += 1
    if len(pos) != 2:
        fail(__doc__.split("\n\n")[1], 2)
    try:
        stations = [float(s) for s in opts["stations"].split(",")]
        cuts = [float(s) for s in opts["cuts"].split(",")]
        q_level = float(opts["q-level"])
        width = int(opts["width"])
        up = None if opts["up-step"] is None else int(opts["up-step"])
        down = None if opts["down-step"] is None else int(opts["down-step"])
        ranges = {"cp": None if opts["cp-range"] is None else [float(v) for v in opts["cp-range"].split(",")],
                  "omega": None if opts["omega-max"] is None else float(opts["omega-max"]),
                  "mach": None if opts["mach-max"] is None else float(opts["mach-max"])}
        ranges["sequence"] = int(opts["sequence"])
        if ranges["sequence"] < 0 or ranges["sequence"] == 1:
            raise ValueError("--sequence takes 0 (none) or a count of at least 2")
        if ranges["cp"] is not None and (len(ranges["cp"]) != 2 or ranges["cp"][0] >= ranges["cp"][1]):
            raise ValueError("--cp-range takes LO,HI with LO < HI")
    except ValueError as e:
        fail("bad option value: " + str(e), 2)
    pictures = opts["pictures"].split(",")
    for p in pictures:
        if p not in ("cp", "vortex", "q", "mach"):
            fail("--pictures: '%s' is not one of cp, vortex, q, mach" % p, 2)
    return pos[0], pos[1], opts["prefix"], up, down, stations, cuts, q_level, width, pictures, ranges


def main(argv):
    run_dir, out_dir, prefix, up, down, stations, cuts, q_level, width, pictures, ranges = parse(argv)
    case = Case(run_dir)
    history = tip_history(run_dir)
    files = flow_files(run_dir)
    steps = sorted(s for s in files if s in history)
    if not steps:
        fail("%s: no flow_step_<n>.vts or .pvts of a step in history.csv (run with [fluid] vtk_interval > 0)" % run_dir)
    for name, s in (("--up-step", up), ("--down-step", down)):
        if s is not None and s not in steps:
            fail("%s %d: no flow_step file of that step in %s" % (name, s, run_dir))
    if up is None:
        up = max(steps, key=lambda s: (history[s], -s))
    if down is None:
        down = min(steps, key=lambda s: (history[s], s))
    os.makedirs(out_dir, exist_ok=True)
    prefix = prefix or os.path.basename(os.path.normpath(run_dir))

    flows = {"up": Flow(files[up], case), "down": Flow(files[down], case)}
    instants = {"up": up, "down": down}
    xy, xy_text = planform_points(run_dir, case, flows["up"])

    # Colour ranges common to both instants.
    surf_cp = np.concatenate([f.surface(case, s)[1].ravel() for f in flows.values() for s in (0, 1)])
    cp_lo, cp_hi = float(np.min(surf_cp)), float(np.max(surf_cp))
    if cp_hi - cp_lo < 1e-3:
        cp_lo, cp_hi = cp_lo - 0.5, cp_hi + 0.5
    c = case.root_chord_m
    w_vals = []
    m_max = 1.2
    for f in flows.values():
        xs = f.x[..., 0] / c
        near = (xs > 0.0) & (xs < 1.0) & (f.x[..., 1] < 1.35 * case.semispan_m) & (np.abs(f.x[..., 2]) < 0.6 * c)
        w_vals.append(np.abs(f.omega_x[near]))
        m_max = max(m_max, float(np.max(f.mach[near])))
    w_max = float(np.percentile(np.concatenate(w_vals), 99.5))
    w_max = w_max if w_max > 1e-6 else 1.0
    m_max = math.ceil(m_max * 10.0) / 10.0
    if ranges["cp"] is not None:
        cp_lo, cp_hi = ranges["cp"]
    if ranges["omega"] is not None:
        w_max = ranges["omega"]
    if ranges["mach"] is not None:
        m_max = ranges["mach"]

    from paraview import simple as pv  # after the numpy work: importing it opens the X display

    r = Renderer(pv, width)
    summary = {"run_dir": os.path.abspath(run_dir), "case": case.name, "model": case.model, "q_psi": case.q_psi,
               "grid": case.grid_points,
               "free_stream": {"q_pa": case.q_pa, "p_pa": case.p_inf, "u_m_s": case.u_inf, "mach": case.mach},
               "colour_ranges": {"cp": [cp_lo, cp_hi], "omega_x": [-w_max, w_max], "mach": [0.0, m_max]},
               "q_level": q_level, "instants": {}, "checks": {}}
    cp_abs, cp_diff, vort_rel = 0.0, 0.0, 0.0
    for which, f in flows.items():
        step = instants[which]
        text = instant_text(case, step, history[step], which)
        cp_abs = max(cp_abs, float(np.max(np.abs(f.cp))))
        cp_diff = max(cp_diff, float(np.max(np.abs(f.cp - f.cp_node))))
        scale = max(float(np.max(f.vort_node)), case.u_inf / case.root_chord_m)  # U_inf / c_r: a uniform stream
        vort_rel = max(vort_rel, float(np.max(np.abs(f.vort - f.vort_node))) / scale)
        grid = field_source(r, case, f)
        out = {}
        for kind in pictures:
            out[kind] = os.path.join(out_dir, "%s_%s_%s.png" % (prefix, kind, which))
        q_cells = None
        if "cp" in out:
            render_cp(r, case, f, xy, xy_text, text, (cp_lo, cp_hi), out["cp"])
        if "vortex" in out:
            render_vortex(r, case, [(f, grid, None)], stations, w_max, text, out["vortex"])
        if "q" in out:
            q_cells = render_q(r, case, f, grid, q_level, w_max, text, out["q"])
        if "mach" in out:
            render_mach(r, case, f, grid, cuts, m_max, text, out["mach"])
        summary["instants"][which] = {
            "step": step, "time_s": step * case.dt_s, "tip_uz_mm": 1000.0 * history[step],
            "surfaces": surface_summary(f, case, xy), "cuts": {"%.2f" % y: cut_summary(f, case, xy, y) for y in cuts},
            "q_isosurface_cells": q_cells, "pictures": sorted(out.values())}
        for p in out.values():
            if not os.path.isfile(p) or os.path.getsize(p) == 0:
                fail("no picture " + p)
            print("flow_field.py: %s (%d bytes)" % (p, os.path.getsize(p)))
    if ranges["sequence"] >= 2:
        t0, t1 = min(up, down), max(up, down)
        chosen = []
        for target in np.linspace(t0, t1, ranges["sequence"]):
            s = min((st for st in steps if t0 <= st <= t1), key=lambda st: abs(st - target))
            if s not in chosen:
                chosen.append(s)
        rows = []
        for s in chosen:
            f = flows["up"] if s == up else flows["down"] if s == down else Flow(files[s], case)
            rows.append((f, field_source(r, case, f), "step %d: tip %+.0f mm" % (s, 1000.0 * history[s])))
        first = "top of the upstroke" if t0 == up else "top of the downstroke"
        text = "%s, q = %.2f psi, %s, grid %s: half a cycle from step %d (%s) to step %d" % (
            case.name, case.q_psi, case.model, case.grid_text(), t0, first, t1)
        path = os.path.join(out_dir, prefix + "_vortex_sequence.png")
        render_vortex(r, case, rows, stations, w_max, text, path)
        summary["sequence"] = {"steps": chosen, "picture": path}
        print("flow_field.py: %s (%d bytes)" % (path, os.path.getsize(path)))
    summary["checks"] = {"cp_abs_max_field": cp_abs, "cp_minus_node_cp_abs_max": cp_diff,
                         "vorticity_minus_node_rel_max": vort_rel}
    path = os.path.join(out_dir, prefix + "_flow_field.json")
    with open(path + ".tmp", "w") as fjson:
        json.dump(summary, fjson, indent=1)
    os.replace(path + ".tmp", path)
    print("flow_field.py: up = step %d (%.1f mm), down = step %d (%.1f mm); largest |C_p| %.4g, "
          "|C_p - node cp| %.2g, |curl u| against the node's %.2g relative: %s" %
          (up, 1000.0 * history[up], down, 1000.0 * history[down], cp_abs, cp_diff, vort_rel, path))
    # The node writes 9 significant digits: C_p and |curl u| agree to that, not to round-off.
    if cp_diff > 1e-5 or vort_rel > 1e-4:
        fail("the C_p or vorticity computed here differs from the node's (see %s)" % path)


if __name__ == "__main__":
    main(sys.argv)
