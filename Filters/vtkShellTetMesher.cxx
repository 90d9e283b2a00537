// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellTetMesher.h"

#include "HexShellSurfaceTools.h"
#include "ShellTetMesh.h"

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
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkTetra.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkShellTetMesher);

namespace
{
/// Both surfaces over the input points, with a locator on each.
struct ShellSurfaces
{
  vtkNew<vtkPoints> points;
  vtkSmartPointer<vtkPolyData> surface[2];
  vtkSmartPointer<vtkStaticCellLocator> locator[2];
  std::vector<vtkIdType> vertices[2];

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
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    for (int s = 0; s < 2; ++s)
    {
      vtkNew<vtkCellArray> polys;
      for (std::size_t t = 0; t < tris.size(); ++t)
      {
        if (labels[t] != s)
        {
          continue;
        }
        const vtkIdType ids[3] = { tris[t][0], tris[t][1], tris[t][2] };
        polys->InsertNextCell(3, ids);
        for (auto p : ids)
        {
          if (!seen[p])
          {
            seen[p] = 1;
            this->vertices[s].push_back(p);
          }
        }
      }
      this->surface[s] = vtkSmartPointer<vtkPolyData>::New();
      this->surface[s]->SetPoints(this->points);
      this->surface[s]->SetPolys(polys);
      this->locator[s] = vtkSmartPointer<vtkStaticCellLocator>::New();
      this->locator[s]->SetDataSet(this->surface[s]);
      this->locator[s]->BuildLocator();
    }
  }

  /// Closest point on surface s to x; returns the distance.
  double closest(int s, const double x[3], double q[3], vtkGenericCell* cell) const
  {
    vtkIdType cellId;
    int subId;
    double d2;
    this->locator[s]->FindClosestPoint(x, q, cell, cellId, subId, d2);
    return std::sqrt(d2);
  }

  /// 10th percentile of the distances from (a few thousand) vertices of each surface to the
  /// other surface.
  double thickness() const
  {
    std::vector<double> distances;
    vtkNew<vtkGenericCell> cell;
    for (int s = 0; s < 2; ++s)
    {
      const std::size_t stride = std::max<std::size_t>(1, this->vertices[s].size() / 4000);
      for (std::size_t k = 0; k < this->vertices[s].size(); k += stride)
      {
        double x[3], q[3];
        this->points->GetPoint(this->vertices[s][k], x);
        distances.push_back(this->closest(1 - s, x, q, cell));
      }
    }
    if (distances.empty())
    {
      return 0.0;
    }
    const std::size_t k = distances.size() / 10;
    std::nth_element(distances.begin(), distances.begin() + k, distances.end());
    return distances[k];
  }

  /// Interior seeds: on the segment from every vertex of M0 to its closest point on M1, the
  /// points at k/n, k = 1..n-1, n = max(3, round(length / h)), each moved by a deterministic
  /// pseudo-random offset of at most 5% of the layer spacing per coordinate (exactly collinear
  /// and cospherical seeds, e.g. along the diagonals of a cube in a cube, make TetGen 1.5.0
  /// fail an assertion).
  std::vector<double> seeds(double h) const
  {
    std::vector<double> out;
    vtkNew<vtkGenericCell> cell;
    std::uint64_t state = 0x2545f4914f6cdd1dULL;
    auto jitter = [&state]() {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      return static_cast<double>(state >> 11) * (2.0 / 9007199254740992.0) - 1.0; // [-1, 1)
    };
    for (vtkIdType v : this->vertices[0])
    {
      double x[3], q[3];
      this->points->GetPoint(v, x);
      const double d = this->closest(1, x, q, cell);
      const int n = std::max(3, std::min(1000, static_cast<int>(std::lround(d / h))));
      const double amplitude = 0.05 * d / n;
      for (int k = 1; k < n; ++k)
      {
        const double f = static_cast<double>(k) / n;
        for (int c = 0; c < 3; ++c)
        {
          out.push_back(x[c] + f * (q[c] - x[c]) + amplitude * jitter());
        }
      }
    }
    return out;
  }
};

