// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellData.h"

#include "common/Abort.h"
#include "quadmesh/SphereQuadMesh.h"
#include "tracing/ShellTracer.h"
#include "vtkAlgorithm.h"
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
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolygon.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <numeric>
#include <unordered_map>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hexshell
{
namespace
{
/// Faces as flat corner lists: face f is conn[offsets[f] .. offsets[f + 1]), made from input
/// cell source[f].
struct Faces
{
  std::vector<vtkIdType> conn;
  std::vector<vtkIdType> offsets{ 0 };
  std::vector<vtkIdType> source;
  std::size_t size() const { return source.size(); }
  void add(const vtkIdType* ids, vtkIdType n, vtkIdType cell)
  {
    conn.insert(conn.end(), ids, ids + n);
    offsets.push_back(static_cast<vtkIdType>(conn.size()));
    source.push_back(cell);
  }
};

double distance2(vtkPoints* pts, vtkIdType a, vtkIdType b)
{
  double p[3], q[3];
  pts->GetPoint(a, p);
  pts->GetPoint(b, q);
  return vtkMath::Distance2BetweenPoints(p, q);
}

/// Split polygon `ids` (n >= 4 corners) of cell `cell` into triangles appended to `faces`.
void triangulatePolygon(vtkPoints* pts, const vtkIdType* ids, vtkIdType n, vtkIdType cell,
  Faces& faces, vtkPolygon* polygon, vtkIdList* local)
{
  if (n == 4)
  {
    // The shorter diagonal; 0-2 where both are equal, so the choice depends on geometry only.
    const bool d02 = distance2(pts, ids[0], ids[2]) <= distance2(pts, ids[1], ids[3]);
    const vtkIdType a[3] = { ids[0], ids[1], ids[2] }, b[3] = { ids[0], ids[2], ids[3] };
    const vtkIdType c[3] = { ids[0], ids[1], ids[3] }, d[3] = { ids[1], ids[2], ids[3] };
    faces.add(d02 ? a : c, 3, cell);
    faces.add(d02 ? b : d, 3, cell);
    return;
  }
  polygon->GetPointIds()->SetNumberOfIds(n);
  polygon->GetPoints()->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    polygon->GetPointIds()->SetId(i, ids[i]);
    polygon->GetPoints()->SetPoint(i, pts->GetPoint(ids[i]));
  }
  local->Reset();
  if (polygon->Triangulate(local) && local->GetNumberOfIds() == 3 * (n - 2))
  {
    for (vtkIdType t = 0; t < n - 2; ++t)
    {
      const vtkIdType tri[3] = { ids[local->GetId(3 * t)], ids[local->GetId(3 * t + 1)],
        ids[local->GetId(3 * t + 2)] };
      faces.add(tri, 3, cell);
    }
    return;
  }
  for (vtkIdType t = 1; t + 1 < n; ++t) // a polygon the ear cut cannot split: a fan
  {
    const vtkIdType tri[3] = { ids[0], ids[t], ids[t + 1] };
    faces.add(tri, 3, cell);
  }
}

/// The polygons and strips of `in` as faces (triangles where `triangulate`); false with `why`
/// on a point id out of range.
bool collectFaces(vtkPolyData* in, bool triangulate, Faces& faces,
  hexshell::SurfacePreparation& report, std::string& why)
{
  const vtkIdType nPts = in->GetNumberOfPoints();
  const vtkIdType polyBase = in->GetNumberOfVerts() + in->GetNumberOfLines();
  const vtkIdType stripBase = polyBase + in->GetNumberOfPolys();
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> local;
  for (int kind = 0; kind < 2; ++kind)
  {
    vtkCellArray* cells = kind == 0 ? in->GetPolys() : in->GetStrips();
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    vtkIdType index = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index)
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (ids[i] < 0 || ids[i] >= nPts)
        {
          std::ostringstream s;
          s << "a cell refers to point " << ids[i] << ", which does not exist (" << nPts
            << " points)";
          why = s.str();
          return false;
        }
      }
      const vtkIdType cell = (kind == 0 ? polyBase : stripBase) + index;
      if (n < 3)
      {
        ++report.degenerateCells;
      }
      else if (kind == 1)
      {
        for (vtkIdType t = 0; t + 2 < n; ++t) // a strip's triangles alternate orientation
        {
          const vtkIdType tri[3] = { ids[t + (t % 2)], ids[t + 1 - (t % 2)], ids[t + 2] };
          faces.add(tri, 3, cell);
        }
        report.triangulatedPolygons += n > 3;
      }
      else if (n == 3 || !triangulate)
      {
        faces.add(ids, n, cell);
      }
      else
      {
        triangulatePolygon(in->GetPoints(), ids, n, cell, faces, polygon, local);
        ++report.triangulatedPolygons;
      }
    }
  }
  return true;
}

