// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellSweepTools.h"

#include "ShellTracer.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

namespace hexshell
{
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
}
