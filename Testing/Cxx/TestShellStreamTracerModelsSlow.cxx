// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The rest of issue 3's judged shells (TestShellStreamTracerModels has eight +-1% and bunny
// +1%): rocker-arm, kitten and fertility at |d| = 1% of the bounding-box diagonal, inward and
// outward, and the bunny inward. Same checks (ShellTracerModelCase.h): every curve from M0
// reaches M1, f within [0, 1], no interior extremum. The bunny at -1% genuinely splits (its
// ears are thinner than 2%): vtkOffsetShell refuses it (checked here) and reports the largest
// safe thickness as about -0.0189 = -0.76% of the diagonal, so the inward bunny is run at
// -0.75%. Measured 06:50 UTC (load ~3): 77k-101k tets per rocker-arm / kitten shell, 48k-49k
// for fertility, 6-12 s per shell, about 50 s in all: hence label "slow" (run by .ci/run,
// which sets HEXSHELL_RUN_SLOW_TESTS=1; skipped elsewhere).
#include "ShellTracerModelCase.h"

#include "vtkOffsetShell.h"

#include <cstdlib>
#include <utility>
#include <vector>

using namespace hexshell_test;

int TestShellStreamTracerModelsSlow(int, char*[])
{
  if (!std::getenv("HEXSHELL_RUN_SLOW_TESTS"))
  {
    std::cout << "SKIPPED: set HEXSHELL_RUN_SLOW_TESTS=1 to run the tracer on the five judged models\n";
    return SKIPPED;
  }
  bool ok = true;
  // The bunny at -1% of the diagonal: vtkOffsetShell must refuse it (empty output).
  {
    const std::string path = modelPath("bunny.obj");
    if (path.empty())
    {
      return SKIPPED;
    }
    auto surface = readSurface(path);
    if (!surface)
    {
      return EXIT_FAILURE;
    }
    vtkNew<vtkOffsetShell> offset;
    offset->SetInputData(surface);
    offset->SetThickness(-0.01 * surface->GetLength());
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