/// Faces with their corners mapped through `rep`, repeated consecutive corners removed and
/// faces left with fewer than 3 corners dropped (counted in `degenerate`).
Faces remapFaces(const Faces& in, const std::vector<vtkIdType>& rep, vtkIdType& degenerate)
{
  Faces out;
  std::vector<vtkIdType> f;
  for (std::size_t i = 0; i < in.size(); ++i)
  {
    f.clear();
    for (vtkIdType k = in.offsets[i]; k < in.offsets[i + 1]; ++k)
    {
      const vtkIdType v = rep[in.conn[k]];
      if (f.empty() || f.back() != v)
      {
        f.push_back(v);
      }
    }
    while (f.size() > 1 && f.front() == f.back())
    {
      f.pop_back();
    }
    std::vector<vtkIdType> sorted(f);
    std::sort(sorted.begin(), sorted.end());
    if (f.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      ++degenerate;
      continue;
    }
    out.add(f.data(), static_cast<vtkIdType>(f.size()), in.source[i]);
  }
  return out;
}

/// Edges used by one face only and by three or more.
void countEdges(const Faces& faces, vtkIdType& boundary, vtkIdType& nonManifold,
  std::vector<std::pair<vtkIdType, vtkIdType>>* boundaryEdges = nullptr)
{
  std::vector<std::pair<vtkIdType, vtkIdType>> e;
  e.reserve(faces.conn.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    const vtkIdType b = faces.offsets[i], n = faces.offsets[i + 1] - b;
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType u = faces.conn[b + k], v = faces.conn[b + (k + 1) % n];
      e.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  std::sort(e.begin(), e.end());
  boundary = nonManifold = 0;
  for (std::size_t i = 0; i < e.size();)
  {
    std::size_t j = i;
    while (j < e.size() && e[j] == e[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      ++boundary;
      if (boundaryEdges)
      {
        boundaryEdges->push_back(e[i]);
      }
    }
    nonManifold += j - i > 2;
    i = j;
  }
}

/**
 * Greedy clusters of the points `order` (used points, sorted by (x, y, z, id)) within `tol`:
 * each point joins the first earlier cluster centre within `tol`, else starts a cluster. The
 * result maps every point id to its centre's id; as the order is geometric, so is the result.
 */
std::vector<vtkIdType> clusterPoints(
  vtkPoints* pts, const std::vector<vtkIdType>& order, double tol, vtkIdType nPts)
{
  std::vector<vtkIdType> rep(static_cast<std::size_t>(nPts), -1);
  if (tol <= 0) // exact: equal points are adjacent in `order`
  {
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      const bool same = i > 0 && distance2(pts, order[i - 1], order[i]) == 0.0;
      rep[order[i]] = same ? rep[order[i - 1]] : order[i];
    }
    return rep;
  }
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash
  {
    std::size_t operator()(const Key& k) const
    {
      return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<Key, std::vector<std::size_t>, KeyHash> grid;
  const double tol2 = tol * tol;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    double p[3];
    pts->GetPoint(order[i], p);
    Key key;
    for (int k = 0; k < 3; ++k)
    {
      key[k] = static_cast<std::int64_t>(std::floor(p[k] / tol));
    }
    std::size_t best = order.size();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          const auto cell = grid.find({ key[0] + dx, key[1] + dy, key[2] + dz });
          if (cell == grid.end())
          {
            continue;
          }
          for (std::size_t c : cell->second)
          {
            if (c < best && distance2(pts, order[c], order[i]) <= tol2)
            {
              best = c;
            }
          }
        }
    if (best == order.size())
    {
      grid[key].push_back(i);
      rep[order[i]] = order[i];
    }
    else
    {
      rep[order[i]] = order[best];
    }
  }
  return rep;
}

struct Loop
{
  vtkIdType edges = 0;
  double centre[3] = { 0, 0, 0 };
  double size = 0.0;
};

/// The boundary loops (connected sets of boundary edges), largest first.
std::vector<Loop> boundaryLoops(
  const std::vector<double>& xyz, const std::vector<std::pair<vtkIdType, vtkIdType>>& edges)
{
  std::map<vtkIdType, vtkIdType> parent;
  std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  for (const auto& e : edges)
  {
    parent.emplace(e.first, e.first);
    parent.emplace(e.second, e.second);
    parent[find(e.first)] = find(e.second);
  }
  std::map<vtkIdType, std::vector<vtkIdType>> members;
  std::map<vtkIdType, vtkIdType> edgeCount;
  for (const auto& p : parent)
  {
    members[find(p.first)].push_back(p.first);
  }
  for (const auto& e : edges)
  {
    ++edgeCount[find(e.first)];
  }
  std::vector<Loop> loops;
  for (const auto& m : members)
  {
    Loop l;
    l.edges = edgeCount[m.first];
    double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
    for (vtkIdType v : m.second)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double x = xyz[3 * v + k];
        l.centre[k] += x / static_cast<double>(m.second.size());
        lo[k] = std::min(lo[k], x);
        hi[k] = std::max(hi[k], x);
      }
    }
    l.size = std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi));
    loops.push_back(l);
  }
  std::stable_sort(
    loops.begin(), loops.end(), [](const Loop& a, const Loop& b) { return a.size > b.size; });
  return loops;
}

