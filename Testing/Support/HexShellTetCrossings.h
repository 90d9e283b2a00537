// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * How many tets a path through a tet mesh crosses (VTK-side helper, not wrapped), shared by
 * TestShellTetMesherModels and bench/bench_tetgen: the measure behind "every integral curve
 * crosses at least three tets" (vtkShellTetMesher).
 *
 * The count is the number of distinct cells that contain the path's points sampled at the
 * midpoints of equal arc-length pieces no longer than `step` (at least 8 samples), so the two
 * ends are excluded and a cell only grazed between two samples is missed: the count is a lower
 * bound of the cells the path crosses (step = thickness / 64 in the test and the bench).
 */
#ifndef HexShellTetCrossings_h
#define HexShellTetCrossings_h

#include "vtkType.h"

#include <vector>

class vtkAbstractCellLocator;
class vtkPolyData;

namespace hexshell
{
/// Distinct cells of `locator`'s data set containing the samples of the polyline `line` (3
/// doubles per point); `seen` (optional) receives them in the order met. 0 for fewer than two
/// points or a zero length.
int cellsAlongPolyline(const std::vector<double>& line, vtkAbstractCellLocator* locator,
  double step, std::vector<vtkIdType>* seen = nullptr);

/// The same for cell `c` (a polyline, e.g. an integral curve of vtkShellStreamTracer) of
/// `curves`.
int cellsAlongCurve(vtkPolyData* curves, vtkIdType c, vtkAbstractCellLocator* locator,
  double step, std::vector<vtkIdType>* seen = nullptr);

/// The mean of the points of cell `c` of `pd` (a triangle's centroid: where the curves from
/// inside M0's triangles start).
void cellCentroid(vtkPolyData* pd, vtkIdType c, double x[3]);
}

#endif
