# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""PolycubeQuadMesh in pvpython on the exact polycube maps of HexShellShapeSource: smoke test
(output type and arrays), invariants (only quads, exact lattice quad counts 6 (2k)^2 on the
cube-sphere and 32 (2k)^2 on the box torus, Euler characteristic V - E + F, valence 4 except at
the corners, LatticeSpacing = u / k, quality from MeshQuality), the defaults, Untangle leaving a
fold-free mesh unchanged, a refused input (the round Torus has no map), and the same torus
meshed with Method 'Triangle Split', which needs no map: each of its 1024 triangles paired
(PairedTriangles 1024), 512 x 4 = 2048 quads, Euler characteristic 0, every vertex of
valence 4, ChartLabel -1, no PolycubeCoordinates."""
from paraview.simple import *
from paraview import servermanager as sm
import hexshell_testing as T

T.load_plugin(globals())


def fetch(proxy):
    proxy.UpdatePipeline()
    return sm.Fetch(proxy)


def euler(pd):
    edges = set()
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        for k in range(n):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            edges.add((min(a, b), max(a, b)))
    return pd.GetNumberOfPoints() - len(edges) + pd.GetNumberOfCells()


def check_mesh(name, src, target, quads, chi, u, k):
    qm = PolycubeQuadMesh(Input=src, TargetEdgeLength=target)
    pd = fetch(qm)
    T.check("%s: output is polydata" % name, pd.IsA("vtkPolyData"))
    T.check_near("%s: quad count" % name, pd.GetNumberOfCells(), quads, 0)
    types = set(pd.GetCellType(c) for c in range(pd.GetNumberOfCells()))
    T.check("%s: only VTK_QUAD (got %s)" % (name, types), types == {9})
    T.check("%s: PolycubeCoordinates" % name, pd.GetPointData().GetArray("PolycubeCoordinates") is not None)
    T.check("%s: ChartLabel" % name, pd.GetCellData().GetArray("ChartLabel") is not None)
    s = pd.GetFieldData().GetArray("LatticeSpacing")
    T.check("%s: LatticeSpacing present" % name, s is not None)
    if s is not None:
        T.check_near("%s: LatticeSpacing" % name, s.GetValue(0), u / k, 1e-12)
    T.check_near("%s: Euler characteristic" % name, euler(pd), chi, 0)
    val = [0] * pd.GetNumberOfPoints()
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        for j in range(4):
            val[ids.GetId(j)] += 1
    irregular = sum(1 for v in val if v != 4)
    corners = pd.GetFieldData().GetArray("NumberOfCorners").GetValue(0)
    T.check_range("%s: irregular vertices (<= corners %d)" % (name, corners), irregular, 1, corners)
    mq = MeshQuality(Input=qm, QuadQualityMeasure="Scaled Jacobian")
    mq.UpdatePipeline()
    rng = mq.CellData["Quality"].GetRange()
    T.check_range("%s: min quad scaled Jacobian" % name, rng[0], 1e-9, 1.0 + 1e-12)
    return qm


r = 1.5
sphere = HexShellShapeSource(Shape="CubeSphere", Radius=r, Resolution=6, GeneratePolycubeMap=1)
qm = check_mesh("cube-sphere k=3", sphere, r / 3, 6 * 36, 2, r, 3)
check_mesh("cube-sphere k=6", sphere, r / 6, 6 * 144, 2, r, 6)
box = HexShellShapeSource(Shape="BoxTorus", Radius=1.0, Resolution=4, Warp=0.05, GeneratePolycubeMap=1)
check_mesh("warped box torus k=2", box, 0.25, 32 * 16, 0, 0.5, 2)

# Defaults: the proxy's default is the C++ in-class default (0, automatic; the C++ test
# TestPolycubeQuadMesher compares the XML with the getter, which Python cannot reach here), and
# the automatic spacing gives about as many quad vertices as M0 has points (6 * 36 + 2 = 218).
fresh = PolycubeQuadMesh(Input=sphere)
T.check_near("default TargetEdgeLength", fresh.TargetEdgeLength, 0.0, 0)
T.check_near("default SmoothingIterations", fresh.SmoothingIterations, 10, 0)
T.check_near("default SmoothingTradeFloor", fresh.SmoothingTradeFloor, 0.7, 0)
T.check_near("default FixCorners", fresh.FixCorners, 0, 0)
T.check_near("default Untangle", fresh.Untangle, 1, 0)
auto = fetch(fresh)
T.check_near("automatic: quad vertices == M0 points", auto.GetNumberOfPoints(), 218, 0)

# Untangle only acts on folded quads: on the cube-sphere's exact map (none folded) it changes
# no vertex.
still = fetch(PolycubeQuadMesh(Input=sphere, Untangle=0))
moved = max(max(abs(a - b) for a, b in zip(auto.GetPoint(i), still.GetPoint(i)))
            for i in range(auto.GetNumberOfPoints()))
T.check_near("Untangle off gives the same vertices on a fold-free mesh", moved, 0.0, 0)

# Refusal: the round torus has no polycube map: empty output.
torus = HexShellShapeSource(Shape="Torus", GeneratePolycubeMap=1)
bad = PolycubeQuadMesh(Input=torus)
pd = fetch(bad)
T.check_near("refused input gives an empty output", pd.GetNumberOfCells(), 0, 0)

# The same torus from split triangles: no map needed.
split = fetch(PolycubeQuadMesh(Input=torus, Method="Triangle Split"))
T.check_near("split torus: PolycubeQuadMesh default Method is Polycube Lattice",
             PolycubeQuadMesh(Input=sphere).Method == "Polycube Lattice", 1, 0)
T.check_near("split torus: every triangle paired",
             split.GetFieldData().GetArray("PairedTriangles").GetValue(0), 1024, 0)
T.check_near("split torus: 4 quads per pair", split.GetNumberOfCells(), 2048, 0)
T.check_near("split torus: Euler characteristic", euler(split), 0, 0)
val = [0] * split.GetNumberOfPoints()
for c in range(split.GetNumberOfCells()):
    ids = split.GetCell(c).GetPointIds()
    for j in range(4):
        val[ids.GetId(j)] += 1
T.check_near("split torus: every vertex of valence 4", sum(1 for v in val if v != 4), 0, 0)
T.check_near("split torus: ChartLabel -1", split.GetCellData().GetArray("ChartLabel").GetRange()[1], -1, 0)
T.check("split torus: no PolycubeCoordinates",
        split.GetPointData().GetArray("PolycubeCoordinates") is None)
T.finish()
