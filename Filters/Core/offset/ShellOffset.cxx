// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/ShellOffset.h"

#include "common/Abort.h"
#include "offset/CleanCoarsening.h"
#include "offset/EdgeCollapse.h"
#include "offset/OffsetGeometry.h"
#include "offset/TriangleIntersection.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>

namespace hexshell
{
namespace
{
using Surface = TriangleSurface;
using Grid = OffsetGrid;

// HEXSHELL_OFFSET_TIMING=1 prints the time of each phase to stderr (for tuning).
struct PhaseTimer
{
  bool on = std::getenv("HEXSHELL_OFFSET_TIMING") != nullptr;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void mark(const std::string& what)
  {
    if (on)
    {
      const auto t1 = std::chrono::steady_clock::now();
      std::cerr << "  [offset] " << what << ": " << std::chrono::duration<double>(t1 - t0).count() << " s\n";
      t0 = t1;
    }
  }
};

Grid makeGrid(const Surface& m0, double d, double h)
{
  return makeOffsetGrid(m0, d, h);
}


void flip(Surface& s)
{
  for (Triangle& t : s.tris)
  {
    std::swap(t[1], t[2]);
  }
}

/// Phase 2: the narrow-band signed distance on `g` and its iso-surface s = d (unprojected;
/// with a field, s = t(c)), without degenerate triangles. False with `why` on failure.
bool levelSet(const OffsetRun& run, double d, const Grid& g, Surface& out, std::string& why,
  const ThicknessField* field = nullptr)
{
  const std::vector<double> values = sampleNarrowBand(run.oracle0, run.m0, d, g, field, run.parallelFor);
  std::vector<Triangle> tris;
  out.xyz.clear();
  run.contour(values, g, d, out.xyz, tris);
  out.tris.clear();
  out.tris.reserve(tris.size());
  for (const Triangle& t : tris)
  {
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
    {
      out.tris.push_back(t);
    }
  }
  if (out.tris.empty())
  {
    why = "the offset surface is empty";
    return false;
  }
  return true;
}

/// True if the iso-surface at signed thickness t, on a grid of at most maxVoxels voxels, has
/// M0's components and Euler characteristic (no projection: only the topology is wanted).
bool topologyMatches(const OffsetRun& run, double t, double maxVoxels)
{
  double h = 0.5 * std::abs(t);
  Grid g = makeGrid(run.m0, t, h);
  if (g.voxels() > maxVoxels)
  {
    h *= std::cbrt(g.voxels() / maxVoxels) * 1.01;
    g = makeGrid(run.m0, t, h);
  }
  Surface s;
  std::string why;
  if (!levelSet(run, t, g, s, why))
  {
    return false;
  }
  const SurfaceReport r = analyzeSurface(s.xyz, s.tris);
  // Degenerate triangles are allowed here: the slivers are only removed on the full path.
  return r.nonFinitePoints == 0 && r.boundaryEdges == 0 && r.nonManifoldEdges == 0 &&
    r.nonManifoldVertices == 0 && r.components == run.rep0.components &&
    r.eulerCharacteristic == run.rep0.eulerCharacteristic;
}

/// The grid spacing: SampleSpacing, or |d| / 2 enlarged to respect the voxel budget.
bool chooseGridSpacing(OffsetRun& run, std::string& error, std::string& warning)
{
  const double ad = std::abs(run.d);
  double h = run.userSpacing > 0 ? run.userSpacing : 0.5 * ad;
  Grid grid = makeGrid(run.m0, run.d, h);
  if (grid.voxels() > run.maxVoxels)
  {
    if (run.userSpacing > 0)
    {
      error = "SampleSpacing " + formatNumber(h) + " needs a grid of " + formatNumber(grid.voxels()) +
        " voxels, more than MaximumNumberOfVoxels (" + formatNumber(run.maxVoxels) +
        "): increase SampleSpacing or MaximumNumberOfVoxels.";
      return false;
    }
    h *= std::cbrt(grid.voxels() / run.maxVoxels) * 1.01;
    if (h > ad)
    {
      error = "|Thickness| = " + formatNumber(ad) + " is too small for this model (bounding-box diagonal " +
        formatNumber(run.rep0.diagonal) + "): the grid spacing would have to be " + formatNumber(h) +
        " > |Thickness| to stay under MaximumNumberOfVoxels (" + formatNumber(run.maxVoxels) +
        "); increase |Thickness| or MaximumNumberOfVoxels.";
      return false;
    }
  }
  if (h > ad)
  {
    warning = "SampleSpacing " + formatNumber(h) + " is larger than |Thickness| " + formatNumber(ad) +
      ": thin parts of the offset may be missed.";
  }
  run.h = h;
  double meanEdge0 = 0.0;
  for (const Triangle& t : run.m0.tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double* a = &run.m0.xyz[3 * t[k]];
      const double* b = &run.m0.xyz[3 * t[(k + 1) % 3]];
      meanEdge0 += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  run.meanEdge0 = meanEdge0 / (3.0 * double(run.m0.tris.size()));
  return true;
}

/// run.m1: the fine M1 coarsened to edges of about |d| (or M0's mean edge, if shorter), each
/// merged vertex projected onto the offset, the coarsening undone where it would make M1 meet
/// M0 or itself.
void coarsen(OffsetRun& run)
{
  const double ad = run.variable() ? run.reach() : std::abs(run.d);
  const ThicknessField* field = run.variable();
  const CoarsenClearResult r = coarsenClear(run.fine,
    std::max(0.2 * run.h, std::min(0.8 * ad, run.meanEdge0)),
    [&](double p[3]) { run.oracle0.project(p, run.d, 1.5 * ad, field); }, run.m0, run.oracle0.bins,
    run.parallelFor, run.m1);
  run.keptFine = r.wholeFine || !r.ok();
  if (std::getenv("HEXSHELL_OFFSET_TIMING") && (r.retries > 0 || !r.ok()))
  {
    std::cerr << "  [offset] coarsening undone locally " << r.retries << " times, kept " << r.keptPoints
              << " points" << (r.wholeFine ? " (the fine M1 whole)" : "") << (r.ok() ? "" : "; the fine M1 crosses")
              << "\n";
  }
}

/// M1 from the level set on the grid of spacing run.h: contour, Newton projection of every
/// vertex onto the exact (or variable) offset, collapse of the slivers of marching cubes, then
/// coarsening to edges of about |d| (the fine M1 is kept in run.fine as a fallback).
bool makeM1(OffsetRun& run)
{
  const double d = run.d, ad = run.variable() ? run.reach() : std::abs(d), h = run.h;
  const ThicknessField* field = run.variable();
  run.oracle0.searchRadius = 2 * ad + 4 * h;
  run.m1 = Surface();
  run.fine = Surface();
  PhaseTimer mt;
  if (!levelSet(run, d, makeGrid(run.m0, field ? std::copysign(ad, d) : d, h), run.m1, run.levelSetWhy, field))
  {
    return false;
  }
  run.bubbles = run.dropBubbles ? removeSmallPieces(run.m1, run.rep0.components, 2 * ad) : 0;
  run.report(0.5);
  mt.mark("level set");
  run.topologyFailed = false;
  if (run.topologyFirst && run.stopDefect > 0)
  {
    // The projection only moves points: the contour's topology is already M1's. A round that
    // would end the adaptive rounds (no closer to M0's topology) needs no projection.
    const SurfaceReport rep = analyzeSurface(run.m1.xyz, run.m1.tris);
    if (std::abs(rep.components - run.rep0.components) +
        std::abs(rep.eulerCharacteristic - run.rep0.eulerCharacteristic) >= run.stopDefect)
    {
      run.topologyFailed = true;
      run.fine = run.m1;
      return true;
    }
  }
  runParallel(run.parallelFor, static_cast<std::int64_t>(run.m1.xyz.size() / 3), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      run.oracle0.project(&run.m1.xyz[3 * i], d, ad + 1.5 * h, field);
    }
  });
  run.report(0.7);
  mt.mark("project");
  if (run.topologyFirst)
  {
    const SurfaceReport rep = analyzeSurface(run.m1.xyz, run.m1.tris);
    if (rep.components != run.rep0.components || rep.eulerCharacteristic != run.rep0.eulerCharacteristic)
    {
      run.topologyFailed = true;
      run.fine = run.m1;
      return true;
    }
  }
  collapseShortEdges(run.m1.xyz, run.m1.tris, 0.2 * h,
    [&](double p[3]) { run.oracle0.project(p, d, ad + 0.5 * h, field); });
  run.fine = run.m1;
  mt.mark("collapse fine");
  coarsen(run);
  run.report(0.8);
  mt.mark("project+collapse");
  return true;
}

/// Checks of a candidate M1 (oriented outward first): 0 = fine; 1 = other topology than M0;
/// 2 = intersects M0 or itself (or its normals cannot be built).
int verifyM1(OffsetRun& run, Surface& cand, std::string& msg)
{
  if (signedVolume(cand.xyz, cand.tris) < 0)
  {
    flip(cand);
  }
  const SurfaceReport& rep0 = run.rep0;
  const SurfaceReport rep1 = analyzeSurface(cand.xyz, cand.tris);
  run.topologyDefect = std::abs(rep1.components - rep0.components) +
    std::abs(rep1.eulerCharacteristic - rep0.eulerCharacteristic);
  if (!run.given &&
    (!rep1.isValidClosedSurface() || rep1.components != rep0.components ||
      rep1.eulerCharacteristic != rep0.eulerCharacteristic))
  {
    std::ostringstream o;
    o << "Thickness " << run.d << " is too large for this model: the offset surface has "
      << rep1.components << " components and Euler characteristic " << rep1.eulerCharacteristic
      << (rep1.genus >= 0 ? " (genus " + std::to_string(rep1.genus) + ")" : std::string()) << " where the input has "
      << rep0.components << " and " << rep0.eulerCharacteristic << " (genus " << rep0.genus << ")";
    if (!rep1.isValidClosedSurface())
    {
      // The offset's own surface (the remedies of describeProblems() are for inputs).
      o << " and is not a valid closed surface";
    }
    o << ": the offset "
      << (run.d < 0 ? "splits or loses a handle where the solid is thinner than 2|d|"
                    : "merges or fills a handle where parts are closer than 2|d|");
    msg = o.str();
    return 1;
  }
  const Result built = run.oracle1.build(cand);
  if (!built.ok())
  {
    msg = (run.given ? "The SecondSurface input: " : "The offset surface: ") + built.message;
    return 2;
  }
  const auto cross01 = findIntersections(cand, run.m0, run.oracle0.bins, false, run.parallelFor);
  const auto self1 = findIntersections(cand, cand, run.oracle1.bins, true, run.parallelFor);
  run.crossings.clear();
  run.crossingTriangles.clear();
  const auto addCentroid = [&](std::int64_t t) {
    run.crossingTriangles.push_back(t);
    for (int k = 0; k < 3; ++k)
    {
      run.crossings.push_back((cand.xyz[3 * cand.tris[t][0] + k] + cand.xyz[3 * cand.tris[t][1] + k] +
                                cand.xyz[3 * cand.tris[t][2] + k]) / 3.0);
    }
  };
  for (const auto& pair : cross01)
  {
    addCentroid(pair[0]);
  }
  for (const auto& pair : self1)
  {
    addCentroid(pair[0]);
    addCentroid(pair[1]);
  }
  if (!run.crossings.empty())
  {
    std::ostringstream o;
    o << (run.given ? "The SecondSurface input" : "The offset surface") << " intersects the input "
      << "surface in " << cross01.size() << " triangle pairs and itself in " << self1.size()
      << ", the first near (" << formatNumber(run.crossings[0]) << ", " << formatNumber(run.crossings[1]) << ", "
      << formatNumber(run.crossings[2]) << ")";
    msg = o.str();
    return 2;
  }
  return 0;
}

/// The checks of run.m1 and, for a uniform offset whose fine M1 meets M0 or itself already
/// (coarsen() mends only what the coarsening did), one retry on a finer grid. Returns
/// verifyM1's status for the M1 kept.
int checkM1(OffsetRun& run, std::string& msg)
{
  const bool retryAllowed = !run.given && !run.variable() && run.userSpacing <= 0;
  PhaseTimer ct;
  int status = verifyM1(run, run.m1, msg);
  ct.mark("verify");
  const double h2 = run.h / 1.5;
  if (status == 2 && retryAllowed && makeGrid(run.m0, run.d, h2).voxels() <= run.maxVoxels)
  {
    // A fold of the fine M1 (where vertices from both sides of a crease of the offset were
    // projected onto it) is a sampling artefact: a finer grid resolves the crease.
    const double h = run.h;
    const std::vector<double> crossings = run.crossings;
    std::string msgRetry;
    run.h = h2;
    if (makeM1(run) && (status = verifyM1(run, run.m1, msgRetry)) == 0)
    {
      msg.clear();
    }
    else
    {
      status = 2;
      run.h = h;
      run.crossings = crossings; // the message and places of the first grid
    }
    ct.mark("finer grid");
  }
  return status;
}

/// Every M1 vertex at a positive distance from M0 and on one side; the deviations from the
/// offset (uniform: |d|; variable: the thickness at the closest point). 0 = fine, 3 = not.
int checkSide(OffsetRun& run, std::string& msg)
{
  const double ad = std::abs(run.d);
  const ThicknessField* field = run.variable();
  const std::int64_t n1 = static_cast<std::int64_t>(run.m1.xyz.size() / 3);
  std::vector<double> sd(static_cast<std::size_t>(n1));
  run.m1Thickness.assign(static_cast<std::size_t>(n1), run.d);
  runParallel(run.parallelFor, n1, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      double c[3];
      std::int64_t tri = -1;
      sd[i] = run.oracle0.signedDistance(&run.m1.xyz[3 * i], c, &tri,
        run.given ? 0.0 : (field ? run.reach() : ad) * (1 + 1e-3));
      if (field && tri >= 0)
      {
        run.m1Thickness[i] = field->at(tri, c);
      }
    }
  });
  double minDist = std::numeric_limits<double>::max(), maxDev = 0.0, sumDev = 0.0;
  int side = 0;
  bool mixed = false;
  for (std::int64_t i = 0; i < n1; ++i)
  {
    const double s = sd[i];
    minDist = std::min(minDist, std::abs(s));
    const int sgn = s < 0 ? -1 : 1;
    if (side == 0)
    {
      side = sgn;
    }
    mixed |= sgn != side;
    if (!run.given)
    {
      const double t = field ? std::abs(run.m1Thickness[i]) : ad;
      const double dev = std::abs(std::abs(s) - t) / t;
      maxDev = std::max(maxDev, dev);
      sumDev += dev;
    }
  }
  run.maxDev = maxDev;
  run.meanDev = n1 > 0 ? sumDev / double(n1) : 0.0;
  if (minDist <= 0 || mixed)
  {
    msg = std::string(run.given ? "The SecondSurface input" : "The offset surface") +
      " touches or crosses the input surface (closest vertex distance " + formatNumber(minDist) +
      (mixed ? ", vertices on both sides" : "") + ")";
    return 3;
  }
  return 0;
}

