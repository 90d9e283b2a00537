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
 * - findThinPlaces: where no thickness at or above a floor can follow M0 or keep its topology
 *   (see below), for the adaptive offset's early refusal.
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

/**
 * The places where no offset of at least a floor thickness can follow M0 (the early refusal
 * of the adaptive offset, before its rounds). A vertex v is covered when the ball of radius
 * r = floor[v] that touches M0 at v on the shell's side (centre v + side r n, n the unit
 * pseudo-normal) holds no point of another sheet of M0 deeper than 1% of r, and no point of
 * its own sheet (the triangles whose normals are within 60 degrees of n) deeper than 20% of r
 * (the chords of a curved M0 reach in a little; a sharp edge on the shell's side, a rim, far). A
 * larger ball touching at v contains that one, so only covered vertices can carry M1 at a
 * distance of at least floor[v] (M1's closest points on M0 are covered), for every thickness
 * field that stays at or above the floor. Two findings follow, each true of all such fields:
 * - lost: an uncovered vertex far along M0's edges from every covered region wider than
 *   `island` (a smaller region gives only a pocket of M1), in a region with thin vertices
 *   (where another sheet faces v, normals more than 120 degrees apart; an edge longer than
 *   4 r counts as reaching coverage: not sampled finely enough): M1 stays at least that far from
 *   it (a thin blade or fin inward, a deep narrow slot outward); infinite where a whole
 *   component of M0 is uncovered (M1 loses it).
 * - bridges: an uncovered vertex whose nearest facing sheet is closer than
 *   bridgeRatio x floor[v] and belongs to another uncovered region (regions: the uncovered
 *   vertices with their one-ring, so that a crease between two uncovered strips does not
 *   split them): the offset joins the two there, which adds a handle or merges components
 *   (outward: two parts; inward: the two sides of a wall, a hole through it). Inside one
 *   region (a slot, a crevice, a blade's two faces around its rim) M1 only recedes.
 */
struct ThinPlaces
{
  std::int64_t uncovered = 0;         ///< uncovered vertices
  double uncoveredAreaFraction = 0.0; ///< their share of M0's area (one third per corner)
  std::int64_t lostVertex = -1;       ///< the uncovered vertex farthest from the covered regions
  double lostDistance = 0.0;          ///< that distance along M0's edges (largest double: unreachable)
  double lostWidth = 0.0;             ///< median width between the two sheets over its region's thin vertices
  double lostWidthMaximum = 0.0;      ///< the largest of those widths
  double lostAreaFraction = 0.0;      ///< share of M0's area of the uncovered vertices of its region
  std::int64_t bridges = 0;           ///< pairs of uncovered regions that face each other closely
  std::int64_t bridgeVertex = -1;     ///< the narrowest such place
  double bridgeWidth = 0.0;           ///< the facing width there
  std::array<double, 3> bridgeFacing{ { 0, 0, 0 } }; ///< the closest point of the other sheet
};
/// `oracle`: M0's (built, outward); `floor`: the smallest thickness per vertex of M0 (model
/// units, > 0); `side`: +1 outward, -1 inward; `island`: the bounding-box diagonal (model units)
/// up to which a covered region only gives a pocket of M1 (the adaptive offset's 2 |d|);
/// `bridgeRatio`: a bridge is narrower than bridgeRatio x floor (1: the floor itself).
ThinPlaces findThinPlaces(const DistanceOracle& oracle, const std::vector<double>& floor, int side, double island,
  double bridgeRatio, const ParallelFor& pf);
}

#endif
