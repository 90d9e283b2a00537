// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellTetMesher.h"

#include "HexShellData.h"
#include "HexShellParallel.h"
#include "tetmesh/ShellSeeds.h"
#include "tetmesh/ShellTetMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkShellTetMesher);

namespace
{
/// Both surfaces over the input points, with a locator on each: the spatial queries of
/// Core/tetmesh/ShellSeeds (serial: one vtkGenericCell serves every query).
struct ShellSurfaces
{
  vtkNew<vtkPoints> points;
  vtkSmartPointer<vtkPolyData> surface[2];
  vtkSmartPointer<vtkStaticCellLocator> locator[2];
  std::vector<std::int64_t> vertices[2];
  vtkNew<vtkGenericCell> cell;
  hexshell::ShellQueries queries;

  ShellSurfaces(const std::vector<double>& xyz, const std::vector<hexshell::Triangle>& tris,
    const std::vector<int>& labels)
  {
    this->points->SetDataTypeToDouble();
    const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
    this->points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      this->points->SetPoint(i, &xyz[3 * i]);
    }
    for (int s = 0; s < 2; ++s)
    {
      vtkNew<vtkCellArray> polys;
      for (std::size_t t = 0; t < tris.size(); ++t)
      {
        if (labels[t] == s)
        {
          const vtkIdType ids[3] = { tris[t][0], tris[t][1], tris[t][2] };
          polys->InsertNextCell(3, ids);
        }
      }
      this->vertices[s] = hexshell::boundaryVertices(tris, labels, s);
      this->surface[s] = vtkSmartPointer<vtkPolyData>::New();
      this->surface[s]->SetPoints(this->points);
      this->surface[s]->SetPolys(polys);
      this->locator[s] = vtkSmartPointer<vtkStaticCellLocator>::New();
      this->locator[s]->SetDataSet(this->surface[s]);
      this->locator[s]->BuildLocator();
    }
    this->queries.closest = [this](int s, const double x[3], double q[3]) {
      vtkIdType cellId;
      int subId;
      double d2;
      this->locator[s]->FindClosestPoint(x, q, this->cell, cellId, subId, d2);
      return std::sqrt(d2);
    };
    this->queries.firstHit = [this](int s, const double a[3], const double b[3], double hit[3]) {
      double pc[3], t;
      int sub;
      vtkIdType cellId;
      // (IntersectWithLine takes non-const end points.)
      double p0[3] = { a[0], a[1], a[2] }, p1[3] = { b[0], b[1], b[2] };
      return this->locator[s]->IntersectWithLine(p0, p1, 0.0, t, hit, pc, sub, cellId, this->cell) != 0;
    };
  }
  ShellSurfaces(const ShellSurfaces&) = delete;
  ShellSurfaces& operator=(const ShellSurfaces&) = delete;
};
}

//------------------------------------------------------------------------------
vtkShellTetMesher::vtkShellTetMesher() = default;
vtkShellTetMesher::~vtkShellTetMesher() = default;

