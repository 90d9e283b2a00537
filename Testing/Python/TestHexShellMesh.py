# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""HexShellMesh in pvpython: the proxy's defaults equal the C++ ones; on the generated round
torus (genus 1) at d = -1% of the diagonal and 2 layers it gives only hexes, none inverted,
two equal layers, mean scaled Jacobian >= 0.9, and the step times and summary in the field
data; zero layers give an empty output."""
from paraview.simple import *
from paraview import servermanager
import hexshell_testing as T

T.load_plugin(globals())

torus = HexShellShapeSource(Shape="Torus", Resolution=6)
mesh = HexShellMesh(Input=torus)
printed = {}
for line in str(mesh.GetClientSideObject()).splitlines():
    key, _, value = line.strip().partition(": ")
    printed[key] = value
for name in ("Thickness", "NumberOfLayers", "TargetEdgeLength", "TetTargetEdgeLength",
             "MinimumThicknessRatio"):
    T.check_near("default %s" % name, float(mesh.GetProperty(name).SMProperty.GetElement(0)),
                 float(printed.get(name, "nan")), 1e-12)

torus.UpdatePipeline()
b = torus.GetDataInformation().GetBounds()
diag = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
mesh.Thickness = -1.0  # percent of the diagonal (ThicknessUnits' default)
mesh.NumberOfLayers = 2
mesh.UpdatePipeline()
out = servermanager.Fetch(mesh)
n = out.GetNumberOfCells()
T.check("hexes produced (%d)" % n, n > 0 and n % 2 == 0)
T.check("only hexes", all(out.GetCellType(c) == 12 for c in range(n)))
layer = out.GetCellData().GetArray("Layer")
T.check_near("hexes in layer 0", sum(1 for c in range(n) if layer.GetValue(c) == 0), n / 2, 0)
fd = out.GetFieldData()
T.check_near("InvertedHexes", fd.GetArray("InvertedHexes").GetTuple1(0), 0, 0)
T.check_range("ScaledJacobianMean", fd.GetArray("ScaledJacobianMean").GetTuple1(0), 0.9, 1.0)
T.check_near("Genus", fd.GetArray("Genus").GetTuple1(0), 1, 0)
T.check_near("HexesPerLayer", fd.GetArray("HexesPerLayer").GetTuple1(0), n / 2, 0)
T.check_near("Thickness used (model units)", fd.GetArray("Thickness").GetTuple1(0), -0.01 * diag,
             1e-12 * diag)
for a in ("TimeOffsetShell", "TimeShellTetMesh", "TimeShellHarmonicField", "TimePolycubeMap",
          "TimePolycubeQuadMesh", "TimeShellHexSweep", "TimeTotal"):
    T.check("field data %s" % a, fd.GetArray(a) is not None and fd.GetArray(a).GetTuple1(0) >= 0)

mesh.NumberOfLayers = 0
mesh.UpdatePipeline()
T.check_near("zero layers: empty output", mesh.GetDataInformation().GetNumberOfCells(), 0, 0)
T.finish()
