# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Run by pvbatch (under mpirun for several ranks) for TestHexShellMeshMPI.py: meshes one
surface with HexShellMesh and writes what the test compares to a JSON file.

    pvbatch mpi_hex_shell_mesh.py OUT.json MODEL|default THICKNESS [spread] [steps]

MODEL is a surface file opened with ParaView's own reader (default: HexShellShapeSource, the
embedded default), THICKNESS HexShellMesh's (percent of the diagonal). "spread" also meshes the surface spread over the ranks (global ids, then
RedistributeDataSet and ExtractSurface) before the mesher. "steps" also runs the step filters (OffsetShell to ShellHexSweep) on the
surface, spread with "spread". The JSON holds, for each run (the
distributed output, GatherOutput on, and the spread surface): the hexes of each rank, the hex
centroids, the QuadId and Layer of each hex with its rank, each rank's quality summary, the wall
time of the update on rank 0 and each rank's TimeTotal."""
import json
import sys
import time

from paraview import servermanager as sm
from paraview.simple import ExtractSurface, GenerateGlobalIds, OpenDataFile, RedistributeDataSet
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkParallelCore import vtkMultiProcessController

import hexshell_testing as ht

ht.load_plugin(globals())
# The plugin's proxies, defined in globals() by load_plugin.
HexShellMesh, HexShellShapeSource = globals()["HexShellMesh"], globals()["HexShellShapeSource"]
OffsetShell, ShellTetMesh, ShellHarmonicField = (
    globals()[n] for n in ("OffsetShell", "ShellTetMesh", "ShellHarmonicField"))
PolycubeMap, PolycubeQuadMesh, ShellHexSweep = (
    globals()[n] for n in ("PolycubeMap", "PolycubeQuadMesh", "ShellHexSweep"))

out_path, model, thickness = sys.argv[1], sys.argv[2], float(sys.argv[3])
spread = "spread" in sys.argv[4:]
steps = "steps" in sys.argv[4:]
controller = vtkMultiProcessController.GetGlobalController()
ranks = controller.GetNumberOfProcesses() if controller else 1

SUMMARY = ["ScaledJacobianMin", "ScaledJacobianMean", "ScaledJacobianMax", "ConditionMin",
           "ConditionMean", "ConditionMax", "OddyMin", "OddyMean", "OddyMax", "InvertedHexes",
           "HexesPerLayer", "NumberOfTets"]


def describe(mesher):
    """Each rank's piece, fetched one by one (a whole-data Fetch of an unstructured grid keeps
    only rank 0's piece in pvbatch), joined with the rank of each hex."""
    start = time.time()
    mesher.UpdatePipeline()
    result = {"hexes": 0, "hexes_by_rank": [], "cell_types": set(), "rank": [], "quad": [],
              "layer": [], "centroids": [], "summary_by_rank": [], "update_seconds":
              time.time() - start, "time_total_by_rank": []}
    for r in range(ranks):
        grid = sm.Fetch(mesher, r) if ranks > 1 else sm.Fetch(mesher)
        n = grid.GetNumberOfCells()
        result["hexes"] += n
        result["hexes_by_rank"].append(n)
        summary = {}
        for name in SUMMARY:
            a = grid.GetFieldData().GetArray(name)
            if a is not None:
                summary[name] = a.GetTuple1(0)
        result["summary_by_rank"].append(summary)
        a = grid.GetFieldData().GetArray("TimeTotal")
        result["time_total_by_rank"].append(a.GetTuple1(0) if a is not None else None)
        if n == 0:
            continue
        result["cell_types"] |= set(int(grid.GetCellType(i)) for i in range(n))
        points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
        cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(n, 8)
        result["centroids"] += points[cells].mean(axis=1).tolist()
        result["rank"] += [r] * n
        result["quad"] += vtk_to_numpy(grid.GetCellData().GetArray("QuadId")).tolist()
        result["layer"] += vtk_to_numpy(grid.GetCellData().GetArray("Layer")).tolist()
    result["cell_types"] = sorted(result["cell_types"])
    return result


source = HexShellShapeSource() if model == "default" else OpenDataFile(model)
result = {"ranks": ranks}
mesher = HexShellMesh(Input=source, Thickness=thickness)
result["distributed"] = describe(mesher)
mesher.GatherOutput = 1
result["gathered"] = describe(mesher)
surface = source
if spread:
    ids = GenerateGlobalIds(Input=source)
    redistributed = RedistributeDataSet(Input=ids)
    surface = ExtractSurface(Input=redistributed)
    result["spread_surface_by_rank"] = [
        sm.Fetch(surface, r).GetNumberOfCells() if ranks > 1 else sm.Fetch(surface).GetNumberOfCells()
        for r in range(ranks)]
    result["spread"] = describe(HexShellMesh(Input=surface, Thickness=thickness))
if steps:
    field = ShellHarmonicField(Input=ShellTetMesh(Input=OffsetShell(Input=surface, Thickness=thickness)))
    quads = PolycubeQuadMesh(Input=PolycubeMap(Input=surface))
    result["steps"] = describe(ShellHexSweep(Input=field, QuadMesh=quads))
with open(out_path, "w") as f:
    json.dump(result, f)
print("wrote", out_path)
