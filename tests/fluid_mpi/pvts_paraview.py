# pvpython tests/fluid_mpi/pvts_paraview.py DIR: ParaView opens DIR/flow_step_000001.pvts (the
# pieces of fluid_mpi_vtk_check's ranks) as one data set, and it equals DIR/whole.vts (the
# one-process file of the same flow): the same dimensions, the same arrays, every value and
# coordinate the same (ParaView joins the pieces' shared faces). Exit 1 on a difference.
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile

d = sys.argv[1]
joined = servermanager.Fetch(OpenDataFile(d + "/flow_step_000001.pvts"))
whole = servermanager.Fetch(OpenDataFile(d + "/whole.vts"))
bad = []
if joined.GetExtent() != whole.GetExtent():
    bad.append("extent %s against %s" % (joined.GetExtent(), whole.GetExtent()))
names = [whole.GetPointData().GetArrayName(a) for a in range(whole.GetPointData().GetNumberOfArrays())]
compared = 0


def compare(what, a, b):
    global compared
    if a is None or b is None or a.GetNumberOfTuples() != b.GetNumberOfTuples() or \
            a.GetNumberOfComponents() != b.GetNumberOfComponents():
        bad.append(what + ": missing or of another size")
        return
    nc = a.GetNumberOfComponents()
    for t in range(a.GetNumberOfTuples()):
        for c in range(nc):
            compared += 1
            if a.GetComponent(t, c) != b.GetComponent(t, c):
                bad.append("%s: point %d component %d: %r against %r" % (what, t, c, a.GetComponent(t, c), b.GetComponent(t, c)))
                return


if not bad:
    for n in names:
        compare(n, joined.GetPointData().GetArray(n), whole.GetPointData().GetArray(n))
    compare("coordinates", joined.GetPoints().GetData(), whole.GetPoints().GetData())
print("pvts_paraview.py: the .pvts opens as one data set of extent %s, %d points, %d arrays; %d values compared with whole.vts"
      % (joined.GetExtent(), joined.GetNumberOfPoints(), len(names), compared))
for b in bad:
    print("FAIL: " + b)
sys.exit(1 if bad else 0)