std::string holesText(const std::vector<double>& xyz,
  const std::vector<std::pair<vtkIdType, vtkIdType>>& edges, int* holes = nullptr)
{
  const std::vector<Loop> loops = boundaryLoops(xyz, edges);
  if (holes)
  {
    *holes = static_cast<int>(loops.size());
  }
  std::ostringstream s;
  s.precision(6);
  s << "The surface is open: " << loops.size() << (loops.size() == 1 ? " hole" : " holes")
    << " (boundary loops; " << edges.size() << " edges belong to one face only)";
  const std::size_t shown = loops.size() <= 3 ? loops.size() : 1;
  for (std::size_t i = 0; i < shown; ++i)
  {
    const Loop& l = loops[i];
    s << (i == 0 ? (shown == loops.size() ? ": " : ": the largest ") : "; ") << "one of "
      << l.edges << " edges centred at (" << l.centre[0] << ", " << l.centre[1] << ", "
      << l.centre[2] << "), " << l.size << " across";
  }
  s << ".";
  return s.str();
}

/// Where 1e-4 or 1e-3 of the diagonal would close the surface (closing tolerance), else 0.
double closingTolerance(vtkPoints* pts, const std::vector<vtkIdType>& order, const Faces& faces,
  double diagonal, vtkIdType nPts)
{
  for (double rel : { 1e-4, 1e-3 })
  {
    vtkIdType degenerate = 0, open = 0, nonManifold = 0;
    const Faces merged = remapFaces(faces, clusterPoints(pts, order, rel * diagonal, nPts), degenerate);
    countEdges(merged, open, nonManifold);
    if (open == 0 && nonManifold == 0 && merged.size() > 0)
    {
      return rel;
    }
  }
  return 0.0;
}

