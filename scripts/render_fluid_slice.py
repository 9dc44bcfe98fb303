"""Renders the plane z = 0 of a run's last fluid output, with the membrane's
section, to a PNG: a look at the field where a norm would hide it.

Usage (ParaView's Python, Debian packages paraview, python3-paraview, xvfb):
    xvfb-run -a pvbatch scripts/render_fluid_slice.py RESULTS_FOLDER OUT.png [FIELD]

FIELD defaults to cell_pressure (the staggered grid's pressure unknowns,
one value per cell) where the output has it, else pressure; any point or
cell array of fluid.xdmf works (velocity is shown by its magnitude). On
the adaptive mesh (fluid.pvd of PVTU files) FIELD defaults to level, the
mesh's edges are drawn and the whole box is shown, so the band around the
membrane shows.
"""
import os
import sys

from paraview.simple import (ColorBy, CreateRenderView, PVDReader,
                             SaveScreenshot, Show, Slice, Xdmf3ReaderS)

folder, out = sys.argv[1], sys.argv[2]
adaptive = not os.path.exists(os.path.join(folder, "fluid.xdmf"))
if adaptive:
    fluid = PVDReader(FileName=os.path.join(folder, "fluid.pvd"))
else:
    fluid = Xdmf3ReaderS(FileName=[os.path.join(folder, "fluid.xdmf")])
time = list(fluid.TimestepValues)[-1] if fluid.TimestepValues else 0.0
fluid.UpdatePipeline(time)
cells = list(fluid.CellData.keys())
points = list(fluid.PointData.keys())
field = sys.argv[3] if len(sys.argv) > 3 else (
    "cell_pressure" if "cell_pressure" in cells else
    "level" if "level" in points else "pressure")
where = "CELLS" if field in cells else "POINTS"

view = CreateRenderView()
view.ViewSize = [900, 800]
view.ViewTime = time
section = Slice(Input=fluid)
section.SliceType.Normal = [0, 0, 1]
section.SliceType.Origin = [0, 0, 0]
shown = Show(section, view)
if adaptive:
    shown.SetRepresentationType("Surface With Edges")
ColorBy(shown, (where, field))
shown.RescaleTransferFunctionToDataRange(True, False)
shown.SetScalarBarVisibility(view, True)

membrane_file = os.path.join(folder, "membrane.pvd")
if os.path.exists(membrane_file):
    outline = Slice(Input=PVDReader(FileName=membrane_file))
    outline.SliceType.Normal = [0, 0, 1]
    line = Show(outline, view)
    ColorBy(line, None)
    line.DiffuseColor = [0, 0, 0]
    line.LineWidth = 3

view.CameraPosition = [0, 0, 20]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 5.2 if adaptive else 2.5
SaveScreenshot(out, view)
print(f"{out}: {field} ({where.lower()}) at t = {time}")
