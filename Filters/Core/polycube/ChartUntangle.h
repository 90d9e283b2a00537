// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Untangling of a planar triangle map with fixed boundary, in plain C++ (no VTK).
 *
 * The map of one polycube chart onto its face of P0 is a 2D triangle mesh whose boundary
 * vertices are fixed on the face's polygon; a Tutte or least-squares interior can fold where
 * the polygon is not convex. untangleChart() moves the free vertices to a minimum of the
 * regularised barrier energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray & Sokolov,
 * "Foldover-free maps in 50 lines of code" (ACM TOG 40(4), 2021): per triangle, with J the
 * Jacobian from the triangle's reference shape,
 *   (1 - theta) |J|_F^2 / chi(det J, eps) + theta (det J^2 + 1) / chi(det J, eps),
 *   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, theta = 0.3 (the paper: 1/128),
 * weighted by the reference area, minimised by L-BFGS for a decreasing sequence of eps (the
 * paper's update rule); as eps -> 0 the energy becomes a barrier against det J <= 0, so the
 * result has no inverted triangle whenever the sequence converges. The reference shapes are
 * scaled so that their total area equals the polygon's (the sum of the signed areas of the
 * current triangles, which folds do not change).
 */
#ifndef hexshell_ChartUntangle_h
#define hexshell_ChartUntangle_h

#include "common/Result.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hexshell
{
struct ChartUntangleResult : Result
{
  int outerIterations = 0;       ///< eps steps taken
  int innerIterations = 0;       ///< L-BFGS steps, all eps together
  double minimumDeterminant = 0; ///< smallest det J at the end
  std::int64_t inverted = 0;     ///< triangles with a free vertex and det J <= 0 at the end
};

/**
 * Untangle the 2D map `uv` (2 per vertex) of the triangles `tris` (counter-clockwise in the
 * reference), moving only the vertices with `free[v] != 0`. `reference` holds per triangle its
 * three corners in a 2D reference frame (6 doubles, counter-clockwise, e.g. the triangle of the
 * input surface laid flat). `uv` is changed only if the result has fewer inverted triangles
 * than the start. At most `maximumOuterIterations` values of eps and `maximumSteps` L-BFGS steps
 * in all (each costs about two evaluations over the triangles). With `improve`, a map that
 * starts without inverted triangles is optimised too (the barrier keeps it so) and kept if it
 * ends without one.
 */
ChartUntangleResult untangleChart(std::vector<double>& uv,
  const std::vector<std::array<std::int64_t, 3>>& tris,
  const std::vector<std::array<double, 6>>& reference, const std::vector<char>& free,
  int maximumOuterIterations = 40, int maximumSteps = 12000, bool improve = false);
}

#endif
