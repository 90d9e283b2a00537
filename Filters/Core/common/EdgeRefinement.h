// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Longest-edge bisection of a triangle surface (plain C++, no VTK): every edge longer than a
 * bound is split at its midpoint, longest first, together with the one or two triangles that
 * share it, until no edge is longer than the bound. The surface's geometry is unchanged (each
 * new point is the midpoint of a straight edge, so it lies on the old triangles), and so are
 * its topology and orientation: a closed manifold stays closed and manifold, with the same
 * genus. Splitting the longest edge first keeps the angles of the new triangles no smaller
 * than about half of the old ones (Rivara's longest-edge bisection).
 *
 * Used where the triangles of a coarse CAD surface are far larger than the shell is thick:
 * TetGen may not split a kept boundary triangle, so without this the tets next to such
 * triangles span the shell and the harmonic field's curves follow them badly.
 */
#ifndef hexshell_EdgeRefinement_h
#define hexshell_EdgeRefinement_h

#include "common/Result.h"
#include "common/SurfaceCheck.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
struct EdgeRefinementResult : Result
{
  /// The surface's points: the input's first (same ids), then one per split edge.
  std::vector<double> xyz;
  /// For each new point (in order, point id = input points + index): the two points (input
  /// or earlier new points) whose midpoint it is; for interpolating point data.
  std::vector<std::array<std::int64_t, 2>> parents;
  std::vector<Triangle> triangles;
  /// For each output triangle, the input triangle it lies in (for copying cell data).
  std::vector<std::int64_t> sourceTriangle;
  std::int64_t splitEdges = 0; ///< edges split (= new points)
};

/**
 * Splits every edge of the surface (`xyz` 3 doubles per point, `triangles` consistently
 * oriented) longer than `maximumLength` (model units, > 0), longest first, until none is
 * longer. Fails with InvalidInput (and no output) where the bound is not positive and finite,
 * an edge is shared by more than two triangles, or the refined surface would have more than
 * `maximumTriangles` triangles (the message gives the count it would need).
 */
EdgeRefinementResult refineLongEdges(const std::vector<double>& xyz,
  const std::vector<Triangle>& triangles, double maximumLength, std::int64_t maximumTriangles);

/// The number of edges of the surface longer than `length`.
std::int64_t countLongEdges(
  const std::vector<double>& xyz, const std::vector<Triangle>& triangles, double length);
}

#endif
