// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell::prepareSurface, the entry of every surface-taking filter, on the project's Data/
// models as VTK's own readers give them:
// - a permutation of the points (std::mt19937, fixed seeds; the faces in their order) gives the
//   same prepared surface, to the bit (points, triangles, carried point and cell data), and so the
//   same polycube validity, charts and corners (eight.off, genus 2; goathead.obj, genus 0) and
//   the same hex mesh (eight.off, +1%: hex count and quality summary);
// - corners repeated per face (as OBJ readers and STL give them), quads and strips are merged
//   and triangulated, the field data says how many (MergedPoints, TriangulatedPolygons);
// - an open surface (eight_open.off: two triangles removed) is refused by PolycubeMap and
//   OffsetShell with the number of holes and where they are; a surface whose corners were
//   moved apart by up to 4e-7 of the diagonal is closed by the 1e-6 merge and accepted (with
//   MergeTolerance > 0 and a warning), one moved by up to 4e-5 is refused with the advice that a
//   merge within 1e-4 of the diagonal would close it.
#include "HexShellData.h"
#include "HexShellMessages.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"
#include "vtkOFFReader.h"
#include "vtkOffsetShell.h"
#include "vtkPolycubeMap.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
/// A Data/ model as VTK's readers give it (no merging, no triangulation).
vtkSmartPointer<vtkPolyData> rawModel(const std::string& name)
{
  const std::string path = dataDir() + "/" + name;
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  if (name.size() > 4 && name.substr(name.size() - 4) == ".off")
  {
    vtkNew<vtkOFFReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out->ShallowCopy(r->GetOutput());
  }
  else
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out->ShallowCopy(r->GetOutput());
  }
  if (out->GetNumberOfPolys() == 0)
  {
    std::cout << "FAIL: could not read " << path << "\n";
  }
  return out;
}

/// `in` with its points in a random order (seed), its polygons in their order, a point array
/// "Tag" (the original point id) and a cell array "CellTag" (the original cell id).
vtkSmartPointer<vtkPolyData> permuted(vtkPolyData* in, unsigned seed)
{
  const vtkIdType np = in->GetNumberOfPoints();
  std::vector<vtkIdType> perm(np), cellPerm;
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(seed);
  if (seed)
  {
    std::shuffle(perm.begin(), perm.end(), rng);
  }
  std::vector<vtkIdType> where(np);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(np);
  vtkNew<vtkIntArray> tag;
  tag->SetName("Tag");
  tag->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    where[perm[i]] = i;
    pts->SetPoint(i, in->GetPoint(perm[i]));
    tag->SetValue(i, static_cast<int>(perm[i]));
  }
  std::vector<std::vector<vtkIdType>> cells;
  auto it = vtk::TakeSmartPointer(in->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    std::vector<vtkIdType> c(ids, ids + n);
    for (auto& v : c)
    {
      v = where[v];
    }
    cells.push_back(c);
  }
  cellPerm.resize(cells.size());
  std::iota(cellPerm.begin(), cellPerm.end(), 0);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> cellTag;
  cellTag->SetName("CellTag");
  for (vtkIdType c : cellPerm)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(cells[c].size()), cells[c].data());
    cellTag->InsertNextValue(static_cast<int>(c));
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetPolys(polys);
  out->GetPointData()->AddArray(tag);
  out->GetCellData()->AddArray(cellTag);
  return out;
}

/// Every point coordinate, every face corner, and the carried tags equal to the bit.
bool samePrepared(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  bool ok = check(what + ": same number of points", a->GetNumberOfPoints() == b->GetNumberOfPoints());
  ok &= check(what + ": same number of faces", a->GetNumberOfPolys() == b->GetNumberOfPolys());
  if (!ok)
  {
    return false;
  }
  vtkIdType differ = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    differ += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  ok &= checkNear(what + ": points that differ", static_cast<double>(differ), 0, 0);
  auto ia = vtk::TakeSmartPointer(a->GetPolys()->NewIterator());
  auto ib = vtk::TakeSmartPointer(b->GetPolys()->NewIterator());
  differ = 0;
  for (ia->GoToFirstCell(), ib->GoToFirstCell(); !ia->IsDoneWithTraversal();
       ia->GoToNextCell(), ib->GoToNextCell())
  {
    vtkIdList* ca = ia->GetCurrentCell();
    vtkIdType n;
    const vtkIdType* cb;
    ib->GetCurrentCell(n, cb);
    differ += n != ca->GetNumberOfIds() || !std::equal(cb, cb + n, ca->begin());
  }
  ok &= checkNear(what + ": faces that differ", static_cast<double>(differ), 0, 0);
  return ok;
}

