// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The local thickness of an adaptive offset shell, in plain C++ (no VTK).
 *
 * A uniform offset at distance D = |d| on one side of M0 keeps M0's topology only where the
 * free space on that side is wider than 2D: the solid (inward) or the gap between parts
 * (outward). These routines give a thickness t(v) in [r D, D] per vertex of M0 that keeps D
 * wherever the space allows and falls smoothly where it does not:
 * - freeSpaceWidths: per vertex, the width of the free space on the shell's side, the smaller
 *   of (a) the distance along the vertex pseudo-normal to the first other triangle of M0 and
 *   (b) where the point v + D n is closer than D to M0 at a closest point c farther than D
 *   from v (another part of M0), the distance |c - v|; `maxWidth` where neither applies.
 * - limitThickness: t = min(D, fraction * width), then limited to change by at most `slope`
 *   per unit length along M0's edges, smoothed by passes that only lower a value towards the
 *   mean of its neighbours, and clamped to at least r D. Untouched vertices keep exactly D.
 * - reduceThickness: t multiplied by `factor` on flagged vertices and their neighbours (for a
 *   retry where an offset still failed), then limited and clamped again.
 * - summarizeThickness: smallest value (and where), area-weighted mean, and the share of M0's
 *   area (one third of each triangle per corner) where t < D.
 */
#ifndef hexshell_LocalThickness_h
#define hexshell_LocalThickness_h

#include "common/Parallel.h"
#include "offset/DistanceOracle.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hexshell
{
struct LocalThicknessOptions
{
  double thickness = 1.0;    ///< D = |d| > 0, model units
  int side = 1;              ///< +1: the shell grows outward, -1: inward
  double minimumRatio = 0.25; ///< r in (0, 1]: t >= r D
  double fraction = 0.45;    ///< t <= fraction * width (below 1/2: the two sides never meet)
  double slope = 0.5;        ///< largest change of t per unit length along M0
  int smoothingPasses = 3;
};

/// Per-vertex width of the free space on the shell's side (see above), at most maxWidth.
std::vector<double> freeSpaceWidths(const DistanceOracle& oracle, const LocalThicknessOptions& o,
  double maxWidth, const ParallelFor& pf);

/// Per-vertex thickness magnitude from the widths (see above).
std::vector<double> limitThickness(const TriangleSurface& m0, const std::vector<double>& widths,
  const LocalThicknessOptions& o);

/// Lower t on the flagged vertices and their one-ring by `factor`, then limit and clamp.
/// Returns false when nothing could be lowered (every flagged value is at r D already).
bool reduceThickness(const TriangleSurface& m0, std::vector<double>& t, const std::vector<char>& flagged,
  double factor, const LocalThicknessOptions& o);

struct LocalThicknessSummary
{
  double minimum = 0.0;             ///< smallest t
  double mean = 0.0;                ///< area-weighted mean of t
  double reducedAreaFraction = 0.0; ///< share of M0's area where t < D
  std::int64_t minimumVertex = -1;  ///< where t is smallest
};
LocalThicknessSummary summarizeThickness(const TriangleSurface& m0, const std::vector<double>& t, double D);

/**
 * The vertices of M0 under the places where an offset M1 (from `field`) went wrong: M1's
 * vertices off the level set by more than `tolerance` (the projection did not settle: a
 * medial place), and all vertices of M1's components beyond the `components` largest.
 * Each such vertex flags the three corners of its closest triangle of M0.
 */
std::vector<char> flagFailures(const DistanceOracle& oracle0, const TriangleSurface& m1,
  const ThicknessField& field, std::int64_t components, double tolerance, const ParallelFor& pf);

/// The vertex of the narrowest free space and its width.
std::int64_t narrowestPlace(const std::vector<double>& widths, double& width);
}

#endif
