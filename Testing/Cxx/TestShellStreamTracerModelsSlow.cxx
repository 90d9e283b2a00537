// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The rest of issue 3's judged shells (TestShellStreamTracerModels has eight +-1% and bunny
// +1%): rocker-arm, kitten and fertility at |d| = 1% of the bounding-box diagonal, inward and
// outward, and the bunny inward. Same checks (ShellTracerModelCase.h): every curve from M0
// reaches M1, f within [0, 1], no interior extremum. The bunny at -1% genuinely splits (its
// ears are thinner than 2%): vtkOffsetShell refuses it (checked here) and reports the largest
// safe thickness as about -0.0189 = -0.76% of the diagonal, so the inward bunny is run at
// -0.75%. Measured 08:00 UTC (load ~8, with ShellTetMesh's interior seed layers): 99k tets
// (bunny -0.75%), 379k-405k (rocker-arm), 345k-346k (kitten), 117k-124k (fertility), 10-26 s
// per shell, about 2 min in all; every curve reached M1, no positive coupling had to be
// dropped (ShellHarmonicField's repair; with the earlier one-or-two-tets-across meshes it
// dropped 19-317 per shell and was what kept f in [0, 1]). Hence label "slow" (run by .ci/run,
// which sets HEXSHELL_RUN_SLOW_TESTS=1; skipped elsewhere).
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
  // The bunny at -1% of the diagonal: vtkOffsetShell must refuse it (empty output).
  {
    int exitCode = 0;
    auto surface = readModel("bunny.obj", exitCode);
    if (!surface)
    {
      return exitCode;
    }
    vtkNew<vtkOffsetShell> offset;
    offset->SetInputData(surface);
    offset->SetThickness(-0.01 * surface->GetLength());
    offset->SetThicknessUnitsToModelUnits();
    offset->SetAdaptiveThickness(false);
    std::cout << "bunny at -1%: vtkOffsetShell is expected to refuse it (an error follows)\n";
    offset->Update();
    ok &= check("bunny at -1%: vtkOffsetShell refuses the splitting offset",
      offset->GetOutput()->GetNumberOfCells() == 0);
  }
  const std::vector<std::pair<std::string, double>> cases = { { "bunny.obj", -0.0075 },
    { "rocker-arm.obj", -0.01 }, { "rocker-arm.obj", 0.01 }, { "kitten.nf20k.off", -0.01 },
    { "kitten.nf20k.off", 0.01 }, { "fertility.off", -0.01 }, { "fertility.off", 0.01 } };
  for (const auto& c : cases)
  {
    const int r = runTracerModelCase(c.first, c.second);
    if (r == SKIPPED)
    {
      return SKIPPED;
    }
    ok &= r == 1;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
