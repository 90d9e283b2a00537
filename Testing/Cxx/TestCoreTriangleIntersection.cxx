// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/TriangleIntersection: pairs of triangles that cross, touch at a point or along an edge,
// stand on each other with an edge inside the other, lie in one plane overlapping or apart,
// or are degenerate; every case also with the triangles swapped and their corners turned.
// neighboursIntersect: triangles of one surface sharing a vertex (a fan, apart: no; folded so
// that the edge opposite the vertex crosses the other: yes; coplanar, overlapping: yes) or an
// edge (a ridge: no; flat, on both sides: no; flat, on one side: yes).
// countIntersections: two nested octahedra (disjoint: 0 pairs), the same with a vertex of the
// inner one pushed through the outer one (> 0), an octahedron against itself (0), and the
// same with its top vertex pulled down through the bottom (> 0 pairs, the same count as
// findIntersections' sorted pairs).
#include "offset/TriangleIntersection.h"
#include "HexShellTestUtilities.h"

#include <array>
#include <iostream>
#include <string>
#include <vector>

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
  // Neighbours, as one surface: vertex 0 shared, or edge 0-1.
  struct NeighbourCase
  {
    const char* name;
    std::vector<double> xyz;
    Triangle a, b;
    bool meet;
  };
  const NeighbourCase neighbours[] = {
    { "vertex fan, apart", { 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0.2 }, { 0, 1, 2 }, { 0, 3, 4 }, false },
    { "vertex fan, folded through", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 0.7, 0.7, -1, 0.7, 0.7, 1 }, { 0, 1, 2 }, { 0, 3, 4 },
      true },
    { "vertex fan, coplanar overlap", { 0, 0, 0, 2, 0, 0, 0, 2, 0, 2, 1, 0, 1, 2, 0 }, { 0, 1, 2 }, { 0, 3, 4 },
      true },
    { "vertex fan, coplanar apart", { 0, 0, 0, 2, 0, 0, 1, 1, 0, -2, 0, 0, -1, -1, 0 }, { 0, 1, 2 }, { 0, 3, 4 },
      false },
    { "edge, ridge", { 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0.3 }, { 0, 1, 2 }, { 1, 0, 3 }, false },
    { "edge, flat both sides", { 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0 }, { 0, 1, 2 }, { 1, 0, 3 }, false },
    { "edge, flat one side", { 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.7, 0.5, 0 }, { 0, 1, 2 }, { 1, 0, 3 }, true },
  };
  for (const NeighbourCase& c : neighbours)
  {
    TriangleSurface s;
    s.xyz = c.xyz;
    ok &= check(std::string(c.name), neighboursIntersect(s, c.a, c.b) == c.meet);
    ok &= check(std::string(c.name) + " (swapped)", neighboursIntersect(s, c.b, c.a) == c.meet);
    const Triangle turned = { c.a[1], c.a[2], c.a[0] };
    ok &= check(std::string(c.name) + " (turned)", neighboursIntersect(s, turned, c.b) == c.meet);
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
  // The top vertex (4) pulled down below the bottom one: its four triangles pass through the
  // lower four.
  TriangleSurface folded = octahedron(2.0, 0.0);
  folded.xyz[3 * 4 + 0] = 1.5;
  folded.xyz[3 * 4 + 1] = 0.0;
  folded.xyz[3 * 4 + 2] = -3.0;
  TriangleBins foldedBins;
  foldedBins.build(folded);
  const auto pairs = findIntersections(folded, folded, foldedBins, true, serial);
  ok &= check("folded octahedron: crossings found (" + std::to_string(pairs.size()) + ")", !pairs.empty());
  bool ordered = true;
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    ordered &= pairs[i][0] < pairs[i][1] && (i == 0 || pairs[i - 1] < pairs[i]);
  }
  ok &= check("folded octahedron: pairs sorted, each once", ordered);
  ok &= checkNear("folded octahedron: count = pairs", double(countIntersections(folded, folded, foldedBins, true, serial)),
    double(pairs.size()), 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
