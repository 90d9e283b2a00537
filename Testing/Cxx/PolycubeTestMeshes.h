// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Triangle meshes with known polycube maps for the Core/Polycube tests (no VTK): the cube
 * [0,n]^3 with an n x n grid of squares per face, each split into two triangles, wound
 * outward, and its exact labeling (label l = 2 a + (0 for +, 1 for -) on the faces normal to
 * axis a, as in Polycube.h).
 */
#ifndef PolycubeTestMeshes_h
#define PolycubeTestMeshes_h

#include "common/SurfaceCheck.h" // for Triangle

#include <cmath>
#include <cstdint>
#include <vector>

namespace hexshell_test
{
/// A cube [0,n]^3 with an n x n grid per face, outward, and its exact labeling.
inline void makeCube(
  int n, std::vector<double>& xyz, std::vector<hexshell::Triangle>& tris, std::vector<int>& labels)
{
  xyz.clear();
  tris.clear();
  labels.clear();
  std::vector<std::int64_t> index((n + 1) * (n + 1) * (n + 1), -1);
  auto id = [&](int i, int j, int k)
  {
    std::int64_t& r = index[(i * (n + 1) + j) * (n + 1) + k];
    if (r < 0)
    {
      r = static_cast<std::int64_t>(xyz.size() / 3);
      xyz.insert(xyz.end(), { double(i), double(j), double(k) });
    }
    return r;
  };
  for (int l = 0; l < 6; ++l)
  {
    const int a = l / 2, p = (a + 1) % 3, q = (a + 2) % 3;
    const bool plus = (l % 2) == 0;
    for (int s = 0; s < n; ++s)
    {
      for (int t = 0; t < n; ++t)
      {
        std::int64_t c[4];
        const int st[4][2] = { { s, t }, { s + 1, t }, { s + 1, t + 1 }, { s, t + 1 } };
        for (int m = 0; m < 4; ++m)
        {
          int ijk[3];
          ijk[a] = plus ? n : 0;
          ijk[p] = st[m][0];
          ijk[q] = st[m][1];
          c[m] = id(ijk[0], ijk[1], ijk[2]);
        }
        // (p, q, a) is right-handed: counter-clockwise in (p, q) faces +a.
        if (plus)
        {
          tris.push_back({ c[0], c[1], c[2] });
          tris.push_back({ c[0], c[2], c[3] });
        }
        else
        {
          tris.push_back({ c[0], c[2], c[1] });
          tris.push_back({ c[0], c[3], c[2] });
        }
        labels.push_back(l);
        labels.push_back(l);
      }
    }
  }
}
/// A round torus (major radius R, minor r) as an nu x nv grid of quads split into triangles,
/// wound outward; appended to `xyz` and `tris`.
inline void makeTorus(
  double R, double r, int nu, int nv, std::vector<double>& xyz, std::vector<hexshell::Triangle>& tris)
{
  const double pi = 3.14159265358979323846;
  const std::int64_t base = static_cast<std::int64_t>(xyz.size() / 3);
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      xyz.insert(xyz.end(),
        { (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v) });
    }
  }
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const std::int64_t a = base + i * nv + j, b = base + ((i + 1) % nu) * nv + j,
                         c = base + ((i + 1) % nu) * nv + (j + 1) % nv,
                         d = base + i * nv + (j + 1) % nv;
      tris.push_back({ a, b, c });
      tris.push_back({ a, c, d });
    }
  }
}
}

#endif
