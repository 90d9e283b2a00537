# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""The displacement field of the README's CalculiX example on the hex mesh (pvpython).

    xvfb-run -a -s "-nolisten tcp" pvpython docs/fea/render_displacement.py FOLDER OUT.png

FOLDER holds mesh.inp (hexshell ... -o mesh.inp) and shell_pressure.dat (ccx -i shell_pressure
with docs/fea/shell_pressure.inp). Reads the nodes and C3D8 elements of mesh.inp and the
displacements that *NODE PRINT wrote, cuts the hexes with a crinkle clip through the centre
(whole hexes, so the layers show on the cut) and colours them by the displacement's magnitude,
with the hex edges drawn."""
import os
import sys

from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid


def read_mesh(path):
    """The *NODE and *ELEMENT blocks of an .inp as a vtkUnstructuredGrid (node id k at k - 1)."""
    points, hexes, block = vtkPoints(), [], ""
    points.SetDataTypeToDouble()
    for line in open(path):
        if line.startswith("*"):
            block = line.upper().split(",")[0].strip() if not line.startswith("**") else block
            continue
        f = [x for x in line.replace(" ", "").strip().split(",") if x]
        if block == "*NODE":
            points.InsertPoint(int(f[0]) - 1, float(f[1]), float(f[2]), float(f[3]))
        elif block == "*ELEMENT":
            hexes.append([int(x) - 1 for x in f[1:9]])
    grid = vtkUnstructuredGrid()
    grid.SetPoints(points)
    for h in hexes:
        grid.InsertNextCell(VTK_HEXAHEDRON, 8, h)
    return grid


def add_displacements(grid, path):
    u = vtkDoubleArray()
    u.SetName("U")
    u.SetNumberOfComponents(3)
    u.SetNumberOfTuples(grid.GetNumberOfPoints())
    u.Fill(0)
    for line in open(path):
        f = line.split()
        if len(f) == 4 and f[0].isdigit():
            u.SetTuple3(int(f[0]) - 1, float(f[1]), float(f[2]), float(f[3]))
    grid.GetPointData().AddArray(u)


folder, out = sys.argv[1], sys.argv[2]
grid = read_mesh(os.path.join(folder, "mesh.inp"))
add_displacements(grid, os.path.join(folder, "shell_pressure.dat"))
src = TrivialProducer()
src.GetClientSideObject().SetOutput(grid)
src.UpdatePipeline()
b = src.GetDataInformation().GetBounds()
diag = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
# Whole hexes on the y < centre side, so that the layers show on the cut.
clip = Clip(Input=src, ClipType="Plane", Crinkleclip=1)
clip.ClipType.Origin, clip.ClipType.Normal = centre, [0, 1, 0]
view = CreateView("RenderView", ViewSize=[640, 400], OrientationAxesVisibility=0)
view.Background = [1, 1, 1]
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
shown = Show(clip, view, Representation="Surface With Edges", EdgeColor=[0.2, 0.2, 0.2])
ColorBy(shown, ("POINTS", "U", "Magnitude"))
lut = GetColorTransferFunction("U")
lut.ApplyPreset("Viridis (matplotlib)", True)
shown.RescaleTransferFunctionToDataRange(True, False)
bar = GetScalarBar(lut, view)
bar.Title, bar.ComponentTitle, bar.RangeLabelFormat = "|U|", "", "%-#.2e"
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.WindowLocation = "Upper Right Corner"
shown.SetScalarBarVisibility(view, True)
Render(view)  # the first render resets the camera: place it after
# From the +y side (the cut) and above, the whole shell in the picture.
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0] + 0.5 * diag, centre[1] + 1.2 * diag, centre[2] + 0.9 * diag]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
view.GetActiveCamera().Dolly(1.2)
Render(view)
SaveScreenshot(out, view, ImageResolution=[640, 400], TransparentBackground=0)
print("wrote", out, "(%d hexes)" % grid.GetNumberOfCells())
