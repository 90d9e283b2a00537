// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The judgement of a vtkHexShellMesher run as the project's targets say (TestHexShellMesher,
// TestHexShellMesherModelsSlow): |d| = 1% of the bounding-box diagonal (sign `sign`), L = 3;
// only hexes, none inverted, mean scaled Jacobian >= 0.9, every layer = #quads hexes,
// conforming, two closed quad boundaries of M0's genus, hex volume = shell (tet) volume within
// 2% (and the mesher's own VolumeError within its MaximumVolumeError, 1.5%), no quad far from
// M0, and the field data the mesher documents.
#ifndef HexShellMesherJudge_h
#define HexShellMesherJudge_h

#include "HexShellMeshChecks.h"
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace hexshell_test
{
/// `expectGivenMap`: the expected InputPolycubeMapUsed; `expectCharts` >= 0: the expected
/// PolycubeCharts (6 = the single cube). `quadMethod`: the mesher's QuadMethod (the field
/// QuadMeshMethod must then be 1 for TRIANGLE_SPLIT, else 0), `minimumMean`: the mean scaled
/// Jacobian asked for (the target's 0.9 for the polycube quads).
inline bool judgeHexShellMesher(vtkPolyData* surface, const std::string& name, double sign,
  int expectGivenMap = 0, int expectCharts = -1, int quadMethod = vtkHexShellMesher::AUTOMATIC,
  double minimumMean = 0.9)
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
  mesher->SetThicknessUnitsToModelUnits();
  mesher->SetThickness(sign * 0.01 * rep.diagonal);
  mesher->SetNumberOfLayers(3);
  mesher->SetQuadMethod(quadMethod);
  mesher->Update();
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  const std::string what = name + (sign > 0 ? " d=+1%" : " d=-1%");
  if (!check(what + ": hex mesh produced", hex->GetNumberOfCells() > 0))
  {
    return false;
  }
  const hexshell::HexShellCheck c =
    hexshell::checkHexShell(hex, mesher->GetTetMesh(), rep.genus, minimumMean, 0.02);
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
  const bool split = quadMethod == vtkHexShellMesher::TRIANGLE_SPLIT;
  ok &= check(what + ": field QuadMeshMethod", fd->GetArray("QuadMeshMethod") != nullptr) &&
    checkNear(
      what + ": QuadMeshMethod", fd->GetArray("QuadMeshMethod")->GetTuple1(0), split ? 1 : 0, 0);
  ok &= checkNear(what + ": field Genus", fd->GetArray("Genus")->GetTuple1(0), rep.genus, 0);
  // The quad smoothing: 10 iterations (vtkPolycubeQuadMesher's default) times the lattice
  // refinement k on a shape-following map (more than 6 charts), at most 100; 10 otherwise.
  vtkDataArray* smoothing = fd->GetArray("QuadSmoothingIterations");
  if (check(what + ": field QuadSmoothingIterations", smoothing != nullptr))
  {
    const int k = static_cast<int>(fd->GetArray("LatticeRefinement")->GetTuple1(0));
    vtkDataArray* charts = fd->GetArray("PolycubeCharts");
    ok &= check(what + ": field PolycubeCharts", charts != nullptr);
    const bool shapeFollowing = charts && charts->GetTuple1(0) > 6 && k > 1;
    if (charts && expectCharts >= 0)
    {
      ok &= checkNear(what + ": PolycubeCharts", charts->GetTuple1(0), expectCharts, 0);
    }
    ok &= checkNear(what + ": QuadSmoothingIterations = 30 k (refined shape map) or 10",
      smoothing->GetTuple1(0), shapeFollowing ? std::min(100, 30 * k) : 10, 0);
  }
  ok &= checkNear(what + ": field HexesPerLayer", fd->GetArray("HexesPerLayer")->GetTuple1(0),
    double(c.hexesPerLayer), 0);
  return ok;
}
}

#endif
