// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Step 1 of the pipeline in plain C++: the offset surface M1 of a closed, outward-oriented
 * triangle surface M0 at a signed thickness d (d > 0 outward), as the level set s = d of M0's
 * signed distance, with M0's topology, clear of M0 and of itself.
 *
 * The phases of one run (OffsetRun holds what passes between them):
 * 1. prepareM0: M0 oriented outward, its distance oracle, its self-intersection check;
 *    chooseSpacing: the grid spacing h (SampleSpacing, or |d| / 2 within the voxel budget).
 * 2. The narrow-band signed distance on the grid and its iso-surface s = d (the contouring is
 *    the caller's: ContourFunction; the VTK side gives vtkFlyingEdges3D).
 * 3. Newton projection of every contour vertex onto the exact offset, collapse of the slivers
 *    of marching cubes, coarsening to edges of about |d|, undone where it makes M1 meet M0 or
 *    itself.
 * 4. The checks: M0's components and Euler characteristic, no intersection with M0 or itself
 *    (one retry on a grid 1.5 times finer), every vertex at a positive distance on one side.
 * 5. Where the uniform offset fails and AdaptiveThickness is on: first the early refusal where
 *    no thickness at or above MinimumThicknessRatio |d| can work (findThinPlaces: a thin part
 *    or a narrow gap that M1 would leave far behind, or two sheets closer than that floor
 *    that the offset would join), naming the place and its width; then rounds that lower the
 *    thickness only where an offset fails (thin parts, close parts), never below
 *    MinimumThicknessRatio |d|; in these rounds the level set's small closed pockets are
 *    removed (removeSmallPieces) and an M1 that crosses itself is mended locally by smoothing
 *    the crossing triangles' neighbourhood (the folds of the projection at creases); off:
 *    the refusal with the largest safe thickness (bisection on coarser grids) and the
 *    narrowest place.
 * acceptSecondSurface runs the checks of phase 4 on a given M1 instead.
 *
 * Every message says what failed, where (coordinates) and which setting would fix it, in the
 * names of vtkOffsetShell's properties.
 */
#ifndef hexshell_ShellOffset_h
#define hexshell_ShellOffset_h

#include "common/Parallel.h"
#include "common/SurfaceCheck.h"
#include "offset/DistanceOracle.h"
#include "offset/LocalThickness.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hexshell
{
/// The iso-surface {values = iso} of the samples `values` on grid g (x fastest) in model
/// coordinates, as points and triangles (degenerate triangles allowed: the caller drops them).
using ContourFunction = std::function<void(const std::vector<double>& values, const OffsetGrid& g,
  double iso, std::vector<double>& xyz, std::vector<Triangle>& tris)>;

/// The settings of one offset (vtkOffsetShell's properties, the thickness in model units).
struct OffsetSettings
{
  double thickness = 0.0;            ///< signed d, model units, non-zero (> 0 outward)
  bool percent = true;               ///< suggestions in percent of the diagonal (else model units)
  double sampleSpacing = 0.0;        ///< grid spacing, model units; 0: |d| / 2 within the budget
  double maximumVoxels = 2e7;        ///< voxel budget of the grid
  bool adaptive = true;              ///< lower the thickness locally where the uniform one fails
  double minimumThicknessRatio = 0.25; ///< the lowest local thickness, as a fraction of |d|
};

/// The state of one run, passed from phase to phase.
struct OffsetRun
{
  TriangleSurface m0, m1, fine;
  SurfaceReport rep0;
  DistanceOracle oracle0, oracle1;
  bool given = false;                    ///< M1 from a given second surface
  bool percent = true;                   ///< see OffsetSettings::percent
  double d = 0.0;                        ///< signed nominal thickness, model units
  double h = 0.0;                        ///< grid spacing
  double userSpacing = 0.0, maxVoxels = 2e7, meanEdge0 = 0.0;
  ThicknessField field;                  ///< the local thickness (empty values: uniform d)
  std::vector<double> widths;            ///< free-space widths, when computed
  double maxDev = 0.0, meanDev = 0.0;    ///< relative deviation of M1 from the offset
  /// Centroids (3 per point) of the candidate M1's triangles in the intersections that the
  /// last check found; where a local repair or a lower thickness is needed.
  std::vector<double> crossings;
  std::vector<std::int64_t> crossingTriangles; ///< the candidate's triangles behind `crossings`
  /// How far the last candidate's topology was from M0's (|components difference| + |Euler
  /// characteristic difference|; 0 when it matched).
  std::int64_t topologyDefect = 0;
  std::vector<double> m1Thickness;       ///< the thickness at each M1 vertex's closest point
  std::string levelSetWhy;
  /// Adaptive rounds: stop after the projection when the topology is wrong already (the edge
  /// collapses keep it), leaving the projected contour in `fine` for the flagging.
  bool topologyFirst = false;
  bool topologyFailed = false;
  /// Adaptive rounds: remove the level set's closed pieces beyond M0's components that are at
  /// most 2 |d| across (cavities of the shell that the grid cut off in a narrow gap).
  bool dropBubbles = false;
  std::int64_t bubbles = 0;              ///< pieces removed from the kept M1
  /// Adaptive rounds: a contour at least this far from M0's topology ends the rounds, so it is
  /// not projected (-1: none).
  std::int64_t stopDefect = -1;
  bool keptFine = false;                 ///< the last coarsening left the fine M1 as it was

  ContourFunction contour;               ///< required
  ParallelFor parallelFor;               ///< empty: serial
  std::function<void(double)> progress;  ///< fraction of the step done, in [0, 1]; may be empty

  const ThicknessField* variable() const { return field.values.empty() ? nullptr : &field; }
  /// The largest |thickness| in use (|d|, or the field's largest magnitude).
  double reach() const;
  /// "Thickness = V" in the units the user gave.
  std::string suggest(double value) const;
  /// "(x, y, z)" of M0's vertex v.
  std::string where(std::int64_t v) const;
  void report(double fraction) const
  {
    if (progress)
    {
      progress(fraction);
    }
  }
};

/// Phase 1 for M0 (run.m0 and run.rep0 set, a valid closed surface): oriented outward, its
/// distance oracle, no self-intersection. False with the message in `error`.
bool prepareM0(OffsetRun& run, std::string& error);

/// Phase 1: run.d, run.userSpacing, run.maxVoxels, run.percent from `s`, and the grid spacing
/// run.h. False with the message in `error`; `warning` where the grid may miss thin parts.
bool chooseSpacing(OffsetRun& run, const OffsetSettings& s, std::string& error, std::string& warning);

/// Phases 2-5: run.m1 at run.d (with run.field, if set, as the per-vertex thickness to keep),
/// adaptive where the uniform offset fails and s.adaptive is on. False with the message.
bool buildOffset(OffsetRun& run, const OffsetSettings& s, std::string& error);

/// The checks of phase 4 on a given M1 (run.m1, `rep1` its report; run.given set): M0's
/// topology, clear of M0 and of itself, on one side, nested. False with the message.
bool acceptSecondSurface(OffsetRun& run, const SurfaceReport& rep1, std::string& error);

/// Local repair of a candidate M1 (run.m1) that the last check found crossing M0 or itself
/// (run.crossingTriangles set): the Newton projection folds triangles where vertices from both
/// sides of a crease of the offset land on it. The vertices of the crossing triangles and their
/// rings (two, then one more each attempt) move halfway to the mean of their neighbours, four
/// Jacobi passes, then M1 is checked again; at most `attempts` times. Returns the last check's
/// status: 0 when M1 is clear of M0 and of itself and on one side of M0, 2 when it still
/// crosses, 3 when a vertex touches M0 or lies on the other side.
int mendCrossings(OffsetRun& run, std::string& msg, int attempts);

/// Removes from `s` its connected pieces beyond the `keep` largest (by triangles) whose
/// bounding-box diagonal is at most `extent` (model units), and the points they leave unused;
/// returns how many pieces it removed. The adaptive rounds remove so, with extent 2 |d|, the
/// closed pockets of the level set that the grid cuts off in a narrow gap or a thin part: each
/// only fills (or empties) a small cavity of the shell and leaves M1's sheets as they are.
std::int64_t removeSmallPieces(TriangleSurface& s, std::int64_t keep, double extent);

/// The largest thickness t (sign of d, |t| < |d|) whose offset keeps M0's topology, by halving
/// then bisection on grids of at most maxVoxels voxels; 0 if even |d| / 64 fails.
double safeThickness(OffsetRun& run, double d, double maxVoxels);
}

#endif