/// One offset at the current thickness: 0 = M1 fine, else the failing check (4 = empty level
/// set) with its message.
int tryOffset(OffsetRun& run, std::string& msg)
{
  if (!makeM1(run))
  {
    msg = run.levelSetWhy;
    return 4;
  }
  if (run.topologyFailed)
  {
    return verifyM1(run, run.m1, msg);
  }
  const int status = checkM1(run, msg);
  return status != 0 ? status : checkSide(run, msg);
}

/// The grid spacing for a variable thickness: fine enough for its smallest value but not finer
/// than `coarsest`, within the voxel budget, never coarser than the uniform one.
void variableSpacing(OffsetRun& run, double uniformH, double coarsest)
{
  if (run.userSpacing > 0)
  {
    run.h = run.userSpacing;
    return;
  }
  double tmin = std::numeric_limits<double>::max();
  for (const double t : run.field.values)
  {
    tmin = std::min(tmin, std::abs(t));
  }
  double h = std::min(uniformH, std::max(coarsest, 0.5 * tmin));
  const Grid g = makeGrid(run.m0, std::copysign(run.reach(), run.d), h);
  if (g.voxels() > run.maxVoxels)
  {
    h = std::min(uniformH, h * std::cbrt(g.voxels() / run.maxVoxels) * 1.01);
  }
  run.h = h;
}

