// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The single-cube labeling of a genus-0 surface (the cube fallback of computePolycube).
 */
#ifndef hexshell_PolycubeSphere_h
#define hexshell_PolycubeSphere_h

#include "polycube/Polycube.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
/// The single-cube labeling of a genus-0 surface: conformalized mean-curvature flow to a
/// sphere, each triangle labelled by the cube face its direction points to, one chart per
/// label, chords removed. `target` receives the sphere (model area, centred on the model),
/// which the embedding follows; `roundness` (if given) the final spread (max-min)/max of the
/// sphere's radii.
std::vector<int> computeCubeLabeling(const PolycubeMesh& mesh, std::vector<double>& target,
  double* roundness = nullptr, const ProgressFunction& progress = nullptr);

/// The same flow on its own: `x` receives the surface centred at its area centroid, scaled to
/// the area of the unit sphere and flowed until its radii spread less than 2% (or 40 steps);
/// returns that spread. Not projected onto the sphere, and not checked for folds.
double flowSurfaceToSphere(
  const PolycubeMesh& mesh, std::vector<double>& x, const ProgressFunction& progress = nullptr);
}

#endif