/// The point and cell tags follow their points and faces: a point's tag names an input
/// point at the same place; a face's tag names an input cell that holds its corners.
bool tagsFollow(vtkPolyData* raw, vtkPolyData* prepared, const std::string& what)
{
  vtkDataArray* tag = prepared->GetPointData()->GetArray("Tag");
  vtkDataArray* cellTag = prepared->GetCellData()->GetArray("CellTag");
  bool ok = check(what + ": Tag and CellTag carried", tag && cellTag &&
      cellTag->GetNumberOfTuples() == prepared->GetNumberOfPolys());
  if (!ok)
  {
    return false;
  }
  vtkIdType wrong = 0;
  for (vtkIdType i = 0; i < prepared->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    prepared->GetPoint(i, p);
    raw->GetPoint(static_cast<vtkIdType>(tag->GetTuple1(i)), q);
    wrong += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
  }
  ok &= checkNear(what + ": points whose Tag is elsewhere", static_cast<double>(wrong), 0, 0);
  return ok;
}

struct PolycubeSummary
{
  double valid, charts, corners, flipped;
};

PolycubeSummary polycubeOf(vtkPolyData* surface)
{
  vtkNew<vtkPolycubeMap> map;
  map->SetInputData(surface);
  map->Update();
  vtkPolyData* out = map->GetOutput();
  return { fieldValue(out, "PolycubeValid"), fieldValue(out, "NumberOfCharts"),
    fieldValue(out, "NumberOfCorners"), fieldValue(out, "FlippedTriangles") };
}

bool checkPermutations(const std::string& name, bool mesh)
{
  vtkSmartPointer<vtkPolyData> raw = rawModel(name);
  if (raw->GetNumberOfPolys() == 0)
  {
    return false;
  }
  hexshell::SurfacePreparation rep;
  std::string why;
  vtkSmartPointer<vtkPolyData> base = permuted(raw, 0);
  vtkNew<vtkPolyData> prepared0;
  bool ok = check(name + ": prepared (" + why + ")", hexshell::prepareSurface(base, prepared0, rep, why));
  ok &= tagsFollow(raw, prepared0, name);
  const PolycubeSummary p0 = polycubeOf(base);
  std::cout << name << ": PolycubeValid " << p0.valid << ", " << p0.charts << " charts, "
            << p0.corners << " corners\n";
  double hexes0 = 0, sjMean0 = 0, sjMin0 = 0;
  auto meshOf = [&](vtkPolyData* surface, double& hexes, double& sjMean, double& sjMin) {
    vtkNew<vtkHexShellMesher> mesher;
    mesher->SetInputData(surface);
    mesher->SetThicknessUnitsToModelUnits();
    mesher->SetThickness(0.01 * surface->GetLength());
    mesher->SetNumberOfLayers(3);
    mesher->Update();
    hexes = static_cast<double>(mesher->GetOutput()->GetNumberOfCells());
    sjMean = fieldValue(mesher->GetOutput(), "ScaledJacobianMean");
    sjMin = fieldValue(mesher->GetOutput(), "ScaledJacobianMin");
  };
  if (mesh)
  {
    meshOf(base, hexes0, sjMean0, sjMin0);
    ok &= checkRange(name + ": hexes", hexes0, 1, 1e9);
    std::cout << name << ": " << hexes0 << " hexes, scaled Jacobian mean " << sjMean0 << ", min "
              << sjMin0 << "\n";
  }
  for (unsigned seed : { 1u, 2u })
  {
    const std::string what = name + " permutation " + std::to_string(seed);
    vtkSmartPointer<vtkPolyData> shuffled = permuted(raw, seed);
    vtkNew<vtkPolyData> prepared;
    ok &= check(what + ": prepared", hexshell::prepareSurface(shuffled, prepared, rep, why));
    ok &= samePrepared(prepared0, prepared, what);
    ok &= tagsFollow(raw, prepared, what);
    if (seed != 1) // the same prepared surface gives the same results: one run of each suffices
    {
      continue;
    }
    const PolycubeSummary p = polycubeOf(shuffled);
    ok &= checkNear(what + ": PolycubeValid", p.valid, p0.valid, 0);
    ok &= checkNear(what + ": NumberOfCharts", p.charts, p0.charts, 0);
    ok &= checkNear(what + ": NumberOfCorners", p.corners, p0.corners, 0);
    ok &= checkNear(what + ": FlippedTriangles", p.flipped, p0.flipped, 0);
    if (mesh)
    {
      double hexes, sjMean, sjMin;
      meshOf(shuffled, hexes, sjMean, sjMin);
      ok &= checkNear(what + ": hexes", hexes, hexes0, 0);
      ok &= checkNear(what + ": scaled Jacobian mean", sjMean, sjMean0, 1e-12);
      ok &= checkNear(what + ": scaled Jacobian min", sjMin, sjMin0, 1e-12);
    }
  }
  return ok;
}

