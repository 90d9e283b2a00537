// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher on hand-made shells: concentric spheres (M0 outside, then M0 inside), a cube
// in a cube, a torus in a torus (genus 1, non-convex), a thin sphere shell, and with
// PreserveBoundary off. Every mesh: tets of positive volume whose total equals
// vol(outer) - vol(inner) of the polyhedral surfaces to 1e-6 relative, no tet with four
// vertices on one boundary, input ids and boundary triangles kept. The automatic edge length
// must let every radial segment of the sphere shell cross at least three tets, also in a 1%
// shell whose boundary triangles are six times larger than the thickness (interior seeds).
#include "HexShellTestUtilities.h"
#include "ShellTestInputs.h"
#include "vtkShellTetMesher.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkStaticCellLocator.h"

#include <iostream>

using namespace hexshell_test;

namespace
{
bool meshAndCheck(const std::string& name, vtkPolyData* m0, vtkPolyData* m1, double target,
  bool preserve, vtkSmartPointer<vtkUnstructuredGrid>* keep = nullptr, double ratio = 1.5)
{
  auto shell = shell_test::makeShell(m0, m1);
  vtkNew<vtkShellTetMesher> mesher;
  mesher->SetInputData(shell);
  mesher->SetTargetEdgeLength(target);
  mesher->SetPreserveBoundary(preserve);
  mesher->SetRadiusEdgeRatio(ratio);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const double expected =
    std::fabs(shell_test::enclosedVolume(m0) - shell_test::enclosedVolume(m1));
  bool ok = shell_test::checkShellMesh(name, shell, mesh, expected, preserve);
  const double minDihedral = fieldValue(mesh, "MinimumDihedralAngle");
  const double maxRatio = fieldValue(mesh, "MaximumRadiusEdgeRatio");
  std::cout << "  min dihedral " << minDihedral << " deg, max radius-edge " << maxRatio
            << ", edge " << fieldValue(mesh, "TargetEdgeLength") << ", thickness "
            << fieldValue(mesh, "EstimatedThickness") << ", Steiner points "
            << fieldValue(mesh, "SteinerPointsAdded") << "\n";
  ok &= checkRange(name + " MinimumDihedralAngle", minDihedral, 1e-6, 70.53);
  ok &= checkRange(name + " MaximumRadiusEdgeRatio", maxRatio, 0.6123, 1e6);
  if (keep)
  {
    *keep = mesh;
  }
  return ok;
}

/// Of the candidate cells (the locator's bins), those the segment a-b really crosses.
int crossedTets(vtkUnstructuredGrid* mesh, vtkIdList* candidates, double a[3], double b[3])
{
  vtkNew<vtkGenericCell> cell;
  int n = 0;
  for (vtkIdType i = 0; i < candidates->GetNumberOfIds(); ++i)
  {
    mesh->GetCell(candidates->GetId(i), cell);
    double t, x[3], pc[3];
    int sub;
    if (cell->IntersectWithLine(a, b, 0.0, t, x, pc, sub))
    {
      ++n;
    }
  }
  return n;
}

/// Fewest tets crossed by 200 random radial segments from radius a to radius b (directions
/// from the random sequence of the given seed).
int fewestCrossed(vtkUnstructuredGrid* mesh, double a, double b, int seed = 11)
{
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(mesh);
  loc->BuildLocator();
  vtkNew<vtkMinimalStandardRandomSequence> rnd;
  rnd->SetSeed(seed);
  int fewest = 1 << 30;
  for (int k = 0; k < 200; ++k)
  {
    double d[3];
    for (int c = 0; c < 3; ++c)
    {
      d[c] = rnd->GetRangeValue(-1, 1);
      rnd->Next();
    }
    vtkMath::Normalize(d);
    double p0[3] = { a * d[0], a * d[1], a * d[2] };
    double p1[3] = { b * d[0], b * d[1], b * d[2] };
    vtkNew<vtkIdList> cells;
    loc->FindCellsAlongLine(p0, p1, 0.0, cells);
    fewest = std::min(fewest, crossedTets(mesh, cells, p0, p1));
  }
  return fewest;
}

/// Radial segments from the inner sphere to the outer one cross at least three tets.
bool checkCrossings(vtkUnstructuredGrid* mesh, double rIn, double rOut)
{
  // Stay clear of the polyhedral boundaries (inscribed in the spheres).
  const int fewest = fewestCrossed(mesh, rIn * 1.02, rOut * 0.98, 7);
  std::cout << "  fewest tets along a radial segment: " << fewest << "\n";
  return checkRange("tets crossed by every radial segment", fewest, 3, 1e9);
}
}

