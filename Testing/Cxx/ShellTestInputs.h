// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Hand-made shells for the tests (header-only): two closed triangle surfaces appended into one
 * vtkPolyData with the cell array ShellBoundary (0 = M0 first, 1 = M1), the layout of the
 * OffsetShell output, plus the checks every tet mesh of a shell must pass.
 */
#ifndef ShellTestInputs_h
#define ShellTestInputs_h

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>

namespace shell_test
{
/// Clean + triangulate (merges duplicate points, drops unused ones).
inline vtkSmartPointer<vtkPolyData> cleanTriangles(vtkAlgorithmOutput* port)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(port);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(tri->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkSmartPointer<vtkPolyData> out = clean->GetOutput();
  out->GetPointData()->Initialize();
  out->GetCellData()->Initialize();
  return out;
}

inline vtkSmartPointer<vtkPolyData> sphere(double r, int res, const double c[3] = nullptr)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(r);
  s->SetThetaResolution(res);
  s->SetPhiResolution(res);
  if (c)
  {
    s->SetCenter(c[0], c[1], c[2]);
  }
  return cleanTriangles(s->GetOutputPort());
}

inline vtkSmartPointer<vtkPolyData> cube(double edge)
{
  vtkNew<vtkCubeSource> s;
  s->SetXLength(edge);
  s->SetYLength(edge);
  s->SetZLength(edge);
  return cleanTriangles(s->GetOutputPort());
}

