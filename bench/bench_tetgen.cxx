// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkShellTetMesher (TetGen) on the shells of the shared models (default: bunny
// and skull) at |d| = 1% of the bounding-box diagonal, inward. M1 comes from vtkOffsetShell
// when the module has it, else from moving each vertex along its normal by -d (a hand-made
// shell of the same size). Per model: the mesher's time with its defaults, and in the same run
// the peer, one plain TetGen call on the same input (-pY: the constrained Delaunay mesh alone,
// the floor of any TetGen-based mesher: no quality, no cavity removal, no Steiner rounds), plus sizes, quality and the fewest / median tets crossed along the
// segments from M0's vertices to the closest points of M1 (a proxy for the integral curves).
//
// usage: bench_tetgen [model ...]   (models from $HEXSHELL_MODELS_DIR or ../shared/models)
#include "vtkShellTetMesher.h"

#if __has_include("vtkOffsetShell.h")
#include "vtkOffsetShell.h"
#define HEXSHELL_BENCH_HAVE_OFFSET 1
#endif

#include "vtkHexShellSurfaceReader.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace
{
double cpu()
{
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string modelsDir()
{
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
#ifdef HEXSHELL_DEFAULT_MODELS_DIR
  return env ? env : HEXSHELL_DEFAULT_MODELS_DIR;
#else
  return env ? env : "../shared/models";
#endif
}

vtkSmartPointer<vtkPolyData> label(vtkPolyData* pd, int value)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(pd);
  out->GetPointData()->Initialize();
  out->GetCellData()->Initialize();
  vtkNew<vtkIntArray> b;
  b->SetName("ShellBoundary");
  b->SetNumberOfTuples(out->GetNumberOfCells());
  b->FillValue(value);
  out->GetCellData()->AddArray(b);
  return out;
}

/// M0 + M1 (vertex normals, consistently outward) moved by -d: a hand-made inward shell.
vtkSmartPointer<vtkPolyData> normalOffsetShell(vtkPolyData* m0, double d, std::string& how)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(m0);
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->Update();
  vtkPolyData* withNormals = normals->GetOutput();
  vtkDataArray* n = withNormals->GetPointData()->GetNormals();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(withNormals->GetNumberOfPoints());
  for (vtkIdType i = 0; i < withNormals->GetNumberOfPoints(); ++i)
  {
    double x[3], v[3];
    withNormals->GetPoint(i, x);
    n->GetTuple(i, v);
    pts->SetPoint(i, x[0] - d * v[0], x[1] - d * v[1], x[2] - d * v[2]);
  }
  vtkNew<vtkPolyData> m1;
  m1->SetPoints(pts);
  m1->SetPolys(withNormals->GetPolys());
  vtkNew<vtkAppendPolyData> app;
  app->AddInputData(label(withNormals, 0));
  app->AddInputData(label(m1, 1));
  app->Update();
  how = "normal offset";
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(app->GetOutput());
  return out;
}

vtkSmartPointer<vtkPolyData> makeShell(vtkPolyData* m0, double d, std::string& how)
{
#ifdef HEXSHELL_BENCH_HAVE_OFFSET
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputData(m0);
  offset->SetThickness(-d);
  offset->Update();
  if (offset->GetOutput()->GetNumberOfCells() > 0)
  {
    how = "vtkOffsetShell";
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(offset->GetOutput());
    return out;
  }
#endif
  return normalOffsetShell(m0, d, how);
}

/// One plain TetGen -pY call on the labelled triangles (the peer).
double plainTetGen(vtkPolyData* shell, double maxVolume, long long& tets)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(shell->GetNumberOfPoints());
  in.pointlist = new REAL[3 * in.numberofpoints];
  for (int i = 0; i < in.numberofpoints; ++i)
  {
    shell->GetPoint(i, in.pointlist + 3 * i);
  }
  in.numberoffacets = static_cast<int>(shell->GetNumberOfCells());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int c = 0; c < in.numberoffacets; ++c)
  {
    tetgenio::facet& f = in.facetlist[c];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    const vtkIdType* ids;
    vtkIdType npts;
    shell->GetCellPoints(c, npts, ids);
    for (int k = 0; k < 3; ++k)
    {
      f.polygonlist[0].vertexlist[k] = static_cast<int>(ids[k]);
    }
  }
  char sw[128];
  (void)maxVolume;
  std::snprintf(sw, sizeof(sw), "pYQ");
  const double t0 = now();
  try
  {
    tetrahedralize(sw, &in, &out);
  }
  catch (int code)
  {
    std::printf("  plain TetGen failed with code %d\n", code);
    tets = -1;
    return now() - t0;
  }
  tets = out.numberoftetrahedra;
  return now() - t0;
}

/// Of the candidate cells (the locator's bins), those the segment a-b really crosses.
int crossedTets(vtkUnstructuredGrid* mesh, vtkIdList* candidates, double a[3], double b[3])
{
  vtkNew<vtkGenericCell> cell;
  int n = 0;
  for (vtkIdType i = 0; i < candidates->GetNumberOfIds(); ++i)
  {
    mesh->GetCell(candidates->GetId(i), cell);
    double t, x[3], pc[3];
    int sub;
    if (cell->IntersectWithLine(a, b, 0.0, t, x, pc, sub))
    {
      ++n;
    }
  }
  return n;
}

