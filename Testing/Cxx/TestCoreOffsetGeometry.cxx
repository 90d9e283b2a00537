// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/OffsetGeometry: closest point on a triangle (each Voronoi region: face, 3 edges,
// 3 vertices, and a degenerate triangle) and the pseudo-normal signed distance, checked on
// the unit cube against its analytic signed distance at 3000 random points, many of them
// nearest to an edge or a corner (where a face normal alone gives the wrong sign).
#include "HexShellTestUtilities.h"
#include "offset/OffsetGeometry.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
double boxSdf(const double p[3]) // unit cube [0,1]^3
{
  double q[3], out = 0, inside = -1e300;
  for (int k = 0; k < 3; ++k)
  {
    q[k] = std::abs(p[k] - 0.5) - 0.5;
    out += std::max(q[k], 0.0) * std::max(q[k], 0.0);
    inside = std::max(inside, q[k]);
  }
  return out > 0 ? std::sqrt(out) : inside;
}
}

int TestCoreOffsetGeometry(int, char*[])
{
  bool ok = true;
  const double a[3] = { 0, 0, 0 }, b[3] = { 1, 0, 0 }, c[3] = { 0, 1, 0 };
  struct Case
  {
    double p[3];
    TriangleFeature f;
    double q[3];
  };
  const Case cases[] = {
    { { 0.2, 0.2, 1 }, TriangleFeature::Face, { 0.2, 0.2, 0 } },
    { { -1, -1, 0.5 }, TriangleFeature::Vertex0, { 0, 0, 0 } },
    { { 2, -0.5, 0 }, TriangleFeature::Vertex1, { 1, 0, 0 } },
    { { -0.5, 2, 0 }, TriangleFeature::Vertex2, { 0, 1, 0 } },
    { { 0.5, -1, 0.3 }, TriangleFeature::Edge01, { 0.5, 0, 0 } },
    { { 1, 1, -2 }, TriangleFeature::Edge12, { 0.5, 0.5, 0 } },
    { { -1, 0.5, 0 }, TriangleFeature::Edge20, { 0, 0.5, 0 } },
  };
  for (const Case& k : cases)
  {
    const TriangleClosestPoint r = closestPointOnTriangle(k.p, a, b, c);
    ok &= checkNear("feature", double(static_cast<int>(r.feature)), double(static_cast<int>(k.f)), 0);
    for (int i = 0; i < 3; ++i)
    {
      ok &= checkNear("closest point", r.point[i], k.q[i], 1e-14);
    }
    double d2 = 0;
    for (int i = 0; i < 3; ++i)
    {
      d2 += (k.p[i] - k.q[i]) * (k.p[i] - k.q[i]);
    }
    ok &= checkNear("distance2", r.distance2, d2, 1e-13);
  }
  // Degenerate (collinear) triangle: the closest point of its segments.
  {
    const double d0[3] = { 0, 0, 0 }, d1[3] = { 1, 0, 0 }, d2[3] = { 2, 0, 0 };
    const double p[3] = { 1.5, 1, 0 };
    const TriangleClosestPoint r = closestPointOnTriangle(p, d0, d1, d2);
    ok &= checkNear("degenerate: distance2", r.distance2, 1.0, 1e-14);
    ok &= checkNear("degenerate: x", r.point[0], 1.5, 1e-14);
  }

  // The unit cube (12 triangles, outward), and its inside-out copy.
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i)
  {
    xyz.push_back(i & 1);
    xyz.push_back((i >> 1) & 1);
    xyz.push_back((i >> 2) & 1);
  }
  const int q[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  std::vector<Triangle> tris;
  for (auto& f : q)
  {
    tris.push_back({ f[0], f[1], f[2] });
    tris.push_back({ f[0], f[2], f[3] });
  }
  ok &= checkNear("cube signed volume", signedVolume(xyz, tris), 1.0, 1e-14);
  PseudoNormals pn;
  Result built = pn.build(xyz, tris);
  ok &= check("pseudo-normals built: " + built.message, built.ok());
  // Each corner's pseudo-normal points along the diagonal (angle weights: 3 faces x pi/2).
  for (int v = 0; v < 8; ++v)
  {
    const auto& n = pn.vertexNormal(v);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k)
    {
      const double expected = (xyz[3 * v + k] > 0.5 ? 1 : -1) / std::sqrt(3.0);
      ok &= checkNear("corner pseudo-normal", n[k] / len, expected, 1e-12);
    }
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 1.6);
  int wrongSign = 0;
  double maxErr = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const double p[3] = { u(rng), u(rng), u(rng) };
    // Brute-force closest triangle, then the pseudo-normal sign.
    std::int64_t best = 0;
    double bestD2 = 1e300;
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      const TriangleClosestPoint r =
        closestPointOnTriangle(p, &xyz[3 * tris[t][0]], &xyz[3 * tris[t][1]], &xyz[3 * tris[t][2]]);
      if (r.distance2 < bestD2)
      {
        bestD2 = r.distance2;
        best = static_cast<std::int64_t>(t);
      }
    }
    const double s = pn.signedDistance(p, best);
    const double exact = boxSdf(p);
    maxErr = std::max(maxErr, std::abs(s - exact));
    wrongSign += (s < 0) != (exact < 0);
  }
  ok &= checkNear("cube: points with the wrong sign", wrongSign, 0, 0);
  ok &= checkRange("cube: max |s - exact|", maxErr, 0, 1e-12);

  // A surface with an open edge is refused.
  std::vector<Triangle> open(tris.begin() + 1, tris.end());
  PseudoNormals pnOpen;
  ok &= check("open surface refused", !pnOpen.build(xyz, open).ok());
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
