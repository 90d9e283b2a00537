// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The coarsening of an offset surface M1 that keeps it clear of M0 and of itself, in plain C++
 * (no VTK).
 *
 * Collapsing the short edges of M1 (EdgeCollapse.h) moves each merged vertex onto the exact
 * offset; near a crease of the offset or where two sheets of M1 (or M1 and M0) come close, the
 * moved vertex can take its triangles through another triangle, which TetGen then rejects.
 * - surfaceCrossings: the centroids of the triangles of S that meet a triangle of M0 or a
 *   non-neighbouring one of S (TriangleIntersection.h: exact tests; neighbours that fold over
 *   each other count), one point per triangle involved, in the order of the sorted pairs.
 * - coarsenClear: collapses `fine` to `coarse`; where the result meets M0 or itself, undoes the
 *   coarsening there: collapses `fine` again with its points within a radius of the crossings
 *   kept (2 x minLength, doubled twice while crossings remain, each retry keeping the places of
 *   the earlier ones too), and takes `fine` whole if that is not enough. `fine` must be clear
 *   itself (else Status::Failed with its crossings: a coarser surface cannot mend it). Where
 *   the first coarsening is clear, `coarse` is exactly collapseShortEdges' result.
 */
#ifndef hexshell_CleanCoarsening_h
#define hexshell_CleanCoarsening_h

#include "common/Parallel.h"
#include "common/Result.h"
#include "offset/DistanceOracle.h"

#include <functional>
#include <vector>

namespace hexshell
{
/// Centroids (3 per point) of S's triangles that meet M0 (through its bins) or S itself.
std::vector<double> surfaceCrossings(const TriangleSurface& s, const TriangleSurface& m0, const TriangleBins& m0Bins,
  const ParallelFor& pf);

struct CoarsenClearResult : Result
{
  int retries = 0;                ///< local undos tried (0: the first coarsening was clear)
  bool wholeFine = false;         ///< `fine` was taken whole
  std::int64_t keptPoints = 0;    ///< points of `fine` kept by the last local undo
  std::vector<double> crossings;  ///< where the first coarsening met M0 or itself (3 per point);
                                  ///< where `fine` does, when it fails
};

/// Coarsen `fine` into `coarse` (edges shorter than minLength collapsed, merged points through
/// `project`) without crossings of M0 or itself (see above).
CoarsenClearResult coarsenClear(const TriangleSurface& fine, double minLength,
  const std::function<void(double p[3])>& project, const TriangleSurface& m0, const TriangleBins& m0Bins,
  const ParallelFor& pf, TriangleSurface& coarse);
}

#endif
