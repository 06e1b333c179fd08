#!/usr/bin/env pvpython
"""Renders a run folder's flow and wing at one time to a PNG with ParaView (offscreen).

usage: scripts/pvpython_offscreen.sh scripts/paraview_snapshot.py RUN_DIR OUT.png [--time T] [--span-fraction F]
       (pvpython on a virtual X server; scripts/setup.sh --paraview installs pvpython and xvfb-run)

Opens RUN_DIR/flow.pvd (the flow_step_*.vts series of fluid_node) and RUN_DIR/wing.pvd (the
structure_step_*.vtu series of structure_node) as ParaView does, checks that the fields the
nodes write are there (flow: pressure_pa, mach, vorticity_magnitude_per_s, grid_velocity_m_s;
wing: displacement, rotation, pressure_jump_pa, surface_strain_equivalent), and draws, at time T
(default: the last file's), the pressure on a spanwise cut of the flow (y = F times the wing's
span, default 0.6) and the deformed wing coloured by its z displacement in mm, with the case,
the time and the tip displacement in the title. RUN_DIR/structure_modes.vtu is checked too
(mode_1_displacement). Exit status 0 done, 1 a file or field missing, 2 bad arguments.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import (Calculator, Clip, ColorBy, CreateRenderView, GetColorTransferFunction, GetScalarBar,
                             PVDReader, SaveScreenshot, Show, Slice, Text, XMLUnstructuredGridReader)

FLOW_FIELDS = ["pressure_pa", "mach", "vorticity_magnitude_per_s", "grid_velocity_m_s"]
WING_FIELDS = ["displacement", "rotation", "pressure_jump_pa"]
WING_CELL_FIELDS = ["surface_strain_equivalent", "membrane_strain", "curvature_per_m"]


def fail(message, code=1):
    sys.stderr.write("paraview_snapshot.py: " + message + "\n")
    sys.exit(code)


def main(argv):
    args = [a for a in argv[1:]]
    time = None
    span_fraction = 0.6
    while "--time" in args or "--span-fraction" in args:
        for flag in ("--time", "--span-fraction"):
            if flag in args:
                i = args.index(flag)
                if i + 1 >= len(args):
                    fail(flag + " needs a value", 2)
                value = float(args[i + 1])
                del args[i:i + 2]
                if flag == "--time":
                    time = value
                else:
                    span_fraction = value
    if len(args) != 2:
        fail("usage: paraview_snapshot.py RUN_DIR OUT.png [--time T] [--span-fraction F]", 2)
    run_dir, out = args
    for name in ("flow.pvd", "wing.pvd", "structure_modes.vtu"):
        if not os.path.isfile(os.path.join(run_dir, name)):
            fail(os.path.join(run_dir, name) + " not found (set [fluid] and [structure] vtk_interval > 0 and run)")

    flow = PVDReader(FileName=os.path.join(run_dir, "flow.pvd"))
    wing = PVDReader(FileName=os.path.join(run_dir, "wing.pvd"))
    modes = XMLUnstructuredGridReader(FileName=[os.path.join(run_dir, "structure_modes.vtu")])
    flow.UpdatePipelineInformation()
    wing.UpdatePipelineInformation()
    times = list(flow.TimestepValues) if flow.TimestepValues else []
    wing_times = list(wing.TimestepValues) if wing.TimestepValues else []
    if not times or not wing_times:
        fail("flow.pvd or wing.pvd lists no time steps")
    t = time if time is not None else times[-1]
    flow.UpdatePipeline(t)
    wing.UpdatePipeline(t)
    modes.UpdatePipeline()
    for name in FLOW_FIELDS:
        if name not in flow.PointData.keys():
            fail("flow.pvd: no point field " + name + " (has " + ", ".join(flow.PointData.keys()) + ")")
    for name in WING_FIELDS:
        if name not in wing.PointData.keys():
            fail("wing.pvd: no point field " + name + " (has " + ", ".join(wing.PointData.keys()) + ")")
    for name in WING_CELL_FIELDS:
        if name not in wing.CellData.keys():
            fail("wing.pvd: no cell field " + name + " (has " + ", ".join(wing.CellData.keys()) + ")")
    if "mode_1_displacement" not in modes.PointData.keys():
        fail("structure_modes.vtu: no mode_1_displacement")

    (x0, x1, y0, y1, z0, z1) = wing.GetDataInformation().GetBounds()
    view = CreateRenderView()
    view.ViewSize = [1400, 800]
    view.ViewTime = t
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 1

    cut = Slice(Input=flow)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.5 * (x0 + x1), y0 + span_fraction * (y1 - y0), 0.0]
    cut.SliceType.Normal = [0.0, 1.0, 0.0]
    # Only the part of the cut around the wing (the grid reaches far out).
    chord = x1 - x0
    y_cut = y0 + span_fraction * (y1 - y0)
    near = Clip(Input=cut)
    near.ClipType = "Box"
    near.ClipType.Position = [x0 - 0.4 * chord, y_cut - 0.05 * chord, -0.4 * chord]
    near.ClipType.Length = [1.8 * chord, 0.1 * chord, 0.8 * chord]
    if hasattr(near, "Invert"):
        near.Invert = 1
    cut_display = Show(near, view)
    ColorBy(cut_display, ("POINTS", "pressure_pa"))
    cut_display.RescaleTransferFunctionToDataRange(True, False)
    cut_display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(GetColorTransferFunction("pressure_pa"), view)
    bar.Title = "pressure [Pa], cut at y = %.3f m" % y_cut
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]

    uz = Calculator(Input=wing)
    uz.ResultArrayName = "uz_mm"
    uz.Function = "displacement_Z*1000"
    wing_display = Show(uz, view)
    ColorBy(wing_display, ("POINTS", "uz_mm"))
    wing_display.RescaleTransferFunctionToDataRange(True, False)
    wing_display.SetScalarBarVisibility(view, True)
    wbar = GetScalarBar(GetColorTransferFunction("uz_mm"), view)
    wbar.Title = "wing z displacement [mm]"
    wbar.TitleColor = wbar.LabelColor = [0.0, 0.0, 0.0]
    wbar.WindowLocation = "Upper Right Corner"

    data = servermanager.Fetch(uz)
    tip = 0.0
    arr = data.GetPointData().GetArray("uz_mm")
    for i in range(arr.GetNumberOfTuples()):
        if abs(arr.GetValue(i)) > abs(tip):
            tip = arr.GetValue(i)
    case = os.path.basename(os.path.normpath(run_dir))
    title = Text(Text="%s   t = %.4f s   largest wing z displacement %.2f mm" % (case, t, tip))
    title_display = Show(title, view)
    title_display.Color = [0.0, 0.0, 0.0]
    title_display.WindowLocation = "Upper Center"
    title_display.FontSize = 14

    # From outboard, behind and above: the cut with the outer part of the wing in front of it.
    view.CameraFocalPoint = [0.5 * (x0 + x1), y_cut, 0.0]
    view.CameraPosition = [x1 + 1.2 * chord, y_cut + 3.2 * chord, 1.3 * chord]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 0
    SaveScreenshot(out, view, ImageResolution=[1400, 800])
    print("paraview_snapshot.py: %s at t = %g s (%d flow files, %d wing files): %s" % (run_dir, t, len(times),
                                                                                      len(wing_times), out))


if __name__ == "__main__":
    main(sys.argv)
