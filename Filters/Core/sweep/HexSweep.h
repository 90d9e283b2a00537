// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The combinatorial and numerical parts of the layered hex sweep (plain C++, no VTK): the
 * levels of f at which the layers are cut, the hexes built from a quad mesh and its vertices'
 * level points, and the invariants of the result (every layer conforming, two closed quad
 * boundaries), used by vtkShellHexSweep and by its tests.
 *
 * Point layout of a sweep: the point of quad vertex p at level k is p + k * numberOfQuadVertices,
 * k = 0 (on M0) .. L (on M1). Hex (quad q, layer k) has its nodes 0-3 at level k and 4-7 at
 * level k+1, in VTK_HEXAHEDRON order; `reverse` lists each quad's vertices backwards, which is
 * needed when the quad's normal (right-hand rule) points against the sweep direction, so that
 * every hex gets a positive volume.
 *
 * The untangling of the hexes is in sweep/HexUntangle.h.
 */
#ifndef hexshell_HexSweep_h
#define hexshell_HexSweep_h

#include "common/Result.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
enum class LayerSpacing
{
  Uniform = 0, ///< t_k = k / L
  Graded = 1   ///< layer k has f-thickness a r^k (k < L-1); the last layer takes the rest
};

struct LevelsResult : Result
{
  std::vector<double> levels; ///< L + 1 values, 0 = t_0 < t_1 < ... < t_L = 1
};

/**
 * The levels of f at which the layers are cut. Uniform: t_k = k / L. Graded: the first L-1
 * layers have f-thickness firstLayerThickness * growthRatio^k, the last one the remainder,
 * which must be positive (else InvalidInput with the largest first thickness that fits).
 * L <= 0 fails ("zero layers").
 */
LevelsResult sweepLevels(
  int numberOfLayers, LayerSpacing spacing, double firstLayerThickness, double growthRatio);

/// Hexes of a sweep (8 point ids each) of `quads` (4 ids each), in the layout above.
std::vector<std::int64_t> layeredHexes(const std::vector<std::int64_t>& quads,
  std::int64_t numberOfQuadVertices, int numberOfLayers, bool reverse);

/**
 * Whether the quads face against the sweep: the sum over the quads of (the Newell normal of
 * the quad at level 0) . (the sum of its 4 vertices' moves from level 0 to level 1) is
 * negative. `bottom(v)` / `top(v)` give quad vertex v's point (3 doubles) at level 0 / 1. Pass
 * the result as layeredHexes' `reverse` so that the hexes have positive volume when the
 * layers move the way the quads' normals point on the whole (vtkShellHexSweep and the normal
 * extrusion of bench_pipeline both orient their hexes so).
 */
template <class Bottom, class Top>
bool quadsFaceAgainstSweep(const std::vector<std::int64_t>& quads, Bottom bottom, Top top)
{
  double orientation = 0;
  for (std::size_t q = 0; q + 3 < quads.size(); q += 4)
  {
    double n[3] = { 0, 0, 0 }, d[3] = { 0, 0, 0 };
    for (std::size_t i = 0; i < 4; ++i)
    {
      const double* a = bottom(quads[q + i]);
      const double* b = bottom(quads[q + (i + 1) % 4]);
      n[0] += (a[1] - b[1]) * (a[2] + b[2]); // Newell's normal
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
      const double* t = top(quads[q + i]);
      for (int c = 0; c < 3; ++c)
      {
        d[c] += t[c] - a[c];
      }
    }
    orientation += n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
  }
  return orientation < 0;
}

/// Counts of a hex mesh's quad faces: interior faces must be shared by exactly two hexes.
struct HexFaceReport : Result
{
  std::int64_t interiorFaces = 0; ///< faces shared by two hexes
  std::int64_t boundaryFaces = 0; ///< faces of one hex
  /// Faces of three or more hexes, or of two with the same orientation.
  std::int64_t nonConformingFaces = 0;
  std::vector<std::int64_t> boundaryQuads; ///< 4 ids per boundary face, oriented out of its hex
};

/// Face matching of an all-hex mesh (8 ids per hex).
HexFaceReport hexFaces(const std::vector<std::int64_t>& hexes);

/**
 * Scaled Jacobian of one hexahedron (VTK_HEXAHEDRON node order, `x` = 8 points of 3
 * doubles): the minimum over the 8 corners and the centre of the Jacobian determinant
 * normalised by the lengths of its three edge vectors, exactly Verdict's (vtkMeshQuality's)
 * definition; in [-1, 1], 1 for a cube, <= 0 for an inverted hex; a hex with a zero-length
 * edge vector gets Verdict's DBL_MAX.
 */
double hexScaledJacobian(const double* const x[8]);

/// The 9 normalised Jacobians of which hexScaledJacobian is the minimum (corners 0-7, then
/// the centre; Verdict's order and edge vectors). Returns false for a zero-length edge vector.
bool hexCornerJacobians(const double* const x[8], double out[9]);

/// hexCornerJacobians' value i alone (0-7 a corner, 8 the centre), to the bit; false for a
/// zero-length edge vector of that corner (or of the centre's axes).
bool hexCornerJacobian(const double* const x[8], int i, double& out);

/// The three neighbours of each hex corner along its edges (VTK_HEXAHEDRON order), in the
/// order of hexCornerJacobian's edge vectors: corner i's value depends on the nodes i and
/// kHexCornerNeighbours[i] alone (and every node's on the centre's).
constexpr int kHexCornerNeighbours[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 },
  { 7, 5, 0 }, { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };
}

#endif
