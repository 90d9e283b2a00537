# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""HexShellMesh with Domain = 'Cylinder' in pvpython: the enumeration text reaches
SetDomain(2); on ParaView's Sphere source stretched to an ellipsoid 3 x 1 x 1 (genus 0),
+1% and 2 layers it gives only hexes, none inverted, mean scaled Jacobian >= 0.9, field data
Domain 2, QuadMeshMethod 3 and CylinderColumns a multiple of 4, and point data
DomainCoordinates; on the generated torus (genus 1) the cylinder gives an empty output."""
from paraview.simple import *
from paraview import servermanager
import hexshell_testing as T

T.load_plugin(globals())

sphere = Sphere(ThetaResolution=48, PhiResolution=24)
ellipsoid = Transform(Input=sphere)
ellipsoid.Transform.Scale = [3.0, 1.0, 1.0]
mesh = HexShellMesh(Input=ellipsoid, Domain="Cylinder", NumberOfLayers=2)
T.check_near("Domain property", mesh.GetProperty("Domain").SMProperty.GetElement(0), 2, 0)
mesh.UpdatePipeline()
out = servermanager.Fetch(mesh)
n = out.GetNumberOfCells()
T.check("hexes produced (%d)" % n, n > 0 and n % 2 == 0)
T.check("only hexes", all(out.GetCellType(c) == 12 for c in range(n)))
fd = out.GetFieldData()
T.check_near("InvertedHexes", fd.GetArray("InvertedHexes").GetTuple1(0), 0, 0)
T.check_range("ScaledJacobianMean", fd.GetArray("ScaledJacobianMean").GetTuple1(0), 0.9, 1.0)
T.check_near("Domain", fd.GetArray("Domain").GetTuple1(0), 2, 0)
T.check_near("QuadMeshMethod", fd.GetArray("QuadMeshMethod").GetTuple1(0), 3, 0)
T.check_near("CylinderColumns mod 4", fd.GetArray("CylinderColumns").GetTuple1(0) % 4, 0, 0)
T.check("DomainCoordinates", out.GetPointData().GetArray("DomainCoordinates") is not None)

torus = HexShellShapeSource(Shape="Torus", Resolution=6)
refused = HexShellMesh(Input=torus, Domain="Cylinder")
refused.UpdatePipeline()
T.check_near("torus: empty output", refused.GetDataInformation().GetNumberOfCells(), 0, 0)
T.finish()
