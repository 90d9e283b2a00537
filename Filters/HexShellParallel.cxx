// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellParallel.h"

#include "vtkAppendFilter.h"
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

thread_local int singleProcessScopes = 0;

vtkMultiProcessController* controller()
{
  if (singleProcessScopes > 0)
  {
    return nullptr;
  }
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

// `piece` without its ghost cells and ghost arrays (a shallow copy where it has none).
vtkSmartPointer<vtkDataObject> withoutGhosts(vtkDataObject* piece)
{
  if (!piece)
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  vtkSmartPointer<vtkDataObject> local = vtk::TakeSmartPointer(piece->NewInstance());
  local->ShallowCopy(piece);
  auto* ds = vtkDataSet::SafeDownCast(local);
  if (!ds)
  {
    return local;
  }
  if (ds->GetCellGhostArray())
  {
    local->DeepCopy(piece); // RemoveGhostCells rewrites the cells in place
    if (auto* pd = vtkPolyData::SafeDownCast(local))
    {
      pd->RemoveGhostCells();
    }
    else if (auto* ug = vtkUnstructuredGrid::SafeDownCast(local))
    {
      ug->RemoveGhostCells();
    }
    ds->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  }
  ds->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  return local;
}

// The pieces of all processes joined (see gatherSurface; unstructured grids are appended with
// their coincident points merged); `local` where no process has a cell.
vtkSmartPointer<vtkDataObject> join(
  const std::vector<vtkSmartPointer<vtkDataObject>>& all, vtkDataObject* local)
{
  std::vector<vtkDataObject*> pieces;
  bool surfaces = true;
  for (auto& d : all)
  {
    if (d && d->GetNumberOfElements(vtkDataObject::CELL) > 0)
    {
      pieces.push_back(d);
      surfaces = surfaces && vtkPolyData::SafeDownCast(d);
    }
  }
  if (pieces.empty())
  {
    return local;
  }
  if (pieces.size() == 1)
  {
    return pieces[0];
  }
  if (surfaces)
  {
    auto* first = static_cast<vtkPolyData*>(pieces[0]);
    if (std::all_of(pieces.begin(), pieces.end(),
          [&](vtkDataObject* p) { return samePiece(static_cast<vtkPolyData*>(p), first); }))
    {
      return first; // a replicated surface
    }
    vtkNew<vtkAppendPolyData> append;
    for (vtkDataObject* p : pieces)
    {
      append->AddInputData(static_cast<vtkPolyData*>(p));
    }
    append->Update();
    return inGlobalOrder(append->GetOutput());
  }
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOn();
  for (vtkDataObject* p : pieces)
  {
    append->AddInputData(p);
  }
  append->Update();
  return append->GetOutput();
}
}

vtkSmartPointer<vtkPolyData> gatherSurface(vtkPolyData* piece)
{
  vtkMultiProcessController* c = controller();
  if (!c)
  {
    return piece;
  }
  vtkSmartPointer<vtkDataObject> local = withoutGhosts(piece);
  std::vector<vtkSmartPointer<vtkDataObject>> all;
  c->AllGather(local, all);
  return vtkPolyData::SafeDownCast(join(all, local));
}

SingleProcessScope::SingleProcessScope()
{
  ++singleProcessScopes;
}

SingleProcessScope::~SingleProcessScope()
{
  --singleProcessScopes;
}

ProcessZeroInputs::ProcessZeroInputs(vtkInformationVector** inputs, int ports)
  : Original(inputs)
{
  vtkMultiProcessController* c = controller();
  if (!c)
  {
    return;
  }
  this->Idle = c->GetLocalProcessId() != 0;
  for (int port = 0; port < ports; ++port)
  {
    auto gathered = vtkSmartPointer<vtkInformationVector>::New();
    for (int k = 0; k < inputs[port]->GetNumberOfInformationObjects(); ++k)
    {
      vtkSmartPointer<vtkDataObject> local = withoutGhosts(vtkDataObject::GetData(inputs[port], k));
      std::vector<vtkSmartPointer<vtkDataObject>> all;
      c->Gather(local, all, 0);
      vtkNew<vtkInformation> info;
      info->Set(vtkDataObject::DATA_OBJECT(), join(all, local));
      gathered->Append(info);
    }
    this->Gathered.push_back(gathered);
    this->Pointers.push_back(gathered);
  }
}

vtkInformationVector** ProcessZeroInputs::vectors()
{
  return this->Pointers.empty() ? this->Original : this->Pointers.data();
}

bool ProcessZeroInputs::idleProcess(vtkInformationVector* outputs)
{
  if (!this->Idle)
  {
    return false;
  }
  for (int i = 0; outputs && i < outputs->GetNumberOfInformationObjects(); ++i)
  {
    if (vtkDataObject* out = vtkDataObject::GetData(outputs, i))
    {
      out->Initialize();
    }
  }
  return true;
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
