// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Intersection tests between triangles and between triangle surfaces, in plain C++ (no VTK).
 *
 * - trianglesIntersect: whether two closed triangles share a point (touching counts). Two
 *   triangles that are not coplanar meet if and only if an edge of one meets the other (the
 *   ends of their common segment lie on their boundaries), so the test is six segment-triangle
 *   tests by orientation determinants; coplanar triangles are tested in the plane that their
 *   normal is most perpendicular to (edge crossings and containment). Degenerate triangles
 *   (zero area) meet a triangle where one of their edges does; two degenerate ones never meet.
 *   Signs are exact (Shewchuk's adaptive orientation predicate, as TetGen uses), so nearly
 *   coplanar neighbours are neither missed nor reported by rounding.
 * - neighboursIntersect: whether two triangles of one surface meet anywhere but where their
 *   shared corners say they touch: sharing one vertex, whether they meet elsewhere (a fold
 *   across the vertex: an edge opposite it crosses the other triangle); sharing an edge,
 *   whether they are coplanar on the same side of it; sharing nothing, trianglesIntersect.
 *   TetGen rejects such folds as intersecting facets. Degenerate triangles are not tested.
 * - findIntersections: the triangle pairs (a of A, b of B) that meet, through B's bins,
 *   sorted; with `same` (A and B the same surface) each pair once (a < b), neighbours by
 *   neighboursIntersect. countIntersections: their number. Neither depends on the number of
 *   threads.
 */
#ifndef hexshell_TriangleIntersection_h
#define hexshell_TriangleIntersection_h

#include "common/Parallel.h"
#include "offset/DistanceOracle.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hexshell
{
/// Sets up the exact predicates that the tests use (countIntersections calls it; call it once,
/// not concurrently with TetGen, before calling trianglesIntersect directly).
void initializePredicates();

/// Whether the closed triangles (p0, p1, p2) and (q0, q1, q2) have a common point.
bool trianglesIntersect(const double p0[3], const double p1[3], const double p2[3], const double q0[3],
  const double q1[3], const double q2[3]);

/// Whether triangles ta and tb of s meet beyond their shared corners (see above).
bool neighboursIntersect(const TriangleSurface& s, const Triangle& ta, const Triangle& tb);

/// The pairs (triangle of A, triangle of B) that meet, sorted (see above); `bBins` are B's bins.
std::vector<std::array<std::int64_t, 2>> findIntersections(const TriangleSurface& a, const TriangleSurface& b,
  const TriangleBins& bBins, bool same, const ParallelFor& pf);

/// The number of pairs that findIntersections gives.
std::int64_t countIntersections(const TriangleSurface& a, const TriangleSurface& b, const TriangleBins& bBins,
  bool same, const ParallelFor& pf);
}

#endif
