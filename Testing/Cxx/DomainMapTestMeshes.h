// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Layered hex shells with exact domain coordinates, for the shell map's tests: the six faces of
// the cube [-1, 1]^3, each an n x n grid, give the quads of P0 (the cube: a polycube) and, by
// central projection, of the unit sphere (the sphere domain). M is the shell between the unit
// sphere (M0, f = 0) and the sphere of radius 1 + t (M1, f = 1; t < 0: inward), each level at
// radius 1 + t f: every curve radial. The hexes have positive volume in M.
#ifndef DomainMapTestMeshes_h
#define DomainMapTestMeshes_h

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace hexshell_test
{
struct LayeredShell
{
  std::vector<double> points; // M, 3 per point
  std::vector<double> cube;   // the cube point of each point's column (polycube coordinates)
  std::vector<double> sphere; // the unit-sphere point of each column
  std::vector<double> level;  // f
  std::vector<std::int64_t> offsets{ 0 }, nodes; // hexes, VTK order, nodes 0-3 toward M0
};

inline LayeredShell makeLayeredShell(int n, int layers, double t)
{
  LayeredShell s;
  // The surface points of the cube, merged along the edges by their integer grid position.
  std::map<std::array<int, 3>, std::int64_t> index;
  std::vector<std::array<double, 3>> base;
  std::vector<std::array<std::int64_t, 4>> quads;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto id = [&](int i, int j) {
        std::array<int, 3> g;
        g[axis] = side ? n : 0;
        g[u] = i;
        g[v] = j;
        auto it = index.find(g);
        if (it != index.end())
        {
          return it->second;
        }
        const std::int64_t k = static_cast<std::int64_t>(base.size());
        base.push_back({ 2.0 * g[0] / n - 1, 2.0 * g[1] / n - 1, 2.0 * g[2] / n - 1 });
        index[g] = k;
        return k;
      };
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          // Counter-clockwise seen from outside: (u, v) is right-handed with the axis.
          std::array<std::int64_t, 4> q = { id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) };
          if (!side)
          {
            std::swap(q[1], q[3]);
          }
          quads.push_back(q);
        }
      }
    }
  }
  const std::int64_t nv = static_cast<std::int64_t>(base.size());
  for (int k = 0; k <= layers; ++k)
  {
    const double f = static_cast<double>(k) / layers;
    for (const auto& b : base)
    {
      const double r = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      for (int d = 0; d < 3; ++d)
      {
        s.cube.push_back(b[d]);
        s.sphere.push_back(b[d] / r);
        s.points.push_back(b[d] / r * (1.0 + t * f));
      }
      s.level.push_back(f);
    }
  }
  for (int k = 0; k < layers; ++k)
  {
    for (const auto& q : quads)
    {
      // The quads face out of the unit sphere: toward M1 when t > 0; reversed otherwise.
      std::array<std::int64_t, 4> o = q;
      if (t < 0)
      {
        std::swap(o[1], o[3]);
      }
      for (int i = 0; i < 4; ++i)
      {
        s.nodes.push_back(o[i] + k * nv);
      }
      for (int i = 0; i < 4; ++i)
      {
        s.nodes.push_back(o[i] + (k + 1) * nv);
      }
      s.offsets.push_back(static_cast<std::int64_t>(s.nodes.size()));
    }
  }
  return s;
}
}

#endif
