# SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
# SPDX-License-Identifier: BSD-3-Clause
"""Write a large closed triangle surface for the memory and time bounds (bench/README.md).

Two kinds (pvpython or any Python with VTK's modules):
  --torus N       a round torus (R = 1, r = 0.4) of N x N quads split in two: 2 N^2 triangles
                  (N = 1000: 2,000,000), genus 1, welded at the seams;
  --subdivide K   MODEL (any format vtkHexShellSurfaceReader reads, e.g. a shared model) with K
                  rounds of Loop subdivision: 4^K times its triangles (armadillo, K = 3: 1.87M;
                  bunny, K = 4: 1.69M).
The output is a binary .vtp, .stl or .ply, or an .off, by its extension. (.off is read by the
project's own reader in-process; VTK's readers run in a child with a wall-clock limit, which a
large file can pass on a loaded machine.)

usage: pvpython make_large_surface.py (--torus N | --subdivide K MODEL) -o OUT
"""
import argparse
import math
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter


def torus(n, big=1.0, small=0.4):
    """N x N quads on the torus, each split into two triangles, outward normals, welded."""
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetNumberOfPoints(n * n)
    for i in range(n):
        u = 2 * math.pi * i / n
        for j in range(n):
            v = 2 * math.pi * j / n
            rr = big + small * math.cos(v)
            pts.SetPoint(i * n + j, rr * math.cos(u), rr * math.sin(u), small * math.sin(v))
    cells = vtkCellArray()
    for i in range(n):
        i1 = (i + 1) % n
        for j in range(n):
            j1 = (j + 1) % n
            a, b, c, d = i * n + j, i1 * n + j, i1 * n + j1, i * n + j1
            # (u, v) runs counter-clockwise seen from outside: outward normals.
            cells.InsertNextCell(3, (a, b, c))
            cells.InsertNextCell(3, (a, c, d))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    return pd


def read(name):
    ext = name.lower().rsplit(".", 1)[-1]
    if ext == "off":
        return read_off(name)
    reader = {"obj": vtkOBJReader, "stl": vtkSTLReader, "ply": vtkPLYReader,
              "vtp": vtkXMLPolyDataReader}[ext]()
    reader.SetFileName(name)
    reader.Update()
    return reader.GetOutput()


def read_off(name):
    with open(name) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    k = 4
    for _ in range(nv):
        pts.InsertNextPoint(float(words[k]), float(words[k + 1]), float(words[k + 2]))
        k += 3
    cells = vtkCellArray()
    for _ in range(nf):
        m = int(words[k])
        cells.InsertNextCell(m, [int(w) for w in words[k + 1:k + 1 + m]])
        k += 1 + m
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    return pd


def write_off(pd, name):
    from vtkmodules.vtkCommonCore import vtkIdList
    pts = pd.GetPoints()
    with open(name, "w") as f:
        f.write("OFF\n%d %d 0\n" % (pd.GetNumberOfPoints(), pd.GetNumberOfCells()))
        for i in range(pd.GetNumberOfPoints()):
            f.write("%.17g %.17g %.17g\n" % pts.GetPoint(i))
        ids = vtkIdList()
        polys = pd.GetPolys()
        polys.InitTraversal()
        while polys.GetNextCell(ids):
            f.write("3 %d %d %d\n" % (ids.GetId(0), ids.GetId(1), ids.GetId(2)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--torus", type=int)
    ap.add_argument("--subdivide", type=int)
    ap.add_argument("model", nargs="?")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    if a.torus:
        pd = torus(a.torus)
    elif a.subdivide is not None and a.model:
        tri = vtkTriangleFilter()
        tri.SetInputData(read(a.model))
        tri.PassLinesOff()
        tri.PassVertsOff()
        loop = vtkLoopSubdivisionFilter()
        loop.SetInputConnection(tri.GetOutputPort())
        loop.SetNumberOfSubdivisions(a.subdivide)
        loop.Update()
        pd = vtkPolyData()
        pd.SetPoints(loop.GetOutput().GetPoints())
        pd.SetPolys(loop.GetOutput().GetPolys())
    else:
        ap.error("give --torus N or --subdivide K MODEL")
    ext = a.output.lower().rsplit(".", 1)[-1]
    if ext == "off":
        write_off(pd, a.output)
        print("%s: %d points, %d triangles" % (a.output, pd.GetNumberOfPoints(),
                                               pd.GetNumberOfCells()))
        return 0
    writer = {"vtp": vtkXMLPolyDataWriter, "stl": vtkSTLWriter, "ply": vtkPLYWriter}[ext]()
    writer.SetInputData(pd)
    writer.SetFileName(a.output)
    if ext == "vtp":
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
    else:
        writer.SetFileTypeToBinary()
    writer.Write()
    print("%s: %d points, %d triangles" % (a.output, pd.GetNumberOfPoints(), pd.GetNumberOfCells()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
