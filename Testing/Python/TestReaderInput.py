# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""The filters on a surface as ParaView's own reader gives it (OpenDataFile, no Clean): an OBJ
with vt/vn (Data/bob_tri.obj), whose corners the OBJ reader repeats wherever texture
coordinates or normals differ. PolycubeMap, PolycubeQuadMesh and HexShellMesh merge them
(MergedPoints = the repeated corners; the reader's Normals and TCoords carried), give a valid
polycube, a quad mesh, and a hex shell at the default +1% that meets the checks' bounds (no
inverted hex, mean scaled Jacobian >= 0.9)."""
from paraview.simple import *
from paraview import servermanager as sm
import hexshell_testing as T

T.load_plugin(globals())

path = T.model("bob_tri.obj")
raw = OpenDataFile(path)
raw.UpdatePipeline()
rawPoints = raw.GetDataInformation().GetNumberOfPoints()
V = 5344  # the model's distinct vertices (../shared/models/README.md)
T.check_range("ParaView's OBJ reader repeats corners", rawPoints, V + 1, 10 * V)


def field(proxy, name, idx=0):
    a = sm.Fetch(proxy, idx=idx).GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a else None


pm = PolycubeMap(Input=raw)
pm.UpdatePipeline()
m0 = sm.Fetch(pm, idx=0)
T.check_near("PolycubeMap: merged points", m0.GetNumberOfPoints(), V, 0)
T.check_near("PolycubeMap: MergedPoints", field(pm, "MergedPoints"), rawPoints - V, 0)
T.check_near("PolycubeMap: MergeTolerance (exact)", field(pm, "MergeTolerance"), 0, 0)
T.check_near("PolycubeMap: PolycubeValid", field(pm, "PolycubeValid"), 1, 0)
T.check("PolycubeMap: the reader's normals carried", m0.GetPointData().GetArray("Normals") is not None)

qm = PolycubeQuadMesh(Input=pm)
qm.UpdatePipeline()
T.check_range("PolycubeQuadMesh: quads", qm.GetDataInformation().GetNumberOfCells(), 100, 1e7)

# The quad mesher on the reader's output directly (its own preparation; split triangles, as
# the lattice needs PolycubeMap's arrays).
qm2 = PolycubeQuadMesh(Input=raw, Method=1)
qm2.UpdatePipeline()
T.check_near("PolycubeQuadMesh on the reader: MergedPoints", field(qm2, "MergedPoints"), rawPoints - V, 0)

hm = HexShellMesh(Input=raw)
hm.UpdatePipeline()
hexes = hm.GetDataInformation().GetNumberOfCells()
T.check_range("HexShellMesh: hexes", hexes, 1000, 1e7)
T.check_near("HexShellMesh: MergedPoints", field(hm, "MergedPoints"), rawPoints - V, 0)
T.check_near("HexShellMesh: InvertedHexes", field(hm, "InvertedHexes"), 0, 0)
T.check_range("HexShellMesh: ScaledJacobianMean", field(hm, "ScaledJacobianMean"), 0.9, 1.0)
print("bob_tri.obj through OpenDataFile: %d reader points, %d hexes, scaled Jacobian mean %.4f min %.4f"
      % (rawPoints, hexes, field(hm, "ScaledJacobianMean"), field(hm, "ScaledJacobianMin")))
T.finish()
