// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher on a coarse CAD-like triangulation: the box torus (a square ring of eight
// unit cubes) with each cube face two triangles, 64 triangles in all, edges up to 35 times the
// shell's thickness. TetGen keeps M0's triangles, so without the split of M0's long edges for
// steps 1-3 the tets next to them span the shell and thousands of hexes fold (the untangling
// then runs for many minutes). Judged at both signs as the targets say (HexShellMesherJudge.h),
// with InputEdgesSplit > 0 and the quads from the input's own (exact) polycube; and the same
// surface at a fine resolution, where no edge is long, splits none. Label "slow" (a minute or
// two on the 2-core machine).
#include "HexShellMesherJudge.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellShapeSource.h"

#include <cstdlib>
#include <iostream>

using namespace hexshell_test;

int TestHexShellMesherCoarseSlow(int, char*[])
{
  if (!slowTestsEnabled("mesh a 64-triangle box torus at +-1% (a minute or two)"))
  {
    return SKIPPED;
  }
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> box;
  box->SetShapeToBoxTorus();
  box->SetResolution(1);
  box->Update();
  vtkPolyData* coarse = box->GetOutput();
  ok &= checkNear("coarse box torus: triangles", coarse->GetNumberOfCells(), 64, 0);
  for (const double sign : { +1.0, -1.0 })
  {
    ok &= judgeHexShellMesher(coarse, "coarse box torus", sign);
  }
  // The split itself, and none on a fine triangulation.
  for (const int resolution : { 1, 8 })
  {
    vtkNew<vtkHexShellShapeSource> shape;
    shape->SetShapeToBoxTorus();
    shape->SetResolution(resolution);
    vtkNew<vtkHexShellMesher> mesher;
    mesher->SetInputConnection(shape->GetOutputPort());
    mesher->SetNumberOfLayers(1);
    mesher->SetQuadMethod(vtkHexShellMesher::TRIANGLE_SPLIT);
    mesher->Update();
    vtkDataArray* split = mesher->GetOutput()->GetFieldData()->GetArray("InputEdgesSplit");
    const std::string what = "resolution " + std::to_string(resolution) + ": InputEdgesSplit";
    if (check(what + " present", split != nullptr))
    {
      std::cout << what << " " << split->GetTuple1(0) << "\n";
      ok &= resolution == 1 ? checkRange(what, split->GetTuple1(0), 100, 1e5)
                            : checkNear(what, split->GetTuple1(0), 0, 0);
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
