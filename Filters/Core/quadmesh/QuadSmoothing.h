// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fold-free smoothing and untangling of a quad mesh on the triangle surface M0 it lies on, in
 * plain C++.
 *
 * Input: M0's points and triangles, and a quad mesh on M0 (PolycubeQuadResult: `points`,
 * `quads`, `quadChart`, and `vertexTriangle`, the M0 triangle that holds each vertex). An edge
 * between quads of two charts lies on a polycube edge; a vertex on three or more such edges is a
 * polycube corner. Output: `points` and `vertexTriangle` moved in place; every vertex stays on
 * M0 (closest points on its triangles); the topology and every other field are unchanged.
 *
 * Quality of a quad: the smaller of Verdict's quad scaled Jacobian (vtkMeshQuality's) and the
 * scaled Jacobians of its corners around M0's smooth normal there (the hex sweep leaves M0 close
 * to that normal, so a corner turned against it would give an inverted hex).
 *
 * 1. Smoothing (smoothingIterations sweeps): each vertex moves to the centroid of its
 *    neighbours, projected onto M0 (a vertex on a polycube edge only toward its two neighbours
 *    along the edge; a corner toward all, unless fixCorners); where that move is rejected it
 *    tries the untangling step below. A move is kept if it raises the smallest quality of
 *    the quads around the vertex, or keeps it and raises their sum, and does not lower their
 *    smallest Verdict scaled Jacobian; or (a trade, with tradeFloor < 1) if it raises their
 *    summed quality, lowers no quad below the smaller of its quality and the floor (at least
 *    the mesh's worst, so the minimum never falls), and does not grow the chord volume of the
 *    quads around the vertex (area times the depth of the quad's centre under M0, from M0's
 *    normals at its corners): the hexes' faces then miss no more of the curved surface.
 * 2. Untangling (untangle), only if a quad's Verdict scaled Jacobian is below untangleMargin:
 *    every vertex within a few quad rings of a quad of quality below the margin (the rings
 *    widened while the worst quad does not improve) minimises, in its tangent plane, the
 *    untangling and shape energy of the quad corners around it, sum of
 *    (|a|^2 + |b|^2) / (2 h(sigma)) over the corners with edges a, b and signed area
 *    sigma = (a x b).N around M0's normal N, h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2,
 *    delta > 0 only while a corner around the vertex is (nearly) folded (Escobar et al. 2003,
 *    simultaneous untangling and smoothing), by Newton steps with a line search; then it is
 *    projected onto M0 and kept if the energy dropped. A vertex on a polycube edge may leave
 *    the edge. It stops when every quality is >= the margin or nothing improves for 10 sweeps at
 *    16 rings (at most maxUntangleSweeps), ends in the best state seen (fewest Verdict folds,
 *    then the highest worst quality) and is followed by smoothingIterations more sweeps.
 *
 * Vertices move colour by colour (no two vertices of one colour share a quad), each colour
 * through `parallelFor`, so the result does not depend on the number of threads.
 */
#ifndef hexshell_QuadSmoothing_h
#define hexshell_QuadSmoothing_h

#include "quadmesh/PolycubeQuadMesh.h"

#include <functional>
#include <vector>

namespace hexshell
{
struct QuadSmoothingParams
{
  int smoothingIterations = 10; ///< sweeps of the smoothing, >= 0 (run again after untangling)
  bool fixCorners = false;      ///< keep the polycube corners where they are
  bool untangle = true;         ///< untangle where a quad is (nearly) folded
  double untangleMargin = 0.1;  ///< Verdict scaled Jacobian below which the untangling runs
  int maxUntangleSweeps = 500;  ///< at most this many untangling sweeps
  /// A smoothing move may lower quads down to this quality (or to the mesh's worst, if that is
  /// higher) where it raises the summed quality around its vertex and keeps its chord volume
  /// (see above); a quality in [0, 1) (a quad scaled Jacobian), >= 1: no such trade, every
  /// move keeps the local minimum. Default: 0.7.
  double tradeFloor = 0.7;
  ParallelFor parallelFor;      ///< optional; serial when empty
  /// Optional progress callback with a fraction in [0, 1]: [0, 0.25] for the first smoothing,
  /// [0.5, 0.75] for the one after an untangling.
  std::function<void(double)> progress;
};

/// Smooths and untangles the quad mesh `quads` on M0 (`m0`, `tris`) in place (see above).
/// Returns the number of untangling sweeps run (0: none was needed or asked for).
int smoothQuadMesh(const std::vector<double>& m0, const std::vector<Triangle>& tris,
  PolycubeQuadResult& quads, const QuadSmoothingParams& params);

/// Verdict's quad scaled Jacobian of the quad (p[0], p[1], p[2], p[3]) (vtkMeshQuality's):
/// the smallest corner normal's component along the quad's centre normal, over the two edge
/// lengths at the corner; 0 for a degenerate quad.
double quadScaledJacobian(const double* p[4]);
}

#endif