/// The adaptive offset: rounds of (thickness field, offset, checks), lowering the thickness
/// where an offset fails, never below MinimumThicknessRatio |d|. `base` holds per-vertex
/// magnitudes to start from (a ThicknessArray) or is empty (|d| everywhere).
bool adaptiveOffset(OffsetRun& run, const LocalThicknessOptions& o, const std::vector<double>& base,
  std::string& msg)
{
  const double uniformH = run.h;
  std::vector<double> t = limitThickness(run.m0, run.widths, o);
  for (std::size_t v = 0; v < base.size(); ++v)
  {
    t[v] = std::min(t[v], base[v]);
  }
  run.topologyFirst = true;
  run.dropBubbles = true;
  bool refine = !base.empty();
  double lastH = 0.0;
  std::int64_t lastDefect = -1;
  for (int round = 0; round < 6; ++round)
  {
    run.field.values.resize(t.size());
    for (std::size_t v = 0; v < t.size(); ++v)
    {
      run.field.values[v] = std::copysign(t[v], run.d);
    }
    // On the uniform grid until a round loses the topology (a narrow place the grid does not
    // resolve), then on one twice as fine; a given ThicknessArray: fine enough for its
    // smallest value from the start.
    variableSpacing(run, uniformH, !base.empty() ? 0.0 : refine ? 0.5 * uniformH : uniformH);
    run.stopDefect = run.h == lastH && lastDefect > 0 ? lastDefect : -1;
    PhaseTimer rt;
    int status = tryOffset(run, msg);
    if (status == 2 && !run.topologyFailed)
    {
      const bool wholeFine = run.keptFine;
      status = mendCrossings(run, msg, 3);
      if (status == 0 && wholeFine)
      {
        // The fine M1 itself crossed, so the coarsening had kept it whole: coarsen the
        // mended one, and keep it whole if its coarsening does not stay clear.
        const Surface mended = run.m1;
        run.fine = mended;
        coarsen(run);
        std::string coarseMsg;
        if (verifyM1(run, run.m1, coarseMsg) != 0 || checkSide(run, coarseMsg) != 0)
        {
          run.m1 = mended;
          checkSide(run, coarseMsg);
        }
      }
    }
    rt.mark(("adaptive round " + std::to_string(round) + " (grid spacing " + formatNumber(run.h) + ", status " +
      std::to_string(status) + (status ? ": " + msg.substr(0, 160) : std::string()) + ")").c_str());
    if (status == 0)
    {
      run.topologyFirst = false;
      run.dropBubbles = false;
      run.stopDefect = -1;
      return true;
    }
    // A round lowers the thickness only where the last one failed: when a round on the same
    // grid brings the topology no closer to M0's, lowering there does not reach it; stop.
    const std::int64_t defect = status == 1 ? run.topologyDefect : -1;
    if (status == 1 && run.h == lastH && lastDefect >= 0 && defect >= lastDefect)
    {
      break;
    }
    lastH = run.h;
    lastDefect = defect;
    refine |= status == 1;
    std::vector<char> flagged;
    if (!run.fine.tris.empty())
    {
      flagged = flagFailures(run.oracle0, run.fine, run.field, run.rep0.components, 1e-3 * o.thickness, run.parallelFor);
    }
    if (status == 2)
    {
      // Intersections that no local undo or finer grid removed: thinner there.
      flagged.resize(t.size(), 0);
      for (std::size_t i = 0; i < run.crossings.size() / 3; ++i)
      {
        double c[3];
        std::int64_t tri = -1;
        run.oracle0.signedDistance(&run.crossings[3 * i], c, &tri);
        for (int k = 0; k < 3 && tri >= 0; ++k)
        {
          flagged[run.m0.tris[tri][k]] = 1;
        }
      }
    }
    if (std::find(flagged.begin(), flagged.end(), 1) == flagged.end())
    {
      // Nowhere to point at: lower where the thickness is lowered already, or everywhere.
      flagged.assign(t.size(), 0);
      bool any = false;
      for (std::size_t v = 0; v < t.size(); ++v)
      {
        any |= (flagged[v] = t[v] < o.thickness) != 0;
      }
      if (!any)
      {
        flagged.assign(t.size(), 1);
      }
    }
    if (!reduceThickness(run.m0, t, flagged, 0.6, o))
    {
      break;
    }
  }
  run.field.values.clear();
  run.topologyFirst = false;
  run.dropBubbles = false;
  run.stopDefect = -1;
  return false;
}

