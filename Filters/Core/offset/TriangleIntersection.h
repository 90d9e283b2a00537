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
 * - countIntersections: the number of triangle pairs (a of A, b of B) that meet, through B's
 *   bins; with `same` (A and B the same surface) each pair is counted once and pairs that
 *   share a point are skipped (neighbours touch by construction). The count does not depend
 *   on the number of threads.
 */
#ifndef hexshell_TriangleIntersection_h
#define hexshell_TriangleIntersection_h

#include "common/Parallel.h"
#include "offset/DistanceOracle.h"

#include <cstdint>

namespace hexshell
{
/// Sets up the exact predicates that the tests use (countIntersections calls it; call it once,
/// not concurrently with TetGen, before calling trianglesIntersect directly).
void initializePredicates();

/// Whether the closed triangles (p0, p1, p2) and (q0, q1, q2) have a common point.
bool trianglesIntersect(const double p0[3], const double p1[3], const double p2[3], const double q0[3],
  const double q1[3], const double q2[3]);

/// Triangle pairs of A and B that meet (see above); `bBins` are B's bins.
std::int64_t countIntersections(const TriangleSurface& a, const TriangleSurface& b, const TriangleBins& bBins,
  bool same, const ParallelFor& pf);
}

#endif
