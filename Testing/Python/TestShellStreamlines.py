# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""ShellStreamlines in pvpython: smoke, defaults and invariants on a generated slab shell.

The slab [0,1] x [0,1] x [0,0.2] (tets of a 6x6x3 grid) with M0 at z = 0, M1 at z = 0.2 and
f = z / 0.2: every integral curve is vertical, so from a seed (x, y, 0) the curve must end
at (x, y, 0.2) with reason 1 (to rounding), with f rising from 0 to 1. Seeds outside give
reason 3."""
import os
from paraview.simple import *
from paraview import servermanager as sm
import hexshell_testing as T

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

T.load_plugin(globals())

# The slab mesh, written as .vtu.
H = 0.2
img = vtkImageData()
img.SetDimensions(7, 7, 4)
img.SetSpacing(1.0 / 6, 1.0 / 6, H / 3)
tf = vtkDataSetTriangleFilter()
tf.SetInputData(img)
tf.TetrahedraOnlyOn()
tf.Update()
ug = tf.GetOutput()
n = ug.GetNumberOfPoints()
# Double-precision points exactly on the grid (the image gives floats).
from vtkmodules.vtkCommonCore import vtkPoints as _P
dp = _P()
dp.SetDataTypeToDouble()
for i in range(n):
    x, y, z = ug.GetPoint(i)
    dp.InsertNextPoint(round(x * 6) / 6.0, round(y * 6) / 6.0, round(z * 3 / H) * H / 3)
ug.SetPoints(dp)
f = vtkDoubleArray(); f.SetName("HarmonicField")
vg = vtkDoubleArray(); vg.SetName("HarmonicGradient"); vg.SetNumberOfComponents(3)
b = vtkIntArray(); b.SetName("ShellBoundary")
for i in range(n):
    z = ug.GetPoint(i)[2]
    f.InsertNextValue(z / H)
    vg.InsertNextTuple3(0.0, 0.0, 1.0 / H)
    b.InsertNextValue(0 if abs(z) < 1e-12 else (1 if abs(z - H) < 1e-12 else -1))
cg = vtkDoubleArray(); cg.SetName("HarmonicGradient"); cg.SetNumberOfComponents(3)
for c in range(ug.GetNumberOfCells()):
    cg.InsertNextTuple3(0.0, 0.0, 1.0 / H)
ug.GetPointData().AddArray(f)
ug.GetPointData().AddArray(vg)
ug.GetPointData().AddArray(b)
ug.GetCellData().AddArray(cg)
path = os.path.join(T.output_dir(), "TestShellStreamlines_slab.vtu")
w = vtkXMLUnstructuredGridWriter()
w.SetFileName(path)
w.SetInputData(ug)
w.Write()
nM0 = sum(1 for i in range(n) if abs(ug.GetPoint(i)[2]) < 1e-12)

mesh = XMLUnstructuredGridReader(FileName=[path])

# Defaults: every proxy property equals the C++ getter.
# The client-side object is wrapped only as its base class, so the getters are read from its
# PrintSelf ("Name: value" lines). (TestShellStreamTracer also compares the XML defaults with
# a fresh C++ object.)
s = ShellStreamlines(Input=mesh)
printed = {}
for line in str(s.GetClientSideObject()).splitlines():
    if ":" in line:
        k, v = line.strip().split(":", 1)
        printed[k.strip()] = v.strip()
for prop in ["Integrator", "StepLength", "MaximumNumberOfSteps"]:
    if T.check("PrintSelf prints %s" % prop, prop in printed):
        T.check_near("default of %s" % prop, float(s.GetProperty(prop).SMProperty.GetElement(0)),
                     float(printed[prop]), 1e-12)
T.check("Integrator default is RK4 (got %r)" % s.Integrator, s.Integrator == "RK4 (interpolated)")
INTEGRATORS = ["Constant per tet", "Euler (interpolated)", "RK4 (interpolated)"]

for integ in (0, 1, 2):
    s.Integrator = INTEGRATORS[integ]
    s.UpdatePipeline()
    info = s.GetDataInformation()
    T.check("integrator %d: polydata" % integ, info.GetDataSetTypeAsString() == "vtkPolyData")
    T.check_near("integrator %d: one curve per M0 vertex" % integ, info.GetNumberOfCells(), nM0, 0)
    T.check("integrator %d: HarmonicField point data" % integ,
            s.PointData.GetArray("HarmonicField") is not None)
    out = sm.Fetch(s)
    reasons = vtk_to_numpy(out.GetCellData().GetArray("ReasonForTermination"))
    seeds = vtk_to_numpy(out.GetCellData().GetArray("SeedId"))
    T.check("integrator %d: every curve reached M1 (reasons %s)" % (integ, np.unique(reasons)),
            np.all(reasons == 1))
    T.check("integrator %d: SeedId are the M0 vertex ids" % integ,
            all(abs(ug.GetPoint(int(i))[2]) < 1e-12 for i in seeds))
    fr = s.PointData["HarmonicField"].GetRange()
    T.check_near("integrator %d: f min" % integ, fr[0], 0.0, 1e-12)
    T.check_near("integrator %d: f max" % integ, fr[1], 1.0, 1e-12)
    pts = vtk_to_numpy(out.GetPoints().GetData())
    offs = vtk_to_numpy(out.GetLines().GetOffsetsArray())
    worst = 0.0
    for c in range(out.GetNumberOfCells()):
        a, e = pts[offs[c]], pts[offs[c + 1] - 1]
        worst = max(worst, abs(e[2] - H), abs(e[0] - a[0]), abs(e[1] - a[1]))
    T.check_range("integrator %d: end point off (x, y, 0.2)" % integ, worst, 0.0, 1e-9)

# Seeds from a second input: two inside on M0, one outside.
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
sp = vtkPoints()
sp.InsertNextPoint(0.3, 0.4, 0.0)
sp.InsertNextPoint(0.5, 0.5, 0.05)
sp.InsertNextPoint(2.0, 0.5, 0.1)
pd = vtkPolyData()
pd.SetPoints(sp)
spath = os.path.join(T.output_dir(), "TestShellStreamlines_seeds.vtp")
pw = vtkXMLPolyDataWriter()
pw.SetFileName(spath)
pw.SetInputData(pd)
pw.Write()
seedsrc = XMLPolyDataReader(FileName=[spath])
s2 = ShellStreamlines(Input=mesh, Seeds=seedsrc)
s2.UpdatePipeline()
out2 = sm.Fetch(s2)
r2 = list(vtk_to_numpy(out2.GetCellData().GetArray("ReasonForTermination")))
T.check("seed input: reasons [1, 1, 3] (got %s)" % r2, r2 == [1, 1, 3])
offs2 = vtk_to_numpy(out2.GetLines().GetOffsetsArray())
T.check_near("outside seed: a curve of one point", offs2[3] - offs2[2], 1, 0)
T.finish()
