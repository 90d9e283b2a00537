// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellTetCrossings.h"

#include "vtkAbstractCellLocator.h"
#include "vtkGenericCell.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

namespace hexshell
{
int cellsAlongPolyline(const std::vector<double>& line, vtkAbstractCellLocator* locator,
  double step, std::vector<vtkIdType>* seen)
{
  std::vector<vtkIdType> local;
  std::vector<vtkIdType>& cells = seen ? *seen : local;
  cells.clear();
  const std::size_t n = line.size() / 3;
  if (n < 2 || !locator || !(step > 0.0))
  {
    return 0;
  }
  double total = 0.0;
  for (std::size_t i = 1; i < n; ++i)
  {
    total += std::sqrt(vtkMath::Distance2BetweenPoints(&line[3 * i - 3], &line[3 * i]));
  }
  if (!(total > 0.0))
  {
    return 0;
  }
  vtkNew<vtkGenericCell> cell;
  const int samples = std::max(8, static_cast<int>(std::ceil(total / step)));
  std::size_t seg = 1;
  double segStart = 0.0;
  double segLength = std::sqrt(vtkMath::Distance2BetweenPoints(&line[0], &line[3]));
  for (int s = 0; s < samples; ++s)
  {
    const double at = (s + 0.5) * total / samples;
    while (seg + 1 < n && at > segStart + segLength)
    {
      segStart += segLength;
      ++seg;
      segLength = std::sqrt(vtkMath::Distance2BetweenPoints(&line[3 * seg - 3], &line[3 * seg]));
    }
    const double f = segLength > 0 ? std::min(1.0, (at - segStart) / segLength) : 0.0;
    double x[3], pc[3], w[8];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = line[3 * seg - 3 + c] + f * (line[3 * seg + c] - line[3 * seg - 3 + c]);
    }
    const vtkIdType id = locator->FindCell(x, 0.0, cell, pc, w);
    if (id >= 0 && std::find(cells.begin(), cells.end(), id) == cells.end())
    {
      cells.push_back(id);
    }
  }
  return static_cast<int>(cells.size());
}

int cellsAlongCurve(vtkPolyData* curves, vtkIdType c, vtkAbstractCellLocator* locator,
  double step, std::vector<vtkIdType>* seen)
{
  if (seen)
  {
    seen->clear();
  }
  if (!curves || c < 0 || c >= curves->GetNumberOfCells())
  {
    return 0;
  }
  const vtkIdType* ids;
  vtkIdType n;
  curves->GetCellPoints(c, n, ids);
  std::vector<double> line(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    curves->GetPoint(ids[i], &line[3 * i]);
  }
  return cellsAlongPolyline(line, locator, step, seen);
}

void cellCentroid(vtkPolyData* pd, vtkIdType c, double x[3])
{
  const vtkIdType* ids;
  vtkIdType n;
  pd->GetCellPoints(c, n, ids);
  x[0] = x[1] = x[2] = 0.0;
  for (vtkIdType k = 0; k < n; ++k)
  {
    const double* y = pd->GetPoint(ids[k]);
    for (int j = 0; j < 3; ++j)
    {
      x[j] += y[j] / static_cast<double>(n);
    }
  }
}
}