/// The output: `faces` (in the input's order) over the points they use, numbered by first use
/// (canonical) or in the input's relative order, with point and cell data carried along.
void buildOutput(vtkPolyData* in, const Faces& faces, const std::vector<vtkIdType>& order,
  bool canonical, vtkPolyData* out, std::vector<vtkIdType>& sourceCells)
{
  const vtkIdType nPts = in->GetNumberOfPoints();
  std::vector<char> used(static_cast<std::size_t>(nPts), 0);
  for (vtkIdType v : faces.conn)
  {
    used[v] = 1;
  }
  std::vector<vtkIdType> kept; // input ids of the output points, in output order
  if (canonical)
  {
    // In the order of first use by the faces, as vtkCleanPolyData numbers merged points: the
    // numbering of the input's points then does not matter, and a file read by any reader
    // (one that repeats each corner, or one that shares them) gives the same surface.
    std::vector<char> seen(static_cast<std::size_t>(nPts), 0);
    for (vtkIdType v : faces.conn)
    {
      if (!seen[v])
      {
        seen[v] = 1;
        kept.push_back(v);
      }
    }
  }
  else
  {
    for (vtkIdType v = 0; v < nPts; ++v)
    {
      if (used[v])
      {
        kept.push_back(v);
      }
    }
  }
  std::vector<vtkIdType> newId(static_cast<std::size_t>(nPts), -1);
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    newId[kept[i]] = static_cast<vtkIdType>(i);
  }
  // Faces in output ids.
  std::vector<std::vector<vtkIdType>> f(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    for (vtkIdType k = faces.offsets[i]; k < faces.offsets[i + 1]; ++k)
    {
      f[i].push_back(newId[faces.conn[k]]);
    }
  }
  std::vector<std::size_t> faceOrder(faces.size());
  std::iota(faceOrder.begin(), faceOrder.end(), 0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(kept.size()));
  out->GetPointData()->CopyAllocate(in->GetPointData(), static_cast<vtkIdType>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), in->GetPoint(kept[i]));
    out->GetPointData()->CopyData(in->GetPointData(), kept[i], static_cast<vtkIdType>(i));
  }
  vtkNew<vtkCellArray> polys;
  const bool cellData = in->GetCellData()->GetNumberOfTuples() == in->GetNumberOfCells();
  if (cellData)
  {
    out->GetCellData()->CopyAllocate(in->GetCellData(), static_cast<vtkIdType>(faces.size()));
  }
  for (std::size_t j = 0; j < faceOrder.size(); ++j)
  {
    const std::size_t i = faceOrder[j];
    polys->InsertNextCell(static_cast<vtkIdType>(f[i].size()), f[i].data());
    sourceCells.push_back(faces.source[i]);
    if (cellData)
    {
      out->GetCellData()->CopyData(in->GetCellData(), faces.source[i], static_cast<vtkIdType>(j));
    }
  }
  out->SetPoints(points);
  out->SetPolys(polys);
}

/// The field data of `out`: the input's, with the preparation's counts added.
void addPreparationFields(vtkPolyData* in, vtkPolyData* out, const hexshell::SurfacePreparation& r)
{
  auto prior = [&](const char* name) {
    const double v = hexshell::fieldValue(in, name);
    return std::isfinite(v) ? v : 0.0;
  };
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(in->GetFieldData());
  hexshell::setFieldId(fd, "MergedPoints", static_cast<vtkIdType>(prior("MergedPoints")) + r.mergedPoints);
  hexshell::setFieldId(fd, "TriangulatedPolygons",
    static_cast<vtkIdType>(prior("TriangulatedPolygons")) + r.triangulatedPolygons);
  hexshell::setFieldValue(fd, "MergeTolerance", std::max(prior("MergeTolerance"), r.mergeTolerance));
  out->SetFieldData(fd);
}

/// The used points of `in`, sorted by (x, y, z, id); false with `why` on non-finite ones.
bool sortUsedPoints(vtkPolyData* in, const Faces& faces, std::vector<vtkIdType>& order,
  double& diagonal, std::string& why)
{
  const vtkIdType nPts = in->GetNumberOfPoints();
  std::vector<char> used(static_cast<std::size_t>(nPts), 0);
  for (vtkIdType v : faces.conn)
  {
    used[v] = 1;
  }
  std::vector<double> xyz(3 * static_cast<std::size_t>(nPts));
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    if (!used[i])
    {
      continue;
    }
    in->GetPoint(i, &xyz[3 * i]);
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(xyz[3 * i + k]))
      {
        std::ostringstream s;
        s << "it has NaN or infinite coordinates (point " << i << " first): fix or remove those points";
        why = s.str();
        return false;
      }
      lo[k] = std::min(lo[k], xyz[3 * i + k]);
      hi[k] = std::max(hi[k], xyz[3 * i + k]);
    }
    order.push_back(i);
  }
  diagonal = order.empty() ? 0.0 : std::sqrt(vtkMath::Distance2BetweenPoints(lo, hi));
  std::sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) {
    for (int k = 0; k < 3; ++k)
    {
      if (xyz[3 * a + k] != xyz[3 * b + k])
      {
        return xyz[3 * a + k] < xyz[3 * b + k];
      }
    }
    return a < b;
  });
  return true;
}

