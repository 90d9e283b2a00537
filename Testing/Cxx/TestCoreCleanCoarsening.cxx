// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/CleanCoarsening on a constructed case where the coarsened surface would meet itself: a
// thin box (2 x 2 x 0.02, faces in squares of 0.05) coarsened to edges of 0.06 with a
// projection that lifts merged points of the bottom's middle by 0.03, through the top.
// Plain collapseShortEdges gives crossings; coarsenClear gives none, keeps the fine box only
// near them (not whole: fewer than a fifth of its points), is at least 2x coarser than it, is
// still a closed genus-0 surface, and farther than 0.61 from the middle is exactly the plain
// coarsening (the same points). A box whose fine surface
// crosses already is refused with the place. The crossing test itself: TestCoreTriangleIntersection.
#include "offset/CleanCoarsening.h"
#include "HexShellTestUtilities.h"
#include "common/SurfaceCheck.h"
#include "offset/EdgeCollapse.h"

#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
/// The box [-1, 1]^2 x [0, height], n x n squares on top and bottom, one row on the sides,
/// each square split in two, facing outward.
TriangleSurface thinBox(int n, double height)
{
  TriangleSurface s;
  std::map<std::array<int, 3>, std::int64_t> id;
  const auto point = [&](int i, int j, int k) {
    const std::array<int, 3> key = { i, j, k };
    auto it = id.find(key);
    if (it != id.end())
    {
      return it->second;
    }
    const std::int64_t v = static_cast<std::int64_t>(s.xyz.size() / 3);
    // Jittered by 1e-3 of a square in x and y, so that no two edges have the same length
    // (as on a contour): the collapses' order, and so the result, is then set by the lengths.
    const double u = std::sin(12.9898 * static_cast<double>(v) + 1.0), w = std::sin(78.233 * static_cast<double>(v) + 2.0);
    s.xyz.insert(s.xyz.end(), { -1.0 + 2.0 * (i + 1e-3 * u) / n, -1.0 + 2.0 * (j + 1e-3 * w) / n, height * k });
    id[key] = v;
    return v;
  };
  // quad(a, b, c, d) counter-clockwise seen from outside.
  const auto quad = [&](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
    s.tris.push_back({ a, b, c });
    s.tris.push_back({ a, c, d });
  };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      quad(point(i, j, 1), point(i + 1, j, 1), point(i + 1, j + 1, 1), point(i, j + 1, 1));
      quad(point(i, j, 0), point(i, j + 1, 0), point(i + 1, j + 1, 0), point(i + 1, j, 0));
    }
    quad(point(i, 0, 0), point(i + 1, 0, 0), point(i + 1, 0, 1), point(i, 0, 1));
    quad(point(i + 1, n, 0), point(i, n, 0), point(i, n, 1), point(i + 1, n, 1));
    quad(point(0, i + 1, 0), point(0, i, 0), point(0, i, 1), point(0, i + 1, 1));
    quad(point(n, i, 0), point(n, i + 1, 0), point(n, i + 1, 1), point(n, i, 1));
  }
  return s;
}

TriangleSurface octahedron(double r, const double c[3])
{
  TriangleSurface s;
  s.xyz = { c[0] + r, c[1], c[2], c[0] - r, c[1], c[2], c[0], c[1] + r, c[2], c[0], c[1] - r, c[2], c[0], c[1],
    c[2] + r, c[0], c[1], c[2] - r };
  s.tris = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
    { 0, 3, 5 } };
  return s;
}

std::set<std::array<double, 3>> pointsFarFrom(const TriangleSurface& s, double radius)
{
  std::set<std::array<double, 3>> out;
  for (std::size_t v = 0; v < s.xyz.size() / 3; ++v)
  {
    if (std::max(std::abs(s.xyz[3 * v]), std::abs(s.xyz[3 * v + 1])) > radius)
    {
      out.insert({ s.xyz[3 * v], s.xyz[3 * v + 1], s.xyz[3 * v + 2] });
    }
  }
  return out;
}
}

