// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell::analyzeSurface on hand-made meshes with known answers: a cube (genus 0, volume 1),
// the same cube inside out, with a hole, with a flipped triangle, with a NaN, two cubes
// sharing a vertex (pinched), and a torus grid (genus 1).
#include "HexShellTestUtilities.h"
#include "common/SurfaceCheck.h"

#include <cmath>
#include <iostream>
#include <limits>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
void cube(std::vector<double>& xyz, std::vector<Triangle>& tris, double ox = 0, std::int64_t base = 0)
{
  for (int i = 0; i < 8; ++i)
  {
    xyz.push_back(ox + (i & 1));
    xyz.push_back((i >> 1) & 1);
    xyz.push_back((i >> 2) & 1);
  }
  // Quads with outward winding, split into two triangles each.
  const int q[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  for (auto& f : q)
  {
    tris.push_back({ base + f[0], base + f[1], base + f[2] });
    tris.push_back({ base + f[0], base + f[2], base + f[3] });
  }
}
}

int TestCoreSurfaceCheck(int, char*[])
{
  bool ok = true;
  {
    std::vector<double> xyz;
    std::vector<Triangle> t;
    cube(xyz, t);
    SurfaceReport r = analyzeSurface(xyz, t);
    ok &= check("cube valid: " + r.describeProblems(), r.isValidClosedSurface());
    ok &= checkNear("cube genus", r.genus, 0, 0);
    ok &= checkNear("cube volume", r.signedVolume, 1.0, 1e-12);
    ok &= checkNear("cube edges", double(r.numberOfEdges), 18, 0);
    ok &= checkNear("cube diagonal", r.diagonal, std::sqrt(3.0), 1e-12);

    for (auto& tri : t)
    {
      std::swap(tri[1], tri[2]);
    }
    r = analyzeSurface(xyz, t);
    ok &= check("inverted cube still valid", r.isValidClosedSurface());
    ok &= checkNear("inverted cube volume", r.signedVolume, -1.0, 1e-12);

    std::swap(t[0][1], t[0][2]);
    r = analyzeSurface(xyz, t);
    ok &= checkNear("one flipped triangle: conflicts", double(r.orientationConflicts), 3, 0);

    std::vector<Triangle> open(t.begin() + 1, t.end());
    r = analyzeSurface(xyz, open);
    ok &= checkNear("hole: boundary edges", double(r.boundaryEdges), 3, 0);
    ok &= check("hole message", r.describeProblems().find("open") != std::string::npos);
  }
  {
    std::vector<double> xyz;
    std::vector<Triangle> t;
    cube(xyz, t);
    xyz[0] = std::numeric_limits<double>::quiet_NaN();
    SurfaceReport r = analyzeSurface(xyz, t);
    ok &= checkNear("NaN points", double(r.nonFinitePoints), 1, 0);
    ok &= check("NaN invalid", !r.isValidClosedSurface());
  }
  {
    // Two unit cubes, the second shifted by +1 in x with its point 0 merged into cube 1's
    // point 1: they touch at one vertex.
    std::vector<double> xyz;
    std::vector<Triangle> t;
    cube(xyz, t);
    cube(xyz, t, 1.0, 8);
    for (auto& tri : t)
    {
      for (auto& v : tri)
      {
        if (v == 8)
        {
          v = 1;
        }
      }
    }
    SurfaceReport r = analyzeSurface(xyz, t);
    ok &= checkNear("pinched vertex", double(r.nonManifoldVertices), 1, 0);
    ok &= checkNear("pinched: no boundary", double(r.boundaryEdges), 0, 0);
    ok &= checkNear("pinched: one unused point", double(r.unusedPoints), 1, 0);
  }
  {
    // Torus grid n x m, outward by construction.
    const int n = 12, m = 8;
    const double R = 2, rr = 0.5;
    std::vector<double> xyz;
    std::vector<Triangle> t;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < m; ++j)
      {
        const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
        xyz.push_back((R + rr * std::cos(v)) * std::cos(u));
        xyz.push_back((R + rr * std::cos(v)) * std::sin(u));
        xyz.push_back(rr * std::sin(v));
      }
    }
    auto id = [&](int i, int j) { return std::int64_t(((i + n) % n) * m + (j + m) % m); };
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < m; ++j)
      {
        t.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        t.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
    SurfaceReport r = analyzeSurface(xyz, t);
    ok &= check("torus valid: " + r.describeProblems(), r.isValidClosedSurface());
    ok &= checkNear("torus genus", r.genus, 1, 0);
    ok &= checkNear("torus chi", r.eulerCharacteristic, 0, 0);
    ok &= check("torus outward", r.signedVolume > 0);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