/// Round torus around the z axis, nu x nv vertices, outward triangles, no duplicate points.
inline vtkSmartPointer<vtkPolyData> torus(double ringRadius, double tubeRadius, int nv)
{
  const int nu = 2 * nv;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * vtkMath::Pi() * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * vtkMath::Pi() * j / nv;
      const double r = ringRadius + tubeRadius * std::cos(v);
      pts->InsertNextPoint(r * std::cos(u), r * std::sin(u), tubeRadius * std::sin(v));
    }
  }
  vtkNew<vtkCellArray> polys;
  auto id = [&](int i, int j) { return static_cast<vtkIdType>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const vtkIdType a[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType b[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      polys->InsertNextCell(3, a);
      polys->InsertNextCell(3, b);
    }
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

/// M0's triangles first (ShellBoundary 0), then M1's (1); M0's points are points 0..N0-1.
inline vtkSmartPointer<vtkPolyData> makeShell(vtkPolyData* m0, vtkPolyData* m1)
{
  vtkSmartPointer<vtkPolyData> parts[2] = { vtkSmartPointer<vtkPolyData>::New(),
    vtkSmartPointer<vtkPolyData>::New() };
  for (int s = 0; s < 2; ++s)
  {
    parts[s]->ShallowCopy(s == 0 ? m0 : m1);
    vtkNew<vtkIntArray> b;
    b->SetName("ShellBoundary");
    b->SetNumberOfTuples(parts[s]->GetNumberOfCells());
    b->FillValue(s);
    parts[s]->GetCellData()->AddArray(b);
  }
  vtkNew<vtkAppendPolyData> app;
  app->AddInputData(parts[0]);
  app->AddInputData(parts[1]);
  app->Update();
  vtkSmartPointer<vtkPolyData> out = app->GetOutput();
  return out;
}

/// Volume enclosed by a closed triangle surface (divergence theorem), unsigned.
inline double enclosedVolume(vtkPolyData* pd)
{
  double v = 0.0;
  const vtkIdType* ids;
  vtkIdType n;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    double a[3], b[3], c[3];
    pd->GetPoint(ids[0], a);
    pd->GetPoint(ids[1], b);
    pd->GetPoint(ids[2], c);
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
  }
  return std::fabs(v);
}

inline bool fail(const std::string& what)
{
  std::cout << "FAIL: " << what << "\n";
  return false;
}

/**
 * The contract of the ShellTetMesh output against its input `shell`: tets only, each of
 * positive volume (vtkMeshQuality), total volume == expectedVolume to 1e-6 relative, no tet
 * with four vertices on one boundary, ShellBoundary point data consistent, and (when
 * `preserved`) input point ids kept and boundary triangles == input triangles.
 */
inline bool checkShellMesh(const std::string& name, vtkPolyData* shell, vtkUnstructuredGrid* mesh,
  double expectedVolume, bool preserved)
{
  bool ok = true;
  const vtkIdType nTets = mesh->GetNumberOfCells();
  std::cout << name << ": " << mesh->GetNumberOfPoints() << " points, " << nTets << " tets\n";
  if (nTets == 0)
  {
    return fail(name + ": empty mesh");
  }
  for (vtkIdType c = 0; c < nTets; ++c)
  {
    if (mesh->GetCellType(c) != VTK_TETRA)
    {
      return fail(name + ": a cell is not VTK_TETRA");
    }
  }
  vtkNew<vtkMeshQuality> q;
  q->SetInputData(mesh);
  q->SetTetQualityMeasureToVolume();
  q->SaveCellQualityOn();
  q->Update();
  vtkDataArray* vol = vtkDataSet::SafeDownCast(q->GetOutput())->GetCellData()->GetArray("Quality");
  double total = 0.0, minVol = 1e300;
  for (vtkIdType c = 0; c < nTets; ++c)
  {
    total += vol->GetTuple1(c);
    minVol = std::min(minVol, vol->GetTuple1(c));
  }
  std::cout << "  total volume " << total << " expected " << expectedVolume << " (rel err "
            << std::fabs(total - expectedVolume) / expectedVolume << "), min tet volume " << minVol
            << "\n";
  if (!(minVol > 0.0))
  {
    ok = fail(name + ": a tet has non-positive volume " + std::to_string(minVol));
  }
  if (!(std::fabs(total - expectedVolume) <= 1e-6 * expectedVolume))
  {
    ok = fail(name + ": total volume differs from the expected one by more than 1e-6 relative");
  }

  vtkDataArray* pb = mesh->GetPointData()->GetArray("ShellBoundary");
  if (!pb || pb->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    return fail(name + ": point array ShellBoundary missing");
  }
  // Input point labels.
  vtkDataArray* cb = shell->GetCellData()->GetArray("ShellBoundary");
  std::vector<int> inLabel(static_cast<std::size_t>(shell->GetNumberOfPoints()), -1);
  std::set<std::array<vtkIdType, 3>> inputTris;
  for (vtkIdType c = 0; c < shell->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    shell->GetCellPoints(c, n, ids);
    std::array<vtkIdType, 3> k{ ids[0], ids[1], ids[2] };
    std::sort(k.begin(), k.end());
    inputTris.insert(k);
    for (int i = 0; i < 3; ++i)
    {
      inLabel[ids[i]] = static_cast<int>(cb->GetTuple1(c));
    }
  }
  vtkIdType wrongLabel = 0, movedPoints = 0;
  for (vtkIdType i = 0; i < shell->GetNumberOfPoints(); ++i)
  {
    if (static_cast<int>(pb->GetTuple1(i)) != inLabel[i])
    {
      ++wrongLabel;
    }
    double a[3], b[3];
    shell->GetPoint(i, a);
    mesh->GetPoint(i, b);
    if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
    {
      ++movedPoints;
    }
  }
  if (wrongLabel || movedPoints)
  {
    ok = fail(name + ": " + std::to_string(movedPoints) + " input points changed id, " +
      std::to_string(wrongLabel) + " have the wrong ShellBoundary");
  }
  // Same-boundary tets and the boundary faces (faces used by one tet).
  vtkIdType same = 0;
  std::map<std::array<vtkIdType, 3>, int> faces;
  for (vtkIdType c = 0; c < nTets; ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(c, n, ids);
    const int l = static_cast<int>(pb->GetTuple1(ids[0]));
    if (l >= 0 && static_cast<int>(pb->GetTuple1(ids[1])) == l &&
      static_cast<int>(pb->GetTuple1(ids[2])) == l && static_cast<int>(pb->GetTuple1(ids[3])) == l)
    {
      ++same;
    }
    for (int k = 0; k < 4; ++k)
    {
      std::array<vtkIdType, 3> f{ ids[(k + 1) % 4], ids[(k + 2) % 4], ids[(k + 3) % 4] };
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  if (same)
  {
    ok = fail(name + ": " + std::to_string(same) + " tets have four vertices on one boundary");
  }
  std::set<std::array<vtkIdType, 3>> boundaryTris;
  vtkIdType nonManifold = 0, interiorOnBoundaryFace = 0;
  for (const auto& f : faces)
  {
    if (f.second > 2)
    {
      ++nonManifold;
    }
    if (f.second == 1)
    {
      boundaryTris.insert(f.first);
      for (auto p : f.first)
      {
        if (pb->GetTuple1(p) < 0)
        {
          ++interiorOnBoundaryFace;
        }
      }
    }
  }
  if (nonManifold || interiorOnBoundaryFace)
  {
    ok = fail(name + ": " + std::to_string(nonManifold) + " faces shared by > 2 tets, " +
      std::to_string(interiorOnBoundaryFace) + " boundary-face corners labelled interior");
  }
  if (preserved && boundaryTris != inputTris)
  {
    ok = fail(name + ": boundary triangles (" + std::to_string(boundaryTris.size()) +
      ") differ from the input triangles (" + std::to_string(inputTris.size()) + ")");
  }
  return ok;
}
}

#endif
