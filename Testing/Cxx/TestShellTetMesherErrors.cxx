// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher on bad input: each case must give an error that names the problem, an empty
// output, and no crash: empty input, no ShellBoundary array, only one boundary, a label other
// than 0/1, lines, quads, NaN coordinates, non-nested surfaces, intersecting surfaces.
#include "HexShellTestUtilities.h"
#include "ShellTestInputs.h"
#include "vtkShellTetMesher.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkPoints.h"

#include <iostream>
#include <string>

using namespace hexshell_test;

namespace
{
struct ErrorCatcher
{
  std::string last;
  int count = 0;
  static void callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCatcher*>(clientData);
    ++self->count;
    self->last = callData ? static_cast<const char*>(callData) : "";
  }
};

bool expectError(const std::string& name, vtkPolyData* input, const std::string& expectedWords)
{
  vtkNew<vtkShellTetMesher> mesher;
  ErrorCatcher catcher;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(ErrorCatcher::callback);
  cb->SetClientData(&catcher);
  mesher->AddObserver(vtkCommand::ErrorEvent, cb);
  mesher->SetInputData(input);
  mesher->Update();
  const vtkIdType cells = mesher->GetOutput()->GetNumberOfCells();
  std::cout << name << ": " << catcher.count << " error(s): " << catcher.last << "\n";
  bool ok = check(name + ": an error was reported", catcher.count > 0);
  ok &= check(name + ": empty output", cells == 0);
  ok &= check(name + ": the error names '" + expectedWords + "'",
    catcher.last.find(expectedWords) != std::string::npos);
  return ok;
}
}

int TestShellTetMesherErrors(int, char*[])
{
  bool ok = true;
  auto outer = shell_test::sphere(1.0, 12);
  auto inner = shell_test::sphere(0.5, 10);

  vtkNew<vtkPolyData> empty;
  ok &= expectError("empty input", empty, "empty");

  auto noArray = shell_test::makeShell(outer, inner);
  noArray->GetCellData()->RemoveArray("ShellBoundary");
  ok &= expectError("no ShellBoundary", noArray, "ShellBoundary");

  auto one = shell_test::makeShell(outer, inner);
  vtkDataArray* b = one->GetCellData()->GetArray("ShellBoundary");
  for (vtkIdType c = 0; c < one->GetNumberOfCells(); ++c)
  {
    b->SetTuple1(c, 0);
  }
  ok &= expectError("only one boundary", one, "Only one shell boundary");

  auto two = shell_test::makeShell(outer, inner);
  two->GetCellData()->GetArray("ShellBoundary")->SetTuple1(3, 2);
  ok &= expectError("label 2", two, "only 0 (M0) and 1 (M1)");

  auto lines = shell_test::makeShell(outer, inner);
  vtkNew<vtkCellArray> l;
  const vtkIdType seg[2] = { 0, 1 };
  l->InsertNextCell(2, seg);
  lines->SetLines(l);
  ok &= expectError("lines", lines, "not a triangle surface");

  vtkNew<vtkCubeSource> cubeSrc;
  vtkNew<vtkCleanPolyData> quadClean;
  quadClean->SetInputConnection(cubeSrc->GetOutputPort());
  quadClean->Update();
  vtkNew<vtkPolyData> quadCube;
  quadCube->ShallowCopy(quadClean->GetOutput());
  quadCube->GetPointData()->Initialize();
  ok &= expectError("quads", shell_test::makeShell(quadCube, inner), "not triangles");

  auto nan = shell_test::makeShell(outer, inner);
  nan->GetPoints()->SetPoint(5, std::nan(""), 0, 0);
  ok &= expectError("NaN coordinates", nan, "NaN");

  const double far[3] = { 3.0, 0.0, 0.0 };
  ok &= expectError("not nested", shell_test::makeShell(outer, shell_test::sphere(0.5, 10, far)),
    "not nested");

  const double shifted[3] = { 0.8, 0.0, 0.0 };
  ok &= expectError("intersecting surfaces",
    shell_test::makeShell(outer, shell_test::sphere(0.5, 10, shifted)), "self-intersection");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