int TestCoreCleanCoarsening(int, char*[])
{
  bool ok = true;
  const ParallelFor serial;
  const double height = 0.02, minLength = 0.06;
  const TriangleSurface fine = thinBox(40, height);
  const double far[3] = { 10, 10, 10 };
  const TriangleSurface m0 = octahedron(0.1, far); // M0 away from it: only self-crossings
  TriangleBins m0Bins;
  m0Bins.build(m0);
  const auto lift = [&](double p[3]) {
    if (p[2] < 0.5 * height && std::abs(p[0]) < 0.25 && std::abs(p[1]) < 0.25)
    {
      p[2] += 1.5 * height;
    }
  };
  ok &= checkNear("fine box: crossings", double(surfaceCrossings(fine, m0, m0Bins, serial).size()), 0, 0);

  TriangleSurface plain = fine;
  collapseShortEdges(plain.xyz, plain.tris, minLength, lift);
  const std::vector<double> plainCrossings = surfaceCrossings(plain, m0, m0Bins, serial);
  ok &= check("plain coarsening meets itself (" + std::to_string(plainCrossings.size() / 3) + " triangles)",
    !plainCrossings.empty());

  TriangleSurface coarse;
  const CoarsenClearResult r = coarsenClear(fine, minLength, lift, m0, m0Bins, serial, coarse);
  std::cout << "retries " << r.retries << ", kept " << r.keptPoints << " of " << fine.xyz.size() / 3
            << " points; triangles fine " << fine.tris.size() << ", plain " << plain.tris.size() << ", clear "
            << coarse.tris.size() << "\n";
  ok &= check("coarsenClear: ok", r.ok());
  ok &= checkNear("coarsenClear: crossings left", double(surfaceCrossings(coarse, m0, m0Bins, serial).size()), 0, 0);
  ok &= checkNear("coarsenClear: first crossings reported", double(r.crossings.size()), double(plainCrossings.size()), 0);
  ok &= check("coarsenClear: a local undo, not the fine box whole", r.retries >= 1 && !r.wholeFine);
  ok &= check("coarsenClear: kept under a fifth of the fine points",
    r.keptPoints > 0 && 5 * r.keptPoints < static_cast<std::int64_t>(fine.xyz.size() / 3));
  ok &= check("coarsenClear: coarser than the fine box by 2x", 2 * coarse.tris.size() < fine.tris.size());
  const SurfaceReport rep = analyzeSurface(coarse.xyz, coarse.tris);
  ok &= check("coarsenClear: a valid closed surface", rep.isValidClosedSurface());
  ok &= checkNear("coarsenClear: genus", double(rep.genus), 0, 0);
  // Away from the middle (beyond the lifted square, the kept radius of two coarse edges and
  // four more), the points are the plain coarsening's.
  const double farRadius = 0.25 + 6 * minLength;
  const auto plainFar = pointsFarFrom(plain, farRadius);
  const auto clearFar = pointsFarFrom(coarse, farRadius);
  std::size_t same = 0;
  for (const auto& p : plainFar)
  {
    same += clearFar.count(p);
  }
  ok &= check("coarsenClear: the plain coarsening away from the middle (" + std::to_string(same) + " of " +
      std::to_string(plainFar.size()) + " points)",
    !plainFar.empty() && same == plainFar.size() && clearFar.size() == plainFar.size());

  // A fine surface that crosses already: refused, with where.
  TriangleSurface bent = fine;
  for (std::size_t v = 0; v < bent.xyz.size() / 3; ++v)
  {
    lift(&bent.xyz[3 * v]);
  }
  const CoarsenClearResult bad = coarsenClear(bent, minLength, lift, m0, m0Bins, serial, coarse);
  ok &= check("crossing fine surface: refused", !bad.ok() && !bad.crossings.empty());
  ok &= check("crossing fine surface: a place in the lifted square",
    !bad.crossings.empty() && std::abs(bad.crossings[0]) < 0.3 && std::abs(bad.crossings[1]) < 0.3);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
