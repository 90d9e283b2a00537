// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Untangling and worst-quality optimisation of a swept hex mesh (plain C++, no VTK). It
 * repairs what the sweep cannot represent (a quad bent over a crease of M0, quads squeezed
 * next to a polycube corner): it moves hex vertices, sliding those on M0 and M1 along their
 * surface, until no hex is inverted where that is possible, never making the worst hex worse.
 * The quality measure is hexScaledJacobian's (sweep/HexSweep.h).
 */
#ifndef hexshell_HexUntangle_h
#define hexshell_HexUntangle_h

#include "common/Parallel.h"
#include "common/Result.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace hexshell
{
/// How untangleHexes may move a vertex.
enum class VertexConstraint : signed char
{
  Fixed = 0, ///< never moved
  OnM0 = 1,  ///< slides on M0: every trial position is projected onto M0
  OnM1 = 2,  ///< slides on M1: every trial position is projected onto M1
  Free = 3   ///< moves freely (within UntangleParams::maximumDisplacement of its start)
};

/// A triangle surface (M0 or M1) that OnM0 / OnM1 vertices slide on: `points` 3 doubles per
/// point, `triangles` 3 point ids each (ids into `points`).
struct SlideSurface
{
  const double* points = nullptr;
  const std::int64_t* triangles = nullptr;
  std::int64_t numberOfTriangles = 0;

  SlideSurface() = default;
  /// Over `points` and the triangles of `triangles` (3 ids each); both must outlive it.
  SlideSurface(const double* p, const std::vector<std::int64_t>& triangles_)
    : points(p)
    , triangles(triangles_.data())
    , numberOfTriangles(static_cast<std::int64_t>(triangles_.size() / 3))
  {
  }
};

struct UntangleParams
{
  /// Hexes whose scaled Jacobian is below this are worked on (their vertices move).
  double targetQuality = 0.6;
  /// Gauss-Seidel passes of each of the two phases (see untangleHexes), at most.
  int maximumPasses = 100;
  /// A vertex stays within this many of its mean incident edge lengths of its start.
  double maximumDisplacement = 4.0;
  /// Quality rounds after the untangling (see untangleHexes), at most; 0 = none.
  int qualityRounds = 3;
  /// Gauss-Seidel passes of each of a quality round's two sweeps, at most.
  int qualityPasses = 20;
  /// The soft minimum's temperature in the quality rounds.
  double qualityTau = 0.05;
  /// In a quality round a vertex's hexes may fall to this fraction of the mesh's worst.
  double qualityFloor = 0.8;
  /// After the quality rounds, up to meanPasses passes over the vertices of the hexes below
  /// meanTarget (0: none) that keep a move where it raises the sum of the scaled Jacobians of
  /// the vertex's hexes, inverts none of them and leaves each above the smaller of its worst
  /// value and max(meanFloor, the mesh's worst): the mean rises, the worst never falls.
  double meanTarget = 0.0;
  int meanPasses = 10;
  double meanFloor = 0.5;
  /// If set, a Free vertex may only move to positions where this returns true (e.g. inside
  /// the shell's tet mesh): a move whose chosen position is outside is not made. Called from
  /// several threads at once when parallelFor is set.
  std::function<bool(const double*)> insideShell;
  /// Optional: runs body(begin, end) over sub-ranges covering [0, n), possibly concurrently.
  /// When set, each pass's attempts (the serial order's: the vertices of the poor hexes, worst
  /// hex first) run in waves, an attempt one wave after the last earlier attempt at a vertex
  /// that shares a hex with it, the attempts of a wave in parallel (they read and write only
  /// their own vertex's hexes; a pass or a wave of few attempts runs on the calling thread):
  /// the result is the serial one to the bit, for any number of threads. Empty: one attempt
  /// after the other.
  ParallelFor parallelFor;
};

struct UntangleResult : Result
{
  std::int64_t movedVertices = 0; ///< vertices whose position changed
  std::int64_t moves = 0;         ///< accepted moves (a vertex can move in several passes)
  int passes = 0;                 ///< passes run
  std::int64_t invertedBefore = 0, invertedAfter = 0; ///< hexes with scaled Jacobian <= 0
  double minimumBefore = 0, minimumAfter = 0;         ///< worst scaled Jacobian
};

/**
 * Untangling and worst-quality optimisation of a hex mesh's vertex positions (`points`, 3
 * doubles per vertex, changed in place; `hexes`, 8 ids each; `constraint` one per vertex).
 * Gauss-Seidel passes over the movable vertices of the poor hexes, worst hex first, in two
 * phases: first the hexes below min(0.05, targetQuality) alone (the inverted ones get all the
 * effort), then every hex below targetQuality; each phase stops after a pass without a move
 * or maximumPasses. Each vertex tries a backtracking line search (steps 2h, h, h/2, ..., h
 * its mean edge length, until a step is no better than the previous one) along the gradient
 * of a soft minimum of its hexes' corner Jacobians, and steps toward the centroid of its edge
 * neighbours; only vertices whose hexes changed since their last attempt are tried again.
 * Trial positions of OnM0 / OnM1 vertices are
 * projected onto the closest point of `m0` / `m1` by a walk over the triangles around the
 * vertex's current triangle (`startTriangle`: one per vertex, the index of the triangle of its
 * surface that it lies on; ignored for Free and Fixed vertices), so they stay on the surface
 * to rounding. A move is kept only if no more of the vertex's hexes are inverted and their
 * worst scaled Jacobian does not fall (it rises, or it stays and the soft minimum rises), so
 * the mesh's worst hex never gets worse and the inverted count never grows; Free vertices
 * move only where params.insideShell (if set) allows.
 *
 * Then up to qualityRounds quality rounds, each of up to qualityPasses passes that accept a
 * move when it raises the soft minimum (temperature qualityTau) of the vertex's hexes while
 * their worst stays above qualityFloor times the mesh's worst (this frees a hex whose two
 * worst corners hold each other down, which a move of one vertex on the worst value alone
 * cannot raise) and no edge at the vertex becomes shorter than half its shortest edge at the
 * start (the scaled Jacobian does not see a hex being flattened), then up to qualityPasses
 * max-min passes again. A round that did not raise the mesh's worst hex (or added an inverted
 * one) is undone and ends the rounds.
 */
UntangleResult untangleHexes(std::vector<double>& points, const std::vector<std::int64_t>& hexes,
  const std::vector<VertexConstraint>& constraint, const SlideSurface& m0, const SlideSurface& m1,
  const std::vector<std::int64_t>& startTriangle, const UntangleParams& params);
}

#endif
