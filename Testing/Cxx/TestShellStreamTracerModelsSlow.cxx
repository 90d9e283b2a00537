// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The judged shells that TestShellStreamTracerModels leaves out (ShellTracerModelCase.h: the
// same checks): rocker-arm, kitten and fertility at |d| = 1% of the bounding-box diagonal,
// inward and outward, and the bunny inward at -0.75%: at -1% its offset splits (parts thinner
// than 2|d|), which vtkOffsetShell must refuse (checked here). Label "slow": runs where
// HEXSHELL_RUN_SLOW_TESTS=1 (.ci/run sets it), skipped elsewhere.
#include "ShellTracerModelCase.h"

#include "vtkOffsetShell.h"

#include <cstdlib>
#include <utility>
#include <vector>

using namespace hexshell_test;

int TestShellStreamTracerModelsSlow(int, char*[])
{
  if (!slowTestsEnabled("run the tracer on the five judged models"))
  {
    return SKIPPED;
  }
  bool ok = true;
  // The bunny at -1% of the diagonal (where the shared models are; else Data/'s humanoid, whose
  // limbs are thinner than 2% of its diagonal too): vtkOffsetShell with AdaptiveThickness off
  // must refuse it (empty output).
  {
    int exitCode = 0;
    const char* thin = findModel("bunny.obj").empty() ? "humanoid.off" : "bunny.obj";
    auto surface = readModel(thin, exitCode);
    if (!surface)
    {
      return exitCode;
    }
    vtkNew<vtkOffsetShell> offset;
    offset->SetInputData(surface);
    offset->SetThickness(-0.01 * surface->GetLength());
    offset->SetThicknessUnitsToModelUnits();
    offset->SetAdaptiveThickness(false);
    std::cout << thin << " at -1%: vtkOffsetShell is expected to refuse it (an error follows)\n";
    offset->Update();
    ok &= check(std::string(thin) + " at -1%: vtkOffsetShell refuses the splitting offset",
      offset->GetOutput()->GetNumberOfCells() == 0);
  }
  const std::vector<std::pair<std::string, double>> cases = { { "bunny.obj", -0.0075 },
    { "rocker-arm.obj", -0.01 }, { "rocker-arm.obj", 0.01 }, { "kitten.nf20k.off", -0.01 },
    { "kitten.nf20k.off", 0.01 }, { "fertility.off", -0.01 }, { "fertility.off", 0.01 } };
  const int r = runTracerModelCases(cases);
  return r == EXIT_SUCCESS && !ok ? EXIT_FAILURE : r;
}
