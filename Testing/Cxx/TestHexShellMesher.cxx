// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher, the whole pipeline, judged as the project's targets say: |d| = 1% of the
// bounding-box diagonal, L = 3, on a generated round torus (genus 1, both signs) and on the
// shared eight.off (genus 2, d > 0): only hexes, none inverted, mean scaled Jacobian >= 0.9
// (eight.off: >= 0.975),
// every layer = #quads hexes, conforming, two closed quad boundaries of M0's genus, hex volume
// = shell (tet) volume within 2% (the target; the mesher refines the automatic quad lattice
// until it is within MaximumVolumeError = 1.5%, and reports VolumeError and the refinement:
// eight.off at +1% needs it, 3.5% at the automatic lattice);
// the per-step times and the summary are in the field data; a cube-sphere with its exact
// polycube map (d < 0) is meshed with that map (InputPolycubeMapUsed); zero layers and a NaN
// thickness are errors naming the problem. With QuadMethod TriangleSplit (the fallback for
// surfaces without a valid polycube map) the torus at +1% is meshed from its triangles, paired
// into quads (all of them: the halves of its grid's quads) and split 2k x 2k: the same checks,
// k^2 (4 P + 3 (T - 2P)) hexes per layer for P pairs. The checks are HexShellMesherJudge.h's
// (shared with TestHexShellMesherModelsSlow, blub +1%).
#include "HexShellMesherJudge.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace hexshell_test;

namespace
{
struct ErrorText : public vtkCommand
{
  static ErrorText* New() { return new ErrorText; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  std::string Last;
};
}

int TestHexShellMesher(int, char*[])
{
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> torus;
  torus->SetShapeToTorus();
  torus->SetResolution(8); // the hexshell tool's default model
  torus->Update();
  ok &= judgeHexShellMesher(torus->GetOutput(), "torus", +1);
  ok &= judgeHexShellMesher(torus->GetOutput(), "torus", -1);

  // The fallback quads: three per triangle, k x k each (k = LatticeRefinement).
  {
    const double MIN_SPLIT_MEAN = 0.9; // measured 0.989: the torus's triangles pair into its grid
    ok &= judgeHexShellMesher(torus->GetOutput(), "torus (split triangles)", +1, 0, 0,
      vtkHexShellMesher::TRIANGLE_SPLIT, MIN_SPLIT_MEAN);
    vtkNew<vtkHexShellMesher> mesher;
    mesher->SetInputConnection(torus->GetOutputPort());
    mesher->SetThicknessUnitsToModelUnits();
    mesher->SetThickness(0.01 * torus->GetOutput()->GetLength());
    mesher->SetQuadMethod(vtkHexShellMesher::TRIANGLE_SPLIT);
    mesher->Update();
    vtkFieldData* fd = mesher->GetOutput()->GetFieldData();
    const double k = fieldValue(mesher->GetOutput(), "LatticeRefinement");
    const double pairs = fieldValue(mesher->GetQuadMesh(), "PairedTriangles") / 2,
                 nt = static_cast<double>(torus->GetOutput()->GetNumberOfCells());
    ok &= checkNear("split torus: every triangle paired", pairs, nt / 2, 0);
    ok &= checkNear("split torus: hexes per layer = k^2 (4 P + 3 (T - 2P))",
      fieldValue(mesher->GetOutput(), "HexesPerLayer"), k * k * (4 * pairs + 3 * (nt - 2 * pairs)),
      0);
    ok &= checkNear(
      "split torus: no polycube charts", fd->GetArray("PolycubeCharts")->GetTuple1(0), 0, 0);
  }

  // A surface that carries its own (exact) polycube map: step 1 uses it.
  vtkNew<vtkHexShellShapeSource> sphere;
  sphere->SetShapeToCubeSphere();
  sphere->GeneratePolycubeMapOn();
  sphere->Update();
  ok &= judgeHexShellMesher(sphere->GetOutput(), "cube-sphere (exact map)", -1, 1);

  // Errors, named.
  std::cout << "(errors expected next)" << std::endl;
  vtkNew<ErrorText> err;
  vtkNew<vtkHexShellMesher> bad;
  bad->AddObserver(vtkCommand::ErrorEvent, err);
  bad->SetInputConnection(torus->GetOutputPort());
  bad->SetNumberOfLayers(0);
  bad->Update();
  ok &= check("zero layers: empty and named (" + err->Last + ")",
    bad->GetOutput()->GetNumberOfCells() == 0 &&
      err->Last.find("zero layers") != std::string::npos);
  bad->SetNumberOfLayers(3);
  bad->SetThickness(std::nan(""));
  bad->Update();
  ok &= check("NaN thickness: empty and named (" + err->Last + ")",
    bad->GetOutput()->GetNumberOfCells() == 0 && err->Last.find("finite") != std::string::npos);

  const std::string eight = modelPath("eight.off");
  if (eight.empty())
  {
    return ok ? SKIPPED : EXIT_FAILURE;
  }
  auto surface = readSurface(eight);
  // One sign here (the torus has both) keeps the test fast; bench_pipeline runs both.
  // Its mean scaled Jacobian at least 0.975: the quad smoothing's trades and the sweep's mean
  // phase (without them 0.968).
  ok &= surface &&
    judgeHexShellMesher(surface, "eight.off", +1, 0, -1, vtkHexShellMesher::AUTOMATIC, 0.975);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
