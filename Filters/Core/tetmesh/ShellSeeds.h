// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The geometry that step 2 measures before TetGen, in plain C++: the shell's thickness, M0's
 * vertex normals, the interior seeds in columns across the shell that make TetGen put tets
 * across it, and the quality of the tets it gives.
 *
 * The spatial queries on the two boundary surfaces (closest point, first hit of a segment)
 * are the caller's (ShellQueries; the VTK side answers them with vtkStaticCellLocator).
 */
#ifndef hexshell_ShellSeeds_h
#define hexshell_ShellSeeds_h

#include "common/Parallel.h"
#include "common/SurfaceCheck.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace hexshell
{
/// Spatial queries on the shell's boundaries: s = 0 is M0, s = 1 is M1.
struct ShellQueries
{
  /// The closest point q of surface s to x; returns the distance.
  std::function<double(int s, const double x[3], double q[3])> closest;
  /// The first point `hit` of surface s on the segment a-b (from a); false where it misses.
  std::function<bool(int s, const double a[3], const double b[3], double hit[3])> firstHit;
};

/// The points of the triangles labelled s (labels: 0 on M0, 1 on M1), in first-use order.
std::vector<std::int64_t> boundaryVertices(const std::vector<Triangle>& tris, const std::vector<int>& labels, int s);

/// The 10th percentile of the distances from (a few thousand) vertices of each surface to the
/// other one: a thickness that thin places of the shell count in. 0 when there are none.
double estimateShellThickness(const std::vector<double>& xyz, const std::vector<std::int64_t> vertices[2],
  const ShellQueries& queries);

/// The angle-weighted unit normal of every vertex of M0 (3 per point id, zero elsewhere), in
/// the orientation of M0's triangles.
std::vector<double> m0VertexNormals(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, const std::vector<std::int64_t>& m0Vertices);

/**
 * Interior seeds (3 per point), in columns across the shell from the vertices of M0 to M1.
 * A column follows the vertex normal (turned toward M1) to its first hit on M1; it falls back
 * to the closest point q of M1 where the normal ray misses M1 within 3 |q - x| or meets M0
 * first (a warped vertex star, a thin part). (The closest point is a poor guide where M0 is
 * convex and curved: all of M1 above a vertex's normal cone is at about the same distance.)
 * A vertex whose column has length l gets one unless a vertex already given one lies within
 * r = min(0.35 l, h) of it (h = TargetEdgeLength, model units; 0 = automatic, no bound), so
 * the columns stand about a third of the local thickness apart. On a column, the points at
 * k/n, k = 1..n-1, n = max(3, round(l / h)) (n = 3 when automatic), each moved by a
 * deterministic pseudo-random offset of at most 5% of the layer spacing per coordinate
 * (exactly collinear and cospherical seeds make TetGen 1.5.0 fail an assertion).
 * `medianLength` receives the median column length.
 */
std::vector<double> shellSeeds(const std::vector<double>& xyz, const std::vector<std::int64_t>& m0Vertices,
  const std::vector<double>& normals, const ShellQueries& queries, double h, double& medianLength);

/// The smallest dihedral angle (degrees) and the largest circumradius / shortest edge ratio
/// over the tets (4 point ids each).
void tetQuality(const std::vector<double>& points, const std::vector<std::int64_t>& tets, const ParallelFor& pf,
  double& minDihedral, double& maxRadiusEdge);
}

#endif
