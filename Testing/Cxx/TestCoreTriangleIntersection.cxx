// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/TriangleIntersection: pairs of triangles that cross, touch at a point or along an edge,
// stand on each other with an edge inside the other, lie in one plane overlapping or apart,
// or are degenerate; every case also with the triangles swapped and their corners turned.
// countIntersections: two nested octahedra (disjoint: 0 pairs), the same with a vertex of the
// inner one pushed through the outer one (> 0), and an octahedron against itself (0: its
// neighbours share points).
#include "offset/TriangleIntersection.h"
#include "HexShellTestUtilities.h"

#include <array>
#include <iostream>
#include <string>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
using P3 = std::array<double, 3>;
struct Case
{
  const char* name;
  P3 p[3], q[3];
  bool meet;
};

bool runCase(const Case& c)
{
  bool ok = true;
  for (int turn = 0; turn < 3; ++turn)
  {
    const P3 &p0 = c.p[turn], &p1 = c.p[(turn + 1) % 3], &p2 = c.p[(turn + 2) % 3];
    ok &= check(std::string(c.name) + " (turn " + std::to_string(turn) + ")",
      trianglesIntersect(p0.data(), p1.data(), p2.data(), c.q[0].data(), c.q[1].data(), c.q[2].data()) == c.meet);
    ok &= check(std::string(c.name) + " (swapped, turn " + std::to_string(turn) + ")",
      trianglesIntersect(c.q[0].data(), c.q[1].data(), c.q[2].data(), p0.data(), p1.data(), p2.data()) == c.meet);
  }
  return ok;
}

TriangleSurface octahedron(double r, double cx)
{
  TriangleSurface s;
  s.xyz = { cx + r, 0, 0, cx - r, 0, 0, cx, r, 0, cx, -r, 0, cx, 0, r, cx, 0, -r };
  s.tris = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
    { 0, 3, 5 } };
  return s;
}
}

int TestCoreTriangleIntersection(int, char*[])
{
  bool ok = true;
  const Case cases[] = {
    { "crossing", { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 0.5, 0.5, -1 }, { 0.5, 0.5, 1 }, { 3, 3, 0.2 } },
      true },
    { "apart above", { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 0, 0, 1 }, { 2, 0, 1 }, { 0, 2, 1.5 } },
      false },
    { "plane crossed beside", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } },
      { { 2, 2, -1 }, { 2, 2, 1 }, { 3, 3, 0 } }, false },
    { "vertex on face", { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 0.5, 0.5, 0 }, { 0.5, 0.5, 1 }, { 1, 0.5, 1 } },
      true },
    { "edge inside the other", { { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } },
      { { 1, 1, 0 }, { 2, 1, 0 }, { 1.5, 1, 1 } }, true },
    { "coplanar overlapping", { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 1, 1, 0 }, { -1, 1, 0 }, { 1, -1, 0 } },
      true },
    { "coplanar nested", { { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } }, { { 1, 1, 0 }, { 1.5, 1, 0 }, { 1, 1.5, 0 } },
      true },
    { "coplanar apart", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 1, 1, 0 }, { 2, 1, 0 }, { 1, 2, 0 } }, false },
    { "shared edge, folded", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },
      true },
    { "degenerate through", { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } },
      { { 0.5, 0.5, -1 }, { 0.5, 0.5, 1 }, { 0.5, 0.5, 0.5 } }, true },
    { "degenerate beside", { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 3, 3, -1 }, { 3, 3, 1 }, { 3, 3, 0.5 } },
      false },
  };
  initializePredicates();
  for (const Case& c : cases)
  {
    ok &= runCase(c);
  }
  const ParallelFor serial;
  TriangleSurface outer = octahedron(2.0, 0.0), inner = octahedron(1.0, 0.2);
  TriangleBins outerBins, innerBins;
  outerBins.build(outer);
  innerBins.build(inner);
  ok &= checkNear("nested octahedra: crossings", double(countIntersections(inner, outer, outerBins, false, serial)),
    0, 0);
  ok &= checkNear("octahedron with itself: crossings",
    double(countIntersections(outer, outer, outerBins, true, serial)), 0, 0);
  inner.xyz[0] = 3.0; // vertex 0 of the inner one pushed out through the outer one
  innerBins.build(inner);
  const std::int64_t pushed = countIntersections(inner, outer, outerBins, false, serial);
  ok &= check("pushed-through vertex: crossings found (" + std::to_string(pushed) + ")", pushed > 0);
  ok &= checkNear("pushed-through vertex: the same from the other side",
    double(countIntersections(outer, inner, innerBins, false, serial)), double(pushed), 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
