# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""ShellDomainMap, ShellSolidTexture and ShellGeometricTexture in pvpython, on the cylinder
domain (ParaView's Sphere source stretched to an ellipsoid 3 x 1 x 1, +1%, 2 layers): the map
forward gives field data Domain 2 and no inverted cell in P, and level-0 points on the capped
cylinder; Inverse with the hex mesh as Reference returns every point within 1e-6 of the
thickness; Marble gives SolidTexture in [0, 1]; a small sphere placed in P half-way up a column of the side
lands in the shell (HarmonicField within 0.5 +- 0.25); Direction 'Inverse' without a
Reference gives an empty output."""
import math
from paraview.simple import *
from paraview import servermanager
import hexshell_testing as T

T.load_plugin(globals())

sphere = Sphere(ThetaResolution=48, PhiResolution=24)
ellipsoid = Transform(Input=sphere)
ellipsoid.Transform.Scale = [3.0, 1.0, 1.0]
mesh = HexShellMesh(Input=ellipsoid, Domain="Cylinder", NumberOfLayers=2)
hexes = servermanager.Fetch(mesh)
thickness = abs(hexes.GetFieldData().GetArray("Thickness").GetTuple1(0))

forward = ShellDomainMap(Input=mesh)
T.check_near("Direction default", forward.GetProperty("Direction").SMProperty.GetElement(0), 0, 0)
p = servermanager.Fetch(forward)
fd = p.GetFieldData()
T.check_near("Domain", fd.GetArray("Domain").GetTuple1(0), 2, 0)
T.check_near("InvertedDomainCells", fd.GetArray("InvertedDomainCells").GetTuple1(0), 0, 0)
f = p.GetPointData().GetArray("HarmonicField")
dc = p.GetPointData().GetArray("DomainCoordinates")
worst = 0.0
for i in range(p.GetNumberOfPoints()):
    if f.GetTuple1(i) == 0.0:
        x, d = p.GetPoint(i), dc.GetTuple3(i)
        worst = max(worst, max(abs(x[k] - d[k]) for k in range(3)))
T.check_range("level 0 on P0", worst, 0, 0)

inverse = ShellDomainMap(Input=forward, Reference=mesh, Direction="Inverse")
back = servermanager.Fetch(inverse)
T.check_near("points back", back.GetNumberOfPoints(), hexes.GetNumberOfPoints(), 0)
worst = 0.0
for i in range(back.GetNumberOfPoints()):
    a, b = hexes.GetPoint(i), back.GetPoint(i)
    worst = max(worst, math.sqrt(sum((a[k] - b[k]) ** 2 for k in range(3))))
T.check_range("M -> P -> M over the thickness", worst / thickness, 0, 1e-6)

marble = ShellSolidTexture(Input=mesh, Texture="Marble")
marble.UpdatePipeline()
r = marble.PointData["SolidTexture"].GetRange()
T.check_range("marble low", r[0], 0, 0.2)
T.check_range("marble high", r[1], 0.8, 1)

# A sphere half-way up the column of the level-0 point nearest the side's middle (z = 0).
i0 = min((i for i in range(p.GetNumberOfPoints()) if f.GetTuple1(i) == 0.0),
         key=lambda i: abs(dc.GetTuple3(i)[2]))
d0 = dc.GetTuple3(i0)
i1 = next(i for i in range(p.GetNumberOfPoints())
          if f.GetTuple1(i) == 1.0 and dc.GetTuple3(i) == d0)
a, b = p.GetPoint(i0), p.GetPoint(i1)
h = fd.GetArray("DomainShellThickness").GetTuple1(0)
ball = Sphere(Center=[0.5 * (a[k] + b[k]) for k in range(3)], Radius=0.25 * h)
geo = ShellGeometricTexture(Input=ball, Reference=mesh)
geo.UpdatePipeline()
T.check("sphere mapped", geo.GetDataInformation().GetNumberOfPoints() > 0)
lr = geo.PointData["HarmonicField"].GetRange()
T.check_range("sphere's lowest level", lr[0], 0.25 - 2e-3, 0.5)
T.check_range("sphere's highest level", lr[1], 0.5, 0.75 + 2e-3)

alone = ShellDomainMap(Input=mesh, Direction="Inverse")
alone.UpdatePipeline()
T.check_near("Inverse without a Reference: empty", alone.GetDataInformation().GetNumberOfPoints(), 0, 0)
T.finish()