int TestShellTetMesher(int, char*[])
{
  bool ok = true;
  auto outer = shell_test::sphere(1.0, 24);
  auto inner = shell_test::sphere(0.5, 16);

  vtkSmartPointer<vtkUnstructuredGrid> auto1;
  ok &= meshAndCheck("spheres, M0 outer", outer, inner, 0.0, true, &auto1);
  ok &= checkNear("estimated thickness", fieldValue(auto1, "EstimatedThickness"), 0.5, 0.03);
  ok &= checkCrossings(auto1, 0.5, 1.0);
  ok &= meshAndCheck("spheres, M0 inner", inner, outer, 0.0, true);
  ok &= meshAndCheck("spheres, boundary not preserved", outer, inner, 0.15, false);

  ok &= meshAndCheck("cube in cube", shell_test::cube(2.0), shell_test::cube(1.0), 0.0, true);
  ok &= meshAndCheck("cube in cube, M0 inner", shell_test::cube(1.0), shell_test::cube(2.0), 0.0,
    true);

  // Genus 1, non-convex; the inner torus has the same ring.
  ok &= meshAndCheck("torus in torus", shell_test::torus(1.0, 0.4, 24),
    shell_test::torus(1.0, 0.2, 16), 0.0, true);

  // A thin shell (thickness 0.04, triangles about 0.1 across).
  ok &= meshAndCheck("thin sphere shell", shell_test::sphere(1.0, 48), shell_test::sphere(0.96, 40),
    0.05, true);

  // A 1% shell (thickness 0.035 = 1% of the bounding-box diagonal) between two coarse spheres
  // whose triangles (about 0.2 across) are six times larger than the thickness. TetGen may not
  // split the kept boundary triangles, so without the interior seeds tets span the shell (a
  // radial segment crosses one or two); with them every radial segment crosses at least three.
  {
    const double rOut = 1.0, rIn = 1.0 - 0.01 * 2.0 * std::sqrt(3.0);
    // Polyhedral spheres of resolution 32: the outer one dips to about 0.9935 between its
    // vertices, the inner one reaches rIn at its vertices; the segments stay between them.
    const double a = rIn + 0.001, b = 0.992;
    vtkSmartPointer<vtkUnstructuredGrid> seeded, plain;
    ok &= meshAndCheck("1% sphere shell, big triangles", shell_test::sphere(rOut, 32),
      shell_test::sphere(rIn, 32), 0.0, true, &seeded);
    const int fewestSeeded = fewestCrossed(seeded, a, b);
    std::cout << "  fewest tets along a radial segment: " << fewestSeeded << ", interior seeds "
              << fieldValue(seeded, "InteriorSeedsUsed") << "\n";
    ok &= checkRange("1% shell: fewest tets crossed (seeds)", fewestSeeded, 3, 1e9);
    ok &= checkRange("1% shell: interior seeds kept", fieldValue(seeded, "InteriorSeedsUsed"),
      2 * 962, 2 * 962 * 1.2);
    // 17229 tets measured (TetGen 1.5.0); the range allows other TetGen builds.
    ok &= checkRange("1% shell: tets (seeds)", seeded->GetNumberOfCells(), 12000, 26000);
    {
      auto shell = shell_test::makeShell(shell_test::sphere(rOut, 32), shell_test::sphere(rIn, 32));
      vtkNew<vtkShellTetMesher> mesher;
      mesher->SetInputData(shell);
      mesher->InteriorSeedsOff();
      mesher->Update();
      plain = mesher->GetOutput();
    }
    const int fewestPlain = fewestCrossed(plain, a, b);
    std::cout << "  without seeds: " << plain->GetNumberOfCells()
              << " tets, fewest tets along a radial segment: " << fewestPlain << "\n";
    // 0 = the segment lies inside one tet (it crosses no tet face).
    ok &= checkRange("1% shell: fewest tets crossed (no seeds)", fewestPlain, 0, 2);
  }

  // A small sphere inside one place of a torus tube, no volume bound, a loose quality bound:
  // far from the sphere the constrained Delaunay tets have four vertices on the torus, which
  // Steiner points must split.
  vtkSmartPointer<vtkUnstructuredGrid> coarse;
  const double off[3] = { 1.0, 0.0, 0.0 };
  ok &= meshAndCheck("small sphere in a torus tube, loose quality", shell_test::torus(1.0, 0.3, 12),
    shell_test::sphere(0.1, 6, off), 100.0, true, &coarse, 100.0);
  ok &= checkRange("sphere in torus: Steiner points added",
    fieldValue(coarse, "SteinerPointsAdded"), 1, 1e6);

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
