// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellHarmonicField as a VTK filter:
// - the paper's Fig. 5 shell (spheres of radii 1 and 0.5, TetGen): the arrays and field data of
//   the contract, f in [0, 1] with the constraints exact, the vertex error against
//   (1/r - 1)/(1/0.5 - 1) under 2.5% at this coarse density (19k tets; the 1% case at 300k tets
//   is in TestCoreHarmonicSolver), the gradients against the analytic -r/|r|^3;
// - a jittered slab with f = x: the cell and point gradients are (1, 0, 0) to 1e-10;
// - bad inputs (no ShellBoundary, non-tet cells, one boundary value missing, empty input, NaN
//   points) give an error naming the problem and an empty output.
#include "HexShellHarmonicTestMeshes.h"
#include "HexShellTestUtilities.h"
#include "vtkShellHarmonicField.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iostream>
#include <sstream>

using namespace hexshell_test;

namespace
{
// Collects the filter's error messages instead of printing them.
struct ErrorCatcher
{
  std::string text;
  vtkNew<vtkCallbackCommand> cmd;
  explicit ErrorCatcher(vtkObject* o)
  {
    cmd->SetClientData(this);
    cmd->SetCallback([](vtkObject*, unsigned long, void* cd, void* data) {
      static_cast<ErrorCatcher*>(cd)->text += static_cast<const char*>(data);
    });
    o->AddObserver(vtkCommand::ErrorEvent, cmd);
  }
};

double fieldValue(vtkUnstructuredGrid* g, const char* name)
{
  vtkAbstractArray* a = g->GetFieldData()->GetAbstractArray(name);
  auto* d = vtkArrayDownCast<vtkDataArray>(a);
  return d && d->GetNumberOfTuples() == 1 ? d->GetTuple1(0) : std::nan("");
}

bool checkSphere()
{
  TetMesh mesh;
  std::string why;
  if (!check("TetGen sphere shell (" + why + ")", sphereShell(3, 2, 0.5, 3e-4, 1.4, mesh, why)))
  {
    return false;
  }
  auto ug = toUnstructuredGrid(mesh);
  vtkNew<vtkShellHarmonicField> filter;
  filter->SetInputData(ug);
  filter->Update();
  vtkUnstructuredGrid* out = filter->GetOutput();
  bool ok = checkNear("points passed", out->GetNumberOfPoints(), mesh.numberOfPoints(), 0);
  ok &= checkNear("cells passed", out->GetNumberOfCells(), mesh.numberOfTets(), 0);
  ok &= check("ShellBoundary passed", out->GetPointData()->GetArray("ShellBoundary") != nullptr);
  vtkDataArray* f = out->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* pg = out->GetPointData()->GetArray("HarmonicGradient");
  vtkDataArray* cg = out->GetCellData()->GetArray("HarmonicGradient");
  if (!check("HarmonicField (point, 1 double)",
        f && f->GetNumberOfComponents() == 1 && f->GetDataType() == VTK_DOUBLE) ||
    !check("HarmonicGradient (point, 3 doubles)",
      pg && pg->GetNumberOfComponents() == 3 && pg->GetDataType() == VTK_DOUBLE) ||
    !check("HarmonicGradient (cell, 3 doubles)",
      cg && cg->GetNumberOfComponents() == 3 && cg->GetDataType() == VTK_DOUBLE))
  {
    return false;
  }
  auto* name = vtkArrayDownCast<vtkStringArray>(out->GetFieldData()->GetAbstractArray("SolverName"));
  ok &= check("SolverName", name && name->GetValue(0) == "ConjugateGradient(SymmetricGaussSeidel)");
  ok &= checkRange("SolverIterations", fieldValue(out, "SolverIterations"), 1, 1000);
  ok &= checkRange("SolverResidual", fieldValue(out, "SolverResidual"), 0.0, 1e-8);
  ok &= checkNear("VerticesOutsideRange", fieldValue(out, "VerticesOutsideRange"), 0, 0);
  ok &= checkNear("InteriorExtrema", fieldValue(out, "InteriorExtrema"), 0, 0);

  double err = 0.0, constraint = 0.0, lo = 1.0, hi = 0.0, gradErrSum = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double v = f->GetTuple1(i);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    err = std::max(err, std::fabs(v - sphereShellField(r, 0.5)));
    if (mesh.boundary[i] >= 0)
    {
      constraint = std::max(constraint, std::fabs(v - mesh.boundary[i]));
    }
    // grad f = -x / |x|^3 (f = 1/r - 1 for these radii).
    double g[3];
    pg->GetTuple(i, g);
    const double e[3] = { g[0] + x[0] / (r * r * r), g[1] + x[1] / (r * r * r),
      g[2] + x[2] / (r * r * r) };
    gradErrSum += std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) * r * r;
  }
  const double gradErrMean = gradErrSum / out->GetNumberOfPoints();
  std::cout << "sphere: " << mesh.numberOfTets() << " tets, max |f - f_exact| " << err
            << ", mean relative vertex-gradient error " << gradErrMean << "\n";
  ok &= checkRange("max vertex error vs analytic (19k tets)", err, 0.0, 0.025);
  ok &= checkNear("constraints exact", constraint, 0.0, 0.0);
  ok &= checkRange("min f", lo, 0.0, 1.0);
  ok &= checkRange("max f", hi, 0.0, 1.0);
  ok &= checkRange("mean relative vertex-gradient error", gradErrMean, 0.0, 0.08);

  // Every tet's gradient points inward (f grows towards M1 at r = 0.5).
  vtkIdType outward = 0;
  for (vtkIdType t = 0; t < out->GetNumberOfCells(); ++t)
  {
    double g[3], c[3] = { 0, 0, 0 };
    cg->GetTuple(t, g);
    for (int k = 0; k < 4; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        c[d] += 0.25 * mesh.points[3 * mesh.tets[4 * t + k] + d];
      }
    }
    outward += g[0] * c[0] + g[1] * c[1] + g[2] * c[2] >= 0.0;
  }
  ok &= checkNear("tets whose gradient points outward", outward, 0, 0);

  // The input is untouched.
  ok &= check("input not modified", ug->GetPointData()->GetArray("HarmonicField") == nullptr);

  // The other solvers through the filter give the same field.
  for (int s = 1; s <= 3; ++s)
  {
    vtkNew<vtkShellHarmonicField> other;
    other->SetInputData(ug);
    other->SetSolver(s);
    other->Update();
    vtkDataArray* f2 = other->GetOutput()->GetPointData()->GetArray("HarmonicField");
    if (!check("solver " + std::to_string(s) + " gives a field", f2 != nullptr))
    {
      ok = false;
      continue;
    }
    double d = 0.0;
    for (vtkIdType i = 0; i < f->GetNumberOfTuples(); ++i)
    {
      d = std::max(d, std::fabs(f->GetTuple1(i) - f2->GetTuple1(i)));
    }
    ok &= checkRange("solver " + std::to_string(s) + " agrees with CG", d, 0.0, 1e-6);
  }
  return ok;
}

