// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Local search on labelings: moves that relabel a few triangles around each issue, scored by
 * the issues they leave and the labeling energy. embedWithRelabeling (Polycube.h), which embeds
 * the labelings it tries, is defined with them.
 */
#ifndef hexshell_PolycubeLabelSearch_h
#define hexshell_PolycubeLabelSearch_h

#include "polycube/Polycube.h"

#include <functional>
#include <utility>
#include <cstdint>
#include <vector>

namespace hexshell
{
/// Triangles within `rings` vertex rings of the `seeds` (not the seeds themselves) for which
/// `allowed` holds, in breadth-first order; `mark` (one per triangle, all 0) is left all 0.
std::vector<std::int64_t> trianglesWithinRings(const PolycubeMesh& mesh,
  std::vector<std::int64_t> seeds, int rings, const std::function<bool(std::int64_t)>& allowed,
  std::vector<char>& mark);

/// Local search on a labeling whose repairs left issues: around each issue, moves
/// that give a set of triangles one label (a vertex's k-ring or the part of it in one chart, a
/// whole chart, a chart grown into a neighbour by a few rings; for opposite labels side by
/// side, the band along their boundary taking a label of the third axes; for an edge with
/// both ends on one plane, either chart of the edge, or its triangles near the edge's ends,
/// taking the label of an end chart) are scored by the number of
/// issues of the result, then by the change of the labeling energy (fidelity to the normals of
/// `deformed` plus `ell` times the boundary length); the best move that lowers the number of
/// issues is applied, until none is left or no move helps. With `facingSides`, the issues of
/// facingSideIssues (in `deformed`) count too; with `reflexCorners`, those of
/// singleTriangleCornerIssues (a move that puts a single triangle back at such a corner is no
/// gain). Returns the number of moves made.
int searchLabeling(const PolycubeMesh& mesh, const std::vector<double>& deformed, double ell,
  std::vector<int>& labels, int maximumMoves, const ProgressFunction& progress = nullptr,
  bool facingSides = false,
  const std::vector<std::pair<std::int64_t, int>>& reflexCorners = {});

/// Corners (vertex, label) where a chart of that label turns through 270 degrees on P0: one
/// issue (Kind::Embedding, `vertex`, `chart`) for each that is still a corner and where a chart
/// of that label has a single triangle in the vertex's fan (a triangle cannot span 270
/// degrees: it flips).
std::vector<ChartIssue> singleTriangleCornerIssues(const PolycubeMesh& mesh,
  const ChartStructure& cs, const std::vector<std::pair<std::int64_t, int>>& corners);

/// Removes the sides facing each other on one plane (facingSideIssues in `deformed`) from a
/// valid labeling: searchLabeling counting them (its moves for them include a step: the
/// triangles of the plane's charts between the two edges' levels, tilted toward the chart's
/// direction, take its label), then chord repairs and the plain search for what that leaves.
/// The labels change only if the result is valid and has fewer such sides. Returns the number
/// of facing-side issues left.
std::size_t repairFacingSides(const PolycubeMesh& mesh, const std::vector<double>& deformed,
  double ell, std::vector<int>& labels);
}

#endif