vtkIdType countMerged(const std::vector<vtkIdType>& order, const std::vector<vtkIdType>& rep)
{
  vtkIdType merged = 0;
  for (vtkIdType v : order)
  {
    merged += rep[v] != v;
  }
  return merged;
}
}

bool prepareSurface(vtkPolyData* in, vtkPolyData* out, SurfacePreparation& report,
  std::string& why, const SurfacePreparationOptions& options)
{
  report = SurfacePreparation();
  out->Initialize();
  const std::string& what = options.what;
  if (!in || in->GetNumberOfPoints() == 0 || in->GetNumberOfCells() == 0)
  {
    why = what + " is empty: give a closed triangle surface.";
    return false;
  }
  if (in->GetNumberOfPolys() == 0 && in->GetNumberOfStrips() == 0)
  {
    std::ostringstream s;
    s << what << " has no polygons (" << in->GetNumberOfVerts() << " vertex cells, "
      << in->GetNumberOfLines() << " lines): give a closed triangle surface.";
    why = s.str();
    return false;
  }
  // Phase 1: faces, and the used points in (x, y, z) order.
  report.droppedCells = in->GetNumberOfVerts() + in->GetNumberOfLines();
  Faces faces;
  std::vector<vtkIdType> order;
  double diagonal = 0.0;
  if (!collectFaces(in, options.triangulate, faces, report, why) ||
    !sortUsedPoints(in, faces, order, diagonal, why))
  {
    why = what + " cannot be used: " + why + ".";
    return false;
  }
  // Phase 2: exact merge; where still open, a merge within a tolerance that closes it.
  const vtkIdType nPts = in->GetNumberOfPoints();
  vtkPoints* pts = in->GetPoints();
  std::vector<vtkIdType> rep = clusterPoints(pts, order, 0.0, nPts);
  vtkIdType degenerate = 0, nonManifold = 0;
  Faces merged = remapFaces(faces, rep, degenerate);
  countEdges(merged, report.boundaryEdges, nonManifold);
  if (report.boundaryEdges > 0)
  {
    for (double rel : { 1e-6, 1e-5 })
    {
      vtkIdType d = 0, open = 0, nm = 0;
      std::vector<vtkIdType> r = clusterPoints(pts, order, rel * diagonal, nPts);
      Faces m = remapFaces(faces, r, d);
      countEdges(m, open, nm);
      if (open == 0 && nm == 0 && m.size() > 0)
      {
        rep.swap(r);
        merged = std::move(m);
        degenerate = d;
        report.boundaryEdges = 0;
        report.mergeTolerance = rel * diagonal;
        report.relativeTolerance = rel;
        break;
      }
    }
  }
  report.degenerateCells += degenerate;
  report.mergedPoints = countMerged(order, rep);
  report.unusedPoints = nPts - static_cast<vtkIdType>(order.size());
  if (merged.size() == 0)
  {
    why = what + " has no face left after merging coincident points (every face is degenerate).";
    return false;
  }
  // Phase 3: open surfaces, with where their holes are.
  if (report.boundaryEdges > 0)
  {
    std::vector<std::pair<vtkIdType, vtkIdType>> edges;
    vtkIdType open = 0;
    countEdges(merged, open, nonManifold, &edges);
    std::vector<double> xyz(3 * static_cast<std::size_t>(nPts));
    for (vtkIdType v : order)
    {
      pts->GetPoint(v, &xyz[3 * v]);
    }
    std::string text = holesText(xyz, edges, &report.holes);
    if (options.requireClosed)
    {
      const double rel = closingTolerance(pts, order, faces, diagonal, nPts);
      std::ostringstream s;
      s << what << " is open: " << text.substr(text.find(": ") + 2);
      if (rel > 0)
      {
        s << " Merging points closer than " << rel * diagonal << " (" << rel
          << " of the bounding-box diagonal) would close it: if those gaps are not meant, merge "
             "them first (vtkCleanPolyData with that absolute tolerance).";
      }
      else
      {
        s << " Close its holes (for example with a hole-filling tool) so that it bounds a solid.";
      }
      why = s.str();
      return false;
    }
  }
  // Phase 4: the output, with what was done.
  buildOutput(in, merged, order, options.canonicalOrder, out, report.sourceCells);
  addPreparationFields(in, out, report);
  std::ostringstream note;
  if (report.droppedCells)
  {
    note << what << ": " << report.droppedCells
         << " vertex and line cells are ignored (only its polygons make the surface).";
  }
  if (report.mergeTolerance > 0)
  {
    note << (note.tellp() > 0 ? " " : "") << what << " was open; merging " << report.mergedPoints
         << " points closer than " << report.mergeTolerance << " (" << report.relativeTolerance
         << " of the bounding-box diagonal) closed it.";
  }
  report.note = note.str();
  return true;
}