/// Minimum dihedral angle (degrees) and maximum radius-edge ratio over the tets, threaded.
void tetQuality(const std::vector<double>& p, const std::vector<std::int64_t>& tets,
  double& minDihedral, double& maxRadiusEdge)
{
  const vtkIdType nTets = static_cast<vtkIdType>(tets.size() / 4);
  vtkSMPThreadLocal<double> tlMin(180.0);
  vtkSMPThreadLocal<double> tlMax(0.0);
  vtkSMPTools::For(0, nTets, [&](vtkIdType begin, vtkIdType end) {
    double& lmin = tlMin.Local();
    double& lmax = tlMax.Local();
    for (vtkIdType t = begin; t < end; ++t)
    {
      double xs[4][3];
      double* x[4];
      for (int k = 0; k < 4; ++k)
      {
        x[k] = xs[k];
        std::copy_n(&p[3 * tets[4 * t + k]], 3, xs[k]);
      }
      // Outward-independent face normals: face k is opposite vertex k.
      double nrm[4][3];
      for (int k = 0; k < 4; ++k)
      {
        const double* a = x[(k + 1) % 4];
        const double* b = x[(k + 2) % 4];
        const double* c = x[(k + 3) % 4];
        const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        vtkMath::Cross(u, v, nrm[k]);
        // Point the normal away from the opposite vertex.
        const double w[3] = { x[k][0] - a[0], x[k][1] - a[1], x[k][2] - a[2] };
        if (vtkMath::Dot(nrm[k], w) > 0)
        {
          nrm[k][0] = -nrm[k][0];
          nrm[k][1] = -nrm[k][1];
          nrm[k][2] = -nrm[k][2];
        }
        vtkMath::Normalize(nrm[k]);
      }
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          const double c = std::max(-1.0, std::min(1.0, -vtkMath::Dot(nrm[i], nrm[j])));
          lmin = std::min(lmin, vtkMath::DegreesFromRadians(std::acos(c)));
        }
      }
      double center[3];
      const double r2 = vtkTetra::Circumsphere(x[0], x[1], x[2], x[3], center);
      double shortest2 = std::numeric_limits<double>::max();
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          shortest2 = std::min(shortest2, vtkMath::Distance2BetweenPoints(x[i], x[j]));
        }
      }
      if (shortest2 > 0)
      {
        lmax = std::max(lmax, std::sqrt(r2 / shortest2));
      }
    }
  });
  minDihedral = 180.0;
  maxRadiusEdge = 0.0;
  for (double v : tlMin)
  {
    minDihedral = std::min(minDihedral, v);
  }
  for (double v : tlMax)
  {
    maxRadiusEdge = std::max(maxRadiusEdge, v);
  }
}

void addFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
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

