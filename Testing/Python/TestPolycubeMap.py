# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""PolycubeMap in pvpython: smoke (defaults on a generated cube-sphere: output types and
arrays), invariants (fetched P0: every triangle on an axis-aligned lattice plane to 1e-9 of
the size, positive area along its label's axis; 6 charts and 8 corners; valid), and the
defaults test (every proxy property equals the getter of the VTK object)."""
from paraview.simple import *
from paraview import servermanager as sm
import hexshell_testing as T

T.load_plugin(globals())

src = HexShellShapeSource(Shape=0, Resolution=8)
pm = PolycubeMap(Input=src)
pm.UpdatePipeline()

# Smoke: both outputs, the arrays of the contract.
info0 = pm.GetDataInformation(0)
info1 = pm.GetDataInformation(1)
T.check("output 0 is polydata", info0.GetDataSetTypeAsString() == "vtkPolyData")
T.check("output 1 is polydata", info1.GetDataSetTypeAsString() == "vtkPolyData")
T.check_near("output 0 cells", info0.GetNumberOfCells(), src.GetDataInformation().GetNumberOfCells(), 0)
T.check_near("output 1 points", info1.GetNumberOfPoints(), info0.GetNumberOfPoints(), 0)
T.check("PolycubeCoordinates point array", "PolycubeCoordinates" in pm.PointData.keys())
T.check("ChartLabel cell array", "ChartLabel" in pm.CellData.keys())
T.check_range("ChartLabel range", pm.CellData["ChartLabel"].GetRange()[1], 5, 5)

# Invariants on the fetched data.
out = sm.Fetch(pm, idx=0)
cube = sm.Fetch(pm, idx=1)
fd = out.GetFieldData()
def fv(name):
    a = fd.GetArray(name)
    return a.GetTuple1(0) if a else None
T.check_near("PolycubeValid", fv("PolycubeValid"), 1, 0)
T.check_near("NumberOfCharts", fv("NumberOfCharts"), 6, 0)
T.check_near("NumberOfCorners", fv("NumberOfCorners"), 8, 0)
u = fv("PolycubeLatticeSpacing")
T.check_range("PolycubeLatticeSpacing", u, 1e-12, 1e12)
T.check_range("AngleDistortionMean", fv("AngleDistortionMean"), 1.0, 1.2)
b = cube.GetBounds()
size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
lab = out.GetCellData().GetArray("ChartLabel")
bad = 0
for t in range(cube.GetNumberOfCells()):
    ids = cube.GetCell(t).GetPointIds()
    p = [cube.GetPoint(ids.GetId(k)) for k in range(3)]
    l = int(lab.GetTuple1(t))
    a, s = l // 2, (-1 if l % 2 else 1)
    i, j = (a + 1) % 3, (a + 2) % 3
    planar = abs(p[1][a] - p[0][a]) <= 1e-9 * size and abs(p[2][a] - p[0][a]) <= 1e-9 * size
    m = p[0][a] / u
    lattice = abs(m - round(m)) * u <= 1e-9 * size
    area = 0.5 * s * ((p[1][i] - p[0][i]) * (p[2][j] - p[0][j]) - (p[1][j] - p[0][j]) * (p[2][i] - p[0][i]))
    if not (planar and lattice and area > 0):
        bad += 1
T.check_near("bad triangles of P0", bad, 0, 0)

# Defaults: the proxy's default values equal the C++ in-class defaults. The client-side
# object is wrapped only as its base class, so the getters are read from its PrintSelf
# ("Name: value" lines).
fresh = PolycubeMap(Input=src)
printed = {}
for line in str(fresh.GetClientSideObject()).splitlines():
    if ":" in line:
        k, v = line.strip().split(":", 1)
        printed[k.strip()] = v.strip()
for prop in ["Compactness", "MinimumChartArea", "NumberOfDeformationIterations",
             "LatticeSpacing", "MaximumNumberOfRepairIterations", "NumberOfRetries", "UseInputLabels",
             "NumberOfDistortionIterations", "SqueezedAreaWeight", "MaximumWorkPerTriangle"]:
    if not T.check("PrintSelf prints %s" % prop, prop in printed):
        continue
    v = printed[prop]
    cv = {"On": 1.0, "Off": 0.0}.get(v, None)
    cv = float(v) if cv is None else cv
    T.check_near("default of %s" % prop, float(fresh.GetPropertyValue(prop)), cv, 1e-12)
T.finish()
