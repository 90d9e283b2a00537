// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The acceptance checks of a layered hex shell mesh (VTK-side helper, not wrapped), shared
 * by the tests and the benchmarks: only VTK_HEXAHEDRON cells, none inverted, the quality
 * summary, every layer with one hex per quad, conforming (every interior quad face shared by
 * exactly two hexes, with opposite orientations), the boundary made of exactly two closed
 * quad surfaces (level 0 = M0, level L = M1) each of M0's genus, and the hex volume against
 * the shell's (tet mesh) volume.
 */
#ifndef HexShellMeshChecks_h
#define HexShellMeshChecks_h

#include "HexShellHexQuality.h"

#include <string>

class vtkUnstructuredGrid;

namespace hexshell
{
struct HexShellCheck
{
  bool onlyHexes = false;
  HexQualitySummary quality;
  int numberOfLayers = 0;
  vtkIdType hexesPerLayer = 0;     ///< the quads of M0
  bool layersEqual = false;        ///< every layer has hexesPerLayer hexes
  vtkIdType nonConformingFaces = 0;
  vtkIdType boundaryFaces = 0;
  int genusM0 = -1, genusM1 = -1;  ///< of the two boundary quad surfaces (-1: not closed / manifold)
  vtkIdType otherBoundaryFaces = 0; ///< boundary faces on neither level 0 nor level L (must be 0)
  double hexVolume = 0, shellVolume = 0;
  std::string failures; ///< empty when every check passed
  bool ok() const { return failures.empty(); }
};

/**
 * Check `hex` (vtkShellHexSweep's layout: Layer cell data, points p + k Nq) against the tet
 * mesh `tets` of the same shell (for the volume; may be nullptr) and M0's `genus`, with the
 * thresholds of the project's targets: mean scaled Jacobian >= minimumMeanScaledJacobian,
 * volume within volumeTolerance (relative).
 */
HexShellCheck checkHexShell(vtkUnstructuredGrid* hex, vtkUnstructuredGrid* tets, int genus,
  double minimumMeanScaledJacobian = 0.9, double volumeTolerance = 0.02);

}

#endif
