// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Why a sweep left inverted hexes (plain C++, no VTK): the two causes that the quad mesh and
 * the curves can show, and the warning text that names the likely one.
 *
 * - Quads far from M0: a quad whose bilinear centre lies farther from M0 than half the local
 *   shell thickness does not follow M0 (a quad mesh too coarse for M0 there, e.g. a polycube
 *   map that squeezes a feature into a few lattice cells); the hexes over it fold or lose
 *   volume. The distance itself is a closest-point query on M0 (the caller's locator); here
 *   are the quad's centre and thickness and the count.
 * - Crevices: where the quads follow M0, curves under inverted hexes much longer than the
 *   median curve mean that the shell fills a crevice of M0 narrower than twice its thickness,
 *   which no quad mesh mends.
 *
 * Point layout as in sweep/HexSweep.h: quad vertex v at level k is point v + k * nv.
 */
#ifndef hexshell_SweepDiagnosis_h
#define hexshell_SweepDiagnosis_h

#include <cstdint>
#include <string>
#include <vector>

namespace hexshell
{
struct UntangleResult;

/// A swept hex mesh (not owned): points 3 doubles each, hexes 8 ids each, the quads they
/// were swept from (4 ids each, into the level-0 points), nv quad vertices, L layers.
struct SweptMeshView
{
  const std::vector<double>* points = nullptr;
  const std::vector<std::int64_t>* hexes = nullptr;
  const std::vector<std::int64_t>* quads = nullptr;
  std::int64_t numberOfQuadVertices = 0;
  int numberOfLayers = 0;
};

/// A quad's centre (the mean of its four level-0 corners `bottom`) and thickness (the mean
/// length of the chords from its corners to their level-L points `top`).
void quadCentreAndThickness(
  const double* const bottom[4], const double* const top[4], double centre[3], double& thickness);

/// Quads far from M0, from each quad's distance ratio (centre-to-M0 distance over its
/// thickness, capped by the caller).
struct FarQuads
{
  std::int64_t count = 0;  ///< quads whose ratio exceeds 0.5
  std::int64_t worst = -1; ///< the quad of the largest ratio (-1: every ratio is 0)
  double worstRatio = 0;   ///< its ratio
};
FarQuads countFarQuads(const std::vector<double>& ratios);

/// Over the inverted hexes (scaled Jacobian <= 0), the largest ratio of the chord (level 0 to
/// level L) of a curve under them to the median chord of all quad vertices; 0 if no hex is
/// inverted or the median is 0.
double longestCurveUnderInvertedHexes(const SweptMeshView& mesh);

/**
 * The cause of `inverted` inverted hexes, for the warning: far quads if any, else crevices
 * (longestCurveUnderInvertedHexes >= 2), else a folded quad mesh or too coarse a tracing; with
 * the untangling's counts when `untangled` is given (Untangle on).
 */
std::string invertedHexesCause(const SweptMeshView& mesh, const FarQuads& far,
  const UntangleResult* untangled, std::int64_t inverted);
}

#endif
