# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""OffsetShell in pvpython: defaults equal the C++ defaults; smoke test on a generated sphere
(output type, arrays, both boundaries, the sphere of radius R + d); invariants on a shared
model (eight.off, genus 2) at -1% of the diagonal; an error gives an empty output."""
import math
from paraview.simple import *
from paraview import servermanager
import hexshell_testing as T

T.load_plugin(globals())

# Defaults: the proxy's values are the XML defaults; the C++ test TestOffsetShell compares the
# XML file with the C++ getters (the client-side object is not Python-wrapped here).
s = Sphere(Radius=1.0, ThetaResolution=48, PhiResolution=48)
f = OffsetShell(Input=s)
T.check_near("Thickness default", f.Thickness, 1.0, 0)
T.check_near("SampleSpacing default", f.SampleSpacing, 0.0, 0)
T.check_near("MaximumNumberOfVoxels default", f.MaximumNumberOfVoxels, 2e7, 0)
T.check("ThicknessUnits default PercentOfDiagonal (%r)" % f.ThicknessUnits,
        f.ThicknessUnits == "PercentOfDiagonal")

# Percent of the diagonal: -2% of the diagonal of a radius-10 sphere; ThicknessUsed reads it back.
big = Sphere(Radius=10.0, ThetaResolution=32, PhiResolution=32)
big.UpdatePipeline()
bb = big.GetDataInformation().GetBounds()
big_diag = math.sqrt(sum((bb[2 * i + 1] - bb[2 * i]) ** 2 for i in range(3)))
rel = OffsetShell(Input=big, Thickness=-2.0)
rel.UpdatePipeline()
rel_out = servermanager.Fetch(rel)
T.check_near("percent: field Thickness = -0.02 * diagonal",
             rel_out.GetFieldData().GetArray("Thickness").GetValue(0), -0.02 * big_diag,
             1e-12 * big_diag)
rel.UpdatePropertyInformation()
T.check_near("percent: ThicknessUsed = -0.02 * diagonal", rel.GetPropertyValue("ThicknessUsed"), -0.02 * big_diag,
             1e-12 * big_diag)

# Smoke + analytic: a sphere of radius 1 offset by -0.1 gives radii in [rIn - 0.1, 0.9].
f.ThicknessUnits = "ModelUnits"
f.Thickness = -0.1
f.UpdatePipeline()
info = f.GetDataInformation()
T.check("output is polydata", info.GetDataSetTypeAsString() == "vtkPolyData")
sb = info.GetCellDataInformation().GetArrayInformation("ShellBoundary")
T.check("ShellBoundary cell array", sb is not None)
if sb is not None:
    T.check_near("ShellBoundary min", sb.GetComponentRange(0)[0], 0, 0)
    T.check_near("ShellBoundary max", sb.GetComponentRange(0)[1], 1, 0)
out = servermanager.Fetch(f)
n0 = s.GetDataInformation().GetNumberOfCells()
arr = out.GetCellData().GetArray("ShellBoundary")
m1 = [c for c in range(out.GetNumberOfCells()) if arr.GetValue(c) == 1]
T.check("M0 triangles first", all(arr.GetValue(c) == 0 for c in range(n0)))
T.check_range("M1 triangles", len(m1), 100, 100000)
ids = set()
for c in m1:
    cell = out.GetCell(c)
    for k in range(3):
        ids.add(cell.GetPointId(k))
radii = [math.sqrt(sum(x * x for x in out.GetPoint(i))) for i in ids]
# rIn = cos(pi/48) ~ 0.9979 bounds the faceting of the input sphere.
T.check_range("M1 min radius", min(radii), 0.9 - 0.004, 0.9 + 1e-6)
T.check_range("M1 max radius", max(radii), 0.9 - 0.004, 0.9 + 1e-6)
T.check_near("field Thickness", out.GetFieldData().GetArray("Thickness").GetValue(0), -0.1, 0)
T.check_range("field OffsetDeviationMaximum", out.GetFieldData().GetArray("OffsetDeviationMaximum").GetValue(0), 0, 0.1)

# A shared model: eight.off, genus 2, inward 1% of the diagonal.
path = T.model("eight.off", required=False)
if path:
    r = OpenDataFile(path)
    diag = 2.89801
    g = OffsetShell(Input=r, Thickness=-0.01 * diag, ThicknessUnits="ModelUnits")
    g.UpdatePipeline()
    gi = g.GetDataInformation()
    T.check_range("eight: cells", gi.GetNumberOfCells(), 1536 + 1000, 1536 + 100000)
    o = servermanager.Fetch(g)
    T.check_range("eight: max deviation / |d|", o.GetFieldData().GetArray("OffsetDeviationMaximum").GetValue(0), 0, 0.1)
    T.check_range("eight: mean deviation / |d|", o.GetFieldData().GetArray("OffsetDeviationMean").GetValue(0), 0, 0.02)
    # Genus of M1 from V - E + F of its triangles.
    a = o.GetCellData().GetArray("ShellBoundary")
    edges, verts, faces = set(), set(), 0
    for c in range(o.GetNumberOfCells()):
        if a.GetValue(c) != 1:
            continue
        faces += 1
        cell = o.GetCell(c)
        p = [cell.GetPointId(k) for k in range(3)]
        verts.update(p)
        for k in range(3):
            edges.add(tuple(sorted((p[k], p[(k + 1) % 3]))))
    chi = len(verts) - len(edges) + faces
    T.check_near("eight: M1 genus", (2 - chi) / 2, 2, 0)
    T.check_near("eight: M1 closed (E = 3F/2)", 2 * len(edges), 3 * faces, 0)
else:
    print("SKIPPED part: eight.off absent")

# An error gives an empty output.
bad = OffsetShell(Input=s, Thickness=0.0)
bad.UpdatePipeline()
T.check_near("zero thickness: empty output", bad.GetDataInformation().GetNumberOfCells(), 0, 0)
T.finish()
