// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkShellTetMesher (TetGen) on the shells of the shared models (default: bunny
// and skull) at |d| = P% of the bounding-box diagonal (default 1%, inward; --both-signs adds
// outward), M1 from vtkOffsetShell. Per model and sign: the mesher's time with its defaults,
// the tet and point counts, the interior seeds used (InteriorSeeds), the Steiner points,
// the minimum dihedral angle, and the tets crossed from M0 to M1 (fewest / median / share of
// curves under 3) along three kinds of path:
//  - seg: the segment from an M0 vertex to its closest point on M1;
//  - curve: the integral curve of the harmonic field (vtkShellHarmonicField, then
//    vtkShellStreamTracer, RK4) from that vertex to M1, the path the hex sweep follows;
//  - tri: the integral curve from the centroid of an M0 triangle (the sweep starts curves
//    anywhere on M0, not only at its vertices).
// A path's count is the number of distinct tets that contain its points sampled every
// thickness / 64 (the ends excluded; Filters/HexShellTetCrossings.h, as in
// TestShellTetMesherModels), so a tet only grazed at an edge may be missed: the counts are
// lower bounds. Up to --paths N (default 1000) evenly spread M0 vertices (and as many
// triangles) are used. --worst K prints the K curves crossing the fewest tets, with the
// angle between the curve's chord and the closest-point segment, and the tets crossed.
// In the same run, the peer: one plain TetGen -pY call on the same input (the constrained
// Delaunay mesh alone, the floor of any TetGen-based mesher). --compare adds a row with
// InteriorSeeds off (TetGen's quality mesh alone, the mesher before the seeds). Times are wall
// clock: TetGen runs in a child process, so the process CPU time leaves it out.
//
// usage: bench_tetgen [--percent P] [--both-signs | --outward] [--compare] [--paths N] [model ...]
//        (models from $HEXSHELL_MODELS_DIR or ../shared/models)
#include "HexShellTetCrossings.h"
#include "tetmesh/TetGenInput.h"
#include "vtkHexShellSurfaceReader.h"
#include "vtkOffsetShell.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellStreamTracer.h"
#include "vtkShellTetMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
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
#include <cstring>
#include <string>
#include <vector>