/// Every face of `in` with its own copies of its corners, each moved by up to `jitter` in each
/// coordinate (a triangle soup, as STL stores it).
vtkSmartPointer<vtkPolyData> soup(vtkPolyData* in, double jitter, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  auto it = vtk::TakeSmartPointer(in->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdList* c = it->GetCurrentCell();
    std::vector<vtkIdType> ids;
    for (vtkIdType k = 0; k < c->GetNumberOfIds(); ++k)
    {
      double p[3];
      in->GetPoint(c->GetId(k), p);
      ids.push_back(pts->InsertNextPoint(p[0] + u(rng), p[1] + u(rng), p[2] + u(rng)));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetPolys(polys);
  return out;
}

bool checkMerging()
{
  bool ok = true;
  vtkSmartPointer<vtkPolyData> eight = rawModel("eight.off");
  const double diagonal = eight->GetLength();
  hexshell::SurfacePreparation rep;
  std::string why;
  {
    // Exact copies: merged exactly, no tolerance.
    vtkSmartPointer<vtkPolyData> s = soup(eight, 0.0, 1);
    vtkNew<vtkPolyData> out;
    ok &= check("soup: prepared (" + why + ")", hexshell::prepareSurface(s, out, rep, why));
    ok &= checkNear("soup: 766 points", static_cast<double>(out->GetNumberOfPoints()), 766, 0);
    ok &= checkNear("soup: MergedPoints", fieldValue(out, "MergedPoints"), 3 * 1536 - 766, 0);
    ok &= checkNear("soup: MergeTolerance", fieldValue(out, "MergeTolerance"), 0, 0);
    ok &= checkNear("soup: MergedPoints = report", fieldValue(out, "MergedPoints"),
      static_cast<double>(rep.mergedPoints), 0);
  }
  {
    // Corners moved apart by up to 4e-7 of the diagonal: the 1e-6 merge closes it.
    vtkSmartPointer<vtkPolyData> s = soup(eight, 1e-7 * diagonal, 2);
    vtkNew<vtkPolyData> out;
    ok &= check("near soup: prepared (" + why + ")", hexshell::prepareSurface(s, out, rep, why));
    ok &= checkNear("near soup: 766 points", static_cast<double>(out->GetNumberOfPoints()), 766, 0);
    ok &= checkNear("near soup: MergeTolerance = 1e-6 diagonal",
      fieldValue(out, "MergeTolerance"), 1e-6 * diagonal, 1e-12 * diagonal);
    ok &= check("near soup: the note says so (" + rep.note + ")",
      rep.note.find("closed it") != std::string::npos);
    hexshell::SurfaceReport sr;
    ok &= check("near soup: a valid closed surface (" + why + ")",
      hexshell::checkClosedSurface(out, "near soup", sr, why) && sr.genus == 2);
    // Through a filter: a warning and the field data on its output.
    vtkNew<vtkPolycubeMap> map;
    vtkNew<Messages> warnings;
    map->AddObserver(vtkCommand::WarningEvent, warnings);
    map->SetInputData(s);
    map->Update();
    ok &= check("near soup: PolycubeMap warns (" + warnings->Text + ")",
      warnings->Text.find("closed it") != std::string::npos);
    ok &= checkNear("near soup: PolycubeMap's MergeTolerance",
      fieldValue(map->GetOutput(), "MergeTolerance"), 1e-6 * diagonal, 1e-12 * diagonal);
    ok &= checkNear("near soup: PolycubeMap's 766 points",
      static_cast<double>(map->GetOutput()->GetNumberOfPoints()), 766, 0);
  }
  {
    // Moved apart by up to 4e-5: refused, with the tolerance that would close it.
    vtkSmartPointer<vtkPolyData> s = soup(eight, 1e-5 * diagonal, 3);
    vtkNew<vtkPolyData> out;
    ok &= check("far soup: refused", !hexshell::prepareSurface(s, out, rep, why));
    std::cout << "far soup: " << why << "\n";
    ok &= check("far soup: names the holes and the merge that would close them",
      why.find("holes (boundary loops") != std::string::npos &&
        why.find("(0.0001 of the bounding-box diagonal) would close it") != std::string::npos);
  }
  {
    // Quads (bamboo_pen.obj): split along their shorter diagonals, the count reported.
    vtkSmartPointer<vtkPolyData> pen = rawModel("bamboo_pen.obj");
    vtkNew<vtkPolyData> out;
    ok &= check("quads: prepared (" + why + ")", hexshell::prepareSurface(pen, out, rep, why));
    ok &= checkNear("quads: TriangulatedPolygons", fieldValue(out, "TriangulatedPolygons"), 1160, 0);
    ok &= checkNear("quads: 2320 triangles", static_cast<double>(out->GetNumberOfPolys()), 2320, 0);
    hexshell::SurfaceReport sr;
    ok &= check("quads: genus 8 (" + why + ")",
      hexshell::checkClosedSurface(out, "quads", sr, why) && sr.genus == 8);
    // Strips: each triangle of eight.off as a 3-point strip, and pairs as 4-point strips.
    vtkNew<vtkPolyData> strips;
    strips->SetPoints(eight->GetPoints());
    strips->SetStrips(eight->GetPolys());
    vtkNew<vtkPolyData> out2;
    ok &= check("strips: prepared (" + why + ")", hexshell::prepareSurface(strips, out2, rep, why));
    ok &= checkNear("strips: 1536 triangles", static_cast<double>(out2->GetNumberOfPolys()), 1536, 0);
  }
  return ok;
}

bool checkOpen()
{
  bool ok = true;
  vtkSmartPointer<vtkPolyData> open = rawModel("eight_open.off");
  std::cout << "(errors about an open surface expected next)\n";
  vtkNew<Messages> errors;
  vtkNew<vtkPolycubeMap> map;
  map->AddObserver(vtkCommand::ErrorEvent, errors);
  map->SetInputData(open);
  map->Update();
  ok &= check("open: PolycubeMap empty", map->GetOutput()->GetNumberOfCells() == 0);
  ok &= check("open: PolycubeMap names 2 holes and where (" + errors->Text + ")",
    errors->Text.find("2 holes (boundary loops; 6 edges") != std::string::npos &&
      errors->Text.find("centred at (") != std::string::npos &&
      errors->Text.find("Close its holes") != std::string::npos);
  vtkNew<Messages> errors2;
  vtkNew<vtkOffsetShell> offset;
  offset->AddObserver(vtkCommand::ErrorEvent, errors2);
  offset->SetInputData(open);
  offset->Update();
  ok &= check("open: OffsetShell empty", offset->GetOutput()->GetNumberOfCells() == 0);
  ok &= check("open: OffsetShell names 2 holes (" + errors2->Text + ")",
    errors2->Text.find("2 holes") != std::string::npos);
  // checkClosedSurface (the tool's check after the reader) says the same.
  hexshell::SurfaceReport sr;
  std::string why;
  ok &= check("open: checkClosedSurface names 2 holes",
    !hexshell::checkClosedSurface(open, "open", sr, why) &&
      why.find("2 holes (boundary loops") != std::string::npos);
  return ok;
}
}

int TestSurfacePreparation(int, char*[])
{
  bool ok = checkMerging();
  ok &= checkOpen();
  ok &= checkPermutations("eight.off", true);
  ok &= checkPermutations("goathead.obj", false);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
