// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The quality summary of a hex mesh (VTK-side helper, not wrapped): vtkMeshQuality's scaled
 * Jacobian, condition number and Oddy metric of every VTK_HEXAHEDRON, reduced to min / mean /
 * max, and the number of inverted hexes (scaled Jacobian <= 0). Attached as field data
 * `ScaledJacobianMin/Mean/Max`, `ConditionMin/Mean/Max`, `OddyMin/Mean/Max` (doubles) and
 * `InvertedHexes` (vtkIdType), the names of contracts.md.
 */
#ifndef HexShellHexQuality_h
#define HexShellHexQuality_h

#include "vtkType.h"

class vtkDataSet;
class vtkFieldData;
class vtkUnstructuredGrid;

namespace hexshell
{
struct HexQualitySummary
{
  vtkIdType numberOfHexes = 0;
  double scaledJacobian[3] = { 0, 0, 0 }; ///< min, mean, max
  double condition[3] = { 0, 0, 0 };      ///< min, mean, max (1 is best)
  double oddy[3] = { 0, 0, 0 };           ///< min, mean, max (0 is best)
  vtkIdType inverted = 0;                 ///< hexes with scaled Jacobian <= 0
  vtkIdType worstHex = -1;                ///< cell id of the (first) lowest scaled Jacobian
};

/// Measure every hexahedron of `mesh` (other cells are ignored).
HexQualitySummary hexQuality(vtkDataSet* mesh);

/// Add (replace) the summary's arrays in `fd` (WorstHexId: the cell id of worstHex).
void addHexQualityFieldData(vtkFieldData* fd, const HexQualitySummary& q);

/// Read a summary back from field data written by addHexQualityFieldData (false if absent).
bool readHexQualityFieldData(vtkFieldData* fd, HexQualitySummary& q);

/// Sum of the signed volumes of the cells of `mesh` (vtkMeshQuality: tets and hexes).
double meshVolume(vtkUnstructuredGrid* mesh);
}

#endif