//------------------------------------------------------------------------------
int vtkShellTetMesher::FillInputPortInformation(int vtkNotUsed(port), vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
/// The labelled triangles of the input, checked (phase 1 of RequestData).
struct ShellInput
{
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  std::vector<int> labels; ///< per triangle: 0 on M0, 1 on M1
};

/// Phase 1: read and validate the input. False (with an error) when it cannot be meshed.
bool readShellInput(vtkShellTetMesher* self, vtkPolyData* input, ShellInput& shell)
{
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    vtkErrorWithObjectMacro(
      self, "The input is empty: give both shell boundaries (the output of OffsetShell).");
    return false;
  }
  std::vector<double>& xyz = shell.xyz;
  std::vector<hexshell::Triangle>& tris = shell.tris;
  std::string why;
  if (!hexshell::polyDataToTriangles(input, xyz, tris, why))
  {
    vtkErrorWithObjectMacro(self, "The input is not a triangle surface: " << why << ".");
    return false;
  }
  vtkDataArray* boundary = input->GetCellData()->GetArray("ShellBoundary");
  if (!boundary)
  {
    vtkErrorWithObjectMacro(self,
      "The input has no cell array ShellBoundary (0 = M0, 1 = M1): give the output "
      "of OffsetShell, or label the triangles of both surfaces.");
    return false;
  }
  if (boundary->GetNumberOfComponents() != 1 ||
    boundary->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    vtkErrorWithObjectMacro(self,
      "The cell array ShellBoundary must have one component and one value per "
      "cell (found "
        << boundary->GetNumberOfComponents() << " components, " << boundary->GetNumberOfTuples()
        << " tuples, type " << boundary->GetDataTypeAsString() << ").");
    return false;
  }
  for (double v : xyz)
  {
    if (!std::isfinite(v))
    {
      vtkErrorWithObjectMacro(
        self, "The input has NaN or infinite coordinates: repair the surfaces.");
      return false;
    }
  }
  std::vector<int>& labels = shell.labels;
  labels.resize(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const double v = boundary->GetTuple1(static_cast<vtkIdType>(t));
    if (v != 0.0 && v != 1.0)
    {
      vtkErrorWithObjectMacro(self,
        "Triangle " << t << " has ShellBoundary " << v << "; only 0 (M0) and 1 (M1) are valid.");
      return false;
    }
    labels[t] = static_cast<int>(v);
  }
  const auto nM0 = std::count(labels.begin(), labels.end(), 0);
  const auto nM1 = std::count(labels.begin(), labels.end(), 1);
  if (nM0 == 0 || nM1 == 0)
  {
    vtkErrorWithObjectMacro(self,
      "Only one shell boundary is present ("
        << nM0 << " triangles with ShellBoundary 0, " << nM1
        << " with 1): give both M0 and M1, e.g. the output of OffsetShell.");
    return false;
  }
  return true;
}

