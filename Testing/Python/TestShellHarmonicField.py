# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""ShellHarmonicField in pvpython on a generated slab (a tetrahedralized image, M0 at x = 0,
M1 at x = 6): the output type and arrays of the contract, f = x / 6 to 1e-9 (the P1 solution of
this problem is exactly linear), the gradients (1/6, 0, 0), the field data, the proxy defaults
against the VTK object, and an error (empty output) without ShellBoundary."""
from paraview.simple import *
from paraview import servermanager
import hexshell_testing as T

T.load_plugin(globals())

wavelet = Wavelet(WholeExtent=[0, 6, 0, 6, 0, 6])
tets = Tetrahedralize(Input=wavelet)
boundary = Calculator(Input=tets)
boundary.ResultArrayName = "ShellBoundary"
boundary.ResultArrayType = "Int"
# 0 on x = 0, 1 on x = 6, -1 inside.
boundary.Function = "(coordsX >= 6) - (coordsX > 0) * (coordsX < 6)"

field = ShellHarmonicField(Input=boundary)
field.Tolerance = 1e-14
field.UpdatePipeline()
info = field.GetDataInformation()
T.check("output is vtkUnstructuredGrid (%s)" % info.GetDataSetTypeAsString(),
        info.GetDataSetTypeAsString() == "vtkUnstructuredGrid")
T.check_near("points passed", info.GetNumberOfPoints(), 7 ** 3, 0)
pinfo = field.PointData
T.check("point HarmonicField", "HarmonicField" in pinfo.keys())
T.check("point HarmonicGradient", "HarmonicGradient" in pinfo.keys())
T.check("cell HarmonicGradient", "HarmonicGradient" in field.CellData.keys())
if "HarmonicField" in pinfo.keys():
    lo, hi = pinfo["HarmonicField"].GetRange()
    T.check_near("min f", lo, 0.0, 0.0)
    T.check_near("max f", hi, 1.0, 0.0)
    T.check_near("HarmonicGradient components", pinfo["HarmonicGradient"].GetNumberOfComponents(), 3, 0)

out = servermanager.Fetch(field)
f = out.GetPointData().GetArray("HarmonicField")
pg = out.GetPointData().GetArray("HarmonicGradient")
cg = out.GetCellData().GetArray("HarmonicGradient")
ferr = max(abs(f.GetValue(i) - out.GetPoint(i)[0] / 6.0) for i in range(out.GetNumberOfPoints()))
T.check_range("max |f - x/6|", ferr, 0.0, 1e-9)
gerr = 0.0
for arr in (pg, cg):
    for i in range(arr.GetNumberOfTuples()):
        g = arr.GetTuple3(i)
        gerr = max(gerr, abs(g[0] - 1.0 / 6.0), abs(g[1]), abs(g[2]))
T.check_range("max gradient error", gerr, 0.0, 1e-10)
fd = out.GetFieldData()
for name in ("SolverName", "SolverIterations", "SolverResidual", "VerticesOutsideRange",
             "InteriorExtrema"):
    T.check("field data %s" % name, fd.GetAbstractArray(name) is not None)
T.check("SolverName", fd.GetAbstractArray("SolverName").GetValue(0) == "ConjugateGradient(SymmetricGaussSeidel)")
T.check_range("SolverResidual", fd.GetArray("SolverResidual").GetValue(0), 0.0, 1e-13)
T.check_near("VerticesOutsideRange", fd.GetArray("VerticesOutsideRange").GetValue(0), 0, 0)
T.check_near("InteriorExtrema", fd.GetArray("InteriorExtrema").GetValue(0), 0, 0)

# Every solver gives the same field.
for solver in (0, 1, 2, 3):
    other = ShellHarmonicField(Input=boundary, Solver=solver, Tolerance=1e-14)
    o = servermanager.Fetch(other)
    fo = o.GetPointData().GetArray("HarmonicField")
    T.check("solver %d gives a field" % solver, fo is not None)
    if fo is not None:
        d = max(abs(fo.GetValue(i) - f.GetValue(i)) for i in range(o.GetNumberOfPoints()))
        T.check_range("solver %d agrees" % solver, d, 0.0, 1e-9)

# Defaults: every proxy property equals the VTK object's value. The module has no Python
# wrapping of its own, so the object's values are read from its PrintSelf ("Name: value").
fresh = ShellHarmonicField(Input=boundary)
printed = {}
for line in str(fresh.GetClientSideObject()).splitlines():
    if ":" in line:
        key, _, value = line.strip().partition(":")
        printed.setdefault(key.strip(), value.strip())
T.check("PrintSelf has Tolerance, Solver, WarmStart (%r)" % printed,
        all(k in printed for k in ("Tolerance", "Solver", "WarmStart")))
if all(k in printed for k in ("Tolerance", "Solver", "WarmStart")):
    T.check_near("default Tolerance", fresh.Tolerance, float(printed["Tolerance"]), 0.0)
    T.check_near("default Tolerance value", fresh.Tolerance, 1e-8, 0.0)
    T.check_near("default Solver", fresh.SMProxy.GetProperty("Solver").GetElement(0), int(printed["Solver"].split()[0]), 0)
    T.check_near("default WarmStart", fresh.SMProxy.GetProperty("WarmStart").GetElement(0), 1 if printed["WarmStart"] == "On" else 0, 0)

# Without ShellBoundary: an error and an empty output.
print("(an error about the missing ShellBoundary array is expected next)")
bad = ShellHarmonicField(Input=tets)
bad.UpdatePipeline()
T.check_near("no ShellBoundary: empty output", bad.GetDataInformation().GetNumberOfPoints(), 0, 0)
T.finish()