std::string describeHoles(const std::vector<double>& xyz, const std::vector<Triangle>& tris)
{
  Faces faces;
  for (const Triangle& t : tris)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    faces.add(ids, 3, 0);
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType open = 0, nonManifold = 0;
  countEdges(faces, open, nonManifold, &edges);
  return edges.empty() ? std::string() : holesText(xyz, edges);
}

PreparedInput::PreparedInput(vtkObject* owner, vtkDataObject* output)
  : Owner(owner)
  , Output(output)
{
}

PreparedInput::~PreparedInput()
{
  if (!this->Surface || !this->Output ||
    this->Output->GetNumberOfElements(vtkDataObject::POINT) == 0)
  {
    return;
  }
  // Ids of the prepared faces that the filter wrote (SurfaceCellId) name the input's cells.
  if (vtkDataSet* ds = vtkDataSet::SafeDownCast(this->Output))
  {
    vtkDataArray* ids = ds->GetPointData()->GetArray("SurfaceCellId");
    const vtkIdType n = static_cast<vtkIdType>(this->Report.sourceCells.size());
    for (vtkIdType i = 0; ids && ids->GetNumberOfComponents() == 1 && i < ids->GetNumberOfTuples(); ++i)
    {
      const vtkIdType v = static_cast<vtkIdType>(ids->GetTuple1(i));
      if (v >= 0 && v < n)
      {
        ids->SetTuple1(i, static_cast<double>(this->Report.sourceCells[v]));
      }
    }
  }
  vtkFieldData* from = this->Surface->GetFieldData();
  vtkFieldData* to = this->Output->GetFieldData();
  for (const char* name : { "MergedPoints", "MergeTolerance", "TriangulatedPolygons" })
  {
    if (vtkAbstractArray* a = from->GetAbstractArray(name))
    {
      to->RemoveArray(name);
      to->AddArray(a);
    }
  }
}

bool PreparedInput::prepare(
  vtkPolyData* in, std::string& why, const SurfacePreparationOptions& options)
{
  this->Surface = vtkSmartPointer<vtkPolyData>::New();
  if (!prepareSurface(in, this->Surface, this->Report, why, options))
  {
    this->Surface = nullptr;
    return false;
  }
  if (!this->Report.note.empty() && this->Owner)
  {
    vtkWarningWithObjectMacro(this->Owner, << this->Report.note);
  }
  return true;
}

vtkPolyData* PreparedInput::surface() const
{
  return this->Surface;
}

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
    std::string problems = report.describeProblems();
    const std::size_t open = problems.find("The surface is open:");
    const std::size_t end = problems.find("bounds a solid.", open);
    if (open != std::string::npos && end != std::string::npos)
    {
      problems.replace(open, end + 15 - open,
        describeHoles(xyz, tris) +
          " Close its holes (for example with a hole-filling tool) so that it bounds a solid.");
    }
    why = what + " is not a valid closed surface. " + problems;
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

