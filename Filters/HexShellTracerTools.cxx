// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellTracerTools.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <sstream>
#include <vector>

namespace hexshell
{
bool buildShellTracer(vtkDataSet* mesh, ShellTracer& tracer, std::string& why)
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
  vtkDataArray* f = mesh->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* vg = mesh->GetPointData()->GetArray("HarmonicGradient");
  vtkDataArray* cg = mesh->GetCellData()->GetArray("HarmonicGradient");
  vtkDataArray* b = mesh->GetPointData()->GetArray("ShellBoundary");
  if (!f || f->GetNumberOfComponents() != 1 || !vg || vg->GetNumberOfComponents() != 3)
  {
    std::ostringstream s;
    s << "The mesh lacks " << (!f || f->GetNumberOfComponents() != 1 ? "point data HarmonicField (1 component)" : "")
      << ((!f || f->GetNumberOfComponents() != 1) && (!vg || vg->GetNumberOfComponents() != 3) ? " and " : "")
      << (!vg || vg->GetNumberOfComponents() != 3 ? "point data HarmonicGradient (3 components)" : "")
      << ": apply ShellHarmonicField to the tet mesh first.";
    why = s.str();
    return false;
  }
  if (cg && cg->GetNumberOfComponents() != 3)
  {
    cg = nullptr;
  }
  if (b && b->GetNumberOfComponents() != 1)
  {
    b = nullptr;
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
  return true;
}
}
