// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/EdgeCollapse: a torus grid (genus 1) with 40 vertices pulled next to a neighbour (edges
// of 1e-3 of the grid's): every short edge is collapsed, each collapse removes one point and
// two triangles, and the result is still a closed, manifold, oriented torus. A 4-point
// tetrahedron is left alone (collapsing it would not leave a surface).
#include "offset/EdgeCollapse.h"
#include "HexShellTestUtilities.h"
#include "common/SurfaceCheck.h"

#include <cmath>
#include <iostream>

using namespace hexshell;
using namespace hexshell_test;

int TestCoreEdgeCollapse(int, char*[])
{
  bool ok = true;
  const int n = 40, m = 16;
  const double R = 2.0, r = 0.75;
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double uu = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      xyz.push_back((R + r * std::cos(v)) * std::cos(uu));
      xyz.push_back((R + r * std::cos(v)) * std::sin(uu));
      xyz.push_back(r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return std::int64_t(((i + n) % n) * m + (j + m) % m); };
  std::vector<Triangle> tris;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      tris.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      tris.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  // Pull vertex (i, j) next to (i+1, j) for every other i at j = 3 (not adjacent to each other).
  int pulled = 0;
  for (int i = 0; i < n; i += 2, ++pulled)
  {
    const std::int64_t a = id(i, 3), b = id(i + 1, 3);
    for (int k = 0; k < 3; ++k)
    {
      xyz[3 * a + k] = xyz[3 * b + k] + 1e-3 * (xyz[3 * a + k] - xyz[3 * b + k]);
    }
  }
  const SurfaceReport before = analyzeSurface(xyz, tris);
  const std::size_t nPts = xyz.size() / 3, nTris = tris.size();
  int projected = 0;
  const EdgeCollapseResult res = collapseShortEdges(xyz, tris, 0.01, [&](double*) { ++projected; });
  const SurfaceReport after = analyzeSurface(xyz, tris);
  ok &= check("status ok", res.ok());
  ok &= checkNear("edges collapsed", double(res.collapsed), pulled, 0);
  ok &= checkNear("points removed", double(nPts - xyz.size() / 3), double(res.collapsed), 0);
  ok &= checkNear("triangles removed", double(nTris - tris.size()), 2.0 * res.collapsed, 0);
  ok &= check("projection called per collapse", projected >= res.collapsed);
  ok &= check("still valid: " + after.describeProblems(), after.isValidClosedSurface());
  ok &= checkNear("genus before", before.genus, 1, 0);
  ok &= checkNear("genus after", after.genus, 1, 0);
  ok &= check("orientation kept", after.signedVolume > 0);
  double shortest = 1e300;
  for (const Triangle& t : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double* p = &xyz[3 * t[k]];
      const double* q = &xyz[3 * t[(k + 1) % 3]];
      shortest = std::min(shortest,
        std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
    }
  }
  ok &= checkRange("shortest edge after", shortest, 0.01, 1e300);

  // A tetrahedron with one short edge: refused, unchanged.
  std::vector<double> tet = { 0, 0, 0, 1e-4, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::vector<Triangle> tt = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  const EdgeCollapseResult rt = collapseShortEdges(tet, tt, 0.01, nullptr);
  ok &= checkNear("tetrahedron: nothing collapsed", double(rt.collapsed), 0, 0);
  ok &= checkNear("tetrahedron: 4 triangles", double(tt.size()), 4, 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
