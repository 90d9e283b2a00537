// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The regular quad mesh of a surface M0 from its polycube map h: M0 -> P0, in plain C++.
 *
 * Input: M0's points (3 doubles each), their positions on P0 (PolycubeCoordinates), M0's
 * triangles, a chart label per triangle (0..5 = +X, -X, +Y, -Y, +Z, -Z), the polycube's lattice
 * spacing u (every chart plane and every polycube edge and corner lies on u Z^3) and the quad
 * spacing s = u / k.
 *
 * Algorithm:
 * 1. Charts are the edge-connected components of equally labelled triangles. Each must be
 *    planar (its vertices' label-axis coordinate constant to `tolerance` u), on the u-lattice,
 *    and every triangle positively oriented around its label's axis (h is a bijection).
 * 2. Point location by rasterisation: every triangle of a chart visits the s-lattice points
 *    (and the lattice-square centres) inside its 2-D bounding box in the chart plane and keeps
 *    those inside it, with barycentric coordinates. Two passes (count, then fill) make this
 *    a thread-safe parallel loop (Params::parallelFor).
 * 3. A lattice point is identified topologically by (chart, i, j); points on a chart boundary
 *    are glued to the other chart's copy through the P0 edges shared by the two charts (walk
 *    along the edge's lattice points), never by coordinates alone, so two sheets of P0 passing
 *    through one lattice point stay apart. A chart that overlaps itself in its plane is
 *    refused.
 * 4. A lattice square whose centre lies in a chart is a quad, wound counter-clockwise around
 *    the label's outward axis (so consistent with M0). Each vertex goes back to M0 through
 *    h^-1: the same barycentric combination of the M0 corners of the P0 triangle holding it.
 * 5. The quad surface is checked: closed, manifold, consistently oriented, with M0's Euler
 *    characteristic; a failure is reported, never returned as a mesh.
 */
#ifndef hexshell_PolycubeQuadMesh_h
#define hexshell_PolycubeQuadMesh_h

#include "common/Parallel.h"
#include "common/Result.h"
#include "common/SurfaceCheck.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace hexshell
{
using Quad = std::array<std::int64_t, 4>;

struct PolycubeQuadParams
{
  double latticeSpacing = 0.0; ///< s > 0, with u / s an integer (to 1e-9)
  double tolerance = 1e-6;     ///< planarity / lattice tolerance, as a fraction of u
  ParallelFor parallelFor;     ///< optional; serial when empty
  /// Optional progress callback, called with a fraction in [0, 1] at phase boundaries.
  std::function<void(double)> progress;
};

struct PolycubeQuadResult : Result
{
  std::vector<double> points;       ///< 3 per vertex: the vertex on M0
  std::vector<double> polycube;     ///< 3 per vertex: the lattice point on P0
  std::vector<std::int64_t> vertexTriangle; ///< the M0 triangle that holds the vertex
  std::vector<int> vertexCharts;    ///< number of charts around the vertex (>= 3: a corner)
  std::vector<Quad> quads;          ///< counter-clockwise around the outward normal
  std::vector<int> quadLabel;       ///< the chart label (0..5) of each quad
  std::vector<std::int64_t> quadChart; ///< the chart (component) of each quad
  int numberOfCharts = 0;
  std::int64_t numberOfCorners = 0;  ///< vertices where three or more charts meet
  std::int64_t irregularVertices = 0; ///< vertices of valence other than 4
  std::int64_t irregularNonCorners = 0; ///< ...of which not at a polycube corner (0 expected)
  int eulerCharacteristic = 0;
  std::int64_t pairedTriangles = 0; ///< triangleSplitQuadMesh: triangles paired into quads
  double polycubeArea = 0.0;        ///< area of P0
};

/// Area of P0 (sum of the triangles' areas at their PolycubeCoordinates).
double polycubeArea(const std::vector<double>& pc, const std::vector<Triangle>& tris);

/// Quad mesh of M0 (points `m0`) from the polycube map (`pc`, `labels`, lattice spacing `u`).
PolycubeQuadResult polycubeQuadMesh(const std::vector<double>& m0, const std::vector<double>& pc,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double u,
  const PolycubeQuadParams& params);

/// Topology of a quad surface: the quads split into two triangles each and analysed by
/// analyzeSurface (same closedness, manifoldness, orientation, components and Euler
/// characteristic as the quad surface).
SurfaceReport analyzeQuadSurface(const std::vector<double>& xyz, const std::vector<Quad>& quads);

/// Number of quads around each of the `numberOfPoints` points.
std::vector<int> quadValences(std::int64_t numberOfPoints, const std::vector<Quad>& quads);
}

#endif
