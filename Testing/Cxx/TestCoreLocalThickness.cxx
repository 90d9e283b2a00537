// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/LocalThickness on a torus grid (R = 2, r = 0.5: the tube is 1 wide, the hole 3 across),
// where the free space is known: inward at D = 0.2 the uniform thickness fits (t = D exactly
// everywhere, nothing reduced); inward at D = 0.8 it does not (t ~ 0.45 x the tube's width
// everywhere, all reduced); outward at D = 2 the side towards the hole is reduced to about
// 0.45 x 3 and the rest rises from there by the slope limit; with a floor above the fit, t is the floor. Also ThicknessField's
// barycentric interpolation on one triangle.
#include "HexShellTestUtilities.h"
#include "offset/DistanceOracle.h"
#include "offset/LocalThickness.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
TriangleSurface torus(double R, double r, int n, int m)
{
  TriangleSurface s;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      s.xyz.push_back((R + r * std::cos(v)) * std::cos(u));
      s.xyz.push_back((R + r * std::cos(v)) * std::sin(u));
      s.xyz.push_back(r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return std::int64_t(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      s.tris.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      s.tris.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return s;
}

std::vector<double> thickness(const DistanceOracle& oracle, double D, int side, double ratio)
{
  LocalThicknessOptions o;
  o.thickness = D;
  o.side = side;
  o.minimumRatio = ratio;
  const std::vector<double> w = freeSpaceWidths(oracle, o, 2.5 * D, ParallelFor());
  return limitThickness(*oracle.surface, w, o);
}
}

int TestCoreLocalThickness(int, char*[])
{
  bool ok = true;
  const TriangleSurface s = torus(2.0, 0.5, 96, 32);
  DistanceOracle oracle;
  ok &= check("oracle builds", oracle.build(s).ok());

  // Inward, fits: exactly D everywhere.
  {
    const std::vector<double> t = thickness(oracle, 0.2, -1, 0.25);
    const LocalThicknessSummary sum = summarizeThickness(s, t, 0.2);
    ok &= checkNear("inward 0.2: every t == D", double(std::count(t.begin(), t.end(), 0.2)), double(t.size()), 0);
    ok &= checkNear("inward 0.2: ReducedAreaFraction", sum.reducedAreaFraction, 0, 0);
    ok &= checkNear("inward 0.2: minimum", sum.minimum, 0.2, 0);
  }
  // Inward, too thick for the tube: about 0.45 x 1 everywhere.
  {
    const std::vector<double> t = thickness(oracle, 0.8, -1, 0.25);
    const LocalThicknessSummary sum = summarizeThickness(s, t, 0.8);
    ok &= checkRange("inward 0.8: minimum", sum.minimum, 0.40, 0.45);
    ok &= checkRange("inward 0.8: largest", *std::max_element(t.begin(), t.end()), 0.40, 0.45);
    ok &= checkNear("inward 0.8: ReducedAreaFraction", sum.reducedAreaFraction, 1, 1e-12);
  }
  // Outward, the hole is 3 across: reduced towards the hole only, never below 0.45 x 3.
  {
    const std::vector<double> t = thickness(oracle, 2.0, 1, 0.25);
    const LocalThicknessSummary sum = summarizeThickness(s, t, 2.0);
    ok &= checkRange("outward 2: minimum", sum.minimum, 1.3, 1.36);
    // The slope limit (0.5) lets t climb by 0.5 x pi r / 2 ~ 0.39 to the top of the tube.
    ok &= checkRange("outward 2: largest", *std::max_element(t.begin(), t.end()), 1.9, 2.0);
    ok &= checkRange("outward 2: mean", sum.mean, 1.5, 1.95);
  }
  // A floor above what fits: t is the floor (0.9 x 0.8 = 0.72).
  {
    const std::vector<double> t = thickness(oracle, 0.8, -1, 0.9);
    ok &= checkNear("floor: minimum", *std::min_element(t.begin(), t.end()), 0.72, 1e-12);
    ok &= checkNear("floor: largest", *std::max_element(t.begin(), t.end()), 0.72, 1e-12);
  }
  // Lowering flagged vertices, and nothing more once at the floor.
  {
    std::vector<double> t(s.xyz.size() / 3, 0.2);
    std::vector<char> flagged(t.size(), 0);
    flagged[0] = 1;
    LocalThicknessOptions o;
    o.thickness = 0.2;
    o.minimumRatio = 0.5;
    ok &= check("reduce: lowers", reduceThickness(s, t, flagged, 0.6, o));
    ok &= checkNear("reduce: flagged vertex", t[0], 0.12, 1e-12);
    for (int k = 0; k < 4; ++k)
    {
      reduceThickness(s, t, flagged, 0.6, o);
    }
    ok &= checkNear("reduce: floor", t[0], 0.1, 1e-12);
    std::vector<double> before = t;
    std::vector<char> atFloor(t.size(), 0);
    atFloor[0] = 1;
    reduceThickness(s, before, atFloor, 0.6, o);
    ok &= checkNear("reduce: the floor holds", before[0], 0.1, 1e-12);
  }
  // ThicknessField: linear on a triangle.
  {
    TriangleSurface tri;
    tri.xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    tri.tris = { { 0, 1, 2 } };
    ThicknessField f;
    f.surface = &tri;
    f.values = { 1.0, 2.0, 3.0 };
    const double c[3] = { 1.0 / 3, 1.0 / 3, 0 }, e[3] = { 0.5, 0.5, 0 };
    ok &= checkNear("field at the centroid", f.at(0, c), 2.0, 1e-14);
    ok &= checkNear("field at the midpoint of edge 1-2", f.at(0, e), 2.5, 1e-14);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
