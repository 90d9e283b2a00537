// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core triangleSplitQuadMesh's pairing of triangles into quads, on generated surfaces:
// - a unit sphere made of the cube's 8 x 8 grids (768 triangles), each square cut along a
//   hashed diagonal and every point moved by a hashed offset of up to 0.3 grid steps (so that
//   best-first pairing strands triangles between pairs: 722 paired): at least 752 triangles
//   paired (the augmenting paths), only quads, 4 per pair and 3 per other triangle, a closed
//   manifold of one component and Euler characteristic 2, every vertex on its M0 triangle (to
//   1e-12), the quads' area M0's within 0.5%, valence 3 to 6 everywhere, at most 45 vertices of
//   valence other than 4 (best first: 100), and after the default smoothing (no trades) a worst
//   quad scaled Jacobian >= 0.5 and a mean >= 0.975 (best first: 0.967);
// - the same sphere with its points and triangles renumbered (fixed seeds): the same number of
//   pairs within 2%, of irregular vertices within 25%, and the smoothed mean within 0.005;
// - a flat double pyramid over a square (apexes 0.27 above and below the square's centre, four
//   triangles around each, their normals 29 degrees apart), with pairQuality 0.1: any two pairs
//   on one side would leave the apex with two quads, flat there; one pair per side, valence 3.
#include "HexShellTestUtilities.h"
#include "common/SurfaceCheck.h"
#include "common/Vector3.h"
#include "quadmesh/PolycubeQuadMesh.h"
#include "quadmesh/QuadSmoothing.h"
#include "quadmesh/TriangleSplit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace hexshell;
using hexshell_test::check;

namespace
{
struct Surface
{
  std::vector<double> xyz;
  std::vector<Triangle> tris;
};

std::uint64_t mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The unit sphere of the cube [-1, 1]^3's m x m face grids, projected from the centre; each
// square cut along the diagonal a hash picks, each point off the cube's edges moved by up to
// `jitter` grid steps (hashed) before the projection.
Surface jitteredSphere(int m, double jitter)
{
  Surface s;
  std::map<std::array<int, 3>, std::int64_t> ids;
  auto vertex = [&](int x, int y, int z)
  {
    const auto found = ids.find({ x, y, z });
    if (found != ids.end())
    {
      return found->second;
    }
    const std::int64_t id = static_cast<std::int64_t>(ids.size());
    ids[{ x, y, z }] = id;
    double p[3] = { 2.0 * x / m - 1, 2.0 * y / m - 1, 2.0 * z / m - 1 };
    for (int d = 0; d < 3; ++d)
    {
      const double h = (static_cast<double>(mix(3 * id + d + 77) % 2001) / 1000.0 - 1.0);
      p[d] += std::fabs(p[d]) < 1 - 1e-9 ? jitter * 2.0 / m * h : 0.0;
    }
    const double l = std::sqrt(dot3(p, p));
    for (int d = 0; d < 3; ++d)
    {
      s.xyz.push_back(p[d] / l);
    }
    return id;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      for (int i = 0; i < m; ++i)
      {
        for (int j = 0; j < m; ++j)
        {
          auto at = [&](int a, int b)
          {
            int c[3];
            c[axis] = side * m;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            return vertex(c[0], c[1], c[2]);
          };
          std::int64_t q[4] = { at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) };
          if (side == 0)
          {
            std::swap(q[1], q[3]); // outward on the near side too
          }
          if (mix(1000003ULL * (2 * axis + side) + 1009ULL * i + j) & 1)
          {
            s.tris.push_back({ q[0], q[1], q[2] });
            s.tris.push_back({ q[0], q[2], q[3] });
          }
          else
          {
            s.tris.push_back({ q[0], q[1], q[3] });
            s.tris.push_back({ q[1], q[2], q[3] });
          }
        }
      }
    }
  }
  return s;
}

// The same surface, points and triangles renumbered by a fixed seed.
Surface renumbered(const Surface& in, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<std::int64_t> p(in.xyz.size() / 3);
  std::iota(p.begin(), p.end(), 0);
  std::shuffle(p.begin(), p.end(), rng);
  Surface out;
  out.xyz.resize(in.xyz.size());
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      out.xyz[3 * p[i] + d] = in.xyz[3 * i + d];
    }
  }
  out.tris = in.tris;
  for (Triangle& t : out.tris)
  {
    for (std::int64_t& v : t)
    {
      v = p[v];
    }
  }
  std::shuffle(out.tris.begin(), out.tris.end(), rng);
  return out;
}

