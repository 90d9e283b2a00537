# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""ShellHexSweep in pvpython: the proxy's defaults equal the C++ getters; on a slab shell
(z in [0, 0.1], f = z / 0.1, tets of a grid) the sweep of a 6 x 6 quad grid of the bottom
face gives 3 x 36 exact boxes (scaled Jacobian 1) with the Layer / QuadId arrays; zero layers
give an empty output; the untangling (on by default) moves nothing there."""
from paraview.simple import *
from paraview import servermanager
import vtkmodules.all as vtk
import hexshell_testing as T

T.load_plugin(globals())

# Slab tet mesh: a 10 x 10 x 4 grid of [0,1]^2 x [0,0.1], each voxel split into tets.
img = vtk.vtkImageData()
img.SetDimensions(11, 11, 5)
img.SetSpacing(0.1, 0.1, 0.025)
tf = vtk.vtkDataSetTriangleFilter()
tf.SetInputData(img)
tf.Update()
tets = tf.GetOutput()
f = vtk.vtkDoubleArray(); f.SetName("HarmonicField")
g = vtk.vtkDoubleArray(); g.SetName("HarmonicGradient"); g.SetNumberOfComponents(3)
sb = vtk.vtkIntArray(); sb.SetName("ShellBoundary")
for i in range(tets.GetNumberOfPoints()):
    z = tets.GetPoint(i)[2]
    f.InsertNextValue(z / 0.1)
    g.InsertNextTuple3(0, 0, 10)
    sb.InsertNextValue(0 if z < 1e-12 else (1 if z > 0.1 - 1e-12 else -1))
for a in (f, g, sb):
    tets.GetPointData().AddArray(a)

# Quads: a 6 x 6 grid of [0.2, 0.8]^2 on z = 0, normals along +z.
quads = vtk.vtkPolyData()
pts = vtk.vtkPoints()
for j in range(7):
    for i in range(7):
        pts.InsertNextPoint(0.2 + 0.1 * i, 0.2 + 0.1 * j, 0)
cells = vtk.vtkCellArray()
for j in range(6):
    for i in range(6):
        q = [j * 7 + i, j * 7 + i + 1, (j + 1) * 7 + i + 1, (j + 1) * 7 + i]
        cells.InsertNextCell(4, q)
quads.SetPoints(pts)
quads.SetPolys(cells)

tp = TrivialProducer()
tp.GetClientSideObject().SetOutput(tets)
qp = TrivialProducer()
qp.GetClientSideObject().SetOutput(quads)

sweep = ShellHexSweep(Input=tp, QuadMesh=qp)

# Defaults: every property equals the VTK object's value (its PrintSelf lines "Name: value";
# the plugin's classes are client-server wrapped, not Python wrapped).
printed = {}
for line in str(sweep.GetClientSideObject()).splitlines():
    key, _, value = line.strip().partition(": ")
    printed[key] = value
for name in ("NumberOfLayers", "LayerSpacing", "FirstLayerThickness", "GrowthRatio",
             "MaximumDistance", "Integrator", "StepLength", "MaximumNumberOfSteps"):
    T.check_near("default %s" % name, float(sweep.GetProperty(name).SMProperty.GetElement(0)),
                 float(printed.get(name, "nan")), 1e-12)
T.check_near("default Untangle", sweep.GetProperty("Untangle").SMProperty.GetElement(0),
             {"On": 1, "Off": 0}.get(printed.get("Untangle"), -1), 0)

sweep.UpdatePipeline()
out = servermanager.Fetch(sweep)
T.check_near("hexes", out.GetNumberOfCells(), 3 * 36, 0)
T.check_near("points", out.GetNumberOfPoints(), 4 * 49, 0)
T.check("only hexes", all(out.GetCellType(c) == 12 for c in range(out.GetNumberOfCells())))
layer = out.GetCellData().GetArray("Layer")
T.check("Layer array", layer is not None and layer.GetRange() == (0.0, 2.0))
T.check("QuadId array", out.GetCellData().GetArray("QuadId").GetRange() == (0.0, 35.0))
fd = out.GetFieldData()
T.check_near("InvertedHexes", fd.GetArray("InvertedHexes").GetTuple1(0), 0, 0)
T.check_near("ScaledJacobianMin", fd.GetArray("ScaledJacobianMin").GetTuple1(0), 1.0, 1e-6)
T.check_near("top level z", out.GetBounds()[5], 0.1, 1e-9)
# Exact boxes: the untangling has nothing to do.
T.check_near("UntangledVertices", fd.GetArray("UntangledVertices").GetTuple1(0), 0, 0)
T.check_near("InvertedHexesBeforeUntangling", fd.GetArray("InvertedHexesBeforeUntangling").GetTuple1(0), 0, 0)
T.check_near("UntangledVerticesOutside", fd.GetArray("UntangledVerticesOutside").GetTuple1(0), 0, 0)

sweep.NumberOfLayers = 0
sweep.UpdatePipeline()
T.check_near("zero layers: empty output", sweep.GetDataInformation().GetNumberOfCells(), 0, 0)
T.finish()
