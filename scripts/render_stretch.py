"""Renders membranes of a tweezers stretch side by side, coloured by the
largest principal tension over G_s, viewed along the disc's axis with the
force vertical: where the tension runs shows what the diameters cannot.

Usage (ParaView's Python, Debian packages paraview, xvfb):
    xvfb-run -a -s "-screen 0 2400x1200x24 +extension GLX" \
        pvbatch scripts/render_stretch.py RESULTS_FOLDER OUT.png CA N [N ...]

N are output numbers (stretch_NNNN.vtu, one per force); CA is the case's
'Capillary number', since the files hold tensions in units of mu gamma_dot R
and G_s is 1/CA of that (tweezers.prm: the default 0.3).
"""
import os
import sys

from paraview.simple import (Calculator, Text, ColorBy, CreateView,
                             GetColorTransferFunction, GetScalarBar,
                             SaveScreenshot, Show, Transform,
                             XMLUnstructuredGridReader)

folder, out, ca = sys.argv[1], sys.argv[2], float(sys.argv[3])
numbers = [int(n) for n in sys.argv[4:]]
view = CreateView("RenderView")
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.Background = [1, 1, 1]
lut = GetColorTransferFunction("tau_1_over_G")
lut.ApplyPreset("Cool to Warm", True)
lut.AutomaticRescaleRangeMode = "Never"
spacing = 2.4
for i, n in enumerate(numbers):
    reader = XMLUnstructuredGridReader(
        FileName=[os.path.join(folder, f"stretch_{n:04d}.vtu")])
    moved = Transform(Input=reader)
    moved.Transform.Translate = [0, -spacing * i, 0]
    scaled = Calculator(Input=moved)
    scaled.AttributeType = "Cell Data"
    scaled.ResultArrayName = "tau_1_over_G"
    scaled.Function = f"tau_1*{ca}"
    shown = Show(scaled, view)
    ColorBy(shown, ("CELLS", "tau_1_over_G"))
    shown.LookupTable = lut
lut.RescaleTransferFunction(0.0, 12.0)
bar = GetScalarBar(lut, view)
bar.WindowLocation = "Any Location"
bar.Position = [0.84, 0.12]
bar.ScalarBarLength = 0.7
bar.LabelFontSize = 12
bar.AddRangeLabels = 0
bar.Title = ""
bar.ComponentTitle = ""
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
bar.Visibility = 1
label = Show(Text(Text="largest principal tension / G_s"), view)
label.Color = [0, 0, 0]
label.FontSize = 12
label.WindowLocation = "Upper Left Corner"
middle = -spacing * (len(numbers) - 1) / 2
view.CameraPosition = [0, middle, 30]
view.CameraFocalPoint = [0, middle, 0]
view.CameraViewUp = [1, 0, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 2.3
view.CameraFocalPoint = [0, middle - 0.9, 0]
view.CameraPosition = [0, middle - 0.9, 30]
width = int(380 * len(numbers)) + 320
SaveScreenshot(out, view, ImageResolution=[width, 560])
