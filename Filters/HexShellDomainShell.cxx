// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellDomainShell.h"

#include "HexShellData.h"
#include "common/Vector3.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hexshell
{
namespace
{
std::string point3(const double* p)
{
  return "(" + formatNumber(p[0]) + ", " + formatNumber(p[1]) + ", " + formatNumber(p[2]) + ")";
}

DomainShape detectShape(vtkDataSet* ds, const std::vector<double>& domain)
{
  const double given = fieldValue(ds->GetFieldData(), "Domain");
  if (given == 0.0 || given == 1.0 || given == 2.0)
  {
    return static_cast<DomainShape>(static_cast<int>(given));
  }
  const std::size_t n = domain.size() / 3;
  bool sphere = true, cylinder = true;
  double zmax = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    zmax = std::max(zmax, std::abs(domain[3 * i + 2]));
  }
  for (std::size_t i = 0; i < n && (sphere || cylinder); ++i)
  {
    const double* p = &domain[3 * i];
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    sphere &= std::abs(std::sqrt(r * r + p[2] * p[2]) - 1.0) < 1e-9;
    cylinder &= std::abs(r - 1.0) < 1e-9 || (std::abs(std::abs(p[2]) - zmax) < 1e-9 && r < 1.0 + 1e-9);
  }
  return sphere ? DomainShape::Sphere : cylinder ? DomainShape::Cylinder : DomainShape::Polycube;
}
}

bool readDomainArrays(vtkDataSet* ds, const char* what, std::vector<double>& domain,
  std::vector<double>& level, std::string& why)
{
  const vtkIdType n = ds->GetNumberOfPoints();
  vtkDataArray* dc = ds->GetPointData()->GetArray("DomainCoordinates");
  vtkDataArray* f = ds->GetPointData()->GetArray("HarmonicField");
  if (!dc || dc->GetNumberOfComponents() != 3 || dc->GetNumberOfTuples() != n)
  {
    why = std::string(what) + " has no point data DomainCoordinates (3 components, one per "
      "point): give the hex mesh of Hex Shell Mesh or Shell Hex Sweep (with the polycube, "
      "sphere or cylinder domain), or data probed from it";
    return false;
  }
  if (!f || f->GetNumberOfComponents() != 1 || f->GetNumberOfTuples() != n)
  {
    why = std::string(what) + " has DomainCoordinates but no point data HarmonicField (1 "
      "component, one per point): the level of each point in the shell is needed with it";
    return false;
  }
  domain.resize(3 * static_cast<std::size_t>(n));
  level.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    dc->GetTuple(i, &domain[3 * static_cast<std::size_t>(i)]);
    level[static_cast<std::size_t>(i)] = f->GetComponent(i, 0);
  }
  return true;
}

const ShellCellLocator* ReferenceShell::inP(std::string& why)
{
  if (!this->builtP_)
  {
    const Result r = this->inP_.build(this->image, this->cells);
    if (!r.ok())
    {
      why = "P's image of the reference mesh: " + r.message;
      return nullptr;
    }
    this->builtP_ = true;
  }
  return &this->inP_;
}

const ShellCellLocator* ReferenceShell::inM(std::string& why)
{
  if (!this->builtM_)
  {
    const Result r = this->inM_.build(this->points, this->cells);
    if (!r.ok())
    {
      why = "the reference mesh: " + r.message;
      return nullptr;
    }
    this->builtM_ = true;
  }
  return &this->inM_;
}