/// Tets crossed along M0 vertex -> closest point of M1 (sampled): fewest and median.
void crossings(vtkPolyData* shell, vtkUnstructuredGrid* mesh, int& fewest, int& median)
{
  vtkDataArray* b = shell->GetCellData()->GetArray("ShellBoundary");
  vtkNew<vtkPolyData> m1;
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> m0Vertices;
  std::vector<char> seen(shell->GetNumberOfPoints(), 0);
  for (vtkIdType c = 0; c < shell->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    shell->GetCellPoints(c, n, ids);
    if (b->GetTuple1(c) == 1)
    {
      polys->InsertNextCell(n, ids);
    }
    else
    {
      for (int k = 0; k < 3; ++k)
      {
        if (!seen[ids[k]])
        {
          seen[ids[k]] = 1;
          m0Vertices.push_back(ids[k]);
        }
      }
    }
  }
  m1->SetPoints(shell->GetPoints());
  m1->SetPolys(polys);
  vtkNew<vtkStaticCellLocator> surf, vol;
  surf->SetDataSet(m1);
  surf->BuildLocator();
  vol->SetDataSet(mesh);
  vol->BuildLocator();
  std::vector<int> counts;
  vtkNew<vtkGenericCell> cell;
  const std::size_t stride = std::max<std::size_t>(1, m0Vertices.size() / 2000);
  for (std::size_t k = 0; k < m0Vertices.size(); k += stride)
  {
    double p[3], q[3], d2;
    vtkIdType cid;
    int sub;
    shell->GetPoint(m0Vertices[k], p);
    surf->FindClosestPoint(p, q, cell, cid, sub, d2);
    // Shrink the segment a little so that it starts and ends inside the shell.
    double a[3], e[3];
    for (int c = 0; c < 3; ++c)
    {
      a[c] = p[c] + 0.01 * (q[c] - p[c]);
      e[c] = p[c] + 0.99 * (q[c] - p[c]);
    }
    vtkNew<vtkIdList> cells;
    vol->FindCellsAlongLine(a, e, 0.0, cells);
    counts.push_back(crossedTets(mesh, cells, a, e));
  }
  std::sort(counts.begin(), counts.end());
  fewest = counts.empty() ? 0 : counts.front();
  median = counts.empty() ? 0 : counts[counts.size() / 2];
}
}

int main(int argc, char* argv[])
{
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i)
  {
    models.emplace_back(argv[i]);
  }
  if (models.empty())
  {
    models = { "bunny.obj", "skull.obj" };
  }
  std::printf("%-14s %-13s %10s %8s %8s %7s %8s %8s %8s %8s %10s %7s %5s %5s\n", "model",
    "M1 from", "shell tris", "tets", "points", "Steiner", "mesher s", "(cpu s)", "plain s",
    "(cpu s)", "plain tets", "min dih", "few x", "med x");
  for (const std::string& name : models)
  {
    const std::string path = name.find('/') == std::string::npos ? modelsDir() + "/" + name : name;
    vtkNew<vtkHexShellSurfaceReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* m0 = reader->GetOutput();
    if (m0->GetNumberOfCells() == 0)
    {
      std::printf("%-14s cannot be read (%s)\n", name.c_str(), path.c_str());
      continue;
    }
    double bounds[6];
    m0->GetBounds(bounds);
    const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    std::string how;
    double d = 0.01 * diag;
    auto shell = makeShell(m0, d, how);
    vtkNew<vtkShellTetMesher> mesher;
    mesher->SetInputData(shell);
    double t0 = now(), c0 = cpu();
    mesher->Update();
    double tMesher = now() - t0, cMesher = cpu() - c0;
    // A normal offset can self-intersect where the model is thin: halve it until it does not.
    while (mesher->GetOutput()->GetNumberOfCells() == 0 && how == "normal offset" && d > 1e-3 * diag)
    {
      d *= 0.5;
      shell = normalOffsetShell(m0, d, how);
      mesher->SetInputData(shell);
      t0 = now();
      c0 = cpu();
      mesher->Update();
      tMesher = now() - t0;
      cMesher = cpu() - c0;
    }
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    if (mesh->GetNumberOfCells() == 0)
    {
      std::printf("%-14s %-13s mesher failed\n", name.c_str(), how.c_str());
      continue;
    }
    if (how == "normal offset")
    {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "normal %.2g%%", 100.0 * d / diag);
      how = buf;
    }
    vtkFieldData* fd = mesh->GetFieldData();
    const double h = fd->GetArray("TargetEdgeLength")->GetTuple1(0);
    long long plainTets = 0;
    const double c1 = cpu();
    const double tPlain = plainTetGen(shell, h * h * h / (6.0 * std::sqrt(2.0)), plainTets);
    const double cPlain = cpu() - c1;
    int fewest = 0, median = 0;
    crossings(shell, mesh, fewest, median);
    std::printf("%-14s %-13s %10lld %8lld %8lld %7d %8.2f %8.2f %8.2f %8.2f %10lld %7.2f %5d %5d\n",
      name.c_str(), how.c_str(), static_cast<long long>(shell->GetNumberOfCells()),
      static_cast<long long>(mesh->GetNumberOfCells()),
      static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<int>(fd->GetArray("SteinerPointsAdded")->GetTuple1(0)), tMesher, cMesher, tPlain,
      cPlain, plainTets, fd->GetArray("MinimumDihedralAngle")->GetTuple1(0), fewest, median);
    std::fflush(stdout);
  }
  std::printf("(plain = one TetGen -pY call on the same input: the constrained Delaunay mesh alone, "
              "cavity included; few x / med x = fewest / median tets crossed from M0 to M1)\n");
  return 0;
}
