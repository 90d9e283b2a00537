// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellHarmonicField.h"

#include "HexShellData.h"
#include "HexShellParallel.h"

#include "harmonic/HarmonicSolver.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShellHarmonicField);

namespace
{
// Core's solver for a value of the Solver property (the property's values are in the order
// the solvers were added; Core numbers its own, with one the property does not offer).
hexshell::HarmonicSolverType coreSolver(int solver)
{
  switch (solver)
  {
    case 1:
      return hexshell::HarmonicSolverType::ConjugateGradientIncompleteCholesky;
    case 2:
      return hexshell::HarmonicSolverType::SimplicialLDLT;
    case 3:
      return hexshell::HarmonicSolverType::Cholmod;
    case 4:
      return hexshell::HarmonicSolverType::ConjugateGradientGaussSeidel;
    default:
      return hexshell::HarmonicSolverType::ConjugateGradient;
  }
}

vtkSmartPointer<vtkDataArray> makeArray(
  const char* name, int components, const std::vector<double>& values)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

// The input's problem, as the error message; empty if it is a tet mesh with ShellBoundary.
std::string inputProblem(vtkDataSet* input)
{
  const vtkIdType nPoints = input->GetNumberOfPoints();
  const vtkIdType nCells = input->GetNumberOfCells();
  std::ostringstream msg;
  if (nPoints == 0 || nCells == 0)
  {
    msg << "The input is empty (" << nPoints << " points, " << nCells
        << " cells): connect a tetrahedral mesh of the shell (ShellTetMesh).";
    return msg.str();
  }
  std::map<int, vtkIdType> otherTypes;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    const int type = input->GetCellType(c);
    if (type != VTK_TETRA)
    {
      ++otherTypes[type];
    }
  }
  if (!otherTypes.empty())
  {
    std::ostringstream os;
    vtkIdType bad = 0;
    for (const auto& kv : otherTypes)
    {
      os << (bad ? ", " : "") << kv.second << " " << vtkCellTypes::GetClassNameFromTypeId(kv.first);
      bad += kv.second;
    }
    msg << "The input must contain only tetrahedra (VTK_TETRA), but " << bad << " of " << nCells
        << " cells are not: " << os.str() << ". Tetrahedralize it first (ShellTetMesh or Tetrahedralize).";
    return msg.str();
  }
  vtkDataArray* boundaryArray = input->GetPointData()->GetArray("ShellBoundary");
  if (!boundaryArray)
  {
    return "The input has no point array ShellBoundary (0 on M0, 1 on M1, -1 inside): use ShellTetMesh's "
           "output, or add that array to the points.";
  }
  if (boundaryArray->GetNumberOfComponents() != 1 || boundaryArray->GetNumberOfTuples() != nPoints)
  {
    msg << "The point array ShellBoundary must have 1 component and one value per point, but has "
        << boundaryArray->GetNumberOfComponents() << " components and " << boundaryArray->GetNumberOfTuples()
        << " tuples for " << nPoints << " points.";
    return msg.str();
  }
  return std::string();
}

// The input as Core's flat arrays.
struct CoreMesh
{
  std::vector<double> xyz;         // 3 per point
  std::vector<int> boundary;       // ShellBoundary per point (non-finite: -1)
  std::vector<std::int64_t> tets;  // 4 per tet
};

CoreMesh toCore(vtkDataSet* input)
{
  const vtkIdType nPoints = input->GetNumberOfPoints();
  const vtkIdType nCells = input->GetNumberOfCells();
  vtkDataArray* boundaryArray = input->GetPointData()->GetArray("ShellBoundary");
  CoreMesh mesh;
  mesh.xyz.resize(3 * static_cast<std::size_t>(nPoints));
  mesh.boundary.resize(nPoints);
  vtkSMPTools::For(0, nPoints, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      input->GetPoint(i, &mesh.xyz[3 * i]);
      const double v = boundaryArray->GetComponent(i, 0);
      mesh.boundary[i] = std::isfinite(v) ? static_cast<int>(std::lround(v)) : -1;
    }
  });
  mesh.tets.resize(4 * static_cast<std::size_t>(nCells));
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(input))
  {
    // vtkUnstructuredGrid::GetCellPoints(id, npts, pts, ids) is thread-safe with its own list.
    vtkSMPTools::For(0, nCells, [&](vtkIdType b, vtkIdType e) {
      vtkNew<vtkIdList> scratch;
      for (vtkIdType c = b; c < e; ++c)
      {
        vtkIdType npts = 0;
        const vtkIdType* pts = nullptr;
        ug->GetCellPoints(c, npts, pts, scratch);
        std::copy(pts, pts + 4, &mesh.tets[4 * c]);
      }
    });
    return mesh;
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
    {
      mesh.tets[4 * c + k] = ids->GetId(k);
    }
  }
  return mesh;
}

