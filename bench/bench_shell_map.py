# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""The shell map's cost beside VTK's own point location (pvpython).

    pvpython bench/bench_shell_map.py MODEL PERCENT [LAYERS]

Meshes MODEL (a shared model's file name; or reads MODEL.vtu, a hex mesh that HexShellMesh
wrote, PERCENT and LAYERS then only labels) with HexShellMesh, then times, on its hex mesh:
- ShellDomainMap Forward of the hex mesh (by its DomainCoordinates and HarmonicField);
- ShellDomainMap Inverse of those places (every hex point located in P's image of the mesh);
- the peer of the inverse: vtkProbeFilter with a vtkStaticCellLocator, probing P's image of the
  mesh (carrying the M coordinates as point data) at the same points: the same location and
  interpolation done by VTK; the largest difference of the two results is printed;
- ShellDomainMap Forward of 100,000 random points of random hexes (located in M) and back;
- ShellSolidTexture Wood on the hex mesh.
Each line: wall seconds and this process's CPU seconds (user + system) for that step."""
import os
import random
import sys
import time
from paraview.simple import *
from paraview import servermanager
import vtk
from vtk.util.numpy_support import vtk_to_numpy

here = os.path.dirname(os.path.abspath(__file__))
plugin = os.environ.get("HEXSHELL_PLUGIN") or os.path.join(
    here, "..", "build", "lib", "paraview-5.11", "plugins", "HexShell", "HexShell.so")
LoadPlugin(plugin, ns=globals())
model, percent = sys.argv[1], float(sys.argv[2])
layers = int(sys.argv[3]) if len(sys.argv) > 3 else 3
models = os.environ.get("HEXSHELL_MODELS_DIR") or os.path.join(here, "..", "..", "shared", "models")
if model.endswith(".vtu"):
    mesh = XMLUnstructuredGridReader(FileName=model)  # a hex mesh written by HexShellMesh
else:
    src = OpenDataFile(os.path.join(models, model))
    mesh = HexShellMesh(Input=src, Thickness=percent, NumberOfLayers=layers)
hexes = servermanager.Fetch(mesh)
if hexes.GetNumberOfCells() == 0:
    sys.exit("no hex mesh for %s at %g%%" % (model, percent))
print("%s %+g%%, L = %d: %d hexes, %d points" % (model, percent, layers,
      hexes.GetNumberOfCells(), hexes.GetNumberOfPoints()))


def timed(what, fn):
    w, c = time.time(), time.process_time()
    out = fn()
    print("%-48s %7.3f s wall %7.3f s CPU" % (what, time.time() - w, time.process_time() - c))
    return out


def update(proxy):
    proxy.UpdatePipeline()
    return proxy


def run(alg):
    alg.Update()
    return alg.GetOutput()


fwd = ShellDomainMap(Input=mesh)
timed("ShellDomainMap Forward (arrays)", lambda: update(fwd))
placed = servermanager.Fetch(fwd)
inv = ShellDomainMap(Input=fwd, Reference=mesh, Direction="Inverse")
timed("ShellDomainMap Inverse (locate in P)", lambda: update(inv))
back = servermanager.Fetch(inv)
a = vtk_to_numpy(hexes.GetPoints().GetData())
b = vtk_to_numpy(back.GetPoints().GetData())
thickness = abs(hexes.GetFieldData().GetArray("Thickness").GetTuple1(0))
print("  round trip: largest |x - back| / |d| = %.3g" % (abs(a - b).max() / thickness))

# The peer: VTK's probe of P's image carrying M's coordinates.
image = vtk.vtkUnstructuredGrid()
image.ShallowCopy(hexes)
image.SetPoints(placed.GetPoints())
m = vtk.vtkDoubleArray()
m.DeepCopy(hexes.GetPoints().GetData())
m.SetName("MPosition")
image.GetPointData().AddArray(m)
cloud = vtk.vtkPolyData()
cloud.SetPoints(placed.GetPoints())
probe = vtk.vtkProbeFilter()
probe.SetInputData(cloud)
probe.SetSourceData(image)
probe.SetCellLocatorPrototype(vtk.vtkStaticCellLocator())
probed = timed("peer: vtkProbeFilter + vtkStaticCellLocator", lambda: run(probe))
pm = vtk_to_numpy(probed.GetPointData().GetArray("MPosition"))
valid = vtk_to_numpy(probed.GetPointData().GetArray("vtkValidPointMask"))
print("  peer: %d of %d found; largest difference to ours / |d| = %.3g" % (
    valid.sum(), len(valid), abs(pm[valid == 1] - b[valid == 1]).max() / thickness))

rng = random.Random(5)
cell = vtk.vtkGenericCell()
pts = vtk.vtkPoints()
w = [0.0] * 8
for i in range(100000):
    hexes.GetCell(rng.randrange(hexes.GetNumberOfCells()), cell)
    x = [0.0, 0.0, 0.0]
    cell.EvaluateLocation(vtk.reference(0), [rng.random(), rng.random(), rng.random()], x, w)
    pts.InsertNextPoint(x)
random_cloud = vtk.vtkPolyData()
random_cloud.SetPoints(pts)
producer = PVTrivialProducer()
producer.GetClientSideObject().SetOutput(random_cloud)
f2 = ShellDomainMap(Input=producer, Reference=mesh)
timed("Forward of 100000 random points (locate in M)", lambda: update(f2))
i2 = ShellDomainMap(Input=f2, Reference=mesh, Direction="Inverse")
timed("Inverse of them (locate in P)", lambda: update(i2))
back2 = servermanager.Fetch(i2)
d = abs(vtk_to_numpy(pts.GetData()) - vtk_to_numpy(back2.GetPoints().GetData())).max()
print("  round trip: largest |x - back| / |d| = %.3g" % (d / thickness))

tex = ShellSolidTexture(Input=mesh)
timed("ShellSolidTexture Wood", lambda: update(tex))
