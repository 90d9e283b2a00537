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
 */
#ifndef hexshell_HexSweep_h
#define hexshell_HexSweep_h

#include "Result.h"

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
LevelsResult sweepLevels(int numberOfLayers, LayerSpacing spacing, double firstLayerThickness, double growthRatio);

/// Hexes of a sweep (8 point ids each) of `quads` (4 ids each), in the layout above.
std::vector<std::int64_t> layeredHexes(const std::vector<std::int64_t>& quads, std::int64_t numberOfQuadVertices,
  int numberOfLayers, bool reverse);

/// Counts of a hex mesh's quad faces: interior faces must be shared by exactly two hexes.
struct HexFaceReport : Result
{
  std::int64_t interiorFaces = 0;      ///< faces shared by two hexes
  std::int64_t boundaryFaces = 0;      ///< faces of one hex
  std::int64_t nonConformingFaces = 0; ///< faces of three or more hexes, or two with the same orientation
  std::vector<std::int64_t> boundaryQuads; ///< 4 ids per boundary face, oriented out of its hex
};

/// Face matching of an all-hex mesh (8 ids per hex).
HexFaceReport hexFaces(const std::vector<std::int64_t>& hexes);
}

#endif