bool reverseShellField(vtkDataSet* tets, vtkDataSet* out)
{
  vtkDataArray* f = tets->GetPointData()->GetArray("HarmonicField");
  if (!f)
  {
    return false;
  }
  out->ShallowCopy(tets);
  auto replace = [](vtkDataSetAttributes* data, vtkDataArray* a, auto value)
  {
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(a->NewInstance());
    copy->DeepCopy(a);
    copy->SetName(a->GetName());
    for (vtkIdType i = 0; i < copy->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < copy->GetNumberOfComponents(); ++c)
      {
        copy->SetComponent(i, c, value(copy->GetComponent(i, c)));
      }
    }
    data->AddArray(copy); // replaces the array of the same name
  };
  replace(out->GetPointData(), f, [](double v) { return 1.0 - v; });
  for (vtkDataSetAttributes* data :
    { static_cast<vtkDataSetAttributes*>(out->GetPointData()),
      static_cast<vtkDataSetAttributes*>(out->GetCellData()) })
  {
    if (vtkDataArray* g = data->GetArray("HarmonicGradient"))
    {
      replace(data, g, [](double v) { return -v; });
    }
  }
  if (vtkDataArray* b = out->GetPointData()->GetArray("ShellBoundary"))
  {
    replace(out->GetPointData(), b, [](double v) { return v == 0 ? 1.0 : v == 1 ? 0.0 : v; });
  }
  return true;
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

int runRequest(vtkAlgorithm* algorithm, vtkInformationVector* outputs, int numberOfThreads,
  const std::function<int()>& body)
{
  // An explicit choice of back-end wins; Sequential without one is only VTK's build default.
  std::string backend = vtkSMPTools::GetBackend();
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") && backend == "Sequential")
  {
    backend = "STDThread";
  }
  int rc = 0;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ std::max(0, numberOfThreads), backend, false },
    [&]()
    {
      AbortHook hook([algorithm]() { return algorithm->CheckAbort(); });
      try
      {
        rc = body();
      }
      catch (const Aborted&)
      {
        for (int i = 0; outputs && i < outputs->GetNumberOfInformationObjects(); ++i)
        {
          if (vtkDataObject* out = vtkDataObject::GetData(outputs, i))
          {
            out->Initialize();
          }
        }
        rc = 1;
      }
    });
  return rc;
}

ParallelFor smpParallelFor()
{
  return [](std::int64_t n, const RangeBody& body)
  {
    pollAbort();
    vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&body](vtkIdType b, vtkIdType e) { body(b, e); });
  };
}

void smpForInBlocks(vtkIdType n, const std::function<void(vtkIdType, vtkIdType)>& body)
{
  constexpr vtkIdType block = 8192;
  for (vtkIdType b = 0; b < n; b += block)
  {
    pollAbort();
    vtkSMPTools::For(b, std::min(n, b + block), [&body](vtkIdType lo, vtkIdType hi) { body(lo, hi); });
  }
}

std::string threadingBackend()
{
  return vtkSMPTools::GetBackend();
}

int numberOfThreadsInUse()
{
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

vtkSmartPointer<vtkPolyData> sphereQuadPolyData(const SphereQuadResult& q)
{
  const vtkIdType nv = static_cast<vtkIdType>(q.xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  vtkNew<vtkDoubleArray> domain;
  domain->SetName("DomainCoordinates");
  domain->SetNumberOfComponents(3);
  domain->SetNumberOfTuples(nv);
  vtkNew<vtkIdTypeArray> cellId;
  cellId->SetName("SurfaceCellId");
  cellId->SetNumberOfTuples(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    points->SetPoint(v, &q.xyz[3 * v]);
    domain->SetTuple(v, &q.sphere[3 * v]);
    cellId->SetValue(v, q.triangle[v]);
  }
  vtkNew<vtkCellArray> polys;
  for (std::size_t i = 0; i + 3 < q.quads.size(); i += 4)
  {
    const vtkIdType quad[4] = { q.quads[i], q.quads[i + 1], q.quads[i + 2], q.quads[i + 3] };
    polys->InsertNextCell(4, quad);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetPointData()->AddArray(domain);
  out->GetPointData()->AddArray(cellId);
  return out;
}
}
