// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher on a judged model whose polycube is the single cube that squeezes whole
// parts of the surface: blub at d = +1% of the bounding-box diagonal, L = 3, judged as the
// targets say (HexShellMesherJudge.h: only hexes, none inverted, mean scaled Jacobian >= 0.9,
// equal layers, conforming, two closed boundaries of genus 0, hex volume = shell volume within
// 2%, no quad far from M0). Before the area-first distortion reduction of squeezed maps
// (reduceMapDistortion, PolycubeDistortion.h; the mesher's SqueezedAreaWeight 0.5) its cube's
// fins and tail got a few lattice cells (area distortion mean 36268), quads spanned them and
// the hexes missed 19.8% of the volume; now the cube's area distortion mean is 1.5 and the
// volume error -1.37% (SJ worst / mean 0.349 / 0.907, 29376 quads at u/6). About 80-100 s on the
// 2-core machine, hence label "slow" (run by .ci/run, which sets HEXSHELL_RUN_SLOW_TESTS=1; skipped
// elsewhere).
#include "HexShellMesherJudge.h"
#include "HexShellTestUtilities.h"

#include <cstdlib>
#include <iostream>

using namespace hexshell_test;

int TestHexShellMesherModelsSlow(int, char*[])
{
  if (!slowTestsEnabled("mesh blub at +1% (about 90 s)"))
  {
    return SKIPPED;
  }
  int exitCode = 0;
  auto surface = readModel("blub_triangulated.obj", exitCode);
  if (!surface)
  {
    return exitCode;
  }
  // The map is still the single cube (blub's shape-following labelings do not embed).
  const bool ok = judgeHexShellMesher(surface, "blub_triangulated.obj", +1, 0, 6);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
