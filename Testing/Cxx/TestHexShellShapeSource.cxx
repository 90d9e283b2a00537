// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellShapeSource: each shape is a valid closed surface of the stated genus, with its
// analytic volume (exact for the box shapes, converging for the curved ones), and the attached
// polycube map puts every triangle on an axis-aligned plane at a multiple of the lattice
// spacing, facing its label's direction.
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellShapeSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

using namespace hexshell_test;

namespace
{
bool checkPolycube(vtkPolyData* pd, const std::string& name)
{
  vtkDataArray* pc = pd->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* lab = pd->GetCellData()->GetArray("ChartLabel");
  vtkDataArray* sp = pd->GetFieldData()->GetArray("PolycubeLatticeSpacing");
  if (!check(name + ": polycube arrays present", pc && lab && sp))
  {
    return false;
  }
  const double u = sp->GetTuple1(0);
  bool ok = true;
  double worstPlane = 0, worstLattice = 0, minNormalDot = 1;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    const int label = static_cast<int>(lab->GetTuple1(c));
    const int axis = label / 2;
    const double sign = label % 2 ? -1.0 : 1.0;
    const vtkIdType* ids;
    vtkIdType n;
    pd->GetCellPoints(c, n, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      pc->GetTuple(ids[k], p[k]);
    }
    worstPlane = std::max({ worstPlane, std::fabs(p[1][axis] - p[0][axis]), std::fabs(p[2][axis] - p[0][axis]) });
    const double q = p[0][axis] / u;
    worstLattice = std::max(worstLattice, std::fabs(q - std::round(q)));
    const double e1[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double e2[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double nn[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0] };
    const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    minNormalDot = std::min(minNormalDot, sign * nn[axis] / len);
  }
  ok &= checkRange(name + ": chart planarity", worstPlane, 0, 1e-12);
  ok &= checkRange(name + ": chart planes on the lattice", worstLattice, 0, 1e-12);
  ok &= checkNear(name + ": triangles face their label", minNormalDot, 1.0, 1e-12);
  return ok;
}

bool checkShape(int shape, double radius, int res, double warp, int genus, double volume, double volTol,
  const std::string& name)
{
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShape(shape);
  src->SetRadius(radius);
  src->SetResolution(res);
  src->SetWarp(warp);
  src->GeneratePolycubeMapOn();
  src->Update();
  vtkPolyData* pd = src->GetOutput();
  hexshell::SurfaceReport rep;
  std::string why;
  bool ok = check(name + " valid: " + why, hexshell::checkClosedSurface(pd, name, rep, why));
  ok &= checkNear(name + " genus", rep.genus, genus, 0);
  ok &= checkNear(name + " volume", rep.signedVolume, volume, volTol);
  if (shape != 1)
  {
    ok &= checkPolycube(pd, name);
  }
  return ok;
}
}

int TestHexShellShapeSource(int, char*[])
{
  bool ok = true;
  const double r = 1.7;
  // Cube-sphere: inscribed polyhedron, so its volume is below the sphere's and converges.
  ok &= checkShape(0, r, 16, 0, 0, 4.0 / 3.0 * M_PI * r * r * r, 0.02 * 4.0 / 3.0 * M_PI * r * r * r, "cube-sphere");
  ok &= checkShape(1, 2.0, 24, 0, 1, 2 * M_PI * M_PI * 2.0 * 0.16, 0.01 * 2 * M_PI * M_PI * 2.0 * 0.16, "torus");
  ok &= checkShape(2, 0.5, 3, 0, 1, 8 * 0.125, 1e-12, "box torus");
  ok &= checkShape(3, 0.5, 2, 0, 2, 13 * 0.125, 1e-12, "double box torus");
  // The warp moves points only along other axes' sines: valid and same genus, volume close.
  ok &= checkShape(2, 0.5, 4, 0.05, 1, 8 * 0.125, 0.1, "warped box torus");

  vtkNew<vtkHexShellShapeSource> src;
  src->SetRadius(r);
  src->Update();
  double worst = 0;
  for (vtkIdType i = 0; i < src->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double x[3];
    src->GetOutput()->GetPoint(i, x);
    worst = std::max(worst, std::fabs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - r));
  }
  ok &= checkRange("cube-sphere points on the sphere", worst, 0, 1e-12);
  ok &= check("no polycube arrays by default", !src->GetOutput()->GetPointData()->GetArray("PolycubeCoordinates"));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