bool checkSlab()
{
  const TetMesh mesh = slab(6, 0.25);
  vtkNew<vtkShellHarmonicField> filter;
  filter->SetInputData(toUnstructuredGrid(mesh));
  filter->SetTolerance(1e-14);
  filter->Update();
  vtkUnstructuredGrid* out = filter->GetOutput();
  vtkDataArray* f = out->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* pg = out->GetPointData()->GetArray("HarmonicGradient");
  vtkDataArray* cg = out->GetCellData()->GetArray("HarmonicGradient");
  if (!check("slab arrays", f && pg && cg))
  {
    return false;
  }
  double fe = 0.0, ge = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    fe = std::max(fe, std::fabs(f->GetTuple1(i) - out->GetPoint(i)[0]));
    const double* g = pg->GetTuple3(i);
    ge = std::max({ ge, std::fabs(g[0] - 1.0), std::fabs(g[1]), std::fabs(g[2]) });
  }
  for (vtkIdType t = 0; t < out->GetNumberOfCells(); ++t)
  {
    const double* g = cg->GetTuple3(t);
    ge = std::max({ ge, std::fabs(g[0] - 1.0), std::fabs(g[1]), std::fabs(g[2]) });
  }
  bool ok = checkRange("slab: max |f - x|", fe, 0.0, 1e-11);
  ok &= checkRange("slab: max gradient error (cells and points)", ge, 0.0, 1e-10);
  return ok;
}