double triangleArea(const double* a, const double* b, const double* c)
{
  double u[3], w[3], n[3];
  for (int d = 0; d < 3; ++d)
  {
    u[d] = b[d] - a[d];
    w[d] = c[d] - a[d];
  }
  cross3(u, w, n);
  return 0.5 * std::sqrt(dot3(n, n));
}

struct QuadStats
{
  double worst = 1, mean = 0;
};

QuadStats quadStats(const PolycubeQuadResult& r)
{
  QuadStats s;
  for (const Quad& q : r.quads)
  {
    const double* p[4];
    for (int i = 0; i < 4; ++i)
    {
      p[i] = &r.points[3 * q[i]];
    }
    const double sj = quadScaledJacobian(p);
    s.worst = std::min(s.worst, sj);
    s.mean += sj / static_cast<double>(r.quads.size());
  }
  return s;
}

// Distance of point p from triangle t of s's plane, and the smallest barycentric coordinate.
void placeInTriangle(const Surface& s, std::int64_t t, const double* p, double& off, double& bary)
{
  const double* a = &s.xyz[3 * s.tris[t][0]];
  const double* b = &s.xyz[3 * s.tris[t][1]];
  const double* c = &s.xyz[3 * s.tris[t][2]];
  double u[3], w[3], n[3], q[3];
  for (int d = 0; d < 3; ++d)
  {
    u[d] = b[d] - a[d];
    w[d] = c[d] - a[d];
    q[d] = p[d] - a[d];
  }
  cross3(u, w, n);
  const double nn = dot3(n, n);
  off = std::fabs(dot3(q, n)) / std::sqrt(nn);
  double x[3];
  cross3(u, q, x);
  const double l2 = dot3(x, n) / nn;
  cross3(q, w, x);
  const double l1 = dot3(x, n) / nn;
  bary = std::min({ 1 - l1 - l2, l1, l2 });
}

bool checkSphere()
{
  bool ok = true;
  const Surface s = jitteredSphere(8, 0.3);
  const std::size_t nt = s.tris.size();
  PolycubeQuadResult r = triangleSplitQuadMesh(s.xyz, s.tris, 1);
  ok &= check("sphere: split ok (" + r.message + ")", r.ok());
  if (!r.ok())
  {
    return false;
  }
  std::cout << "sphere: " << nt << " triangles, " << r.pairedTriangles << " paired, "
            << r.quads.size() << " quads, " << r.irregularVertices << " irregular vertices\n";
  ok &= check("sphere: 768 triangles", nt == 768);
  ok &= check("sphere: >= 752 triangles paired", r.pairedTriangles >= 752);
  const std::size_t nq =
    4 * static_cast<std::size_t>(r.pairedTriangles / 2) + 3 * (nt - r.pairedTriangles);
  ok &= check("sphere: 4 quads per pair, 3 per other triangle", r.quads.size() == nq);
  const SurfaceReport rep = analyzeQuadSurface(r.points, r.quads);
  ok &= check("sphere: closed manifold, one component, chi 2",
    rep.isValidClosedSurface() && rep.components == 1 && rep.eulerCharacteristic == 2);
  double worstOff = 0, worstBary = 1;
  const std::size_t nv = r.points.size() / 3;
  for (std::size_t v = 0; v < nv; ++v)
  {
    double off = 0, bary = 0;
    placeInTriangle(s, r.vertexTriangle[v], &r.points[3 * v], off, bary);
    worstOff = std::max(worstOff, off);
    worstBary = std::min(worstBary, bary);
  }
  ok &= check("sphere: every vertex in its triangle's plane (" + std::to_string(worstOff) + ")",
    worstOff < 1e-12);
  ok &= check("sphere: every vertex inside its triangle (" + std::to_string(worstBary) + ")",
    worstBary > -1e-12);
  double area = 0, m0Area = 0;
  for (const Quad& q : r.quads)
  {
    const double *a = &r.points[3 * q[0]], *b = &r.points[3 * q[1]], *c = &r.points[3 * q[2]],
                 *d = &r.points[3 * q[3]];
    area += 0.5 *
      (triangleArea(a, b, c) + triangleArea(a, c, d) + triangleArea(a, b, d) +
        triangleArea(b, c, d));
  }
  for (const Triangle& t : s.tris)
  {
    m0Area += triangleArea(&s.xyz[3 * t[0]], &s.xyz[3 * t[1]], &s.xyz[3 * t[2]]);
  }
  ok &= check("sphere: quad area " + std::to_string(area) + " = M0's " + std::to_string(m0Area),
    std::fabs(area - m0Area) < 5e-3 * m0Area);
  const std::vector<int> valence = quadValences(static_cast<std::int64_t>(nv), r.quads);
  const auto [vmin, vmax] = std::minmax_element(valence.begin(), valence.end());
  ok &= check("sphere: valence 3 to 6", *vmin >= 3 && *vmax <= 6);
  ok &= check("sphere: <= 45 vertices of valence other than 4", r.irregularVertices <= 45);
  QuadSmoothingParams params;
  params.tradeFloor = 1.0;
  smoothQuadMesh(s.xyz, s.tris, r, params);
  const QuadStats q = quadStats(r);
  std::cout << "sphere smoothed: quad scaled Jacobian worst " << q.worst << ", mean " << q.mean
            << "\n";
  ok &= check("sphere: smoothed worst quad scaled Jacobian >= 0.5", q.worst >= 0.5);
  ok &= check("sphere: smoothed mean quad scaled Jacobian >= 0.975", q.mean >= 0.975);

  for (const unsigned seed : { 1u, 2u, 3u })
  {
    const Surface p = renumbered(s, seed);
    PolycubeQuadResult rp = triangleSplitQuadMesh(p.xyz, p.tris, 1);
    const std::string what = "sphere renumbered " + std::to_string(seed);
    ok &= check(what + ": ok (" + rp.message + ")", rp.ok());
    if (!rp.ok())
    {
      continue;
    }
    smoothQuadMesh(p.xyz, p.tris, rp, params);
    const QuadStats qp = quadStats(rp);
    std::cout << what << ": " << rp.pairedTriangles << " paired, " << rp.irregularVertices
              << " irregular, mean " << qp.mean << "\n";
    ok &= check(what + ": pairs within 2%",
      std::abs(rp.pairedTriangles - r.pairedTriangles) <= 0.02 * r.pairedTriangles);
    ok &= check(what + ": irregular vertices within 25%",
      std::abs(rp.irregularVertices - r.irregularVertices) <= 0.25 * r.irregularVertices);
    ok &= check(what + ": smoothed mean within 0.005", std::fabs(qp.mean - q.mean) <= 0.005);
  }
  return ok;
}

