// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellParallel.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <vector>

namespace hexshell
{
namespace
{

vtkMultiProcessController* controller()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

// The same points (bitwise) and the same cells, in the same order.
bool samePiece(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  double pa[3], pb[3];
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    a->GetPoint(i, pa);
    b->GetPoint(i, pb);
    if (std::memcmp(pa, pb, sizeof pa) != 0)
    {
      return false;
    }
  }
  vtkNew<vtkIdList> ia, ib;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellPoints(c, ia);
    b->GetCellPoints(c, ib);
    if (ia->GetNumberOfIds() != ib->GetNumberOfIds() ||
      !std::equal(ia->begin(), ia->end(), ib->begin()))
    {
      return false;
    }
  }
  return true;
}

// The polygons of `joined` in the order of their global ids, each id once. Only for a surface of
// polygons alone (other cell kinds keep the joined order).
vtkSmartPointer<vtkPolyData> inGlobalOrder(vtkPolyData* joined)
{
  vtkDataArray* ids = joined->GetCellData()->GetGlobalIds();
  const vtkIdType n = joined->GetNumberOfCells();
  if (!ids || ids->GetNumberOfTuples() != n || joined->GetNumberOfPolys() != n)
  {
    return joined;
  }
  std::vector<vtkIdType> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [ids](vtkIdType a, vtkIdType b) { return ids->GetTuple1(a) < ids->GetTuple1(b); });
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(joined->GetPoints());
  out->GetPointData()->ShallowCopy(joined->GetPointData());
  out->GetFieldData()->ShallowCopy(joined->GetFieldData());
  vtkNew<vtkCellArray> polys;
  vtkCellData* inCd = joined->GetCellData();
  vtkCellData* outCd = out->GetCellData();
  outCd->CopyAllocate(inCd, n);
  vtkNew<vtkIdList> pts;
  vtkIdType kept = 0;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const vtkIdType c = order[k];
    if (k > 0 && ids->GetTuple1(c) == ids->GetTuple1(order[k - 1]))
    {
      continue; // a cell that two processes hold
    }
    joined->GetCellPoints(c, pts);
    polys->InsertNextCell(pts);
    outCd->CopyData(inCd, c, kept++);
  }
  out->SetPolys(polys);
  return out;
}

}

int numberOfProcesses()
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c ? std::max(1, c->GetNumberOfProcesses()) : 1;
}

vtkSmartPointer<vtkPolyData> gatherSurface(vtkPolyData* piece)
{
  vtkMultiProcessController* c = controller();
  if (!c)
  {
    return piece;
  }
  auto local = vtkSmartPointer<vtkPolyData>::New();
  if (piece)
  {
    local->ShallowCopy(piece);
    if (piece->GetCellGhostArray())
    {
      local->DeepCopy(piece); // RemoveGhostCells rewrites the cells in place
      local->RemoveGhostCells();
      local->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
    }
    local->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  }
  std::vector<vtkSmartPointer<vtkDataObject>> all;
  c->AllGather(local, all);
  std::vector<vtkPolyData*> pieces;
  for (auto& d : all)
  {
    auto* pd = vtkPolyData::SafeDownCast(d);
    if (pd && pd->GetNumberOfCells() > 0)
    {
      pieces.push_back(pd);
    }
  }
  if (pieces.empty())
  {
    return local;
  }
  const bool replicated = std::all_of(
    pieces.begin(), pieces.end(), [&](vtkPolyData* p) { return samePiece(p, pieces[0]); });
  if (pieces.size() == 1 || replicated)
  {
    return pieces[0];
  }
  vtkNew<vtkAppendPolyData> append;
  for (vtkPolyData* p : pieces)
  {
    append->AddInputData(p);
  }
  append->Update();
  return inGlobalOrder(append->GetOutput());
}

void requestedPiece(vtkInformationVector* outputs, int& piece, int& pieces)
{
  piece = 0;
  pieces = 1;
  vtkInformation* info = outputs ? outputs->GetInformationObject(0) : nullptr;
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    piece = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    pieces = std::max(1, info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  }
}

void extractColumns(vtkUnstructuredGrid* whole, int piece, int pieces, vtkUnstructuredGrid* out)
{
  vtkDataArray* quad = whole ? whole->GetCellData()->GetArray("QuadId") : nullptr;
  if (pieces <= 1 || !quad)
  {
    out->ShallowCopy(whole);
    return;
  }
  const vtkIdType nCells = whole->GetNumberOfCells();
  double range[2] = { 0, -1 };
  if (nCells > 0)
  {
    quad->GetRange(range, 0);
  }
  const auto quads = static_cast<long long>(range[1]) + 1;
  const long long lo = quads * piece / pieces, hi = quads * (piece + 1) / pieces;

  std::vector<vtkIdType> newId(static_cast<std::size_t>(whole->GetNumberOfPoints()), -1);
  vtkNew<vtkPoints> points;
  points->SetDataType(whole->GetPoints() ? whole->GetPoints()->GetDataType() : VTK_DOUBLE);
  vtkPointData* inPd = whole->GetPointData();
  vtkCellData* inCd = whole->GetCellData();
  out->Initialize();
  out->GetPointData()->CopyAllocate(inPd);
  out->GetCellData()->CopyAllocate(inCd);
  out->Allocate(nCells / pieces + 1);
  vtkNew<vtkIdList> pts;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    const auto q = static_cast<long long>(quad->GetComponent(c, 0));
    if (q < lo || q >= hi)
    {
      continue;
    }
    whole->GetCellPoints(c, pts);
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k)
    {
      vtkIdType& id = newId[pts->GetId(k)];
      if (id < 0)
      {
        id = points->InsertNextPoint(whole->GetPoint(pts->GetId(k)));
        out->GetPointData()->CopyData(inPd, pts->GetId(k), id);
      }
      pts->SetId(k, id);
    }
    const vtkIdType cell = out->InsertNextCell(whole->GetCellType(c), pts);
    out->GetCellData()->CopyData(inCd, c, cell);
  }
  out->SetPoints(points);
  out->GetPointData()->Squeeze();
  out->GetCellData()->Squeeze();
  out->GetFieldData()->ShallowCopy(whole->GetFieldData());
}

}
