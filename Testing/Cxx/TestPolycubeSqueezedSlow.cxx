// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeMap's area-first distortion reduction of a squeezed map (SqueezedAreaWeight,
// Core reduceMapDistortion), on blub, whose polycube is the single cube that squeezes its fins
// and tail (mean area distortion 36268 before step 4e):
// - SqueezedAreaWeight 0 (the reduction as on any other map, which refuses every result here
//   because the mean angle distortion would rise): the cube stays squeezed (area mean > 1000);
// - 0.1: valid, 6 charts, area mean 2.38 (< 3), angle mean 1.22 and max 8.0
//   (< 1.3 and < 30), and its quad mesh at the defaults meets issue 4's criteria
//   (QuadMeshChecks.h: no folded quad, mean scaled Jacobian 0.932 >= 0.9, ...);
// - the default 0.5 (as vtkHexShellMesher's): area mean 1.50 (< 2), angle max 11.6 (< 30), the areas more even
//   than at 0.1 and the angles less.
// Three polycube maps of blub, about 25 s each on the 2-core machine, hence label "slow" (run
// by .ci/run, which sets HEXSHELL_RUN_SLOW_TESTS=1; skipped elsewhere).
#include "HexShellTestUtilities.h"
#include "QuadMeshChecks.h"
#include "vtkPolycubeMap.h"
#include "vtkPolycubeQuadMesher.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <iostream>
#include <string>

using namespace hexshell_test;

int TestPolycubeSqueezedSlow(int, char*[])
{
  if (!slowTestsEnabled("map blub three times (about 75 s)"))
  {
    return SKIPPED;
  }
  int exitCode = 0;
  auto surface = readModel("blub_triangulated.obj", exitCode);
  if (!surface)
  {
    return exitCode;
  }
  bool ok = true;
  double areaMean[3] = { 0, 0, 0 }, angleMean[3] = { 0, 0, 0 };
  const double weights[3] = { 0.0, 0.1, 0.5 };
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkPolycubeMap> map;
    map->SetInputData(surface);
    if (i != 2)
    {
      map->SetSqueezedAreaWeight(weights[i]);
    }
    map->Update();
    vtkPolyData* m0 = map->GetOutput(0);
    const std::string what = "blub, SqueezedAreaWeight " + std::to_string(weights[i]);
    areaMean[i] = fieldValue(m0, "AreaDistortionMean");
    angleMean[i] = fieldValue(m0, "AngleDistortionMean");
    const double angleMax = fieldValue(m0, "AngleDistortionMax");
    std::cout << what << ": area mean " << areaMean[i] << ", angle mean / max " << angleMean[i]
              << " / " << angleMax << "\n";
    ok &= checkNear(what + ": valid", fieldValue(m0, "PolycubeValid"), 1, 0);
    ok &= checkNear(what + ": the single cube", fieldValue(m0, "NumberOfCharts"), 6, 0);
    if (i == 0)
    {
      ok &= checkRange(what + ": still squeezed (area mean)", areaMean[i], 1000, 1e300);
      continue;
    }
    ok &= checkRange(what + ": area mean", areaMean[i], 1.0, i == 1 ? 3.0 : 2.0);
    ok &= checkRange(what + ": angle max", angleMax, 1.0, 30.0);
    if (i == 1)
    {
      ok &= checkRange(what + ": angle mean", angleMean[i], 1.0, 1.3);
      // Issue 4's criteria on the quad mesh of the map at 0.1, at the quad mesher's defaults.
      vtkNew<vtkPolycubeQuadMesher> qm;
      qm->SetInputData(m0);
      qm->Update();
      const quadmesh_check::Numbers n = quadmesh_check::measure(qm->GetOutput(), m0);
      quadmesh_check::print(what + " (quad mesh)", n);
      ok &= quadmesh_check::passes(what, n, 2);
    }
  }
  ok &= check("0.5 evens the areas more than 0.1", areaMean[2] < areaMean[1]);
  ok &= check("0.5 keeps the angles less than 0.1", angleMean[2] > angleMean[1]);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
