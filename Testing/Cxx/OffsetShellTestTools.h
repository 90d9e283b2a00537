// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Independent checks of a vtkOffsetShell output, shared by the TestOffsetShell* tests: split
// M0 / M1 by ShellBoundary, measure M1's distance to M0 with a separate locator, and its
// topology with hexshell::analyzeSurface.
#ifndef OffsetShellTestTools_h
#define OffsetShellTestTools_h

#include "common/SurfaceCheck.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkCellLocator.h"

#include <cmath>
#include <string>
#include <vector>

namespace offset_test
{
struct Split
{
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> m0, m1;
  std::vector<double> xyz1; // M1's points, compacted
  std::vector<hexshell::Triangle> m1c;
  std::vector<double> xyz0;
  std::vector<hexshell::Triangle> m0c;
};

inline void compact(const std::vector<double>& xyz, const std::vector<hexshell::Triangle>& tris,
  std::vector<double>& outXyz, std::vector<hexshell::Triangle>& outTris)
{
  std::vector<std::int64_t> id(xyz.size() / 3, -1);
  outXyz.clear();
  outTris.clear();
  for (auto t : tris)
  {
    for (auto& v : t)
    {
      if (id[v] < 0)
      {
        id[v] = static_cast<std::int64_t>(outXyz.size() / 3);
        outXyz.insert(outXyz.end(), &xyz[3 * v], &xyz[3 * v] + 3);
      }
      v = id[v];
    }
    outTris.push_back(t);
  }
}

inline bool split(vtkPolyData* out, Split& s)
{
  auto* sb = out->GetCellData()->GetArray("ShellBoundary");
  if (!sb || out->GetNumberOfPolys() != out->GetNumberOfCells())
  {
    return false;
  }
  s.xyz.resize(3 * out->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    out->GetPoint(i, &s.xyz[3 * i]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 3)
    {
      return false;
    }
    hexshell::Triangle t = { ids->GetId(0), ids->GetId(1), ids->GetId(2) };
    (sb->GetTuple1(c) == 0 ? s.m0 : s.m1).push_back(t);
  }
  compact(s.xyz, s.m1, s.xyz1, s.m1c);
  compact(s.xyz, s.m0, s.xyz0, s.m0c);
  return true;
}

struct Deviation
{
  double maxDev = 0, meanDev = 0; // fractions of |d|
  double minDist = 1e300;          // of M1 vertices, edge midpoints and centroids to M0
};

/// Distances of M1's vertices to M0 (unsigned, with a locator of M0's triangles), and the
/// smallest distance of any vertex, edge midpoint or centroid of M1 to M0.
inline Deviation deviation(vtkPolyData* out, const Split& s, double absD)
{
  vtkNew<vtkPolyData> m0;
  m0->SetPoints(out->GetPoints());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : s.m0)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  m0->SetPolys(polys);
  vtkNew<vtkCellLocator> loc;
  loc->SetDataSet(m0);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  Deviation d;
  const std::size_t n = s.xyz1.size() / 3;
  // An independent locator (VTK's octree) with a bounded search: M1 is within about |d| of M0.
  auto dist = [&](const double* p) {
    double c[3], d2, x[3] = { p[0], p[1], p[2] };
    vtkIdType cid;
    int sub;
    if (!loc->FindClosestPointWithinRadius(x, 2 * absD, c, cell, cid, sub, d2))
    {
      loc->FindClosestPoint(p, c, cell, cid, sub, d2);
    }
    return std::sqrt(d2);
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    const double r = dist(&s.xyz1[3 * i]);
    const double dev = std::abs(r - absD) / absD;
    d.maxDev = std::max(d.maxDev, dev);
    d.meanDev += dev;
    d.minDist = std::min(d.minDist, r);
  }
  d.meanDev /= n ? double(n) : 1.0;
  // Edge midpoints and centroids of every 4th triangle.
  for (std::size_t ti = 0; ti < s.m1c.size(); ti += 4)
  {
    const auto& t = s.m1c[ti];
    const double* P[3] = { &s.xyz1[3 * t[0]], &s.xyz1[3 * t[1]], &s.xyz1[3 * t[2]] };
    double q[3];
    for (int e = 0; e < 3; ++e)
    {
      for (int k = 0; k < 3; ++k)
      {
        q[k] = 0.5 * (P[e][k] + P[(e + 1) % 3][k]);
      }
      d.minDist = std::min(d.minDist, dist(q));
    }
    for (int k = 0; k < 3; ++k)
    {
      q[k] = (P[0][k] + P[1][k] + P[2][k]) / 3.0;
    }
    d.minDist = std::min(d.minDist, dist(q));
  }
  return d;
}

/// Collects the text of the error events of an algorithm.
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += data ? static_cast<const char*>(data) : "";
    ++this->Count;
  }
  std::string Text;
  int Count = 0;
};

/// The two triangles (a, b, c) and (a, c, d) of the quad a b c d.
inline void addQuad(vtkCellArray* cells, vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d)
{
  const vtkIdType t0[3] = { a, b, c };
  const vtkIdType t1[3] = { a, c, d };
  cells->InsertNextCell(3, t0);
  cells->InsertNextCell(3, t1);
}

/// A torus about z (radii R > r), n x m quads split in two, facing outward.
inline vtkSmartPointer<vtkPolyData> torus(double R, double r, int n = 48, int m = 24)
{
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      pts->InsertNextPoint((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  vtkNew<vtkCellArray> tris;
  auto id = [&](int i, int j) { return vtkIdType(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      addQuad(tris, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(tris);
  return pd;
}
}

#endif
