// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellStreamTracer.h"

#include "HexShellData.h"
#include "HexShellParallel.h"
#include "tracing/ShellTracer.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShellStreamTracer);

namespace
{
// The seeds, their start hints and their ids in the output.
struct Seeds
{
  std::vector<double> points; // 3 per seed
  std::vector<hexshell::StartHint> hints;
  std::vector<int> ids;
};

// The points of `seedInput`, each located once in `mesh` with a vtkStaticCellLocator.
Seeds seedsFromInput(vtkDataSet* seedInput, vtkUnstructuredGrid* mesh)
{
  Seeds seeds;
  const vtkIdType ns = seedInput->GetNumberOfPoints();
  seeds.points.resize(3 * ns);
  seeds.hints.resize(ns);
  seeds.ids.resize(ns);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  const double diag = mesh->GetLength();
  const double tol2 = (1e-9 * diag) * (1e-9 * diag);
  vtkNew<vtkGenericCell> cell;
  double pcoords[3], weights[4], closest[3], dist2;
  int subId;
  for (vtkIdType i = 0; i < ns; ++i)
  {
    double* x = &seeds.points[3 * i];
    seedInput->GetPoint(i, x);
    seeds.ids[i] = static_cast<int>(i);
    vtkIdType c = locator->FindCell(x, tol2, cell, subId, pcoords, weights);
    if (c < 0)
    {
      // A seed on the boundary may sit a rounding error outside every tet: take the
      // closest tet and let the tracer accept it within its tolerance.
      vtkIdType cc = -1;
      locator->FindClosestPoint(x, closest, cell, cc, subId, dist2);
      if (cc >= 0 && dist2 <= (1e-6 * diag) * (1e-6 * diag))
      {
        c = cc;
      }
    }
    seeds.hints[i] = c >= 0 ? hexshell::StartHint::tet(c) : hexshell::StartHint();
  }
  return seeds;
}

// The vertices of M0 (ShellBoundary 0), in point-id order. Empty, with `why` set, if there
// are none.
Seeds seedsOnM0(vtkUnstructuredGrid* mesh, std::string& why)
{
  Seeds seeds;
  vtkDataArray* b = mesh->GetPointData()->GetArray("ShellBoundary");
  if (!b)
  {
    why = "No seeds: the mesh has no point data ShellBoundary to find M0's vertices. Connect seed points to the "
          "Seeds input, or give the mesh of ShellTetMesh / ShellHarmonicField.";
    return seeds;
  }
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    if (b->GetComponent(i, 0) == 0)
    {
      double x[3];
      mesh->GetPoint(i, x);
      seeds.points.insert(seeds.points.end(), x, x + 3);
      seeds.hints.push_back(hexshell::StartHint::vertex(i));
      seeds.ids.push_back(static_cast<int>(i));
    }
  }
  if (seeds.hints.empty())
  {
    why = "No seeds: no point of the mesh has ShellBoundary 0 (M0). Connect seed points to the Seeds input.";
  }
  return seeds;
}

// The curves as polylines in seed order, with their point and cell arrays.
void curvesToPolyData(const std::vector<hexshell::TracedCurve>& curves, const std::vector<int>& seedIds,
  vtkPolyData* output)
{
  const vtkIdType ns = static_cast<vtkIdType>(curves.size());
  vtkIdType total = 0;
  for (const auto& c : curves)
  {
    total += static_cast<vtkIdType>(c.field.size());
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(total);
  vtkNew<vtkDoubleArray> field;
  field->SetName("HarmonicField");
  field->SetNumberOfTuples(total);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfTuples(ns + 1);
  connectivity->SetNumberOfTuples(total);
  vtkNew<vtkIntArray> seedIdArray, reasons;
  seedIdArray->SetName("SeedId");
  seedIdArray->SetNumberOfTuples(ns);
  reasons->SetName("ReasonForTermination");
  reasons->SetNumberOfTuples(ns);
  vtkIdType at = 0;
  for (vtkIdType i = 0; i < ns; ++i)
  {
    const auto& c = curves[i];
    offsets->SetValue(i, at);
    for (std::size_t k = 0; k < c.field.size(); ++k, ++at)
    {
      points->SetPoint(at, &c.points[3 * k]);
      field->SetValue(at, c.field[k]);
      connectivity->SetValue(at, at);
    }
    seedIdArray->SetValue(i, seedIds[i]);
    reasons->SetValue(i, static_cast<int>(c.reason));
  }
  offsets->SetValue(ns, at);
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(field);
  output->GetCellData()->AddArray(seedIdArray);
  output->GetCellData()->AddArray(reasons);
}
}

vtkShellStreamTracer::vtkShellStreamTracer()
{
  this->SetNumberOfInputPorts(2);
}

int vtkShellStreamTracer::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkShellStreamTracer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Under several processes: the inputs on process 0, which alone runs (HexShellParallel.h).
  hexshell::ProcessZeroInputs inputs(inputVector, this->GetNumberOfInputPorts());
  if (inputs.idleProcess(outputVector))
  {
    return 1;
  }
  return hexshell::runRequest(this, outputVector, this->NumberOfThreads,
    [&]() { return this->ExecuteRequest(inputs.vectors(), outputVector); });
}

int vtkShellStreamTracer::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkDataSet* seedInput =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkDataSet::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!mesh || !output)
  {
    vtkErrorMacro("No input mesh: connect the output of ShellHarmonicField to port 0.");
    return 0;
  }

  // Phase 1: the tracing core (tet adjacency) from the mesh and its field arrays.
  this->SetProgressText("Step 4: curves (tet adjacency)");
  hexshell::ShellTracer tracer;
  std::string why;
  if (!hexshell::buildShellTracer(mesh, tracer, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.1);

  // Phase 2: the seeds and their start hints.
  this->SetProgressText("Step 4: curves (locating the seeds)");
  const Seeds seeds = seedInput ? seedsFromInput(seedInput, mesh) : seedsOnM0(mesh, why);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.2);

  // Phase 3: trace, one slot per seed (the output does not depend on the thread count).
  this->SetProgressText("Step 4: curves (tracing)");
  hexshell::TraceParams prm;
  prm.integrator = static_cast<hexshell::TracerIntegrator>(this->Integrator);
  prm.stepLength = this->StepLength;
  prm.maximumNumberOfSteps = this->MaximumNumberOfSteps;
  const vtkIdType ns = static_cast<vtkIdType>(seeds.hints.size());
  std::vector<hexshell::TracedCurve> curves(ns);
  hexshell::smpForInBlocks(ns, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      curves[i] = tracer.trace(&seeds.points[3 * i], seeds.hints[i], prm);
    }
  });
  this->UpdateProgress(0.9);

  // Phase 4: the polylines, in seed order.
  this->SetProgressText("Step 4: curves (polylines)");
  curvesToPolyData(curves, seeds.ids, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkShellStreamTracer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Integrator: " << this->Integrator << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
