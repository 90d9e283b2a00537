// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher on coarse CAD-like shells: M0 is an octahedron whose eight faces are fans of
// long thin triangles from the poles to the subdivided equator (coplanar neighbours, aspect
// ratio about 10), M1 its offset by vtkOffsetShell at +1% of the diagonal (fine triangles close
// to M0's long edges); and a sphere inside a larger such octahedron. TetGen merges coplanar fan
// triangles and triangulates them anew, so the cavity inside M0 is only found from TetGen's own
// boundary faces. Every mesh must exist,
// have tets of positive volume filling vol(outer) - vol(inner) to 1e-6 relative, keep the input
// point ids and labels, and have boundary faces on both M0 and M1 (ShellBoundary 0 and 1),
// which the harmonic field and the sweep need.
#include "HexShellTestUtilities.h"
#include "ShellTestInputs.h"
#include "vtkOffsetShell.h"
#include "vtkShellTetMesher.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>

using namespace hexshell_test;

namespace
{
/// Octahedron of circumradius r, each face a fan from its pole to n points of its equator edge.
vtkSmartPointer<vtkPolyData> fanOctahedron(double r, int n)
{
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, r);
  pts->InsertNextPoint(0, 0, -r);
  const double eq[4][2] = { { r, 0 }, { 0, r }, { -r, 0 }, { 0, -r } };
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < n; ++i)
    {
      const double t = static_cast<double>(i) / n;
      pts->InsertNextPoint((1 - t) * eq[k][0] + t * eq[(k + 1) % 4][0],
        (1 - t) * eq[k][1] + t * eq[(k + 1) % 4][1], 0.0);
    }
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType m = 4 * n;
  for (vtkIdType i = 0; i < m; ++i)
  {
    const vtkIdType p = 2 + i, q = 2 + (i + 1) % m;
    const vtkIdType top[3] = { 0, p, q }, bottom[3] = { 1, q, p };
    polys->InsertNextCell(3, top);
    polys->InsertNextCell(3, bottom);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

/// M1 of vtkOffsetShell at thickness d (model units), as the pipeline makes it.
vtkSmartPointer<vtkPolyData> offsetOf(vtkPolyData* m0, double d)
{
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputData(m0);
  offset->SetThicknessUnitsToModelUnits();
  offset->SetThickness(d);
  offset->Update();
  vtkSmartPointer<vtkPolyData> m1 = vtkSmartPointer<vtkPolyData>::New();
  vtkDataArray* label = offset->GetOutput()->GetCellData()->GetArray("ShellBoundary");
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkPoints> pts;
  std::map<vtkIdType, vtkIdType> ids;
  for (vtkIdType c = 0; label && c < offset->GetOutput()->GetNumberOfCells(); ++c)
  {
    if (label->GetTuple1(c) != 1)
    {
      continue;
    }
    const vtkIdType* v;
    vtkIdType n;
    offset->GetOutput()->GetCellPoints(c, n, v);
    vtkIdType tri[3];
    for (int k = 0; k < 3; ++k)
    {
      auto it = ids.find(v[k]);
      if (it == ids.end())
      {
        it = ids.emplace(v[k], pts->InsertNextPoint(offset->GetOutput()->GetPoint(v[k]))).first;
      }
      tri[k] = it->second;
    }
    polys->InsertNextCell(3, tri);
  }
  m1->SetPoints(pts);
  m1->SetPolys(polys);
  return m1;
}

/// Boundary faces (used by one tet) whose three vertices have ShellBoundary `label`.
vtkIdType boundaryFaces(vtkUnstructuredGrid* mesh, int label)
{
  vtkDataArray* pb = mesh->GetPointData()->GetArray("ShellBoundary");
  std::map<std::array<vtkIdType, 3>, int> faces;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(c, n, ids);
    for (int k = 0; k < 4; ++k)
    {
      std::array<vtkIdType, 3> f{ ids[(k + 1) % 4], ids[(k + 2) % 4], ids[(k + 3) % 4] };
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  vtkIdType count = 0;
  for (const auto& e : faces)
  {
    bool on = e.second == 1;
    for (const vtkIdType v : e.first)
    {
      on = on && static_cast<int>(pb->GetTuple1(v)) == label;
    }
    count += on;
  }
  return count;
}

bool meshCoarse(const std::string& name, vtkPolyData* m0, vtkPolyData* m1)
{
  auto shell = shell_test::makeShell(m0, m1);
  vtkNew<vtkShellTetMesher> mesher;
  mesher->SetInputData(shell);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const double expected =
    std::fabs(shell_test::enclosedVolume(m0) - shell_test::enclosedVolume(m1));
  bool ok = shell_test::checkShellMesh(name, shell, mesh, expected, false);
  if (mesh->GetNumberOfCells() == 0)
  {
    return false;
  }
  const vtkIdType on0 = boundaryFaces(mesh, 0), on1 = boundaryFaces(mesh, 1);
  std::cout << "  boundary faces on M0 " << on0 << ", on M1 " << on1 << "\n";
  // The fans may be triangulated anew by TetGen, never with fewer triangles than 2 per face.
  ok &= checkRange(name + ": boundary faces on M0", on0, 16, 1e9);
  ok &= checkRange(name + ": boundary faces on M1", on1, m1->GetNumberOfCells(), 1e9);
  return ok;
}
}

int TestShellTetMesherCoarseSlow(int, char*[])
{
  if (!slowTestsEnabled("mesh three coarse CAD-like shells"))
  {
    return SKIPPED;
  }
  bool ok = true;
  auto fans = fanOctahedron(1.0, 10);
  auto around = offsetOf(fans, 0.01 * 2.0 * std::sqrt(2.0));
  ok &= meshCoarse("fan octahedron, offset +1%", fans, around);
  ok &= meshCoarse("sphere in a fan octahedron", fanOctahedron(2.0, 10),
    shell_test::sphere(1.0, 24));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
