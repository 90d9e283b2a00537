// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The module's one internal bridge between VTK data and Core's plain containers (not
 * installed, not wrapped): surfaces to points and triangles with the input check whose message
 * names the problem and the remedy, hex connectivity to a VTK_HEXAHEDRON grid, a tet mesh with
 * ShellHarmonicField's arrays to a hexshell::ShellTracer, one-value field data, and the text of
 * a VTK error or warning event without VTK's "ERROR: In file, line N / vtkClass (0x...): "
 * prefix.
 */
#ifndef HexShellData_h
#define HexShellData_h

#include "common/SurfaceCheck.h"
#include "tracing/ShellTracer.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkCellArray;
class vtkDataObject;
class vtkDataSet;
class vtkFieldData;
class vtkPoints;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace hexshell
{
/// Copy the points (as doubles) and the triangles of `pd`. Returns false, with `why` set, if
/// `pd` has cells other than triangles (vertices, lines, strips, polygons of other sizes).
bool polyDataToTriangles(vtkPolyData* pd, std::vector<double>& xyz, std::vector<Triangle>& tris,
  std::string& why);

/// Check that `pd` is a valid M0: non-empty, triangles only, finite, closed, manifold,
/// consistently oriented. On failure returns false and a message naming the problem(s) and a
/// remedy, prefixed by `what` ("The input surface").
bool checkClosedSurface(vtkPolyData* pd, const std::string& what, SurfaceReport& report, std::string& why);

/// The same check, also handing back the converted points and triangles (filled whenever the
/// surface is made of triangles), so that callers need not convert the surface a second time.
bool checkClosedSurface(vtkPolyData* pd, const std::string& what, SurfaceReport& report,
  std::string& why, std::vector<double>& xyz, std::vector<Triangle>& tris);

/// Mean edge length of the cells of a dataset (over every cell edge; 0 for an empty set).
double meanEdgeLength(vtkDataSet* ds);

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

/// Build `tracer` from `mesh`. Every cell must be a VTK_TETRA; HarmonicField (1 component)
/// and point-data HarmonicGradient (3 components) are required; cell-data HarmonicGradient is
/// used when present (else the P1 gradient of f); ShellBoundary (point data) is used when
/// present (else the boundary faces are classified by f = 0 / f = 1); an array with the wrong
/// number of components or tuples counts as absent. On failure returns false and a message
/// naming the problem and the remedy. If `points` is given, it receives the mesh's points (3
/// doubles each, in the mesh's order).
bool buildShellTracer(vtkDataSet* mesh, ShellTracer& tracer, std::string& why,
  std::vector<double>* points = nullptr);

/// Set the one-value field array `name` of `fd` (replacing one of that name): a
/// vtkDoubleArray, a vtkIntArray or a vtkIdTypeArray.
void setFieldValue(vtkFieldData* fd, const char* name, double value);
void setFieldInt(vtkFieldData* fd, const char* name, int value);
void setFieldId(vtkFieldData* fd, const char* name, vtkIdType value);

/// The first value of the field array `name` of `fd` (or of `d`'s field data), NaN where
/// there is none.
double fieldValue(vtkFieldData* fd, const char* name);
double fieldValue(vtkDataObject* d, const char* name);

/// The message of a VTK error or warning event's call data, without the "ERROR: In file, line
/// N\nvtkClass (0x...): " prefix and trailing white space.
std::string vtkMessageText(const void* callData);
}

#endif