// The output's mesh: the input's (shallow copy), or an unstructured grid of its tets.
void copyMesh(vtkDataSet* input, const CoreMesh& mesh, vtkUnstructuredGrid* output)
{
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(input))
  {
    output->ShallowCopy(ug);
    return;
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  const vtkIdType nCells = input->GetNumberOfCells();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    points->SetPoint(i, &mesh.xyz[3 * i]);
  }
  output->SetPoints(points);
  output->Allocate(nCells);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    const vtkIdType ids[4] = { static_cast<vtkIdType>(mesh.tets[4 * c]),
      static_cast<vtkIdType>(mesh.tets[4 * c + 1]), static_cast<vtkIdType>(mesh.tets[4 * c + 2]),
      static_cast<vtkIdType>(mesh.tets[4 * c + 3]) };
    output->InsertNextCell(VTK_TETRA, 4, ids);
  }
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
}

// The field, the gradients and the solver's report on the output.
void attachResults(const hexshell::HarmonicResult& res, vtkDataSet* input, vtkUnstructuredGrid* output)
{
  output->GetPointData()->AddArray(makeArray("HarmonicField", 1, res.field));
  output->GetPointData()->SetActiveScalars("HarmonicField");
  output->GetPointData()->AddArray(makeArray("HarmonicGradient", 3, res.pointGradient));
  output->GetPointData()->SetActiveVectors("HarmonicGradient");
  output->GetCellData()->AddArray(makeArray("HarmonicGradient", 3, res.cellGradient));
  output->GetCellData()->SetActiveVectors("HarmonicGradient");

  // Field data is per output: copy the input's and add ours (replacing any earlier run's).
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(input->GetFieldData());
  vtkNew<vtkStringArray> name;
  name->SetName("SolverName");
  name->InsertNextValue(res.solverName);
  fd->AddArray(name);
  hexshell::setFieldInt(fd, "SolverIterations", static_cast<int>(res.iterations));
  vtkNew<vtkDoubleArray> residual;
  residual->SetName("SolverResidual");
  residual->InsertNextValue(res.residual);
  fd->AddArray(residual);
  hexshell::setFieldInt(fd, "VerticesOutsideRange", static_cast<int>(res.verticesOutsideRange));
  hexshell::setFieldInt(fd, "InteriorExtrema", static_cast<int>(res.interiorExtrema));
  hexshell::setFieldInt(fd, "ClippedCouplings", static_cast<int>(res.clippedEdges));
  hexshell::setFieldInt(fd, "FlatTets", static_cast<int>(res.flatTets));
  output->SetFieldData(fd);
}
}

int vtkShellHarmonicField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkShellHarmonicField::RequestData(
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

int vtkShellHarmonicField::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Phase 1: fetch and validate the input.
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("No input dataset: connect a tetrahedral mesh of the shell (ShellTetMesh).");
    return 0;
  }
  const std::string problem = inputProblem(input);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  this->SetProgressText("Step 3: harmonic field");
  this->UpdateProgress(0.05);

  // Phase 2: convert to Core.
  const CoreMesh mesh = toCore(input);
  this->UpdateProgress(0.1);

  // Phase 3: assemble and solve (Core), threaded through vtkSMPTools.
  hexshell::HarmonicParams params;
  params.tolerance = this->Tolerance;
  params.solver = coreSolver(this->Solver);
  params.warmStart = this->WarmStart;
  params.enforceMaximumPrinciple = this->EnforceMaximumPrinciple;
  params.parallelFor = hexshell::smpParallelFor();
  const hexshell::HarmonicResult res = hexshell::solveHarmonicField(mesh.xyz.data(), input->GetNumberOfPoints(),
    mesh.tets.data(), input->GetNumberOfCells(), mesh.boundary.data(), params);
  if (res.status == hexshell::Status::InvalidInput || res.status == hexshell::Status::Failed)
  {
    vtkErrorMacro("Cannot compute the harmonic field: " << res.message << ".");
    return 0;
  }
  if (res.status == hexshell::Status::NotConverged)
  {
    vtkWarningMacro("The harmonic field is not converged: " << res.message << ".");
  }
  if (res.flatTets > 0)
  {
    vtkWarningMacro(<< res.flatTets << " of " << input->GetNumberOfCells()
                    << " tets are flat (zero volume): they are left out of the field, and their "
                       "gradient is their corners' mean.");
  }
  if (res.unusedPoints > 0)
  {
    vtkWarningMacro(<< res.unusedPoints << " points are used by no tet: they get f = 0.");
  }
  vtkDebugMacro("harmonic field: " << res.numberOfUnknowns << " unknowns, assembly "
                                   << res.assemblySeconds << " s, solve " << res.solveSeconds
                                   << " s, " << res.iterations << " iterations");
  this->UpdateProgress(0.9);

  // Phase 4: the output is the input plus the new arrays.
  copyMesh(input, mesh, output);
  attachResults(res, input, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkShellHarmonicField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Solver: " << this->Solver << " ("
     << hexshell::harmonicSolverName(coreSolver(this->Solver))
     << ")\n";
  os << indent << "WarmStart: " << (this->WarmStart ? "On" : "Off") << "\n";
  os << indent << "EnforceMaximumPrinciple: " << (this->EnforceMaximumPrinciple ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