bool setUpReferenceShell(vtkDataSet* ds, const char* what, double thicknessFraction,
  LevelDirectionChoice choice, ReferenceShell& ref, std::string& why)
{
  if (!ds || ds->GetNumberOfPoints() == 0)
  {
    why = std::string(what) + " is empty";
    return false;
  }
  if (!readDomainArrays(ds, what, ref.domain, ref.level, why))
  {
    return false;
  }
  const vtkIdType np = ds->GetNumberOfPoints();
  ref.points.resize(3 * static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    ds->GetPoint(i, &ref.points[3 * static_cast<std::size_t>(i)]);
  }

  // The volume cells (linear tets and hexes), and the 2D cells as candidate faces of P0.
  ref.cells = CellList();
  FaceList surface;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    const int type = ds->GetCellType(c);
    const bool volume = type == VTK_TETRA || type == VTK_HEXAHEDRON;
    const bool face = type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON;
    if (!volume && !face)
    {
      continue;
    }
    ds->GetCellPoints(c, ids);
    CellList& list = volume ? ref.cells : surface;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      list.nodes.push_back(ids->GetId(k));
    }
    list.offsets.push_back(static_cast<std::int64_t>(list.nodes.size()));
  }
  DomainShape shape = detectShape(ds, ref.domain);
  FaceList p0 = levelFaces(ref.cells, ref.level);
  ref.feet = p0;
  if (p0.size() == 0)
  {
    // A surface (M0, M1 or the shell's boundary): its faces on one level boundary.
    for (int side = 0; side < 2 && p0.size() == 0; ++side)
    {
      for (std::int64_t f = 0; f < surface.size(); ++f)
      {
        bool on = true;
        for (std::int64_t k = surface.offsets[f]; k < surface.offsets[f + 1]; ++k)
        {
          const double l = ref.level[static_cast<std::size_t>(surface.nodes[k])];
          on &= side == 0 ? l <= 1e-9 : l >= 1.0 - 1e-9;
        }
        if (on)
        {
          p0.nodes.insert(p0.nodes.end(), surface.nodes.begin() + surface.offsets[f],
            surface.nodes.begin() + surface.offsets[f + 1]);
          p0.offsets.push_back(static_cast<std::int64_t>(p0.nodes.size()));
        }
      }
    }
  }

  // h from the domain's extent; the direction: the one that keeps the cells' orientation.
  Result r = ref.shell.setUp(shape, ref.domain, p0, 1.0, 1);
  if (r.ok())
  {
    double h = thicknessFraction * ref.shell.diagonal();
    if (!(thicknessFraction > 0.0))
    {
      // Automatic: 5% of the diagonal; on a polycube at most half of P0's shortest face edge,
      // since next to a concave edge the faces moved by h overlap over a width h.
      h = 0.05 * ref.shell.diagonal();
      for (std::int64_t f = 0; shape == DomainShape::Polycube && f < p0.size(); ++f)
      {
        for (std::int64_t k = p0.offsets[f]; k < p0.offsets[f + 1]; ++k)
        {
          const std::int64_t a = p0.nodes[k], b = p0.nodes[k + 1 < p0.offsets[f + 1] ? k + 1 : p0.offsets[f]];
          const double e = std::sqrt(distance2(&ref.domain[3 * a], &ref.domain[3 * b]));
          h = e > 0.0 ? std::min(h, 0.5 * e) : h;
        }
      }
    }
    r = ref.shell.setUp(shape, ref.domain, p0, std::max(h, 1e-300), 1);
  }
  if (!r.ok())
  {
    why = std::string(what) + ": " + r.message +
      (shape == DomainShape::Polycube
          ? " (a polycube's faces come from the tets or hexes, or the polygons, whose points "
            "all have HarmonicField 0, or all 1)"
          : "");
    return false;
  }
  // P0's normal at each point once (a polycube's is a face search), then X = p0 + s h f n.
  std::vector<double> normals(ref.domain.size());
  for (std::size_t i = 0; i < ref.level.size(); ++i)
  {
    ref.shell.normal(&ref.domain[3 * i], &normals[3 * i]);
  }
  auto placeAll = [&]() {
    ref.image.resize(ref.domain.size());
    const double t = ref.shell.direction() * ref.shell.thickness();
    for (std::size_t i = 0; i < ref.level.size(); ++i)
    {
      for (int d = 0; d < 3; ++d)
      {
        ref.image[3 * i + d] = ref.domain[3 * i + d] + t * ref.level[i] * normals[3 * i + d];
      }
    }
  };
  placeAll();
  int direction = 1;
  const auto lv = std::minmax_element(ref.level.begin(), ref.level.end());
  const bool levelsVary = *lv.second - *lv.first > 1e-12;
  if (choice == LevelDirectionChoice::Outward || choice == LevelDirectionChoice::Inward)
  {
    direction = choice == LevelDirectionChoice::Outward ? 1 : -1;
    ref.directionSource = "as set";
  }
  else if (ref.cells.size() > 0 && levelsVary)
  {
    direction = orientationSign(ref.points, ref.image, ref.cells);
    ref.directionSource = "from the orientation of the cells";
  }
  else
  {
    const double recorded = fieldValue(ds->GetFieldData(), "DomainShellDirection");
    direction = recorded < 0 ? -1 : 1;
    ref.directionSource = std::isnan(recorded) ? "outward (no cells to orient by)"
                                               : "from field data DomainShellDirection";
  }
  ref.shell.setUp(shape, ref.domain, p0, ref.shell.thickness(), direction);
  placeAll();
  ref.inverted = ref.cells.size() > 0 ? countInvertedCells(ref.points, ref.image, ref.cells) : 0;
  return true;
}

