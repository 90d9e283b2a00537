// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * VTK-side helpers of the hex sweep (not wrapped), shared by vtkShellHexSweep, the pipeline
 * benchmark and the tests: the VTK_HEXAHEDRON grid of a flat hex connectivity, and the
 * boundary triangles of one kind (M0 or M1) of a tracer's tet mesh.
 */
#ifndef HexShellSweepTools_h
#define HexShellSweepTools_h

#include "vtkSmartPointer.h"

#include <cstdint>
#include <vector>

class vtkCellArray;
class vtkPoints;
class vtkUnstructuredGrid;

namespace hexshell
{
class ShellTracer;

/// An unstructured grid of VTK_HEXAHEDRON cells (8 point ids each in `hexes`, VTK order)
/// over `points` (shared, not copied); no point or cell data.
vtkSmartPointer<vtkUnstructuredGrid> hexGrid(
  vtkPoints* points, const std::vector<std::int64_t>& hexes);

/// The same over flat coordinates (3 doubles per point, copied into double-precision points).
vtkSmartPointer<vtkUnstructuredGrid> hexGrid(
  const std::vector<double>& xyz, const std::vector<std::int64_t>& hexes);

/**
 * The boundary faces of kind `kind` (ShellTracer::faceKind: 1 = M1, 2 = M0) of the tracer's
 * `numberOfTets` tets, as triangles of tet-mesh point ids: appended to `ids` (3 per
 * triangle) and, if `cells` is given, inserted into it.
 */
void tracerBoundaryTriangles(const ShellTracer& tracer, std::int64_t numberOfTets, int kind,
  std::vector<std::int64_t>& ids, vtkCellArray* cells);
}

#endif
