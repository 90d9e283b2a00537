// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Flat tets of a tet mesh, and their removal by a local re-triangulation, in plain C++ (no VTK).
 *
 * A tet is flat when 6 V / h^3 (V its volume, h its longest edge) is below a threshold: four
 * (nearly) coplanar corners. TetGen leaves a few such slivers where it keeps a (nearly) planar
 * boundary, and a split of a flat tet (a point on one of its faces) gives flat children. The
 * harmonic field leaves flat tets out (measure zero) and the tracer cannot cross them, so the
 * tet mesh step removes them.
 *
 * repairFlatTets() replaces each flat tet T and a few of its neighbours (a cavity C: T with the
 * tet behind one of its faces, the tets around one of its edges, or T with all its face
 * neighbours) by the cone of C's boundary faces from one new interior point p, chosen off T's
 * plane (a centroid of a neighbour, of C's vertices, or midway between them and T's). A cone
 * is kept only if every new tet is positively oriented, which for the closed boundary of C
 * means p sees all of it from inside: the new tets fill C exactly, and the mesh stays
 * conforming with its boundary faces unchanged (the cavity's faces on the mesh boundary
 * become faces of new tets). Of the cavities and points tried, the one whose worst new tet is
 * the least flat is taken. A cavity whose vertices all lie on one boundary is not used: p
 * would be joined only to points of that boundary, and its harmonic value would equal theirs.
 */
#ifndef hexshell_FlatTets_h
#define hexshell_FlatTets_h

#include <cstdint>
#include <vector>

namespace hexshell
{
/// Below this 6 V / h^3 the harmonic field treats a tet as flat (measure zero).
constexpr double kFlatTetRatio = 1e-12;

/// 6 V / h^3 of the tet `tet` (4 point ids into `points`, 3 coordinates per point): signed
/// (positive for VTK's orientation), 1/sqrt(2) for a regular tet; 0 for a tet with no length.
double tetShapeRatio(const std::vector<double>& points, const std::int64_t* tet);

/// The tets with tetShapeRatio below `threshold` (their ids, in order).
std::vector<std::int64_t> findFlatTets(
  const std::vector<double>& points, const std::vector<std::int64_t>& tets, double threshold);

/// What repairFlatTets did.
struct FlatTetRepair
{
  std::int64_t found = 0;       ///< flat tets at the start
  std::int64_t cavities = 0;    ///< cavities re-triangulated (one new point each)
  std::int64_t left = 0;        ///< flat tets at the end (none where every repair succeeded)
  double worstNew = 0.0;        ///< smallest tetShapeRatio of the tets made (0 if none)
  double firstLeft[3] = { 0.0, 0.0, 0.0 }; ///< centroid of the first flat tet left, if any
};

/**
 * Remove the tets whose tetShapeRatio is below `threshold` (> 0) from the mesh (points: 3 per
 * point; tets: 4 point ids per tet, positively oriented; pointBoundary: per point, 0 or 1 on a
 * boundary, -1 inside) by the cavity re-triangulation described above, accepting only cavities
 * whose new tets all have tetShapeRatio >= `accept` (> threshold). New points are appended
 * (label -1); a replaced cavity's tets keep their slots for the first new tets, the others are
 * appended. Passes repeat until no flat tet is left or a pass repairs none (at most `maxPasses`).
 */
FlatTetRepair repairFlatTets(std::vector<double>& points, std::vector<std::int64_t>& tets,
  std::vector<int>& pointBoundary, double threshold, double accept, int maxPasses = 8);
}

#endif