void addDomainShellFieldData(const ReferenceShell& ref, vtkFieldData* fd)
{
  setFieldValue(fd, "DomainShellThickness", ref.shell.thickness());
  setFieldInt(fd, "DomainShellDirection", ref.shell.direction());
  setFieldInt(fd, "Domain", static_cast<int>(ref.shell.shape()));
  setFieldId(fd, "InvertedDomainCells", ref.inverted);
}

namespace
{
// Locates every point of out with loc (in M or in P's image of the reference) and moves it to
// the reference's `target` coordinates there (its points in M, or its image in P), adding the
// interpolated DomainCoordinates and HarmonicField (fromP: the exact inverse of the point's
// place in P where DomainShell::invert has one). False, with out untouched, if some point
// lies outside: their number, the first one's id and position.
bool relocatePoints(const ShellCellLocator& loc, const ReferenceShell& ref, const std::vector<double>& target,
  bool fromP, vtkPointSet* out, vtkIdType& outside, vtkIdType& first, double firstX[3])
{
  const vtkIdType n = out->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> domain, level;
  domain->SetName("DomainCoordinates");
  domain->SetNumberOfComponents(3);
  domain->SetNumberOfTuples(n);
  level->SetName("HarmonicField");
  level->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3], X[3], d[3], f;
    out->GetPoint(i, x);
    const CellLocation at = loc.locate(x);
    if (at.cell < 0)
    {
      if (outside++ == 0)
      {
        first = i;
        std::copy(x, x + 3, firstX);
      }
      continue;
    }
    loc.interpolate(at, target, 3, X);
    loc.interpolate(at, ref.domain, 3, d);
    loc.interpolate(at, ref.level, 1, &f);
    if (fromP)
    {
      // The point's own place in P (not the cell's interpolation of it), so that forward by
      // these arrays returns it where place() can.
      ref.shell.invert(x, d, f);
    }
    points->SetPoint(i, X);
    domain->SetTuple(i, d);
    level->SetValue(i, f);
  }
  if (outside > 0)
  {
    return false;
  }
  out->SetPoints(points);
  out->GetPointData()->AddArray(domain);
  out->GetPointData()->AddArray(level);
  return true;
}
}

bool mapPointsToShell(ReferenceShell& ref, vtkPointSet* out, std::string& why)
{
  const ShellCellLocator* loc = ref.inP(why);
  if (!loc)
  {
    return false;
  }
  vtkIdType outside = 0, first = -1;
  double firstX[3] = { 0, 0, 0 };
  if (!relocatePoints(*loc, ref, ref.points, true, out, outside, first, firstX))
  {
    std::ostringstream s;
    s << outside << " of " << out->GetNumberOfPoints() << " points lie outside the domain shell P (the image of the "
      << "reference mesh between P0 and P1, " << formatNumber(ref.shell.thickness())
      << " thick, " << (ref.shell.direction() > 0 ? "outward" : "inward")
      << " from P0); the first is point " << first << " at " << point3(firstX)
      << ". Place the geometry between P0 and P1 (levels 0 to 1), with the same DomainThickness";
    why = s.str();
    return false;
  }
  return true;
}

