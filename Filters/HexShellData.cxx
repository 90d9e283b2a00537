// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellData.h"

#include "tracing/ShellTracer.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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

vtkSmartPointer<vtkUnstructuredGrid> hexGrid(
  vtkPoints* points, const std::vector<std::int64_t>& hexes)
{
  const vtkIdType nh = static_cast<vtkIdType>(hexes.size() / 8);
  vtkNew<vtkIdTypeArray> connectivity, offsets;
  connectivity->SetNumberOfTuples(8 * nh);
  std::copy(hexes.begin(), hexes.begin() + 8 * nh, connectivity->GetPointer(0));
  offsets->SetNumberOfTuples(nh + 1);
  for (vtkIdType h = 0; h <= nh; ++h)
  {
    offsets->SetValue(h, 8 * h);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfTuples(nh);
  types->FillValue(VTK_HEXAHEDRON);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(types, cells);
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> hexGrid(
  const std::vector<double>& xyz, const std::vector<std::int64_t>& hexes)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * static_cast<std::size_t>(i)]);
  }
  return hexGrid(points, hexes);
}

void tracerBoundaryTriangles(const ShellTracer& tracer, std::int64_t numberOfTets, int kind,
  std::vector<std::int64_t>& ids, vtkCellArray* cells)
{
  for (std::int64_t t = 0; t < numberOfTets; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (tracer.faceKind(t, i) == kind)
      {
        std::int64_t v[3];
        tracer.faceVertices(t, i, v);
        ids.insert(ids.end(), v, v + 3);
        if (cells)
        {
          const vtkIdType tri[3] = { v[0], v[1], v[2] };
          cells->InsertNextCell(3, tri);
        }
      }
    }
  }
}

bool buildShellTracer(
  vtkDataSet* mesh, ShellTracer& tracer, std::string& why, std::vector<double>* points)
{
  if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0)
  {
    why = "The mesh is empty: give the tetrahedral mesh of ShellHarmonicField.";
    return false;
  }
  const vtkIdType n = mesh->GetNumberOfPoints(), nc = mesh->GetNumberOfCells();
  vtkIdType nonTet = 0;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    nonTet += mesh->GetCellType(c) != VTK_TETRA;
  }
  if (nonTet)
  {
    std::ostringstream s;
    s << "The mesh has " << nonTet << " cells that are not tetrahedra (of " << nc
      << "): give a tetrahedral mesh (ShellTetMesh, or Tetrahedralize).";
    why = s.str();
    return false;
  }
  // An array of the wrong shape counts as absent.
  auto array = [](vtkDataArray* a, int components, vtkIdType tuples) -> vtkDataArray*
  {
    return a && a->GetNumberOfComponents() == components && a->GetNumberOfTuples() == tuples
      ? a
      : nullptr;
  };
  vtkDataArray* f = array(mesh->GetPointData()->GetArray("HarmonicField"), 1, n);
  vtkDataArray* vg = array(mesh->GetPointData()->GetArray("HarmonicGradient"), 3, n);
  vtkDataArray* cg = array(mesh->GetCellData()->GetArray("HarmonicGradient"), 3, nc);
  vtkDataArray* b = array(mesh->GetPointData()->GetArray("ShellBoundary"), 1, n);
  if (!f || !vg)
  {
    std::ostringstream s;
    s << "The mesh lacks " << (!f ? "point data HarmonicField (1 component)" : "")
      << (!f && !vg ? " and " : "") << (!vg ? "point data HarmonicGradient (3 components)" : "")
      << ": apply ShellHarmonicField to the tet mesh first.";
    why = s.str();
    return false;
  }

  std::vector<double> xyz(3 * n), field(n), vgrad(3 * n), cgrad;
  std::vector<std::int64_t> tets(4 * nc);
  std::vector<int> boundary;
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, &xyz[3 * i]);
    field[i] = f->GetComponent(i, 0);
    vg->GetTuple(i, &vgrad[3 * i]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
    {
      tets[4 * c + k] = ids->GetId(k);
    }
  }
  if (cg)
  {
    cgrad.resize(3 * nc);
    for (vtkIdType c = 0; c < nc; ++c)
    {
      cg->GetTuple(c, &cgrad[3 * c]);
    }
  }
  if (b)
  {
    boundary.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      boundary[i] = static_cast<int>(b->GetComponent(i, 0));
    }
  }
  TracerMesh m;
  m.points = xyz.data();
  m.numberOfPoints = n;
  m.tets = tets.data();
  m.numberOfTets = nc;
  m.field = field.data();
  m.vertexGradient = vgrad.data();
  m.cellGradient = cg ? cgrad.data() : nullptr;
  m.boundary = b ? boundary.data() : nullptr;
  const Result r = tracer.build(m);
  if (!r.ok())
  {
    why = "The tracer could not use the mesh: " + r.message + ".";
    return false;
  }
  if (points)
  {
    *points = std::move(xyz);
  }
  return true;
}

namespace
{
template <typename ArrayT, typename T>
void setOne(vtkFieldData* fd, const char* name, T value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}
}

void setFieldValue(vtkFieldData* fd, const char* name, double value)
{
  setOne<vtkDoubleArray>(fd, name, value);
}

void setFieldInt(vtkFieldData* fd, const char* name, int value)
{
  setOne<vtkIntArray>(fd, name, value);
}

void setFieldId(vtkFieldData* fd, const char* name, vtkIdType value)
{
  setOne<vtkIdTypeArray>(fd, name, value);
}

double fieldValue(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0)
                                         : std::numeric_limits<double>::quiet_NaN();
}

double fieldValue(vtkDataObject* d, const char* name)
{
  return d ? fieldValue(d->GetFieldData(), name) : std::numeric_limits<double>::quiet_NaN();
}

std::string vtkMessageText(const void* callData)
{
  std::string msg = callData ? static_cast<const char*>(callData) : "";
  const std::size_t p = msg.find("): ");
  if (p != std::string::npos)
  {
    msg = msg.substr(p + 3);
  }
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
  {
    msg.pop_back();
  }
  return msg;
}
}
