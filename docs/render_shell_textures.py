# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Pictures of the shell map's uses for the README (pvpython, offscreen or under Xvfb).

    xvfb-run -a -s "-nolisten tcp" pvpython docs/render_shell_textures.py MODEL PERCENT SOLID.png GEOMETRIC.png [MESH.vtu]

MODEL is a shared model's file name (in $HEXSHELL_MODELS_DIR or ../shared/models); PERCENT the
signed thickness in % of the bounding-box diagonal. Runs HexShellMesh (L = 6), then
- SOLID.png: ShellSolidTexture (Wood) on the hexes, cut by a crinkle clip through the centre so
  that the grain shows running through the shell's thickness;
- GEOMETRIC.png: a relief laid out in the domain shell P (P0's quads lifted to a wave of
  levels between 0.1 and 0.9) carried into M by ShellGeometricTexture, cut like the first
  picture, over the model's surface.
With MESH.vtu (a hex mesh HexShellMesh wrote for MODEL at PERCENT), it is read instead.
Needs HEXSHELL_PLUGIN (the built plugin) or the default build path."""
import math
import os
import sys
from paraview.simple import *
from paraview import servermanager
import vtk

here = os.path.dirname(os.path.abspath(__file__))
plugin = os.environ.get("HEXSHELL_PLUGIN") or os.path.join(
    here, "..", "build", "lib", "paraview-5.11", "plugins", "HexShell", "HexShell.so")
LoadPlugin(plugin, ns=globals())

model, percent, solid_png, geometric_png = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4]
models = os.environ.get("HEXSHELL_MODELS_DIR") or os.path.join(here, "..", "..", "shared", "models")
src = Clean(Input=OpenDataFile(os.path.join(models, model)))
src.UpdatePipeline()
b = src.GetDataInformation().GetBounds()
diag = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
if len(sys.argv) > 5:
    mesh = XMLUnstructuredGridReader(FileName=sys.argv[5])
else:
    mesh = HexShellMesh(Input=src, Thickness=percent, NumberOfLayers=6)
mesh.UpdatePipeline()
n = mesh.GetDataInformation().GetNumberOfCells()
if n == 0:
    sys.exit("HexShellMesh gave no hexes for %s at %g%%" % (model, percent))


def new_view():
    view = CreateView("RenderView")
    view.ViewSize = [640, 480]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def look(view):
    # y up (the shared models' convention); the cut (z < centre) seen from +z, a little above.
    view.CameraPosition = [centre[0] + 0.5 * diag, centre[1] + 0.6 * diag, centre[2] + 1.4 * diag]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
    view.CameraParallelScale = 0.3 * diag


# Solid texture: wood, cut through the centre.
wood = ShellSolidTexture(Input=mesh, Texture="Wood", Frequency=10, TextureAxis=[0, 1, 0])
clip = Clip(Input=wood, ClipType="Plane", Crinkleclip=1)
clip.ClipType.Origin = centre
clip.ClipType.Normal = [0, 0, 1]
view = new_view()
disp = Show(clip, view)
disp.SetRepresentationType("Surface")
ColorBy(disp, ("POINTS", "SolidTexture"))
lut = GetColorTransferFunction("SolidTexture")
lut.RGBPoints = [0.0, 0.93, 0.80, 0.60, 0.55, 0.80, 0.58, 0.35, 0.85, 0.55, 0.33, 0.15,
                 1.0, 0.40, 0.22, 0.10]
lut.RescaleTransferFunction(0.0, 1.0)
disp.SetScalarBarVisibility(view, False)
look(view)
Render(view)
SaveScreenshot(solid_png, view, ImageResolution=[640, 480], TransparentBackground=0)
print("wrote", solid_png, "(%d hexes)" % n)

# Geometric texture: a relief laid out in P: P0's quads (the hex mesh's faces on M0) lifted
# along their columns to the level f = 0.5 + 0.4 sin(a) sin(b) of a wave over the domain
# coordinates, carried into M.
forward = ShellDomainMap(Input=mesh)
p = servermanager.Fetch(forward)
f = p.GetPointData().GetArray("HarmonicField")
dc = p.GetPointData().GetArray("DomainCoordinates")
top = {}
for i in range(p.GetNumberOfPoints()):
    if f.GetTuple1(i) == 1.0:
        top[dc.GetTuple3(i)] = i
layer = p.GetCellData().GetArray("Layer")
db = p.GetPointData().GetArray("DomainCoordinates").GetRange(0)
wave = 12 * 3.14159265 / (db[1] - db[0])
relief = vtk.vtkPolyData()
rp = vtk.vtkPoints()
quads = vtk.vtkCellArray()
index = {}
ids = vtk.vtkIdList()
for c in range(p.GetNumberOfCells()):
    if layer.GetTuple1(c) != 0:
        continue
    p.GetCellPoints(c, ids)
    q = []
    for k in range(4):
        i = ids.GetId(k)
        if i not in index:
            d = dc.GetTuple3(i)
            a, b = p.GetPoint(i), p.GetPoint(top[d])
            t = 0.5 + 0.4 * math.sin(wave * d[0]) * math.sin(wave * (d[1] + d[2]))
            index[i] = rp.InsertNextPoint([a[e] + t * (b[e] - a[e]) for e in range(3)])
        q.append(index[i])
    quads.InsertNextCell(4, q)
relief.SetPoints(rp)
relief.SetPolys(quads)
placed = PVTrivialProducer()
placed.GetClientSideObject().SetOutput(relief)
geo = ShellGeometricTexture(Input=placed, Reference=mesh)
geo.UpdatePipeline()
view2 = new_view()
m0cut = Clip(Input=src, ClipType="Plane")
m0cut.ClipType.Origin = centre
m0cut.ClipType.Normal = [0, 0, 1]
d1 = Show(m0cut, view2)
d1.DiffuseColor = [0.8, 0.8, 0.82]
d1.ColorArrayName = ["POINTS", ""]
cut = Clip(Input=geo, ClipType="Plane")
cut.ClipType.Origin = centre
cut.ClipType.Normal = [0, 0, 1]
d2 = Show(cut, view2)
ColorBy(d2, ("POINTS", "HarmonicField"))
hl = GetColorTransferFunction("HarmonicField")
hl.ApplyPreset("Cool to Warm", True)
hl.RescaleTransferFunction(0.0, 1.0)
d2.SetScalarBarVisibility(view2, False)
look(view2)
Render(view2)
SaveScreenshot(geometric_png, view2, ImageResolution=[640, 480], TransparentBackground=0)
print("wrote", geometric_png, "(%d relief quads)" % quads.GetNumberOfCells())