bool mapPointsToDomain(
  ReferenceShell& ref, vtkPointSet* out, bool useArrays, bool isReference, std::string& why)
{
  const vtkIdType n = out->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  std::vector<double> domain, level;
  std::string arraysWhy;
  if (useArrays && isReference)
  {
    // The reference itself: its places are known.
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->SetPoint(i, &ref.image[3 * static_cast<std::size_t>(i)]);
    }
    out->SetPoints(points);
    return true;
  }
  if (useArrays && readDomainArrays(out, "the input", domain, level, arraysWhy))
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      double X[3];
      ref.shell.place(&domain[3 * static_cast<std::size_t>(i)], level[static_cast<std::size_t>(i)], X);
      points->SetPoint(i, X);
    }
    out->SetPoints(points);
    return true;
  }
  const ShellCellLocator* loc = ref.inM(why);
  if (!loc)
  {
    return false;
  }
  vtkIdType outside = 0, first = -1;
  double firstX[3] = { 0, 0, 0 };
  if (!relocatePoints(*loc, ref, ref.image, false, out, outside, first, firstX))
  {
    std::ostringstream s;
    s << outside << " of " << out->GetNumberOfPoints() << " points lie outside the shell M (the reference mesh); the "
      << "first is point " << first << " at " << point3(firstX)
      << ". Map only points of the shell, or data that carries DomainCoordinates and "
         "HarmonicField";
    why = s.str();
    return false;
  }
  return true;
}

bool hasShellField(vtkDataSet* ds)
{
  const vtkIdType n = ds->GetNumberOfPoints();
  vtkDataArray* f = ds->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* g = ds->GetPointData()->GetArray("HarmonicGradient");
  if (!f || f->GetNumberOfComponents() != 1 || f->GetNumberOfTuples() != n || !g ||
    g->GetNumberOfComponents() != 3 || g->GetNumberOfTuples() != n || ds->GetNumberOfCells() == 0)
  {
    return false;
  }
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    if (ds->GetCellType(c) != VTK_TETRA)
    {
      return false;
    }
  }
  return true;
}