bool expectError(const std::string& what, vtkDataSet* input, const std::string& words)
{
  vtkNew<vtkShellHarmonicField> filter;
  ErrorCatcher errors(filter);
  filter->SetInputData(input);
  filter->Update();
  std::cout << what << ": " << errors.text << "\n";
  return check(what + ": error mentions '" + words + "'",
           errors.text.find(words) != std::string::npos) &&
    check(what + ": empty output", filter->GetOutput()->GetNumberOfPoints() == 0);
}

bool checkBadInputs()
{
  const TetMesh mesh = slab(2, 0.0);
  bool ok = true;

  auto noArray = toUnstructuredGrid(mesh);
  noArray->GetPointData()->RemoveArray("ShellBoundary");
  ok &= expectError("no ShellBoundary", noArray, "no point array ShellBoundary");

  auto mixed = toUnstructuredGrid(mesh);
  const vtkIdType hex[8] = { 0, 1, 4, 3, 9, 10, 13, 12 };
  mixed->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  const vtkIdType tri[3] = { 0, 1, 4 };
  mixed->InsertNextCell(VTK_TRIANGLE, 3, tri);
  mixed->InsertNextCell(VTK_TRIANGLE, 3, tri);
  ok &= expectError("non-tet cells", mixed, "3 of 51 cells are not: 2 vtkTriangle, 1 vtkHexahedron");

  TetMesh noM1 = mesh;
  for (int& b : noM1.boundary)
  {
    b = b == 1 ? -1 : b;
  }
  ok &= expectError("no M1", toUnstructuredGrid(noM1), "ShellBoundary 1 (M1");

  vtkNew<vtkUnstructuredGrid> empty;
  ok &= expectError("empty input", empty, "empty");

  auto nan = toUnstructuredGrid(mesh);
  nan->GetPoints()->SetPoint(13, std::nan(""), 0.5, 0.5);
  ok &= expectError("NaN point", nan, "non-finite");
  return ok;
}

bool checkParameters()
{
  vtkNew<vtkShellHarmonicField> f;
  bool ok = checkNear("default Tolerance", f->GetTolerance(), 1e-8, 0);
  ok &= checkNear("default Solver", f->GetSolver(), 4, 0);
  ok &= check("default WarmStart off", !f->GetWarmStart());
  f->WarmStartOn();
  f->SetTolerance(10.0);
  ok &= checkNear("Tolerance clamped to 1", f->GetTolerance(), 1.0, 0);
  f->SetTolerance(0.0);
  ok &= checkNear("Tolerance clamped to 1e-16", f->GetTolerance(), 1e-16, 0);
  f->SetSolverToCholmod();
  ok &= checkNear("SetSolverToCholmod", f->GetSolver(), 3, 0);
  f->SetSolver(vtkShellHarmonicField::SolverType::SimplicialLDLT);
  ok &= checkNear("SetSolver(enum)", f->GetSolver(), 2, 0);
  f->SetSolverToConjugateGradient();
  ok &= checkNear("SetSolverToConjugateGradient", f->GetSolver(), 0, 0);
  f->SetSolver(7);
  ok &= checkNear("Solver clamped to 4", f->GetSolver(), 4, 0);
  f->SetSolver(vtkShellHarmonicField::SolverType::SimplicialLDLT);
  std::ostringstream os;
  f->Print(os);
  ok &= check("PrintSelf lists Tolerance, Solver, WarmStart",
    os.str().find("Tolerance: 1e-16") != std::string::npos &&
      os.str().find("Solver: 2") != std::string::npos &&
      os.str().find("WarmStart: On") != std::string::npos);
  return ok;
}
}

int TestShellHarmonicField(int, char*[])
{
  bool ok = checkParameters();
  ok &= checkSlab();
  ok &= checkSphere();
  ok &= checkBadInputs();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
