// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOffsetShell on sharp-edged CAD shapes (vtkHexShellShapeSource's box torus and double box
// torus) at +-1% of the bounding-box diagonal. The inward offset of a convex edge is a crease
// of M1, where the Newton projection puts marching-cubes vertices from both sides onto the
// crease line (zero-length edges, zero-area triangles); M1 must still come out closed,
// manifold, of M0's genus, outward, disjoint from M0, with every vertex at |d| from M0 to
// 1e-6 |d|. The inward box torus has an exact answer: its offset at distance t is the prism of
// height 1 - 2t over the square ring [-(1.5 - t), 1.5 - t]^2 minus the hole [-0.5, 0.5]^2
// grown by t with corners rounded to radius t (the hole's vertical edges are reflex), so
// vol = ((3 - 2t)^2 - (1 + 2t)^2 + (4 - pi) t^2) (1 - 2t); M1's triangles chamfer the creases,
// so M1's volume is a little below it (within 0.3%).
#include "HexShellTestUtilities.h"
#include "OffsetShellTestTools.h"
#include "vtkHexShellShapeSource.h"
#include "vtkOffsetShell.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

using namespace hexshell_test;

namespace
{
bool sharpCase(int shape, double percent, int genus, double exactVolume = 0.0)
{
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShape(shape);
  src->SetResolution(4);
  src->Update();
  double b[6];
  src->GetOutput()->GetBounds(b);
  const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
  const double d = 0.01 * percent * diag;
  vtkNew<vtkOffsetShell> f;
  f->SetInputData(src->GetOutput());
  f->SetThickness(d);
  f->SetThicknessUnitsToModelUnits();
  f->Update();
  vtkPolyData* out = f->GetOutput();
  const std::string tag = "shape " + std::to_string(shape) + " d=" + std::to_string(d) + ": ";
  bool ok = check(tag + "non-empty output", out->GetNumberOfCells() > 0);
  offset_test::Split s;
  ok &= ok && check(tag + "triangles with ShellBoundary", offset_test::split(out, s));
  if (!ok)
  {
    return false;
  }
  const hexshell::SurfaceReport r1 = hexshell::analyzeSurface(s.xyz1, s.m1c);
  ok &= check(tag + "M1 closed manifold: " + r1.describeProblems(), r1.isValidClosedSurface());
  ok &= checkNear(tag + "M1 components", r1.components, 1, 0);
  ok &= checkNear(tag + "M1 genus", r1.genus, genus, 0);
  ok &= check(tag + "M1 faces outward", r1.signedVolume > 0);
  const offset_test::Deviation dev = offset_test::deviation(out, s, std::abs(d));
  ok &= checkRange(tag + "max deviation / |d|", dev.maxDev, 0, 1e-6);
  ok &= checkRange(tag + "min distance of M1 to M0 / |d|", dev.minDist / std::abs(d), 0.5, 1.0 + 1e-6);
  if (exactVolume > 0)
  {
    // M1's vertices lie on the exact offset, but its triangles cut each crease (marching cubes
    // does not preserve sharp features): a chamfer about one grid cell wide, which only removes
    // volume from the solid M1 bounds (0.13% measured on the box torus at -1%).
    ok &= checkRange(tag + "M1 volume / exact offset volume", r1.signedVolume / exactVolume, 0.997,
      1.0 + 1e-9);
  }
  std::cout << tag << "M1 " << s.m1c.size() << " triangles, genus " << r1.genus << ", volume "
            << r1.signedVolume << " (exact " << exactVolume << "), max dev " << dev.maxDev << "\n";
  return ok;
}
}

int TestOffsetShellSharp(int, char*[])
{
  bool ok = true;
  const double diag = std::sqrt(3.0 * 3.0 + 3.0 * 3.0 + 1.0);
  const double t = 0.01 * diag;
  const double exact =
    ((3 - 2 * t) * (3 - 2 * t) - (1 + 2 * t) * (1 + 2 * t) + (4 - M_PI) * t * t) * (1 - 2 * t);
  ok &= sharpCase(2, -1.0, 1, exact);
  ok &= sharpCase(2, 1.0, 1);
  ok &= sharpCase(3, -1.0, 2);
  ok &= sharpCase(3, 1.0, 2);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
