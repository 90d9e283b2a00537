// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellHexQuality.h"

#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <limits>
#include <string>

namespace hexshell
{
namespace
{
// vtkMeshQuality works on a copy so the caller's cell data is left alone.
enum class Measure
{
  ScaledJacobian,
  Condition,
  Oddy
};

vtkSmartPointer<vtkDataArray> measure(vtkDataSet* mesh, Measure m)
{
  vtkSmartPointer<vtkDataSet> copy;
  copy.TakeReference(mesh->NewInstance());
  copy->CopyStructure(mesh);
  vtkNew<vtkMeshQuality> q;
  q->SetInputData(copy);
  // The named setters exist in VTK 9.1 and 9.2 alike (9.2 added an enum class).
  if (m == Measure::ScaledJacobian)
  {
    q->SetHexQualityMeasureToScaledJacobian();
  }
  else if (m == Measure::Condition)
  {
    q->SetHexQualityMeasureToCondition();
  }
  else
  {
    q->SetHexQualityMeasureToOddy();
  }
  q->SaveCellQualityOn();
  q->Update();
  return q->GetOutput()->GetCellData()->GetArray("Quality");
}

void reduce(vtkDataSet* mesh, vtkDataArray* a, double out[3], vtkIdType* nonPositive)
{
  double lo = std::numeric_limits<double>::max(), hi = -lo, sum = 0;
  vtkIdType n = 0;
  for (vtkIdType c = 0; a && c < a->GetNumberOfTuples(); ++c)
  {
    if (mesh->GetCellType(c) != VTK_HEXAHEDRON)
    {
      continue;
    }
    const double v = a->GetTuple1(c);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    ++n;
    if (nonPositive && !(v > 0))
    {
      ++*nonPositive;
    }
  }
  out[0] = n ? lo : 0;
  out[1] = n ? sum / n : 0;
  out[2] = n ? hi : 0;
}

void setDouble(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(v);
  fd->RemoveArray(name);
  fd->AddArray(a);
}
}

HexQualitySummary hexQuality(vtkDataSet* mesh)
{
  HexQualitySummary s;
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    return s;
  }
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    s.numberOfHexes += mesh->GetCellType(c) == VTK_HEXAHEDRON ? 1 : 0;
  }
  if (s.numberOfHexes == 0)
  {
    return s;
  }
  reduce(mesh, measure(mesh, Measure::ScaledJacobian), s.scaledJacobian, &s.inverted);
  reduce(mesh, measure(mesh, Measure::Condition), s.condition, nullptr);
  reduce(mesh, measure(mesh, Measure::Oddy), s.oddy, nullptr);
  return s;
}

void addHexQualityFieldData(vtkFieldData* fd, const HexQualitySummary& q)
{
  const char* suffix[3] = { "Min", "Mean", "Max" };
  for (int i = 0; i < 3; ++i)
  {
    setDouble(fd, (std::string("ScaledJacobian") + suffix[i]).c_str(), q.scaledJacobian[i]);
    setDouble(fd, (std::string("Condition") + suffix[i]).c_str(), q.condition[i]);
    setDouble(fd, (std::string("Oddy") + suffix[i]).c_str(), q.oddy[i]);
  }
  vtkNew<vtkIdTypeArray> inv;
  inv->SetName("InvertedHexes");
  inv->InsertNextValue(q.inverted);
  fd->RemoveArray("InvertedHexes");
  fd->AddArray(inv);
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
  return true;
}
}
