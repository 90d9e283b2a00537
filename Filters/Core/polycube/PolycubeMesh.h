// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Charts of a labeling and their validity (the validation phase of Polycube.h), and the
 * repairs that act on the chart structure alone. PolycubeMesh::build, labelName and
 * PolycubeResult::summary (declared in Polycube.h) are defined with them.
 */
#ifndef hexshell_PolycubeMesh_h
#define hexshell_PolycubeMesh_h

#include "polycube/Polycube.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
/// Split a labeling into charts and check it (the validation phase of Polycube.h): the
/// charts, their corners and plane groups, and the issues that keep the labeling from being a
/// polycube's.
ChartStructure analyzeCharts(const PolycubeMesh& mesh, const std::vector<int>& labels);

/// The same analysis into `cs`, whose storage is reused (for the searches, which analyze many
/// labelings of one mesh): the result equals analyzeCharts(mesh, labels).
void analyzeCharts(const PolycubeMesh& mesh, const std::vector<int>& labels, ChartStructure& cs);

/// Sides of a chart that face each other on one plane: two polycube edges of chart C with
/// charts of one plane group (one plane on P0), one convex and one concave in `target` (so C
/// lies on opposite sides of that plane at them), overlapping along their common direction, or
/// both with one and the same chart N (they lie on one line, and C and N would both have to
/// cross it between them), overlapping or not.
/// Between them C would have zero width on P0 (its triangles there flip). One issue (Kind::Facing,
/// `related` = the two neighbour charts, `vertex` / `otherVertex` on either edge) per chart and
/// plane.
std::vector<ChartIssue> facingSideIssues(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<double>& target);

/// One round of chord repairs. A chord is an edge inside chart C whose two ends both touch one
/// neighbour chart N: it lies on the line where the planes of C and N meet, so the part of C
/// between it and the boundary collapses on P0. The triangle on that side (the one touching N
/// along more edges) takes N's label; triangles next to a changed one wait for the next round.
/// With `keepOppositeApart`, a change that would put opposite labels side by side is skipped.
/// Returns whether a label changed.
bool repairChords(const PolycubeMesh& mesh, const ChartStructure& cs, std::vector<int>& labels,
  bool keepOppositeApart);
}

#endif
