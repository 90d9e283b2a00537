# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""ShellTetMesh in pvpython on a hand-made shell (a sphere of radius 1 around one of radius 0.5,
ShellBoundary 0 outside, 1 inside): tets only, positive volumes (MeshQuality), total volume
vol(outer) - vol(inner) of the polyhedral spheres to 1e-6 relative, the arrays of the contract,
input point ids kept, and the properties of the XML."""
import os
from paraview.simple import *
from paraview import servermanager as sm
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkMassProperties
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
import hexshell_testing as T

T.load_plugin(globals())


def sphere(r, res):
    s = vtkSphereSource()
    s.SetRadius(r)
    s.SetThetaResolution(res)
    s.SetPhiResolution(res)
    s.Update()
    return s.GetOutput()


outer, inner = sphere(1.0, 20), sphere(0.5, 14)
app = vtkAppendPolyData()
for label, pd in enumerate((outer, inner)):
    a = vtkIntArray()
    a.SetName("ShellBoundary")
    a.SetNumberOfTuples(pd.GetNumberOfCells())
    a.Fill(label)
    pd.GetCellData().AddArray(a)
    app.AddInputData(pd)
app.Update()
shell = app.GetOutput()
path = os.path.join(T.output_dir(), "TestShellTetMesh_shell.vtp")
w = vtkXMLPolyDataWriter()
w.SetFileName(path)
w.SetInputData(shell)
w.Write()


def volume(pd):
    m = vtkMassProperties()
    m.SetInputData(pd)
    m.Update()
    return m.GetVolume()


expected = volume(outer) - volume(inner)

reader = XMLPolyDataReader(FileName=[path])
tets = ShellTetMesh(Input=reader)
T.check("default TargetEdgeLength 0", tets.TargetEdgeLength == 0.0)
T.check("default RadiusEdgeRatio 1.5", abs(tets.RadiusEdgeRatio - 1.5) < 1e-12)
T.check("default PreserveBoundary on", tets.PreserveBoundary == 1)
tets.UpdatePipeline()
info = tets.GetDataInformation()
T.check("output is vtkUnstructuredGrid (%s)" % info.GetDataSetTypeAsString(),
        info.GetDataSetTypeAsString() == "vtkUnstructuredGrid")
T.check_range("tet count", info.GetNumberOfCells(), 1000, 200000)
rng = tets.PointData["ShellBoundary"].GetRange()
T.check("ShellBoundary point range [-1, 1] (%r)" % (rng,), rng[0] == -1 and rng[1] == 1)

grid = sm.Fetch(tets)
fd = grid.GetFieldData()
for name in ("MinimumDihedralAngle", "MaximumRadiusEdgeRatio", "TargetEdgeLength",
             "EstimatedThickness", "SteinerPointsAdded"):
    T.check("field data %s" % name, fd.GetArray(name) is not None)
T.check_range("MinimumDihedralAngle", fd.GetArray("MinimumDihedralAngle").GetValue(0), 1.0, 70.53)
T.check_near("EstimatedThickness", fd.GetArray("EstimatedThickness").GetValue(0), 0.5, 0.03)
T.check("only VTK_TETRA (10)", all(grid.GetCellType(c) == 10 for c in range(grid.GetNumberOfCells())))
moved = sum(1 for i in range(shell.GetNumberOfPoints()) if grid.GetPoint(i) != shell.GetPoint(i))
T.check_near("input points whose id changed", moved, 0, 0)

q = MeshQuality(Input=tets)
q.TetQualityMeasure = "Volume"
q.UpdatePipeline()
qg = sm.Fetch(q)
vols = qg.GetCellData().GetArray("Quality")
total = sum(vols.GetValue(c) for c in range(vols.GetNumberOfTuples()))
T.check_range("smallest tet volume", vols.GetRange()[0], 1e-12, 1.0)
T.check_near("total volume relative error", (total - expected) / expected, 0.0, 1e-6)

# Explicit edge length, boundary not preserved: still a valid shell mesh.
tets.TargetEdgeLength = 0.2
tets.PreserveBoundary = 0
tets.UpdatePipeline()
q.UpdatePipeline()
qg = sm.Fetch(q)
vols = qg.GetCellData().GetArray("Quality")
total = sum(vols.GetValue(c) for c in range(vols.GetNumberOfTuples()))
T.check_range("smallest tet volume (boundary not preserved)", vols.GetRange()[0], 1e-12, 1.0)
T.check_near("total volume relative error (boundary not preserved)",
             (total - expected) / expected, 0.0, 1e-6)
T.finish()
