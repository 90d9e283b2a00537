// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Tetrahedral mesh of the region between two nested closed triangle surfaces (a shell), with
 * TetGen 1.5, in plain C++ (no VTK).
 *
 * meshShell() takes the points and triangles of both boundaries, each triangle labelled 0 (M0)
 * or 1 (M1), and returns the tets that fill only the shell: the cavity inside the inner surface
 * and the outside of the outer one are removed, whichever of M0 and M1 is the inner one.
 *
 * Algorithm.
 *  1. A constrained Delaunay tetrahedralization of the two surfaces (TetGen -pY, no
 *     refinement). Its tets are split into face-connected regions, never crossing an input
 *     triangle. The region whose boundary holds triangles of both surfaces is the shell; every
 *     other region is a cavity, and the centroid of its largest tet becomes a TetGen hole point
 *     (a point strictly inside the cavity, found without assuming convexity or genus).
 *  2. The quality mesh: TetGen -pq<ratio>a<volume> (and -Y to keep the boundary triangles),
 *     with the hole points and the given interior points (-i).
 *  3. A tet whose four vertices lie on one boundary has a zero harmonic gradient and stops the
 *     integral curves that enter it. While such tets exist, their centroids are inserted into
 *     the mesh (TetGen -ri: refinement of the mesh with additional points; every tet created
 *     by the insertion contains the new interior point), at most maxSteinerRounds times.
 *
 * Point ids: the input points come first, in their order (point i of the output is point i of
 * the input); TetGen's Steiner points follow. Tets are oriented positively in VTK's convention
 * ((p1-p0) x (p2-p0) . (p3-p0) > 0).
 */
#ifndef hexshell_ShellTetMesh_h
#define hexshell_ShellTetMesh_h

#include "Result.h"
#include "SurfaceCheck.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hexshell
{
struct ShellTetMeshParams
{
  /// Largest tet volume (TetGen -a); 0 = no volume bound.
  double maxVolume = 0.0;
  /// Largest radius-edge ratio (TetGen -q); must be >= 1.
  double radiusEdgeRatio = 1.5;
  /// Keep the input triangles exactly (TetGen -Y): no Steiner point on the boundary.
  bool preserveBoundary = true;
  /// Rounds of Steiner-point insertion for tets with four vertices on one boundary.
  int maxSteinerRounds = 8;
  /// Points (3 per point) inserted inside the shell before the quality refinement (TetGen -i);
  /// points outside the shell are ignored. With a boundary kept exactly (-Y), TetGen rejects
  /// every refinement point that encroaches on a boundary triangle, so where the triangles are
  /// larger than the thickness only such seeds put vertices across the shell.
  std::vector<double> interiorPoints;
};

struct ShellTetMeshResult : Result
{
  std::vector<double> points;       ///< 3 per point; the input points first, in order
  std::vector<std::int64_t> tets;   ///< 4 per tet, positively oriented
  std::vector<int> pointBoundary;   ///< per point: 0 on M0, 1 on M1, -1 interior
  std::int64_t initialSameBoundaryTets = 0; ///< after step 2
  std::int64_t insertedPoints = 0;  ///< Steiner points added in step 3
  std::int64_t seedPoints = 0;      ///< interior points given to step 2
  int steinerRounds = 0;            ///< rounds of step 3 that were run
  int holes = 0;                    ///< cavities removed
  std::string switches;             ///< the TetGen switches of step 2
};

/// Progress callback: fraction in [0, 1] and a phase label.
using ProgressFunction = std::function<void(double, const char*)>;

/**
 * Mesh the shell between the labelled triangles (label 0 = M0, 1 = M1) over `xyz`. Every point
 * of `xyz` must be a corner of at least one triangle, and no point may belong to both surfaces.
 * Fails with Status::InvalidInput for bad labels, unused or shared points, or non-nested
 * surfaces; with Status::Failed when TetGen fails (the message says why, e.g. a
 * self-intersection of the input).
 */
ShellTetMeshResult meshShell(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, const ShellTetMeshParams& params,
  const ProgressFunction& progress = nullptr);

/// Number of tets whose four vertices carry the same boundary label (0 or 1).
std::int64_t countSameBoundaryTets(const std::vector<std::int64_t>& tets,
  const std::vector<int>& pointBoundary);
}

#endif