/// Phase 3: the seeds and TetGen (Core/tetmesh/ShellTetMesh) with the volume bound of a
/// regular tet of edge h. False (with an error) when meshing fails.
bool meshShellTets(vtkShellTetMesher* self, const ShellInput& shell, const ShellSurfaces& surfaces,
  double h, hexshell::ShellTetMeshResult& r, hexshell::ShellTetMeshEstimate& estimate,
  double& estimatedPeak)
{
  const double target = self->GetTargetEdgeLength();
  hexshell::ShellTetMeshParams params;
  params.maxVolume = h * h * h / (6.0 * std::sqrt(2.0));
  params.radiusEdgeRatio = self->GetRadiusEdgeRatio();
  params.preserveBoundary = self->GetPreserveBoundary();
  double medianColumn = 0.0;
  if (self->GetInteriorSeeds())
  {
    params.interiorPoints = hexshell::shellSeeds(shell.xyz, surfaces.vertices[0],
      hexshell::m0VertexNormals(shell.xyz, shell.tris, shell.labels, surfaces.vertices[0]), surfaces.queries, target,
      medianColumn);
  }
  // Bounded memory and time: refuse what would not fit in the machine, and give TetGen's
  // refinement a CPU time in proportion to the expected mesh (at least 20 s).
  estimate = hexshell::estimateShellTetMesh(shell.xyz,
    shell.tris, shell.labels, params.maxVolume,
    static_cast<std::int64_t>(params.interiorPoints.size() / 3));
  const hexshell::TetMeshMemoryCheck memory = hexshell::checkTetMeshMemory(estimate, h,
    hexshell::residentMemoryBytes(), hexshell::memoryLimitBytes(), "The tet mesh of the shell");
  estimatedPeak = memory.peakBytes;
  if (!memory.fits)
  {
    vtkErrorWithObjectMacro(self, "" << memory.message);
    return false;
  }
  // (The CPU time from the points' and the bound's tets together, as before the memory model
  // took the larger of the two: the refinement's time grows with both.)
  const double refinedTets = 4.0 * static_cast<double>(estimate.points) +
    (params.maxVolume > 0.0 ? estimate.shellVolume / params.maxVolume : 0.0);
  params.qualityCpuSeconds = std::max(20.0, std::min(refinedTets, 1e12) / 5000.0);
  auto progress = [self](double f, const char* phase)
  {
    self->SetProgressText(phase);
    self->UpdateProgress(0.05 + 0.85 * f);
  };
  r = hexshell::meshShell(shell.xyz, shell.tris, shell.labels, params, progress);
  self->SetProgressText(nullptr);
  if (!r.ok())
  {
    vtkErrorWithObjectMacro(self, "Tet meshing of the shell failed: " << r.message << ".");
    return false;
  }
  if (!r.qualityFallback.empty())
  {
    vtkWarningWithObjectMacro(self,
      "" << r.qualityFallback << " (long thin boundary triangles against the thickness); the shell "
                           "was meshed without RadiusEdgeRatio and the volume bound.");
  }
  if (!r.seedFailure.empty())
  {
    vtkWarningWithObjectMacro(self,
      "TetGen failed with the interior seeds (" << r.seedFailure
                                                << "); the shell was meshed "
                                                   "without them, so fewer than "
                                                   "three tets may lie across it.");
  }
  if (r.flatTetsLeft > 0)
  {
    vtkWarningWithObjectMacro(self,
      "" << r.flatTetsLeft << " tets are flat (four nearly coplanar corners) and no local "
         << "re-triangulation removes them, the first near (" << r.flatTetWhere[0] << ", "
         << r.flatTetWhere[1] << ", " << r.flatTetWhere[2] << "): the harmonic field leaves "
         << "them out and integral curves stop in them; remesh the surfaces there (nearly "
         << "coplanar triangles close to the other boundary) or try a smaller TargetEdgeLength.");
  }
  vtkDebugWithObjectMacro(self,
    "TetGen " << r.switches << ": " << r.tets.size() / 4 << " tets, " << r.holes
              << " cavities removed, " << r.seedPoints << " seeds (" << r.seedPointsDropped
              << " outside), " << r.initialSameBoundaryTets << " same-boundary tets split with "
              << r.insertedPoints << " points, " << r.spanningTetsSplit << " spanning tets split, "
              << r.crossingFacesSplit << " M0-vertex/M1-edge faces and " << r.ridgeFacesSplit
              << " interior faces on M1 split; median "
              << "seed column " << medianColumn << "; estimated " << estimate.tets << " tets, "
              << "a peak of " << estimatedPeak / 1e6 << " MB");
  return true;
}