// Two square pyramids of height 0.27 on the diamond (+-1, 0, 0), (0, +-1, 0): closed, outward.
bool checkFlatApex()
{
  bool ok = true;
  Surface s;
  s.xyz = { 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, 0.27, 0, 0, -0.27 };
  for (std::int64_t i = 0; i < 4; ++i)
  {
    s.tris.push_back({ 4, i, (i + 1) % 4 });
    s.tris.push_back({ 5, (i + 1) % 4, i });
  }
  const PolycubeQuadResult r = triangleSplitQuadMesh(s.xyz, s.tris, 1, 0.1);
  ok &= check("flat apex: split ok (" + r.message + ")", r.ok());
  if (!r.ok())
  {
    return false;
  }
  const std::int64_t nv = static_cast<std::int64_t>(r.points.size() / 3);
  const std::vector<int> valence = quadValences(nv, r.quads);
  std::vector<int> apexValences; // the output vertices at M0's apexes (x = y = 0, |z| = 0.27)
  for (std::int64_t v = 0; v < nv; ++v)
  {
    if (r.points[3 * v] == 0 && r.points[3 * v + 1] == 0 && std::fabs(r.points[3 * v + 2]) == 0.27)
    {
      apexValences.push_back(valence[v]);
    }
  }
  ok &= check("flat apex: two apexes", apexValences.size() == 2);
  if (apexValences.size() != 2)
  {
    return false;
  }
  std::cout << "flat apex: " << r.pairedTriangles << " paired, apex valences " << apexValences[0]
            << " and " << apexValences[1] << "\n";
  ok &= check("flat apex: one pair per side", r.pairedTriangles == 4);
  ok &= check("flat apex: valence 3 at the apexes", apexValences[0] == 3 && apexValences[1] == 3);
  ok &= check(
    "flat apex: no vertex of valence < 3", *std::min_element(valence.begin(), valence.end()) >= 3);
  return ok;
}
}

int TestCoreTriangleSplitPairs(int, char*[])
{
  bool ok = checkSphere();
  ok &= checkFlatApex();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