bool mapPointsByCurves(ReferenceShell& ref, vtkPointSet* out, bool keepPoints, CurveMapCounts& counts,
  std::string& why)
{
  // Phase 1: the reference's faces on the feet's level, in M, fanned into triangles, located in.
  const FaceList& faces = ref.feet;
  if (faces.size() == 0)
  {
    why = "the reference mesh has no tets or hexes with a face on level 0 or 1 (HarmonicField), "
          "where the integral curves end: give the whole hex mesh";
    return false;
  }
  const bool onM0 = ref.level[static_cast<std::size_t>(faces.nodes[0])] < 0.5;
  vtkNew<vtkPoints> refPoints;
  refPoints->SetDataTypeToDouble();
  refPoints->SetNumberOfPoints(static_cast<vtkIdType>(ref.level.size()));
  for (std::size_t i = 0; i < ref.level.size(); ++i)
  {
    refPoints->SetPoint(static_cast<vtkIdType>(i), &ref.points[3 * i]);
  }
  vtkNew<vtkCellArray> triangles;
  for (std::int64_t f = 0; f < faces.size(); ++f)
  {
    const std::int64_t* v = &faces.nodes[static_cast<std::size_t>(faces.offsets[f])];
    for (std::int64_t k = 1; k + 1 < faces.offsets[f + 1] - faces.offsets[f]; ++k)
    {
      const vtkIdType tri[3] = { v[0], v[k], v[k + 1] };
      triangles->InsertNextCell(3, tri);
    }
  }
  vtkNew<vtkPolyData> footSurface;
  footSurface->SetPoints(refPoints);
  footSurface->SetPolys(triangles);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(footSurface);
  locator->BuildLocator();

  // Phase 2: the curves, with the field turned so that they run up to the feet's level.
  vtkSmartPointer<vtkDataSet> field = out;
  if (onM0)
  {
    field = vtk::TakeSmartPointer(out->NewInstance());
    reverseShellField(out, field);
  }
  ShellTracer tracer;
  if (!buildShellTracer(field, tracer, why))
  {
    return false;
  }
  vtkDataArray* levelArray = out->GetPointData()->GetArray("HarmonicField");
  const vtkIdType n = out->GetNumberOfPoints();
  std::vector<double> feet(3 * static_cast<std::size_t>(n));
  std::vector<char> reached(static_cast<std::size_t>(n), 0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    const double top = 1.0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      const double f = levelArray->GetComponent(i, 0);
      double* foot = &feet[3 * static_cast<std::size_t>(i)];
      if ((onM0 ? f : 1.0 - f) <= 1e-12)
      {
        std::copy(x, x + 3, foot); // on the feet's boundary already
        reached[static_cast<std::size_t>(i)] = 1;
        continue;
      }
      LevelStatus status = LevelStatus::NotReached;
      tracer.levelPoints(x, StartHint::vertex(i), &top, 1, foot, &status);
      reached[static_cast<std::size_t>(i)] = status == LevelStatus::Ok ? 1 : 0;
    }
  });

  // Phase 3: each foot's DomainCoordinates on the reference's faces; the rest by location.
  const ShellCellLocator* inM = nullptr;
  vtkNew<vtkPoints> placed;
  placed->SetDataTypeToDouble();
  placed->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> domain;
  domain->SetName("DomainCoordinates");
  domain->SetNumberOfComponents(3);
  domain->SetNumberOfTuples(n);
  vtkIdType outside = 0, first = -1;
  counts = CurveMapCounts();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double d[3] = { 0, 0, 0 };
    if (reached[static_cast<std::size_t>(i)])
    {
      double closest[3], dist2 = 0.0, pcoords[3], weights[3];
      vtkIdType cellId = -1;
      int subId = 0;
      locator->FindClosestPoint(&feet[3 * static_cast<std::size_t>(i)], closest, cellId, subId, dist2);
      vtkCell* tri = footSurface->GetCell(cellId);
      double d2 = 0.0;
      tri->EvaluatePosition(closest, nullptr, subId, pcoords, d2, weights);
      for (int k = 0; k < 3; ++k)
      {
        const double* dk = &ref.domain[3 * static_cast<std::size_t>(tri->GetPointId(k))];
        for (int c = 0; c < 3; ++c)
        {
          d[c] += weights[k] * dk[c];
        }
      }
      ref.shell.project(d); // the foot's place is on P0, not on a chord of it
      counts.footDistanceMaximum = std::max(counts.footDistanceMaximum, std::sqrt(dist2));
      ++counts.traced;
    }
    else
    {
      if (!inM && !(inM = ref.inM(why)))
      {
        return false;
      }
      double x[3];
      out->GetPoint(i, x);
      const CellLocation at = inM->locate(x);
      if (at.cell < 0)
      {
        first = outside++ == 0 ? i : first;
        continue;
      }
      inM->interpolate(at, ref.domain, 3, d);
      ++counts.located;
    }
    double X[3];
    ref.shell.place(d, levelArray->GetComponent(i, 0), X);
    placed->SetPoint(i, X);
    domain->SetTuple(i, d);
  }
  if (outside > 0)
  {
    double x[3];
    out->GetPoint(first, x);
    std::ostringstream s;
    s << outside << " of " << n << " points have an integral curve that does not reach level "
      << (onM0 ? 0 : 1) << " and lie outside the reference mesh; the first is point " << first
      << " at " << point3(x) << ". Give the tet mesh of the reference's shell (Shell Harmonic "
      << "Field's output)";
    why = s.str();
    return false;
  }
  if (!keepPoints)
  {
    out->SetPoints(placed);
  }
  out->GetPointData()->AddArray(domain);
  return true;
}
}