/// Phase 4: the tets, their points and the point data ShellBoundary.
void fillTetGrid(const hexshell::ShellTetMeshResult& r, vtkUnstructuredGrid* output)
{
  const vtkIdType nPts = static_cast<vtkIdType>(r.points.size() / 3);
  const vtkIdType nTets = static_cast<vtkIdType>(r.tets.size() / 4);
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(nPts);
  std::copy(r.points.begin(), r.points.end(), coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(nTets + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(4 * nTets);
  for (vtkIdType t = 0; t <= nTets; ++t)
  {
    offsets->SetValue(t, 4 * t);
  }
  std::copy(r.tets.begin(), r.tets.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);

  vtkNew<vtkIntArray> pointBoundary;
  pointBoundary->SetName("ShellBoundary");
  pointBoundary->SetNumberOfTuples(nPts);
  std::copy(r.pointBoundary.begin(), r.pointBoundary.end(), pointBoundary->GetPointer(0));
  output->GetPointData()->AddArray(pointBoundary);
}

/// Phase 5: the field data (tet quality, edge length, thickness, the counts of the splits).
void addTetFieldData(const hexshell::ShellTetMeshResult& r, double h, double thickness,
  const hexshell::ShellTetMeshEstimate& estimate, double estimatedPeak,
  vtkUnstructuredGrid* output)
{
  double minDihedral, maxRadiusEdge;
  hexshell::tetQuality(r.points, r.tets, hexshell::smpParallelFor(), minDihedral, maxRadiusEdge);
  vtkFieldData* fd = output->GetFieldData();
  hexshell::setFieldValue(fd, "MinimumDihedralAngle", minDihedral);
  hexshell::setFieldValue(fd, "MaximumRadiusEdgeRatio", maxRadiusEdge);
  hexshell::setFieldValue(fd, "TargetEdgeLength", h);
  hexshell::setFieldValue(fd, "EstimatedThickness", thickness);
  hexshell::setFieldId(fd, "EstimatedTets", static_cast<vtkIdType>(estimate.tets));
  hexshell::setFieldValue(fd, "EstimatedPeakMemory", estimatedPeak);
  hexshell::setFieldInt(
    fd, "InteriorSeedsUsed", static_cast<int>(r.seedPoints - r.seedPointsDropped));
  hexshell::setFieldInt(fd, "SpanningTetsSplit", static_cast<int>(r.spanningTetsSplit));
  hexshell::setFieldInt(fd, "CrossingFacesSplit", static_cast<int>(r.crossingFacesSplit));
  hexshell::setFieldInt(fd, "RidgeFacesSplit", static_cast<int>(r.ridgeFacesSplit));
  hexshell::setFieldInt(fd, "SteinerPointsAdded", static_cast<int>(r.insertedPoints));
  hexshell::setFieldInt(fd, "FlatTetsRepaired", static_cast<int>(r.flatTetsRepaired));
  hexshell::setFieldInt(fd, "FlatTetsLeft", static_cast<int>(r.flatTetsLeft));
}
}

//------------------------------------------------------------------------------
int vtkShellTetMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Under several processes: the inputs on process 0, which alone runs (HexShellParallel.h).
  hexshell::ProcessZeroInputs inputs(inputVector, this->GetNumberOfInputPorts());
  if (inputs.idleProcess(outputVector))
  {
    return 1;
  }
  return hexshell::runRequest(this, outputVector, this->NumberOfThreads,
    [&]() { return this->ExecuteRequest(inputs.vectors(), outputVector); });
}

int vtkShellTetMesher::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("No input polydata: connect the output of OffsetShell.");
    return 0;
  }

  // Phase 1: validate.
  ShellInput shell;
  if (!readShellInput(this, input, shell))
  {
    return 0;
  }
  this->UpdateProgress(0.02);

  // Phase 2: the edge length and the volume bound.
  const ShellSurfaces surfaces(shell.xyz, shell.tris, shell.labels);
  const double thickness = hexshell::estimateShellThickness(shell.xyz, surfaces.vertices, surfaces.queries);
  // Explicit TargetEdgeLength h: the volume bound of a regular tet of edge h, seed layers
  // about h apart. Automatic: with the seeds, three layers of seeds on every column and a
  // volume bound of edge = the estimated thickness (the seeds, not the bound, put the tets
  // across the shell; a bound of a third of the thickness would make TetGen refine the whole
  // shell to that size, for many times the tets and the time); without the seeds, a third of
  // the thickness.
  const double target = this->TargetEdgeLength;
  double h = target;
  if (h <= 0.0)
  {
    if (!(thickness > 0.0))
    {
      vtkErrorMacro("M0 and M1 touch (estimated thickness 0): the surfaces must be disjoint.");
      return 0;
    }
    h = this->InteriorSeeds ? thickness : thickness / 3.0;
  }
  this->UpdateProgress(0.05);

  // Phase 3: TetGen.
  hexshell::ShellTetMeshResult r;
  hexshell::ShellTetMeshEstimate estimate;
  double estimatedPeak = 0.0;
  if (!meshShellTets(this, shell, surfaces, h, r, estimate, estimatedPeak))
  {
    return 0;
  }

  // Phases 4 and 5: the output grid and its field data.
  fillTetGrid(r, output);
  addTetFieldData(r, h, thickness, estimate, estimatedPeak, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkShellTetMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
  os << indent << "PreserveBoundary: " << (this->PreserveBoundary ? "On" : "Off") << "\n";
  os << indent << "InteriorSeeds: " << (this->InteriorSeeds ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
