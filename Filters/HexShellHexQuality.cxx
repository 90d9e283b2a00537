// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellHexQuality.h"

#include "HexShellData.h"

#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"
#include "vtkCellData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace hexshell
{
HexQualitySummary hexQuality(vtkDataSet* mesh)
{
  HexQualitySummary s;
  const vtkIdType n = mesh ? mesh->GetNumberOfCells() : 0;
  if (n == 0)
  {
    return s;
  }
  // One pass over the cells in parallel, with vtkMeshQuality's (Verdict's) per-cell measures;
  // the values are kept per cell and reduced serially, so the summary does not depend on the
  // number of threads. The first GetCell from one thread makes the later ones thread-safe.
  std::vector<double> value(3 * static_cast<std::size_t>(n), 0.0);
  std::vector<unsigned char> isHex(n, 0);
  {
    vtkNew<vtkGenericCell> warmUp;
    mesh->GetCell(0, warmUp);
  }
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkGenericCell* cell = cells.Local();
      for (vtkIdType c = begin; c < end; ++c)
      {
        if (mesh->GetCellType(c) != VTK_HEXAHEDRON)
        {
          continue;
        }
        mesh->GetCell(c, cell);
        isHex[c] = 1;
        value[3 * c] = vtkMeshQuality::HexScaledJacobian(cell);
        value[3 * c + 1] = vtkMeshQuality::HexCondition(cell);
        value[3 * c + 2] = vtkMeshQuality::HexOddy(cell);
      }
    });
  double* out[3] = { s.scaledJacobian, s.condition, s.oddy };
  for (int m = 0; m < 3; ++m)
  {
    out[m][0] = std::numeric_limits<double>::max();
    out[m][2] = -std::numeric_limits<double>::max();
  }
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (!isHex[c])
    {
      continue;
    }
    ++s.numberOfHexes;
    for (int m = 0; m < 3; ++m)
    {
      const double v = value[3 * c + m];
      if (m == 0 && v < out[m][0])
      {
        s.worstHex = c;
      }
      out[m][0] = std::min(out[m][0], v);
      out[m][1] += v;
      out[m][2] = std::max(out[m][2], v);
    }
    if (!(value[3 * c] > 0))
    {
      ++s.inverted;
    }
  }
  for (int m = 0; m < 3; ++m)
  {
    if (s.numberOfHexes)
    {
      out[m][1] /= static_cast<double>(s.numberOfHexes);
    }
    else
    {
      out[m][0] = out[m][1] = out[m][2] = 0;
    }
  }
  return s;
}

void addHexQualityFieldData(vtkFieldData* fd, const HexQualitySummary& q)
{
  const char* suffix[3] = { "Min", "Mean", "Max" };
  for (int i = 0; i < 3; ++i)
  {
    setFieldValue(fd, (std::string("ScaledJacobian") + suffix[i]).c_str(), q.scaledJacobian[i]);
    setFieldValue(fd, (std::string("Condition") + suffix[i]).c_str(), q.condition[i]);
    setFieldValue(fd, (std::string("Oddy") + suffix[i]).c_str(), q.oddy[i]);
  }
  setFieldId(fd, "InvertedHexes", q.inverted);
  setFieldId(fd, "WorstHexId", q.worstHex);
}

bool readHexQualityFieldData(vtkFieldData* fd, HexQualitySummary& q)
{
  const char* suffix[3] = { "Min", "Mean", "Max" };
  if (!fd || !fd->GetArray("InvertedHexes"))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    vtkDataArray* a = fd->GetArray((std::string("ScaledJacobian") + suffix[i]).c_str());
    vtkDataArray* b = fd->GetArray((std::string("Condition") + suffix[i]).c_str());
    vtkDataArray* c = fd->GetArray((std::string("Oddy") + suffix[i]).c_str());
    if (!a || !b || !c)
    {
      return false;
    }
    q.scaledJacobian[i] = a->GetTuple1(0);
    q.condition[i] = b->GetTuple1(0);
    q.oddy[i] = c->GetTuple1(0);
  }
  q.inverted = static_cast<vtkIdType>(fd->GetArray("InvertedHexes")->GetTuple1(0));
  const double worst = fieldValue(fd, "WorstHexId");
  q.worstHex = std::isnan(worst) ? -1 : static_cast<vtkIdType>(worst);
  return true;
}

double meshVolume(vtkUnstructuredGrid* mesh)
{
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    return 0;
  }
  vtkNew<vtkUnstructuredGrid> copy;
  copy->CopyStructure(mesh);
  vtkNew<vtkMeshQuality> mq;
  mq->SetInputData(copy);
  mq->SetTetQualityMeasureToVolume();
  mq->SetHexQualityMeasureToVolume();
  mq->Update();
  vtkDataArray* vol = mq->GetOutput()->GetCellData()->GetArray("Quality");
  double sum = 0;
  for (vtkIdType c = 0; vol && c < vol->GetNumberOfTuples(); ++c)
  {
    sum += vol->GetTuple1(c);
  }
  return sum;
}
}
