// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/ChartUntangle without VTK: a grid on an L-shaped polygon (non-convex, where a Tutte
// embedding can fold) whose interior vertices are scrambled so that many triangles are
// inverted; the barrier untangling with the boundary fixed must leave none inverted, keep the
// boundary where it was and every vertex inside the polygon; an already valid map is left as is.
#include "polycube/ChartUntangle.h"
#include "HexShellTestUtilities.h"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>

using namespace hexshell;
using hexshell_test::check;

namespace
{
struct Grid
{
  std::vector<double> uv;
  std::vector<std::array<std::int64_t, 3>> tris;
  std::vector<std::array<double, 6>> reference;
  std::vector<char> free;
};

/// The cells (i, j) of an n x n grid on [0, 2]^2 except those with i, j >= n/2 (an L), two
/// triangles each, counter-clockwise; boundary vertices fixed.
Grid makeL(int n)
{
  Grid g;
  const double h = 2.0 / n;
  std::vector<std::int64_t> id((n + 1) * (n + 1), -1);
  auto inL = [&](int i, int j) { return i >= 0 && j >= 0 && i < n && j < n && !(i >= n / 2 && j >= n / 2); };
  auto vid = [&](int i, int j) {
    std::int64_t& r = id[i * (n + 1) + j];
    if (r < 0)
    {
      r = static_cast<std::int64_t>(g.uv.size() / 2);
      g.uv.push_back(i * h);
      g.uv.push_back(j * h);
    }
    return r;
  };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      if (!inL(i, j))
      {
        continue;
      }
      const std::int64_t a = vid(i, j), b = vid(i + 1, j), c = vid(i + 1, j + 1), d = vid(i, j + 1);
      g.tris.push_back({ a, b, c });
      g.tris.push_back({ a, c, d });
      g.reference.push_back({ 0, 0, 1, 0, 1, 1 });
      g.reference.push_back({ 0, 0, 1, 1, 0, 1 });
    }
  }
  // A vertex is interior when all four cells around it are in the L.
  g.free.assign(g.uv.size() / 2, 0);
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      if (id[i * (n + 1) + j] >= 0 && inL(i - 1, j - 1) && inL(i, j - 1) && inL(i - 1, j) && inL(i, j))
      {
        g.free[id[i * (n + 1) + j]] = 1;
      }
    }
  }
  return g;
}

std::int64_t inverted(const Grid& g)
{
  std::int64_t n = 0;
  for (const auto& t : g.tris)
  {
    const double* a = &g.uv[2 * t[0]];
    const double* b = &g.uv[2 * t[1]];
    const double* c = &g.uv[2 * t[2]];
    n += (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0;
  }
  return n;
}
}

int TestCoreChartUntangle(int, char*[])
{
  bool ok = true;
  Grid g = makeL(16);
  const std::vector<double> start = g.uv;
  ok &= check("valid start: no inverted triangle", inverted(g) == 0);
  ChartUntangleResult r0 = untangleChart(g.uv, g.tris, g.reference, g.free);
  ok &= check("valid start: ok", r0.ok());
  ok &= check("valid start: left as is", g.uv == start && r0.outerIterations == 0);

  // Scramble: every interior vertex to a random point of the square [0, 2]^2 (many land in
  // the missing quadrant, outside the polygon).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 2.0);
  for (std::size_t v = 0; v < g.free.size(); ++v)
  {
    if (g.free[v])
    {
      g.uv[2 * v] = U(rng);
      g.uv[2 * v + 1] = U(rng);
    }
  }
  const std::int64_t before = inverted(g);
  std::cout << "scrambled L: " << g.tris.size() << " triangles, " << before << " inverted\n";
  ok &= check("scrambled: many inverted", before > 50);
  ChartUntangleResult r = untangleChart(g.uv, g.tris, g.reference, g.free);
  const std::int64_t after = inverted(g);
  std::cout << "untangled: " << after << " inverted, min det " << r.minimumDeterminant << ", "
            << r.outerIterations << " eps steps, " << r.innerIterations << " L-BFGS steps\n";
  ok &= check("untangled: ok", r.ok());
  ok &= check("untangled: no inverted triangle", after == 0 && r.inverted == 0);
  ok &= check("untangled: min det > 0", r.minimumDeterminant > 0);
  bool boundaryKept = true, inside = true;
  for (std::size_t v = 0; v < g.free.size(); ++v)
  {
    const double x = g.uv[2 * v], y = g.uv[2 * v + 1];
    if (!g.free[v])
    {
      boundaryKept &= x == start[2 * v] && y == start[2 * v + 1];
    }
    inside &= x >= 0 && y >= 0 && x <= 2 && y <= 2 && !(x > 1 && y > 1);
  }
  ok &= check("untangled: boundary unchanged", boundaryKept);
  ok &= check("untangled: every vertex inside the L", inside);

  // A reversed (clockwise) polygon cannot be untangled: reported, uv unchanged.
  Grid m = makeL(4);
  for (std::size_t v = 0; v < m.free.size(); ++v)
  {
    m.uv[2 * v] = -m.uv[2 * v];
  }
  const std::vector<double> mirrored = m.uv;
  ChartUntangleResult rm = untangleChart(m.uv, m.tris, m.reference, m.free);
  ok &= check("mirrored polygon: reported", !rm.ok());
  ok &= check("mirrored polygon: uv unchanged", m.uv == mirrored);
  return ok ? 0 : 1;
}
