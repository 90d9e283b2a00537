// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The automatic labeling of the polycube map (the labeling phase of Polycube.h) and the
 * triangle measures it and the other phases share (normals, edge lengths, cotangent weights).
 */
#ifndef hexshell_PolycubeLabeling_h
#define hexshell_PolycubeLabeling_h

#include "polycube/Polycube.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
/// Unit normal of triangle `t` in geometry x (zero for a degenerate triangle).
void triangleNormal(const std::vector<double>& x, const Triangle& t, double n[3]);

/// The label (0..5) of the axis direction nearest to the unit vector n (the first on ties).
int nearestLabel(const double n[3]);

/// The label (0..5) of least cost(label), `current` kept unless another is strictly cheaper
/// (the first of equals wins): one move of iterated conditional modes.
template <typename Cost>
int cheapestLabel(int current, const Cost& cost)
{
  int best = current;
  double bc = cost(best);
  for (int l = 0; l < 6; ++l)
  {
    const double c = cost(l);
    if (c < bc)
    {
      bc = c;
      best = l;
    }
  }
  return best;
}

/// Length of the edge (v[i], v[i+1]) of triangle t of the mesh.
double meshEdgeLength(const PolycubeMesh& mesh, std::int64_t t, int i);

/// Cotangent of the angle opposite the edge (v[i], v[i+1]) of `tri` in geometry x (0 for a
/// degenerate angle).
double oppositeCotangent(const std::vector<double>& x, const Triangle& tri, int i);

/// Positive (clamped) cotangent weight of that edge: 0.5 cot, cot clamped to [0.1, 10].
double polycubeEdgeWeight(const std::vector<double>& x, const Triangle& tri, int i);

/// Weight of the boundary length in the labeling energy (model length units):
/// 0.05 sqrt(area / 6) times the compactness.
double labelingBoundaryWeight(const PolycubeMesh& mesh, const PolycubeParams& params);

/// Automatic labeling (the labeling phase of Polycube.h) of a built mesh: the deformation
/// toward the axes (params.deformationIterations Poisson steps; `deformed` receives the
/// deformed surface, 3 doubles per point), the nearest axis of each deformed normal, iterated
/// conditional modes with the compactness term, the repairs and, where issues remain, the
/// local search (searchLabeling). Returns one label (0..5) per triangle.
std::vector<int> computeLabeling(const PolycubeMesh& mesh, const PolycubeParams& params,
  std::vector<double>& deformed, const ProgressFunction& progress = nullptr);
}

#endif