namespace
{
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

/// One plain TetGen -pY call on the labelled triangles (the peer); returns the wall time.
double plainTetGen(vtkPolyData* shell, long long& tets)
{
  std::vector<double> xyz(3 * static_cast<std::size_t>(shell->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < shell->GetNumberOfPoints(); ++i)
  {
    shell->GetPoint(i, &xyz[3 * i]);
  }
  std::vector<hexshell::Triangle> tris(static_cast<std::size_t>(shell->GetNumberOfCells()));
  for (vtkIdType c = 0; c < shell->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType npts;
    shell->GetCellPoints(c, npts, ids);
    std::copy(ids, ids + 3, tris[c].begin());
  }
  tetgenio in, out;
  hexshell::fillTetGenInput(in, xyz, tris);
  char sw[] = "pYQ";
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

struct Stats
{
  int fewest = 0;
  int median = 0;
  double under3 = 0.0; ///< share of paths crossing fewer than 3 tets, in percent
  int paths = 0;
};

Stats summarize(std::vector<int> counts)
{
  Stats s;
  s.paths = static_cast<int>(counts.size());
  if (counts.empty())
  {
    return s;
  }
  std::sort(counts.begin(), counts.end());
  s.fewest = counts.front();
  s.median = counts[counts.size() / 2];
  s.under3 = 100.0 * static_cast<double>(std::count_if(counts.begin(), counts.end(),
                       [](int c) { return c < 3; })) /
    static_cast<double>(counts.size());
  return s;
}

/// Tets crossed along the segments M0 vertex -> closest point of M1 and along the integral
/// curves from the same vertices.
void crossings(vtkPolyData* shell, vtkUnstructuredGrid* mesh, double thickness, int maxPaths,
  Stats& seg, Stats& curve, Stats& centroid, double& tCurves, int worst)
{
  vtkDataArray* b = shell->GetCellData()->GetArray("ShellBoundary");
  vtkNew<vtkPolyData> m1;
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> m0Vertices, m0Triangles;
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
      m0Triangles.push_back(c);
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
  std::sort(m0Vertices.begin(), m0Vertices.end());
  std::vector<vtkIdType> chosen;
  const std::size_t stride =
    std::max<std::size_t>(1, m0Vertices.size() / static_cast<std::size_t>(maxPaths));
  for (std::size_t k = 0; k < m0Vertices.size(); k += stride)
  {
    chosen.push_back(m0Vertices[k]);
  }
  m1->SetPoints(shell->GetPoints());
  m1->SetPolys(polys);
  vtkNew<vtkStaticCellLocator> surf, vol;
  surf->SetDataSet(m1);
  surf->BuildLocator();
  vol->SetDataSet(mesh);
  vol->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  std::vector<vtkIdType> scratch;
  const double step = thickness / 64.0;

  std::vector<int> counts;
  std::vector<double> segDirection;
  for (vtkIdType v : chosen)
  {
    double p[3], q[3], d2;
    vtkIdType cid;
    int sub;
    shell->GetPoint(v, p);
    surf->FindClosestPoint(p, q, cell, cid, sub, d2);
    const std::vector<double> line{ p[0], p[1], p[2], q[0], q[1], q[2] };
    counts.push_back(hexshell::cellsAlongPolyline(line, vol, step, &scratch));
    double u[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
    vtkMath::Normalize(u);
    segDirection.insert(segDirection.end(), u, u + 3);
  }
  const std::vector<int> segCounts = counts;
  seg = summarize(counts);

  // Integral curves: harmonic field, then the tracer from the same vertices.
  const double t0 = now();
  vtkNew<vtkShellHarmonicField> harmonic;
  harmonic->SetInputData(mesh);
  harmonic->Update();
  vtkNew<vtkPoints> seedPoints;
  seedPoints->SetDataTypeToDouble();
  for (vtkIdType v : chosen)
  {
    seedPoints->InsertNextPoint(mesh->GetPoint(v));
  }
  // Curves from M0's triangle centroids too: the hex sweep starts curves anywhere on M0.
  const std::size_t triStride =
    std::max<std::size_t>(1, m0Triangles.size() / static_cast<std::size_t>(maxPaths));
  for (std::size_t k = 0; k < m0Triangles.size(); k += triStride)
  {
    double x[3];
    hexshell::cellCentroid(shell, m0Triangles[k], x);
    seedPoints->InsertNextPoint(x);
  }
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(seedPoints);
  vtkNew<vtkShellStreamTracer> tracer;
  tracer->SetInputConnection(0, harmonic->GetOutputPort());
  tracer->SetInputData(1, seeds);
  tracer->Update();
  vtkPolyData* curves = tracer->GetOutput();
  vtkDataArray* reason = curves->GetCellData()->GetArray("ReasonForTermination");
  counts.clear();
  std::vector<int> centroidCounts;
  int notReached = 0;
  struct Path
  {
    int count;
    vtkIdType curve;
  };
  std::vector<Path> paths;
  vtkDataArray* seedId = curves->GetCellData()->GetArray("SeedId");
  vtkDataArray* pb = mesh->GetPointData()->GetArray("ShellBoundary");
  for (vtkIdType c = 0; c < curves->GetNumberOfCells(); ++c)
  {
    if (!reason || reason->GetTuple1(c) != 1)
    {
      ++notReached;
      continue;
    }
    const int crossed = hexshell::cellsAlongCurve(curves, c, vol, step, &scratch);
    const vtkIdType sid = seedId ? static_cast<vtkIdType>(seedId->GetTuple1(c)) : c;
    paths.push_back({ crossed, c });
    if (sid >= static_cast<vtkIdType>(chosen.size()))
    {
      centroidCounts.push_back(crossed);
      continue;
    }
    counts.push_back(crossed);
  }
  curve = summarize(counts);
  centroid = summarize(centroidCounts);
  // --worst N: the curves crossing the fewest tets, with what lies along them.
  std::sort(paths.begin(), paths.end(),
    [](const Path& a, const Path& b) { return a.count < b.count; });
  for (int k = 0; k < worst && k < static_cast<int>(paths.size()); ++k)
  {
    const vtkIdType c = paths[k].curve;
    const int s = seedId ? static_cast<int>(seedId->GetTuple1(c)) : -1;
    const vtkIdType* ids;
    vtkIdType n;
    curves->GetCellPoints(c, n, ids);
    std::vector<double> line(3 * static_cast<std::size_t>(n));
    double length = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      curves->GetPoint(ids[i], &line[3 * i]);
      if (i)
      {
        length += std::sqrt(vtkMath::Distance2BetweenPoints(&line[3 * i - 3], &line[3 * i]));
      }
    }
    double dir[3] = { line[3 * n - 3] - line[0], line[3 * n - 2] - line[1],
      line[3 * n - 1] - line[2] };
    const double chord = vtkMath::Normalize(dir);
    const bool atVertex = s >= 0 && s < static_cast<int>(chosen.size());
    const double angle = atVertex
      ? vtkMath::DegreesFromRadians(std::acos(std::max(-1.0, std::min(1.0,
          vtkMath::Dot(dir, &segDirection[3 * static_cast<std::size_t>(s)])))))
      : -1.0;
    std::printf("  worst %d: %s %lld at (%.5f %.5f %.5f), %d tets (segment %d), curve "
                "length %.4g, chord %.4g, |d| %.4g, angle chord/segment %.1f deg\n",
      k, atVertex ? "vertex" : "centroid", atVertex ? static_cast<long long>(chosen[s]) : s,
      line[0], line[1], line[2], paths[k].count, atVertex ? segCounts[s] : -1, length, chord,
      thickness, angle);
    hexshell::cellsAlongPolyline(line, vol, step, &scratch);
    for (vtkIdType t : scratch)
    {
      vtkIdType np;
      const vtkIdType* tp;
      mesh->GetCellPoints(t, np, tp);
      std::printf("    tet %lld:", static_cast<long long>(t));
      for (int j = 0; j < 4; ++j)
      {
        double x[3];
        mesh->GetPoint(tp[j], x);
        std::printf(" %lld[%d](%.5f %.5f %.5f)", static_cast<long long>(tp[j]),
          pb ? static_cast<int>(pb->GetTuple1(tp[j])) : -9, x[0], x[1], x[2]);
      }
      std::printf("\n");
    }
  }
  tCurves = now() - t0;
  if (notReached)
  {
    std::printf("  (%d of %lld curves did not reach M1)\n", notReached,
      static_cast<long long>(curves->GetNumberOfCells()));
  }
}

double fieldValue(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  return a ? a->GetTuple1(0) : -1.0;
}
}

int main(int argc, char* argv[])
{
  std::vector<std::string> models;
  double percent = 1.0;
  bool bothSigns = false, outward = false, compare = false;
  int maxPaths = 1000;
  int worst = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--percent" && i + 1 < argc)
    {
      percent = std::atof(argv[++i]);
    }
    else if (a == "--both-signs")
    {
      bothSigns = true;
    }
    else if (a == "--outward")
    {
      outward = true;
    }
    else if (a == "--compare")
    {
      compare = true;
    }
    else if (a == "--paths" && i + 1 < argc)
    {
      maxPaths = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--worst" && i + 1 < argc)
    {
      worst = std::max(0, std::atoi(argv[++i]));
    }
    else if (a.rfind("--", 0) == 0)
    {
      std::printf("usage: bench_tetgen [--percent P] [--both-signs | --outward] [--compare] [--paths N] "
                  "[--worst N] [model ...]\n");
      return 1;
    }
    else
    {
      models.push_back(a);
    }
  }
  if (models.empty())
  {
    models = { "bunny.obj", "skull.obj" };
  }
  std::printf("%-17s %6s %-4s %8s %8s %8s %7s %7s %7s %7s %8s %6s %6s %7s %6s %9s %7s %9s %7s\n",
    "model", "d %", "seed", "M0 tris", "M1 tris", "tets", "points", "seeds", "Steiner", "mesh s",
    "plain s", "plain", "min", "seg x", "", "curve x", "", "tri x", "");
  std::printf("%-17s %6s %-4s %8s %8s %8s %7s %7s %7s %7s %8s %6s %6s %7s %6s %9s %7s %9s %7s\n", "", "",
    "", "", "", "", "", "", "", "", "", "ktets", "dih", "few/med", "<3 %", "few/med", "<3 %",
    "few/med", "<3 %");
  for (const std::string& name : models)
  {
    const std::string path = name.find('/') == std::string::npos ? modelsDir() + "/" + name : name;
    vtkNew<vtkHexShellSurfaceReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* m0 = reader->GetOutput();
    if (m0->GetNumberOfCells() == 0)
    {
      std::printf("%-17s cannot be read (%s)\n", name.c_str(), path.c_str());
      continue;
    }
    double bounds[6];
    m0->GetBounds(bounds);
    const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    std::vector<double> signs{ outward ? 1.0 : -1.0 };
    if (bothSigns)
    {
      signs = { -1.0, 1.0 };
    }
    for (double sign : signs)
    {
      const double d = sign * 0.01 * percent * diag;
      vtkNew<vtkOffsetShell> offset;
      offset->SetInputData(m0);
      offset->SetThickness(d);
      offset->SetThicknessUnitsToModelUnits();
      offset->Update();
      vtkPolyData* shell = offset->GetOutput();
      if (shell->GetNumberOfCells() == 0)
      {
        std::printf("%-17s %+6.2f OffsetShell failed\n", name.c_str(), sign * percent);
        continue;
      }
      vtkDataArray* sb = shell->GetCellData()->GetArray("ShellBoundary");
      vtkIdType m0Tris = 0;
      for (vtkIdType c = 0; c < shell->GetNumberOfCells(); ++c)
      {
        m0Tris += sb->GetTuple1(c) == 0 ? 1 : 0;
      }
      long long plainTets = 0;
      const double tPlain = plainTetGen(shell, plainTets);
      for (int refine = 1; refine >= (compare ? 0 : 1); --refine)
      {
        vtkNew<vtkShellTetMesher> mesher;
        mesher->SetInputData(shell);
        mesher->SetInteriorSeeds(refine != 0);
        const double t0 = now();
        mesher->Update();
        const double tMesher = now() - t0;
        vtkUnstructuredGrid* mesh = mesher->GetOutput();
        if (mesh->GetNumberOfCells() == 0)
        {
          std::printf("%-17s %+6.2f %-4s mesher failed\n", name.c_str(), sign * percent,
            refine ? "on" : "off");
          continue;
        }
        vtkFieldData* fd = mesh->GetFieldData();
        Stats seg, curve, centroid;
        double tCurves = 0.0;
        crossings(shell, mesh, std::fabs(d), maxPaths, seg, curve, centroid, tCurves, worst);
        char segText[32], curveText[32], centroidText[32];
        std::snprintf(centroidText, sizeof(centroidText), "%d/%d", centroid.fewest, centroid.median);
        std::snprintf(segText, sizeof(segText), "%d/%d", seg.fewest, seg.median);
        std::snprintf(curveText, sizeof(curveText), "%d/%d", curve.fewest, curve.median);
        std::printf("%-17s %+6.2f %-4s %8lld %8lld %8lld %7lld %7.0f %7.0f %7.2f %8.2f %6.0f "
                    "%6.2f %7s %6.1f %9s %7.1f %9s %7.1f\n",
          name.c_str(), sign * percent, refine ? "on" : "off", static_cast<long long>(m0Tris),
          static_cast<long long>(shell->GetNumberOfCells() - m0Tris),
          static_cast<long long>(mesh->GetNumberOfCells()),
          static_cast<long long>(mesh->GetNumberOfPoints()),
          fieldValue(fd, "InteriorSeedsUsed"), fieldValue(fd, "SteinerPointsAdded") + std::max(0.0, fieldValue(fd, "SpanningTetsSplit")) + std::max(0.0, fieldValue(fd, "CrossingFacesSplit")), tMesher,
          tPlain, plainTets / 1000.0, fieldValue(fd, "MinimumDihedralAngle"), segText,
          seg.under3, curveText, curve.under3, centroidText, centroid.under3);
        std::fflush(stdout);
        (void)tCurves;
      }
    }
  }
  std::printf("(seed = InteriorSeeds; seeds = seeds kept in the mesh; Steiner = face centroids "
              "splitting same-boundary tets; plain = one "
              "TetGen -pY call on the same input: the constrained Delaunay mesh alone, cavity "
              "included; seg x / curve x = fewest/median distinct tets containing the points of "
              "the segment M0 vertex -> closest point of M1 / of the integral curve, sampled "
              "every |d|/64; tri x = the same for the curves from M0 triangle centroids; <3 %% = share of paths crossing fewer than 3 tets)\n");
  return 0;
}
