// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The sphere shell of HexShellSphereShell.h as a vtkUnstructuredGrid of VTK_TETRA cells (double
 * points, the tets in order), for the tracing test and benchmark; with `withArrays`, the arrays
 * of ShellHarmonicField's output: point data HarmonicField, HarmonicGradient, ShellBoundary and
 * cell data HarmonicGradient.
 */
#ifndef HexShellSphereShellGrid_h
#define HexShellSphereShellGrid_h

#include "HexShellSphereShell.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace hexshell_test
{
inline vtkSmartPointer<vtkUnstructuredGrid> sphereShellGrid(const SphereShell& s, bool withArrays = true)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(s.numberOfPoints());
  for (vtkIdType i = 0; i < s.numberOfPoints(); ++i)
  {
    pts->SetPoint(i, &s.points[3 * i]);
  }
  ug->SetPoints(pts);
  ug->Allocate(s.numberOfTets());
  for (vtkIdType t = 0; t < s.numberOfTets(); ++t)
  {
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k)
    {
      ids[k] = s.tets[4 * t + k];
    }
    ug->InsertNextCell(VTK_TETRA, 4, ids);
  }
  if (!withArrays)
  {
    return ug;
  }
  vtkNew<vtkDoubleArray> f, vg, cg;
  vtkNew<vtkIntArray> b;
  f->SetName("HarmonicField");
  vg->SetName("HarmonicGradient");
  cg->SetName("HarmonicGradient");
  b->SetName("ShellBoundary");
  vg->SetNumberOfComponents(3);
  cg->SetNumberOfComponents(3);
  f->SetNumberOfTuples(s.numberOfPoints());
  vg->SetNumberOfTuples(s.numberOfPoints());
  b->SetNumberOfTuples(s.numberOfPoints());
  cg->SetNumberOfTuples(s.numberOfTets());
  for (vtkIdType i = 0; i < s.numberOfPoints(); ++i)
  {
    f->SetValue(i, s.field[i]);
    vg->SetTuple(i, &s.vertexGradient[3 * i]);
    b->SetValue(i, s.boundary[i]);
  }
  for (vtkIdType t = 0; t < s.numberOfTets(); ++t)
  {
    cg->SetTuple(t, &s.cellGradient[3 * t]);
  }
  ug->GetPointData()->AddArray(f);
  ug->GetPointData()->AddArray(vg);
  ug->GetPointData()->AddArray(b);
  ug->GetCellData()->AddArray(cg);
  return ug;
}
}

#endif
