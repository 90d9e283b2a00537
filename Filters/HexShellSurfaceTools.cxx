// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellSurfaceTools.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>

namespace hexshell
{
bool polyDataToTriangles(vtkPolyData* pd, std::vector<double>& xyz, std::vector<Triangle>& tris,
  std::string& why)
{
  xyz.clear();
  tris.clear();
  if (!pd)
  {
    why = "no input";
    return false;
  }
  const vtkIdType nPts = pd->GetNumberOfPoints();
  xyz.resize(static_cast<std::size_t>(3 * nPts));
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    pd->GetPoint(i, &xyz[3 * i]);
  }
  std::ostringstream s;
  if (pd->GetNumberOfVerts() || pd->GetNumberOfLines() || pd->GetNumberOfStrips())
  {
    s << "it has " << pd->GetNumberOfVerts() << " vertex cells, " << pd->GetNumberOfLines()
      << " lines and " << pd->GetNumberOfStrips()
      << " triangle strips besides its polygons; give triangles only (vtkTriangleFilter)";
    why = s.str();
    return false;
  }
  tris.reserve(static_cast<std::size_t>(pd->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  vtkIdType nonTri = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      ++nonTri;
      continue;
    }
    tris.push_back({ ids[0], ids[1], ids[2] });
  }
  if (nonTri)
  {
    s << nonTri << " of its polygons are not triangles; triangulate it first (vtkTriangleFilter)";
    why = s.str();
    return false;
  }
  return true;
}

bool checkClosedSurface(vtkPolyData* pd, const std::string& what, SurfaceReport& report, std::string& why)
{
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  return checkClosedSurface(pd, what, report, why, xyz, tris);
}

bool checkClosedSurface(vtkPolyData* pd, const std::string& what, SurfaceReport& report,
  std::string& why, std::vector<double>& xyz, std::vector<Triangle>& tris)
{
  if (!pd || pd->GetNumberOfPoints() == 0 || pd->GetNumberOfCells() == 0)
  {
    why = what + " is empty: give a closed triangle surface.";
    return false;
  }
  if (pd->GetNumberOfPolys() == 0)
  {
    std::ostringstream s;
    s << what << " has no polygons (" << pd->GetNumberOfVerts() << " vertex cells, "
      << pd->GetNumberOfLines() << " lines): give a closed triangle surface.";
    why = s.str();
    return false;
  }
  std::string conv;
  if (!polyDataToTriangles(pd, xyz, tris, conv))
  {
    why = what + " is not a triangle surface: " + conv + ".";
    return false;
  }
  report = analyzeSurface(xyz, tris);
  if (!report.isValidClosedSurface())
  {
    why = what + " is not a valid closed surface. " + report.describeProblems();
    return false;
  }
  return true;
}

double meanEdgeLength(vtkDataSet* ds)
{
  if (!ds || ds->GetNumberOfCells() == 0)
  {
    return 0.0;
  }
  double sum = 0.0;
  long long count = 0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    ds->GetCell(c, cell);
    for (int e = 0; e < cell->GetNumberOfEdges(); ++e)
    {
      vtkCell* edge = cell->GetEdge(e);
      double a[3], b[3];
      ds->GetPoint(edge->GetPointId(0), a);
      ds->GetPoint(edge->GetPointId(1), b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}
}
