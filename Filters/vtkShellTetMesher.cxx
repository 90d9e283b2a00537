// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellTetMesher.h"

#include "HexShellData.h"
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
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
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

  /// Angle-weighted normal of every vertex of M0 (indexed by point id; zero elsewhere), in the
  /// orientation of M0's triangles.
  std::vector<double> m0Normals(const std::vector<hexshell::Triangle>& tris,
    const std::vector<int>& labels) const
  {
    std::vector<double> n(3 * static_cast<std::size_t>(this->points->GetNumberOfPoints()), 0.0);
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
      if (labels[t] != 0)
      {
        continue;
      }
      double x[3][3];
      for (int k = 0; k < 3; ++k)
      {
        this->points->GetPoint(tris[t][k], x[k]);
      }
      double e1[3], e2[3], fn[3];
      vtkMath::Subtract(x[1], x[0], e1);
      vtkMath::Subtract(x[2], x[0], e2);
      vtkMath::Cross(e1, e2, fn);
      if (vtkMath::Normalize(fn) <= 0.0)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        double a[3], b[3];
        vtkMath::Subtract(x[(k + 1) % 3], x[k], a);
        vtkMath::Subtract(x[(k + 2) % 3], x[k], b);
        const double angle = vtkMath::AngleBetweenVectors(a, b);
        for (int c = 0; c < 3; ++c)
        {
          n[3 * tris[t][k] + c] += angle * fn[c];
        }
      }
    }
    for (vtkIdType v : this->vertices[0])
    {
      vtkMath::Normalize(&n[3 * v]);
    }
    return n;
  }

  /**
   * Where a column of seeds from the point x of M0 ends on M1. The integral curve from x leaves
   * along grad f, normal to M0, so the column follows the normal n (a vertex's angle-weighted
   * normal), turned toward M1, up to its first hit on M1. The closest
   * point of M1 is a poor guide where M0 is convex and curved (an ear's rim): all of M1 above a
   * vertex's normal cone is at about the same distance, the locator returns any of it, possibly
   * far off the normal, and the curve then leaves through tets with no seed.
   * Falls back to the closest point q when the normal ray misses M1 within 3 |q - x| or meets
   * M0 first (a warped vertex star, a thin part).
   */
  void seedColumn(const double x[3], const double* normal, double end[3], vtkGenericCell* cell) const
  {
    const double d = this->closest(1, x, end, cell);
    double dir[3] = { normal[0], normal[1], normal[2] };
    double toward[3];
    vtkMath::Subtract(end, x, toward);
    const double side = vtkMath::Dot(dir, toward);
    if (!(d > 0.0) || side == 0.0 || vtkMath::Norm(dir) < 0.5)
    {
      return;
    }
    if (side < 0.0)
    {
      vtkMath::MultiplyScalar(dir, -1.0);
    }
    double a[3], b[3], hit[3], pc[3], t;
    int sub;
    vtkIdType cellId;
    for (int c = 0; c < 3; ++c)
    {
      a[c] = x[c] + 1e-3 * d * dir[c];
      b[c] = x[c] + 3.0 * d * dir[c];
    }
    if (!this->locator[1]->IntersectWithLine(a, b, 0.0, t, hit, pc, sub, cellId, cell))
    {
      return;
    }
    double m0hit[3];
    if (this->locator[0]->IntersectWithLine(a, hit, 0.0, t, m0hit, pc, sub, cellId, cell))
    {
      return;
    }
    std::copy_n(hit, 3, end);
  }

  /**
   * Interior seeds, in columns across the shell from the vertices of M0 to M1 (seedColumn()).
   * A vertex whose column has length l gets one unless a vertex already given one lies within
   * r = min(0.35 l, h) of it (h = TargetEdgeLength; 0 = automatic, no bound), so the columns
   * stand about a third of the local thickness apart: where M0's triangles are small against
   * the thickness only some vertices get one, where they are large every vertex does. On a
   * column, the points at k/n, k = 1..n-1, n = max(3, round(l / h)) (n = 3 when automatic),
   * each moved by a deterministic pseudo-random offset of at most 5 percent of the layer
   * spacing per coordinate (exactly collinear and cospherical seeds, e.g. along the diagonals
   * of a cube in a cube, make TetGen 1.5.0 fail an assertion). Where M0's triangles are large against the thickness, the tet made of a
   * triangle and an M1 vertex over its middle has a circumsphere that misses the columns'
   * seeds, so the Delaunay mesh keeps it: Core/ShellTetMesh splits those tets afterwards.
   * Returns the seeds; `medianLength` receives the median column length.
   */
  std::vector<double> seeds(double h, const std::vector<double>& normals, double& medianLength) const
  {
    // Why 0.35: a vertex v left without a column, under a small M1 triangle at height l, makes
    // with it a tet whose circumsphere (centre at about l/2 above v, radius about l/2) holds a
    // seed at height l/3 or 2l/3 only if that seed's column stands within 0.47 l of v; 0.35
    // keeps a margin below that bound.
    constexpr double kSpacing = 0.35;
    struct Column
    {
      double x[3];
      double q[3];
      double length;
    };
    std::vector<Column> columns;
    vtkNew<vtkGenericCell> cell;
    for (vtkIdType v : this->vertices[0])
    {
      Column c;
      this->points->GetPoint(v, c.x);
      this->seedColumn(c.x, &normals[3 * v], c.q, cell);
      c.length = std::sqrt(vtkMath::Distance2BetweenPoints(c.x, c.q));
      columns.push_back(c);
    }
    std::vector<double> lengths;
    for (const Column& c : columns)
    {
      lengths.push_back(c.length);
    }
    medianLength = 0.0;
    if (lengths.empty())
    {
      return {};
    }
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    medianLength = lengths[lengths.size() / 2];
    if (!(medianLength > 0.0))
    {
      return {};
    }

    // Greedy thinning on a hash grid of cell size a third of the median length.
    const double cellSize = medianLength / 3.0;
    auto key = [cellSize](const double x[3], int i) {
      return static_cast<std::int64_t>(std::floor(x[i] / cellSize));
    };
    struct KeyHash
    {
      std::size_t operator()(const std::array<std::int64_t, 3>& k) const
      {
        return static_cast<std::size_t>(
          (k[0] * 73856093LL) ^ (k[1] * 19349663LL) ^ (k[2] * 83492791LL));
      }
    };
    std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::size_t>, KeyHash> grid;
    std::vector<double> out;
    std::uint64_t state = 0x2545f4914f6cdd1dULL;
    auto jitter = [&state]() {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      return static_cast<double>(state >> 11) * (2.0 / 9007199254740992.0) - 1.0; // [-1, 1)
    };
    for (std::size_t i = 0; i < columns.size(); ++i)
    {
      const Column& c = columns[i];
      if (!(c.length > 0.0))
      {
        continue;
      }
      // (At most the median length, so that a long column looks at a few grid cells only.)
      const double r =
        std::min(h > 0.0 ? std::min(kSpacing * c.length, h) : kSpacing * c.length, medianLength);
      const int reach = static_cast<int>(std::ceil(r / cellSize));
      const std::int64_t k0 = key(c.x, 0), k1 = key(c.x, 1), k2 = key(c.x, 2);
      bool near = false;
      for (std::int64_t a = k0 - reach; a <= k0 + reach && !near; ++a)
      {
        for (std::int64_t b = k1 - reach; b <= k1 + reach && !near; ++b)
        {
          for (std::int64_t z = k2 - reach; z <= k2 + reach && !near; ++z)
          {
            const auto it = grid.find({ a, b, z });
            if (it == grid.end())
            {
              continue;
            }
            for (std::size_t j : it->second)
            {
              if (vtkMath::Distance2BetweenPoints(c.x, columns[j].x) < r * r)
              {
                near = true;
                break;
              }
            }
          }
        }
      }
      if (near)
      {
        continue;
      }
      grid[{ k0, k1, k2 }].push_back(i);
      const int n = h > 0.0 ? std::max(3, std::min(1000, static_cast<int>(std::lround(c.length / h))))
                            : 3;
      const double amplitude = 0.05 * c.length / n;
      for (int k = 1; k < n; ++k)
      {
        const double f = static_cast<double>(k) / n;
        for (int j = 0; j < 3; ++j)
        {
          out.push_back(c.x[j] + f * (c.q[j] - c.x[j]) + amplitude * jitter());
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
    params.interiorPoints =
      surfaces.seeds(target, surfaces.m0Normals(shell.tris, shell.labels), medianColumn);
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
  tetQuality(r.points, r.tets, minDihedral, maxRadiusEdge);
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
}
}

//------------------------------------------------------------------------------
int vtkShellTetMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return hexshell::runRequest(this, outputVector, this->NumberOfThreads,
    [&]() { return this->ExecuteRequest(inputVector, outputVector); });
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
  const double thickness = surfaces.thickness();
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
