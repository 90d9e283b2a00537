// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/EdgeRefinement: a long box of 12 triangles (10 x 1 x 1, the slivers of a coarse CAD
// part) refined to edges of at most 0.5: no edge longer, the same closed, oriented surface
// (genus 0, the same volume and area to rounding), every new point the midpoint of its
// parents, each triangle inside the input triangle it names; the same result for a permuted
// triangle order (the split order depends only on lengths and ids); a bound below what is
// needed is refused; a surface with no long edge is returned as it is.
#include "common/EdgeRefinement.h"
#include "HexShellTestUtilities.h"

#include <algorithm>
#include <cmath>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
double triangleArea(const std::vector<double>& x, const Triangle& t, double* normal = nullptr)
{
  double u[3], v[3], n[3];
  for (int k = 0; k < 3; ++k)
  {
    u[k] = x[3 * t[1] + k] - x[3 * t[0] + k];
    v[k] = x[3 * t[2] + k] - x[3 * t[0] + k];
  }
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  if (normal)
  {
    std::copy(n, n + 3, normal);
  }
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

double longestEdge(const std::vector<double>& x, const std::vector<Triangle>& tris)
{
  double longest = 0;
  for (const Triangle& t : tris)
  {
    for (int i = 0; i < 3; ++i)
    {
      double s = 0;
      for (int k = 0; k < 3; ++k)
      {
        const double d = x[3 * t[i] + k] - x[3 * t[(i + 1) % 3] + k];
        s += d * d;
      }
      longest = std::max(longest, std::sqrt(s));
    }
  }
  return longest;
}
}

int TestCoreEdgeRefinement(int, char*[])
{
  bool ok = true;
  // The box [0,10] x [0,1] x [0,1], outward normals, two triangles a face.
  const std::vector<double> box = { 0, 0, 0, 10, 0, 0, 10, 1, 0, 0, 1, 0, 0, 0, 1, 10, 0, 1, 10,
    1, 1, 0, 1, 1 };
  const std::vector<Triangle> tris = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 },
    { 0, 1, 5 }, { 0, 5, 4 }, { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 },
    { 3, 4, 7 } };
  const SurfaceReport before = analyzeSurface(box, tris);
  ok &= checkNear("box: long edges over 0.5", double(countLongEdges(box, tris, 0.5)), 18, 0);

  const EdgeRefinementResult r = refineLongEdges(box, tris, 0.5, 100000);
  ok &= check("refined: ok (" + r.message + ")", r.ok());
  ok &= check("refined: no edge longer than 0.5", longestEdge(r.xyz, r.triangles) <= 0.5);
  ok &= check("refined: no long edge counted", countLongEdges(r.xyz, r.triangles, 0.5) == 0);
  ok &= check("refined: input points kept first",
    std::equal(box.begin(), box.end(), r.xyz.begin()));
  ok &= checkNear("refined: one new point per split edge", double(r.parents.size()),
    double(r.splitEdges), 0);
  ok &= checkNear("refined: points", double(r.xyz.size() / 3), 8.0 + r.splitEdges, 0);
  const SurfaceReport after = analyzeSurface(r.xyz, r.triangles);
  ok &= check("refined: a valid closed surface " + after.describeProblems(),
    after.isValidClosedSurface());
  ok &= checkNear("refined: genus", after.genus, 0, 0);
  ok &= checkNear("refined: volume", after.signedVolume, before.signedVolume, 1e-12);
  // V - E + F = 2 with E = 3F/2: F = 2V - 4.
  ok &= checkNear("refined: triangles = 2 V - 4", double(r.triangles.size()),
    2.0 * (r.xyz.size() / 3) - 4, 0);
  // The new points are midpoints; each triangle lies in (and is wound like) its source.
  double midpointError = 0;
  for (std::size_t i = 0; i < r.parents.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double mid =
        0.5 * (r.xyz[3 * r.parents[i][0] + k] + r.xyz[3 * r.parents[i][1] + k]);
      midpointError = std::max(midpointError, std::fabs(mid - r.xyz[3 * (8 + i) + k]));
    }
  }
  ok &= checkNear("refined: midpoints", midpointError, 0, 0);
  double areaIn = 0, areaOut = 0, worstAlignment = 1;
  for (const Triangle& t : tris)
  {
    areaIn += triangleArea(box, t);
  }
  for (std::size_t t = 0; t < r.triangles.size(); ++t)
  {
    double n[3], m[3];
    areaOut += triangleArea(r.xyz, r.triangles[t], n);
    triangleArea(box, tris[r.sourceTriangle[t]], m);
    const double dot = (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]) /
      (std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) *
        std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]));
    worstAlignment = std::min(worstAlignment, dot);
  }
  ok &= checkNear("refined: area", areaOut, areaIn, 1e-9);
  ok &= checkNear("refined: each triangle in its source's plane and orientation", worstAlignment,
    1, 1e-12);

  // Permuted triangles: the same points (the split order is by length, then ids).
  std::vector<Triangle> reversed(tris.rbegin(), tris.rend());
  const EdgeRefinementResult p = refineLongEdges(box, reversed, 0.5, 100000);
  ok &= check("permuted: the same points", p.ok() && p.xyz == r.xyz);
  ok &= checkNear("permuted: the same triangle count", double(p.triangles.size()),
    double(r.triangles.size()), 0);

  // Too few triangles allowed: refused, nothing returned.
  const EdgeRefinementResult small = refineLongEdges(box, tris, 0.5, 100);
  ok &= check("bounded: refused (" + small.message + ")", !small.ok() &&
      small.triangles.empty() && small.message.find("more than 100 triangles") != std::string::npos);
  ok &= check("bad bound: refused", !refineLongEdges(box, tris, 0.0, 100).ok());

  // Nothing to split: the surface as it is.
  const EdgeRefinementResult same = refineLongEdges(box, tris, 20.0, 100);
  ok &= check("no long edge: unchanged",
    same.ok() && same.splitEdges == 0 && same.xyz == box && same.triangles == tris);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
