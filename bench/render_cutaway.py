# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Cut-away pictures of a hex shell for the README (pvpython, offscreen or under Xvfb).

    xvfb-run -a -s "-nolisten tcp" pvpython bench/render_cutaway.py MODEL PERCENT OUT.png [CLOSEUP.png]

MODEL is a shared model's file name (in $HEXSHELL_MODELS_DIR or ../shared/models) or "torus"
(the hexshell tool's default model); PERCENT the signed thickness in % of the bounding-box
diagonal. Runs HexShellMesh (L = 3), clips the hexes with a crinkle clip (whole hexes, so the
three layers show on the cut) and colours them by Layer. With CLOSEUP.png, a second picture
looks straight at a piece of the cut. Needs HEXSHELL_PLUGIN (the built plugin) or the default
build path."""
import os
import sys
from paraview.simple import *

here = os.path.dirname(os.path.abspath(__file__))
plugin = os.environ.get("HEXSHELL_PLUGIN") or os.path.join(
    here, "..", "build", "lib", "paraview-5.11", "plugins", "HexShell", "HexShell.so")
LoadPlugin(plugin, ns=globals())

model, percent, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
closeup = sys.argv[4] if len(sys.argv) > 4 else None
if model == "torus":
    src = HexShellShapeSource(Shape="Torus", Radius=1.0, MinorRadius=0.4, Resolution=8)
else:
    models = os.environ.get("HEXSHELL_MODELS_DIR") or os.path.join(here, "..", "..", "shared", "models")
    # Clean: ParaView's OBJ reader gives every triangle its own corners.
    src = Clean(Input=OpenDataFile(os.path.join(models, model)))
src.UpdatePipeline()
b = src.GetDataInformation().GetBounds()
diag = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
mesh = HexShellMesh(Input=src, Thickness=percent, NumberOfLayers=3)
mesh.UpdatePipeline()
n = mesh.GetDataInformation().GetNumberOfCells()
if n == 0:
    sys.exit("HexShellMesh gave no hexes for %s at %g%%" % (model, percent))
centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
clip = Clip(Input=mesh, ClipType="Plane", Crinkleclip=1)
clip.ClipType.Origin = centre
clip.ClipType.Normal = [0, 1, 0]
view = CreateView("RenderView")
view.ViewSize = [640, 420]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
disp = Show(clip, view)
disp.SetRepresentationType("Surface With Edges")
ColorBy(disp, ("CELLS", "Layer"))
lut = GetColorTransferFunction("Layer")
lut.ApplyPreset("Rainbow Uniform", True)
lut.Discretize = 1
lut.NumberOfTableValues = 3
lut.RescaleTransferFunction(0, 2)
disp.EdgeColor = [0.15, 0.15, 0.15]
# The clip keeps y < centre; look at the cut face from the +y side, from above.
view.CameraPosition = [centre[0] + 0.5 * diag, centre[1] + 1.2 * diag, centre[2] + 0.9 * diag]
view.CameraFocalPoint = centre
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
Render(view)
SaveScreenshot(out, view, ImageResolution=[640, 420], TransparentBackground=0)
print("wrote", out, "(%d hexes)" % n)
if closeup:
    # Look along -y at the cut face, zoomed on the shell's section nearest to x max.
    section = Slice(Input=mesh, SliceType="Plane")
    section.SliceType.Origin = centre
    section.SliceType.Normal = [0, 1, 0]
    section.UpdatePipeline()
    sb = section.GetDataInformation().GetBounds()
    focus = [sb[1] - 0.02 * diag, centre[1], (sb[4] + sb[5]) / 2]
    view.CameraFocalPoint = focus
    view.CameraPosition = [focus[0] + 0.03 * diag, focus[1] + 0.12 * diag, focus[2] + 0.04 * diag]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 0
    Render(view)
    SaveScreenshot(closeup, view, ImageResolution=[640, 420], TransparentBackground=0)
    print("wrote", closeup)