/// The early refusal of the adaptive offset (before its rounds): where no thickness field at
/// or above the floor (MinimumThicknessRatio |d|, or the ThicknessArray where lower) can give an
/// M1 that follows M0 (a part lost more than kLostReach |d| from where an offset fits) or keeps
/// its topology (two sheets closer than the floor itself, in different thin regions). False
/// with the message, naming the place and how narrow it is.
bool thinPartsAllowOffset(OffsetRun& run, const LocalThicknessOptions& o, const std::vector<double>& base,
  std::string& error)
{
  constexpr double kLostReach = 8.0;
  const double D = o.thickness, floorT = o.minimumRatio * D;
  std::vector<double> floors(run.m0.xyz.size() / 3, floorT);
  for (std::size_t v = 0; v < base.size(); ++v)
  {
    floors[v] = std::min(floors[v], base[v]);
  }
  const ThinPlaces tp = findThinPlaces(run.oracle0, floors, o.side, 2 * D, 1.0, run.parallelFor);
  if (std::getenv("HEXSHELL_OFFSET_TIMING"))
  {
    std::cerr << "  [offset] thin places: " << tp.uncovered << " vertices uncovered at the floor, lost "
              << tp.lostDistance / D << " |d| away, " << tp.bridges << " bridges\n";
  }
  const bool inward = o.side < 0;
  std::ostringstream e;
  e << "No offset of at least MinimumThicknessRatio (" << formatNumber(o.minimumRatio) << ") x " << formatNumber(D)
    << " = " << formatNumber(floorT) << " ";
  if (tp.lostVertex >= 0 && tp.lostDistance > kLostReach * D)
  {
    e << "follows the input surface: near " << run.where(tp.lostVertex) << " "
      << (inward ? "the solid is thinner" : "the space between parts of the input is narrower") << " than twice that ("
      << formatNumber(2 * floorT) << ") over " << formatNumber(100 * tp.lostAreaFraction) << "% of its area ("
      << formatNumber(tp.lostWidth) << (inward ? " thick" : " wide") << ", at most " << formatNumber(tp.lostWidthMaximum)
      << "), ";
    if (tp.lostDistance < std::numeric_limits<double>::max())
    {
      e << "up to " << formatNumber(tp.lostDistance) << " (" << formatNumber(tp.lostDistance / D)
        << " |d|) from where an offset of that thickness fits, so M1 would stay that far from it";
    }
    else
    {
      e << "and nowhere on that part does an offset of that thickness fit, so M1 would lose it";
    }
    e << ". Lower MinimumThicknessRatio (under " << formatNumber(tp.lostWidth / (2 * D)) << " there), "
      << (inward ? "grow the shell outward" : "grow the shell inward")
      << ", or give a ThicknessArray under half the local " << (inward ? "thickness" : "gap") << " there.";
    error = e.str();
    return false;
  }
  if (tp.bridges > 0)
  {
    e << "keeps the input's topology: near " << run.where(tp.bridgeVertex) << " "
      << (inward ? "the solid is only " : "two parts of the input are only ") << formatNumber(tp.bridgeWidth)
      << (inward ? " thick" : " apart") << " (across to (" << formatNumber(tp.bridgeFacing[0]) << ", "
      << formatNumber(tp.bridgeFacing[1]) << ", " << formatNumber(tp.bridgeFacing[2]) << ")), less than that thickness, "
      << "so the offset from both sides meets there and "
      << (inward ? "opens a hole through the solid" : "joins the two parts (a handle more, or parts merged)")
      << (tp.bridges > 1 ? " (" + std::to_string(tp.bridges) + " such places)" : std::string())
      << ". Lower MinimumThicknessRatio (under " << formatNumber(tp.bridgeWidth / (2 * D)) << " there), use a smaller "
      << "|Thickness|, or " << (inward ? "thicken the model there." : "move the parts apart.");
    error = e.str();
    return false;
  }
  return true;
}

