// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Distortion reduction of a valid polycube map h: M0 -> P0, in plain C++ (no VTK).
 *
 * Once P0 is valid (every triangle on its chart's plane, none flipped), the positions of its
 * vertices are optimised without changing the polycube: a vertex inside a chart moves in the
 * chart's plane (two coordinates free), a vertex on a polycube edge slides along the edge (the
 * edge's axis coordinate free), corners stay. The energy, over each triangle's affine map J
 * from its M0 shape (laid flat, scaled so that each chart's total area equals its area on P0,
 * which the fixed corners and planes determine), is
 *   E = sum_t A_t ( |J_t|_F^2 / det J_t + w (det J_t + 1 / det J_t) ),
 * A_t the scaled M0 area: the conformal (MIPS) energy, 2 at a similarity, plus w times an area
 * term, 2 where the area is kept; E is infinite at a flip. It is minimised by projected Newton
 * (each triangle's 4x4 Hessian in J made positive semidefinite by its eigen decomposition, one
 * sparse LDL^T per step) with a line search that starts at 0.9 times the first step at which
 * any triangle degenerates (the smallest positive root of each triangle's determinant along the
 * step) and backtracks until the energy decreases (Armijo), so no step can flip a triangle
 * (Smith & Schaefer 2015, "Bijective parameterization with free boundaries"; Teran et al. 2005
 * for the projection).
 *
 * Mostly conformal, because the quad mesh needs angles: the symmetric Dirichlet energy
 * (|J|^2 + |J^-1|^2, angles and areas alike) lowers the mean area distortion more but leaves
 * more folded quads; a small area weight lowers both distortions' mean and worst
 * (measurements in bench/README.md).
 */
#ifndef hexshell_PolycubeDistortion_h
#define hexshell_PolycubeDistortion_h

#include "polycube/Polycube.h"

namespace hexshell
{
struct DistortionReductionResult : Result
{
  int iterations = 0;      ///< Newton steps taken
  double energyBefore = 0; ///< E / ((2 + 2w) sum A_t) at the start (1 = isometric per chart)
  double energyAfter = 0;  ///< the same at the end
  std::int64_t freeCoordinates = 0; ///< unknowns (2 per chart-interior vertex, 1 per edge vertex)
};

/**
 * Minimise the distortion energy above, area weight `areaWeight` (w >= 0), over P0's free
 * coordinates `coords` (3 per point; a valid P0 of `labels` / `cs`), at most
 * `maximumIterations` Newton steps, stopping when a step lowers E by less than
 * `relativeTolerance` of it. `coords` changes only by steps that keep
 * every triangle positive; on failure (a start with a flipped triangle, a failed
 * factorisation) it is left as it was at the last accepted step, and the status says why.
 */
DistortionReductionResult reduceDistortion(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<int>& labels, std::vector<double>& coords, int maximumIterations,
  double areaWeight = 0.02, double relativeTolerance = 1e-4);

/**
 * The distortion reduction of a computed map (the last part of step 5): reduceDistortion
 * with the iteration count and area weight of `params` (nothing when distortionIterations is
 * 0 or the map is not valid). The result is kept only if P0 stays valid (checkPolycube) and
 * none of the mean and worst angle and area distortions (as in PolycubeResult) rises; then
 * `result`'s coordinates, distortion numbers, distortionEnergyAfter and distortionIterations
 * are updated (distortionIterations stays 0 when the result is not kept). Where the first run
 * is refused by these measures (the mostly conformal energy trading area for angles), it is
 * run again from the same start with the area weight 5x, then 25x, and the first result that
 * none of them refuses is kept. A map that squeezes parts of the surface (mean area
 * distortion above 100, as a single cube over a shape with thin parts) is first tried at
 * params.squeezedAreaWeight with 3x the steps, kept where the mean area distortion falls at
 * least tenfold with no angle distortion above 30, although the mean angle distortion rises.
 * computePolycube calls it on the map it returns (after the choice between the
 * shape-following map and the cube, which compares the maps without it), not
 * computeEmbedding.
 */
void reduceMapDistortion(const PolycubeMesh& mesh, PolycubeResult& result,
  const PolycubeParams& params, const ProgressFunction& progress = nullptr);
}

#endif
