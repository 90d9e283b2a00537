// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellStreamTracer on the shells of shared models (ShellTracerModelCase.h: OffsetShell at
// |d| = 1% of the bounding-box diagonal -> ShellTetMesh -> ShellHarmonicField, every M0 vertex
// a seed, RK4): every curve reaches M1, f within [0, 1]. The fast cases: eight inward and
// outward, bunny outward. The other judged models are in TestShellStreamTracerModelsSlow.
// HEXSHELL_TRACER_CASES="model:fraction,..." replaces the list (for diagnosis).
#include "ShellTracerModelCase.h"

#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

using namespace hexshell_test;

int TestShellStreamTracerModels(int, char*[])
{
  std::vector<std::pair<std::string, double>> cases = { { "eight.off", -0.01 }, { "eight.off", 0.01 },
    { "bunny.obj", 0.01 } };
  if (const char* env = std::getenv("HEXSHELL_TRACER_CASES"))
  {
    cases.clear();
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ','))
    {
      const auto colon = item.rfind(':');
      if (colon != std::string::npos)
      {
        cases.emplace_back(item.substr(0, colon), std::atof(item.c_str() + colon + 1));
      }
    }
  }
  // A case whose model is neither in Data/ nor in the shared folder is skipped alone (eight.off
  // is in Data/); the test skips only where no case ran.
  bool ok = true;
  int ran = 0;
  for (const auto& c : cases)
  {
    const int r = runTracerModelCase(c.first, c.second);
    if (r == SKIPPED)
    {
      continue;
    }
    ++ran;
    ok &= r == 1;
  }
  return ran == 0 ? SKIPPED : ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
