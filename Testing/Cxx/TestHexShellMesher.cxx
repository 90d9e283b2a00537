// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher, the whole pipeline, judged as the project's targets say: |d| = 1% of the
// bounding-box diagonal, L = 3, on a generated round torus (genus 1, both signs) and on the
// shared eight.off (genus 2, d > 0): only hexes, none inverted, mean scaled Jacobian >= 0.9,
// every layer = #quads hexes, conforming, two closed quad boundaries of M0's genus, hex volume
// = shell (tet) volume within 2% (the target; the mesher refines the automatic quad lattice
// until it is within MaximumVolumeError = 1.5%, and reports VolumeError and the refinement:
// eight.off at +1% needs it, 3.5% at the automatic lattice);
// the per-step times and the summary are in the field data; a cube-sphere with its exact
// polycube map (d < 0) is meshed with that map (InputPolycubeMapUsed); zero layers and a NaN
// thickness are errors naming the problem.
#include "HexShellMeshChecks.h"
#include "HexShellSurfaceTools.h"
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

bool judge(vtkPolyData* surface, const std::string& name, double sign, int expectGivenMap = 0)
{
  hexshell::SurfaceReport rep;
  std::string why;
  if (!check(name + " is a valid surface: " + why,
        hexshell::checkClosedSurface(surface, name, rep, why)))
  {
    return false;
  }
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetThickness(sign * 0.01 * rep.diagonal);
  mesher->SetNumberOfLayers(3);
  mesher->Update();
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  const std::string what = name + (sign > 0 ? " d=+1%" : " d=-1%");
  if (!check(what + ": hex mesh produced", hex->GetNumberOfCells() > 0))
  {
    return false;
  }
  const hexshell::HexShellCheck c =
    hexshell::checkHexShell(hex, mesher->GetTetMesh(), rep.genus, 0.9, 0.02);
  vtkFieldData* fd = hex->GetFieldData();
  std::cout << what << ": " << hex->GetNumberOfCells() << " hexes (" << c.hexesPerLayer
            << " per layer), SJ " << c.quality.scaledJacobian[0] << " / "
            << c.quality.scaledJacobian[1] << ", inverted " << c.quality.inverted
            << ", genus M0/M1 " << c.genusM0 << "/" << c.genusM1 << ", volume " << c.hexVolume
            << " vs " << c.shellVolume << " (lattice u/"
            << fd->GetArray("LatticeRefinement")->GetTuple1(0) << "), time "
            << fd->GetArray("TimeTotal")->GetTuple1(0) << " s\n";
  bool ok = check(what + ": " + c.failures, c.ok());
  ok &= checkNear(what + ": layers", c.numberOfLayers, 3, 0);
  ok &= checkRange(what + ": worst scaled Jacobian", c.quality.scaledJacobian[0], 1e-6, 1.0);
  for (const char* a :
    { "TimeOffsetShell", "TimeShellTetMesh", "TimeShellHarmonicField", "TimePolycubeMap",
      "TimePolycubeQuadMesh", "TimeShellHexSweep", "TimeTotal", "Genus", "NumberOfTets",
      "HexesPerLayer", "ScaledJacobianMean", "InvertedHexes", "LatticeRefinement", "VolumeError" })
  {
    ok &= check(what + ": field data " + a, fd->GetArray(a) != nullptr);
  }
  ok &=
    checkRange(what + ": field VolumeError", fd->GetArray("VolumeError")->GetTuple1(0), 0, 0.015);
  ok &=
    checkNear(what + ": field VolumeError = the check's", fd->GetArray("VolumeError")->GetTuple1(0),
      std::fabs(c.hexVolume - c.shellVolume) / std::fabs(c.shellVolume), 1e-9);
  ok &= check(what + ": field QuadsFarFromM0", fd->GetArray("QuadsFarFromM0") != nullptr) &&
    checkNear(what + ": no quad far from M0", fd->GetArray("QuadsFarFromM0")->GetTuple1(0), 0, 0);
  ok &= checkNear(what + ": field InputPolycubeMapUsed",
    fd->GetArray("InputPolycubeMapUsed")->GetTuple1(0), expectGivenMap, 0);
  ok &= checkNear(what + ": field Genus", fd->GetArray("Genus")->GetTuple1(0), rep.genus, 0);
  // The quad smoothing: 10 iterations (vtkPolycubeQuadMesher's default) times the lattice
  // refinement k on a shape-following map (more than 6 charts), at most 100; 10 otherwise.
  vtkDataArray* smoothing = fd->GetArray("QuadSmoothingIterations");
  if (check(what + ": field QuadSmoothingIterations", smoothing != nullptr))
  {
    const int k = static_cast<int>(fd->GetArray("LatticeRefinement")->GetTuple1(0));
    const bool shapeFollowing = !expectGivenMap && k > 1;
    ok &= checkNear(what + ": QuadSmoothingIterations = 10 k (refined shape map) or 10",
      smoothing->GetTuple1(0), shapeFollowing ? std::min(100, 10 * k) : 10, 0);
  }
  ok &= checkNear(what + ": field HexesPerLayer", fd->GetArray("HexesPerLayer")->GetTuple1(0),
    double(c.hexesPerLayer), 0);
  return ok;
}
}

int TestHexShellMesher(int, char*[])
{
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> torus;
  torus->SetShapeToTorus();
  torus->SetResolution(8); // the hexshell tool's default model
  torus->Update();
  ok &= judge(torus->GetOutput(), "torus", +1);
  ok &= judge(torus->GetOutput(), "torus", -1);

  // A surface that carries its own (exact) polycube map: step 1 uses it.
  vtkNew<vtkHexShellShapeSource> sphere;
  sphere->SetShapeToCubeSphere();
  sphere->GeneratePolycubeMapOn();
  sphere->Update();
  ok &= judge(sphere->GetOutput(), "cube-sphere (exact map)", -1, 1);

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
  ok &= surface && judge(surface, "eight.off", +1);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
