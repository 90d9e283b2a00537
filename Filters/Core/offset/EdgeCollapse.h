// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Removal of short edges (slivers, near-duplicate vertices) from a closed manifold triangle
 * surface without changing its topology, in plain C++ (no VTK).
 *
 * collapseShortEdges() collapses, shortest first, every edge shorter than `minLength` whose
 * collapse is safe: the two end points' common neighbours are exactly the two opposite
 * corners of the edge's triangles (the link condition of Dey et al., which keeps the surface a
 * manifold of the same genus), neither end's neighbourhood is a tetrahedron, and no remaining
 * triangle around the new point turns by more than 37 degrees (cosine 0.8) or becomes degenerate
 * (triangles that are degenerate already, e.g. two coincident corners, are not tested: they go
 * away when their own zero-length edge collapses). The
 * merged point goes to the edge's midpoint and then through `project` (for example onto an
 * exact offset surface). Unused points are removed at the end and triangles renumbered.
 * Points flagged in `frozen` (one entry per point, or empty) are kept where they are: no edge
 * with a frozen end collapses, so the surface is left as it was around them (for a local
 * undo of a coarsening that went wrong there).
 */
#ifndef hexshell_EdgeCollapse_h
#define hexshell_EdgeCollapse_h

#include "common/Result.h"
#include "common/SurfaceCheck.h"

#include <functional>
#include <vector>

namespace hexshell
{
struct EdgeCollapseResult : Result
{
  std::int64_t collapsed = 0; ///< edges collapsed (each removes one point and two triangles)
  std::int64_t refused = 0;   ///< short edges left because a collapse was unsafe
};

/// Collapse the short edges of (xyz, tris) in place. `project` may be empty.
EdgeCollapseResult collapseShortEdges(std::vector<double>& xyz, std::vector<Triangle>& tris,
  double minLength, const std::function<void(double p[3])>& project,
  const std::vector<char>& frozen = std::vector<char>());
}

#endif
