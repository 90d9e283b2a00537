// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The module's one internal bridge between VTK data and Core's plain containers (not
 * installed, not wrapped): a surface as readers give it to one closed triangle surface in a
 * canonical order (prepareSurface, PreparedInput), surfaces to points and triangles with the
 * input check whose message names the problem and the remedy, hex connectivity to a VTK_HEXAHEDRON grid, a tet mesh with
 * ShellHarmonicField's arrays to a hexshell::ShellTracer, one-value field data, the text of
 * a VTK error or warning event without VTK's "ERROR: In file, line N / vtkClass (0x...): "
 * prefix, and the run of a filter's RequestData with its threads and Core's abort hook
 * (runRequest, smpParallelFor, smpForInBlocks).
 */
#ifndef HexShellData_h
#define HexShellData_h

#include "common/Parallel.h"
#include "common/SurfaceCheck.h"
#include "tracing/ShellTracer.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkCellArray;
class vtkDataObject;
class vtkDataSet;
class vtkFieldData;
class vtkInformationVector;
class vtkObject;
class vtkPoints;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace hexshell
{
/// What prepareSurface did to its input (counts of this call; the field data it writes adds
/// the counts that the input's own field data carries from an earlier preparation).
struct SurfacePreparation
{
  vtkIdType triangulatedPolygons = 0; ///< polygons of 4+ corners and strips split into triangles
  vtkIdType droppedCells = 0;         ///< vertex and line cells (only polygons make a surface)
  vtkIdType degenerateCells = 0;      ///< polygons left with fewer than 3 distinct corners
  vtkIdType mergedPoints = 0;         ///< points merged into another (exactly or within tolerance)
  vtkIdType unusedPoints = 0;         ///< points that no polygon uses (dropped)
  double mergeTolerance = 0.0;        ///< model units; 0 where only exact duplicates were merged
  double relativeTolerance = 0.0;     ///< mergeTolerance / bounding-box diagonal
  vtkIdType boundaryEdges = 0;        ///< edges with one face after merging (0: closed)
  int holes = 0;                      ///< boundary loops after merging
  std::string note;                   ///< one line for a warning (dropped cells, tolerance merge)
  std::vector<vtkIdType> sourceCells; ///< the input cell of each output face
};

/// How prepareSurface treats its input.
struct SurfacePreparationOptions
{
  std::string what = "The input surface"; ///< how messages name the input
  bool triangulate = true;    ///< off: polygons keep their corners (a quad mesh stays quads)
  bool canonicalOrder = true; ///< points numbered by first use; off: their relative order
  bool requireClosed = true;  ///< an open surface (after merging) is an error naming its holes
};

/**
 * The one entry of every filter that takes a surface. Into `out`: the polygons (and strips) of
 * `in` as triangles (a quad split along its shorter diagonal, the first one where both are
 * equal; larger polygons by vtkPolygon's ear cut), vertex and line cells dropped (said in
 * report.note), exactly coincident points merged and, only where the surface is still open,
 * points within 1e-6 and then 1e-5 of the bounding-box diagonal, if that closes it (said in
 * report.note); unused points dropped. Point data follows the points (a merged point keeps the
 * data of the first of its points in (x, y, z, id) order), cell data the faces (a triangle takes
 * its polygon's). With canonicalOrder the faces keep their order and the points are numbered by
 * their first use in it (as vtkCleanPolyData numbers merged points), so that any numbering of
 * the input's points, and any reader of the same file (one that repeats each corner per face
 * or one that shares them), gives the same `out`. Field data: the input's,
 * with `MergedPoints` and `TriangulatedPolygons` (vtkIdType) and `MergeTolerance` (double,
 * model units) added to the input's values. Returns false, with `why`, where no surface can be
 * made (empty, no polygons, a bad point id, non-finite coordinates) or, with requireClosed,
 * where the surface is open: the message gives the number of holes, where they are and how
 * large, and whether a larger merge tolerance would close them.
 */
bool prepareSurface(vtkPolyData* in, vtkPolyData* out, SurfacePreparation& report,
  std::string& why, const SurfacePreparationOptions& options = SurfacePreparationOptions());

/**
 * prepareSurface for a filter's RequestData, in one call at its start:
 * `hexshell::PreparedInput prepared(this, output); if (!prepared.prepare(input, why)) ...;
 * input = prepared.surface();`. prepare() warns through `owner` with report().note where it
 * is not empty. When it goes out of scope with a non-empty `output`, it writes MergedPoints,
 * MergeTolerance and TriangulatedPolygons into the output's field data (replacing arrays of
 * those names), so that every return path of the filter carries them, and maps the point
 * array SurfaceCellId of the output (ids of prepared faces) to the input's cell ids.
 */
class PreparedInput
{
public:
  PreparedInput(vtkObject* owner, vtkDataObject* output);
  ~PreparedInput();
  PreparedInput(const PreparedInput&) = delete;
  PreparedInput& operator=(const PreparedInput&) = delete;
  bool prepare(vtkPolyData* in, std::string& why,
    const SurfacePreparationOptions& options = SurfacePreparationOptions());
  vtkPolyData* surface() const;
  const SurfacePreparation& report() const { return this->Report; }

private:
  vtkObject* Owner;
  vtkDataObject* Output;
  vtkSmartPointer<vtkPolyData> Surface;
  SurfacePreparation Report;
};

/// A description of the holes of an open triangle surface: how many boundary loops, how many
/// edges, where the largest (or each of up to three) is centred and how wide it is.
std::string describeHoles(const std::vector<double>& xyz, const std::vector<Triangle>& tris);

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

/// A shallow copy of a shell's tet mesh (`out`, of `tets`' type) with M0 and M1 exchanged:
/// HarmonicField f -> 1 - f, both HarmonicGradient arrays negated, ShellBoundary 0 <-> 1.
/// False (and `out` untouched) without a HarmonicField.
bool reverseShellField(vtkDataSet* tets, vtkDataSet* out);

/// Set the one-value field array `name` of `fd` (replacing one of that name): a
/// vtkDoubleArray, a vtkIntArray or a vtkIdTypeArray.
void setFieldValue(vtkFieldData* fd, const char* name, double value);
void setFieldInt(vtkFieldData* fd, const char* name, int value);
void setFieldId(vtkFieldData* fd, const char* name, vtkIdType value);

/// The first value of the field array `name` of `fd` (or of `d`'s field data), NaN where
/// there is none.
double fieldValue(vtkFieldData* fd, const char* name);
double fieldValue(vtkDataObject* d, const char* name);

/**
 * The one wrapper of the filters' RequestData: runs `body` (the filter's work) with
 * vtkSMPTools on `numberOfThreads` threads (0: all cores, or VTK_SMP_MAX_THREADS where set) and
 * with Core's abort hook (common/Abort.h) on `algorithm->CheckAbort()`. The back-end: where the
 * user chose none (VTK_SMP_BACKEND_IN_USE unset) and the active one is Sequential (ParaView's
 * start-up default), STDThread for the length of the run; otherwise the active one. Both are
 * restored on return. An abort (hexshell::Aborted) empties every output and returns 1.
 */
int runRequest(vtkAlgorithm* algorithm, vtkInformationVector* outputs, int numberOfThreads,
  const std::function<int()>& body);

/// vtkSMPTools as Core's ParallelFor (common/Parallel.h); it polls for an abort (common/Abort.h)
/// before each parallel section, on the calling thread.
ParallelFor smpParallelFor();

/// vtkSMPTools::For(0, n, body) in blocks of a few thousand items, polling for an abort between
/// them: for the loops whose items are expensive (tracing), so that an abort stops them soon.
void smpForInBlocks(vtkIdType n, const std::function<void(vtkIdType, vtkIdType)>& body);

/// The back-end and the number of threads that vtkSMPTools uses in the calling scope.
std::string threadingBackend();
int numberOfThreadsInUse();

/// The message of a VTK error or warning event's call data, without the "ERROR: In file, line
/// N\nvtkClass (0x...): " prefix and trailing white space.
std::string vtkMessageText(const void* callData);

struct SphereQuadResult;

/// The quad mesh of the sphere domain (quadmesh/SphereQuadMesh.h) as polydata: its quads, point
/// data `DomainCoordinates` (3 doubles, each vertex's point on the unit sphere) and
/// `SurfaceCellId` (vtkIdType, the surface triangle that holds it).
vtkSmartPointer<vtkPolyData> sphereQuadPolyData(const SphereQuadResult& quads);
}

#endif
