// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Uses the installed HexShell::Filters: the shell between a cube of edge 2 (M0) and a cube of
// edge 1 (M1) meshed by vtkShellTetMesher; the tets' total volume must be 8 - 1 = 7.
#include "vtkShellTetMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTetra.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main()
{
  // Corner k of a cube has coordinates (+-s, +-s, +-s) with bit 0 = x, bit 1 = y, bit 2 = z.
  static const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("ShellBoundary");
  for (int cube = 0; cube < 2; ++cube)
  {
    const double s = cube == 0 ? 1.0 : 0.5;
    const vtkIdType base = points->GetNumberOfPoints();
    for (int k = 0; k < 8; ++k)
    {
      points->InsertNextPoint(k & 1 ? s : -s, k & 2 ? s : -s, k & 4 ? s : -s);
    }
    for (const auto& f : faces)
    {
      const vtkIdType a[3] = { base + f[0], base + f[1], base + f[2] };
      const vtkIdType b[3] = { base + f[0], base + f[2], base + f[3] };
      tris->InsertNextCell(3, a);
      tris->InsertNextCell(3, b);
      boundary->InsertNextValue(cube);
      boundary->InsertNextValue(cube);
    }
  }
  vtkNew<vtkPolyData> shell;
  shell->SetPoints(points);
  shell->SetPolys(tris);
  shell->GetCellData()->AddArray(boundary);

  vtkNew<vtkShellTetMesher> mesher;
  mesher->SetInputData(shell);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  double volume = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      mesh->GetPoint(mesh->GetCell(c)->GetPointId(k), p[k]);
    }
    volume += vtkTetra::ComputeVolume(p[0], p[1], p[2], p[3]);
  }
  std::printf("hexshell_consumer: %lld tets, volume %.12g (expected 7)\n",
    static_cast<long long>(mesh->GetNumberOfCells()), volume);
  return (mesh->GetNumberOfCells() > 0 && std::fabs(volume - 7.0) < 1e-9) ? EXIT_SUCCESS
                                                                          : EXIT_FAILURE;
}