//------------------------------------------------------------------------------
int vtkShellTetMesher::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("No input polydata: connect the output of OffsetShell.");
    return 0;
  }

  // Phase 1: validate.
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input is empty: give both shell boundaries (the output of OffsetShell).");
    return 0;
  }
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  std::string why;
  if (!hexshell::polyDataToTriangles(input, xyz, tris, why))
  {
    vtkErrorMacro("The input is not a triangle surface: " << why << ".");
    return 0;
  }
  vtkDataArray* boundary = input->GetCellData()->GetArray("ShellBoundary");
  if (!boundary)
  {
    vtkErrorMacro("The input has no cell array ShellBoundary (0 = M0, 1 = M1): give the output "
                  "of OffsetShell, or label the triangles of both surfaces.");
    return 0;
  }
  if (boundary->GetNumberOfComponents() != 1 ||
    boundary->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    vtkErrorMacro("The cell array ShellBoundary must have one component and one value per "
                  "cell (found "
      << boundary->GetNumberOfComponents() << " components, " << boundary->GetNumberOfTuples()
      << " tuples, type " << boundary->GetDataTypeAsString() << ").");
    return 0;
  }
  for (double v : xyz)
  {
    if (!std::isfinite(v))
    {
      vtkErrorMacro("The input has NaN or infinite coordinates: repair the surfaces.");
      return 0;
    }
  }
  std::vector<int> labels(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const double v = boundary->GetTuple1(static_cast<vtkIdType>(t));
    if (v != 0.0 && v != 1.0)
    {
      vtkErrorMacro("Triangle " << t << " has ShellBoundary " << v
                                << "; only 0 (M0) and 1 (M1) are valid.");
      return 0;
    }
    labels[t] = static_cast<int>(v);
  }
  const auto nM0 = std::count(labels.begin(), labels.end(), 0);
  const auto nM1 = std::count(labels.begin(), labels.end(), 1);
  if (nM0 == 0 || nM1 == 0)
  {
    vtkErrorMacro("Only one shell boundary is present ("
      << nM0 << " triangles with ShellBoundary 0, " << nM1
      << " with 1): give both M0 and M1, e.g. the output of OffsetShell.");
    return 0;
  }
  this->UpdateProgress(0.02);

  // Phase 2: the edge length and the volume bound.
  const ShellSurfaces surfaces(xyz, tris, labels);
  const double thickness = surfaces.thickness();
  double h = this->TargetEdgeLength;
  if (h <= 0.0)
  {
    if (!(thickness > 0.0))
    {
      vtkErrorMacro("M0 and M1 touch (estimated thickness 0): the surfaces must be disjoint.");
      return 0;
    }
    h = thickness / 3.0;
  }
  this->UpdateProgress(0.05);

  // Phase 3: TetGen.
  hexshell::ShellTetMeshParams params;
  params.maxVolume = h * h * h / (6.0 * std::sqrt(2.0));
  params.radiusEdgeRatio = this->RadiusEdgeRatio;
  params.preserveBoundary = this->PreserveBoundary;
  if (this->InteriorSeeds)
  {
    params.interiorPoints = surfaces.seeds(h);
  }
  auto progress = [this](double f, const char* phase) {
    this->SetProgressText(phase);
    this->UpdateProgress(0.05 + 0.85 * f);
  };
  const hexshell::ShellTetMeshResult r = hexshell::meshShell(xyz, tris, labels, params, progress);
  this->SetProgressText(nullptr);
  if (!r.ok())
  {
    vtkErrorMacro("Tet meshing of the shell failed: " << r.message << ".");
    return 0;
  }
  if (!r.seedFailure.empty())
  {
    vtkWarningMacro("TetGen failed with the interior seeds (" << r.seedFailure
                                                               << "); the shell was meshed "
                                                                  "without them, so fewer than "
                                                                  "three tets may lie across it.");
  }
  vtkDebugMacro("TetGen " << r.switches << ": " << r.tets.size() / 4 << " tets, " << r.holes
                          << " cavities removed, " << r.seedPoints << " seeds ("
                          << r.seedPointsDropped << " outside), " << r.initialSameBoundaryTets
                          << " same-boundary tets split with " << r.insertedPoints
                          << " points");

  // Phase 4: the output grid.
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

  double minDihedral, maxRadiusEdge;
  tetQuality(r.points, r.tets, minDihedral, maxRadiusEdge);
  vtkFieldData* fd = output->GetFieldData();
  addFieldValue(fd, "MinimumDihedralAngle", minDihedral);
  addFieldValue(fd, "MaximumRadiusEdgeRatio", maxRadiusEdge);
  addFieldValue(fd, "TargetEdgeLength", h);
  addFieldValue(fd, "EstimatedThickness", thickness);
  vtkNew<vtkIntArray> seedsUsed;
  seedsUsed->SetName("InteriorSeedsUsed");
  seedsUsed->InsertNextValue(static_cast<int>(r.seedPoints - r.seedPointsDropped));
  fd->AddArray(seedsUsed);
  vtkNew<vtkIntArray> steiner;
  steiner->SetName("SteinerPointsAdded");
  steiner->InsertNextValue(static_cast<int>(r.insertedPoints));
  fd->AddArray(steiner);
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
}