/// The refusal of a uniform offset, with the largest safe thickness where the topology fails.
std::string uniformFailure(OffsetRun& run, int status, const std::string& msg, const std::string& place)
{
  const double budget = std::min(run.maxVoxels, 4e6);
  std::ostringstream o;
  if (status != 1 && status != 4)
  {
    o << msg << "." << place << " Use a smaller |Thickness| or a smaller SampleSpacing, or turn AdaptiveThickness on.";
    return o.str();
  }
  run.report(0.85);
  const double safe = safeThickness(run, run.d, budget);
  if (status == 4)
  {
    o << "Thickness " << run.d << " is too large for this model: " << msg
      << " (the solid is nowhere thicker than 2|d|)." << place;
  }
  else
  {
    o << msg << "." << place;
  }
  if (safe != 0.0)
  {
    o << " The largest safe thickness found is about " << formatNumber(safe)
      << " (bisection on a coarser grid); use for example " << run.suggest(0.9 * safe)
      << ", or turn AdaptiveThickness on.";
  }
  else
  {
    o << " No thickness down to |d|/64 keeps the topology: check the input surface.";
  }
  return o.str();
}
}

//------------------------------------------------------------------------------
int mendCrossings(OffsetRun& run, std::string& msg, int attempts)
{
  TriangleSurface& m1 = run.m1;
  const std::size_t n = m1.xyz.size() / 3;
  std::vector<std::vector<std::int64_t>> adj(n);
  for (const Triangle& t : m1.tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      adj[t[k]].push_back(t[(k + 1) % 3]);
      adj[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  int status = 2;
  for (int attempt = 0; attempt < attempts && status == 2; ++attempt)
  {
    pollAbort();
    std::vector<char> moving(n, 0);
    for (const std::int64_t t : run.crossingTriangles)
    {
      for (const std::int64_t v : m1.tris[t])
      {
        moving[v] = 1;
      }
    }
    for (int ring = 0; ring < 2 + attempt; ++ring)
    {
      std::vector<char> grown = moving;
      for (std::size_t v = 0; v < n; ++v)
      {
        if (moving[v])
        {
          for (const std::int64_t u : adj[v])
          {
            grown[u] = 1;
          }
        }
      }
      moving.swap(grown);
    }
    for (int pass = 0; pass < 4; ++pass)
    {
      std::vector<double> next = m1.xyz;
      for (std::size_t v = 0; v < n; ++v)
      {
        if (!moving[v] || adj[v].empty())
        {
          continue;
        }
        double q[3] = { 0, 0, 0 };
        for (const std::int64_t u : adj[v])
        {
          for (int k = 0; k < 3; ++k)
          {
            q[k] += m1.xyz[3 * u + k];
          }
        }
        for (int k = 0; k < 3; ++k)
        {
          next[3 * v + k] = 0.5 * m1.xyz[3 * v + k] + 0.5 * q[k] / double(adj[v].size());
        }
      }
      m1.xyz.swap(next);
    }
    status = verifyM1(run, m1, msg);
  }
  return status == 0 ? checkSide(run, msg) : status;
}

std::int64_t removeSmallPieces(TriangleSurface& s, std::int64_t keep, double extent)
{
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  std::vector<std::int64_t> parent(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i)
  {
    parent[i] = i;
  }
  const auto root = [&](std::int64_t x) {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (const Triangle& t : s.tris)
  {
    parent[root(t[0])] = root(t[1]);
    parent[root(t[1])] = root(t[2]);
  }
  std::vector<std::int64_t> count(static_cast<std::size_t>(n), 0);
  std::vector<double> box(static_cast<std::size_t>(6 * n));
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      box[6 * i + 2 * k] = std::numeric_limits<double>::max();
      box[6 * i + 2 * k + 1] = -std::numeric_limits<double>::max();
    }
  }
  for (const Triangle& t : s.tris)
  {
    const std::int64_t r = root(t[0]);
    ++count[r];
    for (const std::int64_t v : t)
    {
      for (int k = 0; k < 3; ++k)
      {
        box[6 * r + 2 * k] = std::min(box[6 * r + 2 * k], s.xyz[3 * v + k]);
        box[6 * r + 2 * k + 1] = std::max(box[6 * r + 2 * k + 1], s.xyz[3 * v + k]);
      }
    }
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> pieces;
  for (std::int64_t i = 0; i < n; ++i)
  {
    if (count[i] > 0)
    {
      pieces.emplace_back(-count[i], i);
    }
  }
  if (static_cast<std::int64_t>(pieces.size()) <= keep)
  {
    return 0;
  }
  std::sort(pieces.begin(), pieces.end());
  std::vector<char> drop(static_cast<std::size_t>(n), 0);
  std::int64_t dropped = 0;
  for (std::size_t k = static_cast<std::size_t>(keep); k < pieces.size(); ++k)
  {
    const std::int64_t r = pieces[k].second;
    double diag2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double e = box[6 * r + 2 * a + 1] - box[6 * r + 2 * a];
      diag2 += e * e;
    }
    if (diag2 <= extent * extent)
    {
      drop[r] = 1;
      ++dropped;
    }
  }
  if (dropped == 0)
  {
    return 0;
  }
  std::vector<std::int64_t> newId(static_cast<std::size_t>(n), -1);
  TriangleSurface out;
  for (const Triangle& t : s.tris)
  {
    if (drop[root(t[0])])
    {
      continue;
    }
    Triangle u;
    for (int k = 0; k < 3; ++k)
    {
      std::int64_t& id = newId[t[k]];
      if (id < 0)
      {
        id = static_cast<std::int64_t>(out.xyz.size() / 3);
        out.xyz.insert(out.xyz.end(), s.xyz.begin() + 3 * t[k], s.xyz.begin() + 3 * t[k] + 3);
      }
      u[k] = id;
    }
    out.tris.push_back(u);
  }
  s = std::move(out);
  return dropped;
}

//------------------------------------------------------------------------------
double OffsetRun::reach() const
{
  double r = std::abs(d);
  for (const double t : field.values)
  {
    r = std::max(r, std::abs(t));
  }
  return r;
}

std::string OffsetRun::suggest(double value) const
{
  return percent ? "Thickness = " + formatNumber(100.0 * value / rep0.diagonal) + " (percent of the diagonal)"
                 : "Thickness = " + formatNumber(value);
}

std::string OffsetRun::where(std::int64_t v) const
{
  return "(" + formatNumber(m0.xyz[3 * v]) + ", " + formatNumber(m0.xyz[3 * v + 1]) + ", " + formatNumber(m0.xyz[3 * v + 2]) + ")";
}

//------------------------------------------------------------------------------
bool prepareM0(OffsetRun& run, std::string& error)
{
  if (run.rep0.signedVolume < 0)
  {
    flip(run.m0);
  }
  const Result built = run.oracle0.build(run.m0);
  if (!built.ok())
  {
    error = "The input surface: " + built.message;
    return false;
  }
  const std::int64_t crossings = countIntersections(run.m0, run.m0, run.oracle0.bins, true, run.parallelFor);
  if (crossings > 0)
  {
    std::ostringstream o;
    o << "The input surface intersects itself (" << crossings
      << " pairs of non-adjacent triangles cross): the inside of the solid and the sign of the "
         "distance are undefined; repair the self-intersections (for example with a remeshing "
         "or mesh-repair tool).";
    error = o.str();
    return false;
  }
  run.field.surface = &run.m0;
  return true;
}

bool chooseSpacing(OffsetRun& run, const OffsetSettings& s, std::string& error, std::string& warning)
{
  run.d = s.thickness;
  run.percent = s.percent;
  run.userSpacing = s.sampleSpacing;
  run.maxVoxels = s.maximumVoxels;
  return chooseGridSpacing(run, error, warning);
}

bool buildOffset(OffsetRun& run, const OffsetSettings& s, std::string& error)
{
  const double uniformH = run.h;
  std::string msg;
  int status = tryOffset(run, msg);
  if (status == 0)
  {
    return true;
  }
  LocalThicknessOptions o;
  o.side = run.d < 0 ? -1 : 1;
  o.thickness = run.variable() ? run.reach() : std::abs(run.d);
  o.minimumRatio = s.minimumThicknessRatio;
  // A fifth of the width stays free between the two sheets of M1 in a thin part: wide enough
  // for the uniform grid to resolve in most places, so the first round seldom needs a finer one.
  o.fraction = 0.4;
  PhaseTimer wt;
  run.widths = freeSpaceWidths(run.oracle0, o, std::max(2.5, 1.1 / o.fraction) * o.thickness, run.parallelFor);
  wt.mark("widths");
  double width = 0.0;
  const std::int64_t narrowest = narrowestPlace(run.widths, width);
  const std::string place = width < 2 * o.thickness
    ? " The narrowest place is near " + run.where(narrowest) + ", " + formatNumber(width) + " wide."
    : std::string();
  run.h = uniformH;
  if (!s.adaptive)
  {
    error = uniformFailure(run, status, msg, place);
    return false;
  }
  std::vector<double> base;
  for (const double t : run.field.values)
  {
    base.push_back(std::abs(t));
  }
  if (!thinPartsAllowOffset(run, o, base, error))
  {
    return false;
  }
  wt.mark("thin places");
  std::string adaptiveMsg;
  if (adaptiveOffset(run, o, base, adaptiveMsg))
  {
    return true;
  }
  error = "No offset with a thickness of at least MinimumThicknessRatio (" + formatNumber(o.minimumRatio) + ") x " +
    formatNumber(o.thickness) + " keeps the input's topology and stays clear of it and of itself (" +
    (adaptiveMsg.empty() ? msg : adaptiveMsg) + ")." + place +
    " Lower MinimumThicknessRatio or |Thickness|, or thicken the model there.";
  return false;
}

bool acceptSecondSurface(OffsetRun& run, const SurfaceReport& rep1, std::string& error)
{
  const SurfaceReport& rep0 = run.rep0;
  if (rep1.components != rep0.components || rep1.eulerCharacteristic != rep0.eulerCharacteristic)
  {
    std::ostringstream o;
    o << "The SecondSurface input has " << rep1.components << " components and Euler characteristic "
      << rep1.eulerCharacteristic << " (genus " << rep1.genus << ") but the input surface has "
      << rep0.components << " and " << rep0.eulerCharacteristic << " (genus " << rep0.genus
      << "): give a second surface of the same topology.";
    error = o.str();
    return false;
  }
  if (rep1.signedVolume < 0)
  {
    flip(run.m1);
  }
  std::string msg;
  if (verifyM1(run, run.m1, msg) != 0 || checkSide(run, msg) != 0)
  {
    error = msg + ": give a second surface disjoint from the input surface.";
    return false;
  }
  double c[3];
  if (run.oracle0.signedDistance(&run.m1.xyz[0], c) > 0 && run.oracle1.signedDistance(&run.m0.xyz[0], c) >= 0)
  {
    error = "The SecondSurface input and the input surface are not nested (neither lies inside "
            "the other): give a second surface that encloses the input or lies inside it.";
    return false;
  }
  return true;
}

double safeThickness(OffsetRun& run, double d, double maxVoxels)
{
  const double sign = d < 0 ? -1.0 : 1.0;
  double hi = std::abs(d), lo = 0.0, t = 0.5 * hi;
  for (int i = 0; i < 6 && lo == 0.0; ++i)
  {
    if (topologyMatches(run, sign * t, maxVoxels))
    {
      lo = t;
    }
    else
    {
      hi = t;
      t *= 0.5;
    }
  }
  if (lo == 0.0)
  {
    return 0.0;
  }
  for (int i = 0; i < 5; ++i)
  {
    const double m = 0.5 * (lo + hi);
    (topologyMatches(run, sign * m, maxVoxels) ? lo : hi) = m;
  }
  return sign * lo;
}
}
