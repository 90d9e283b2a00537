// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellHexSweep.h"

#include "HexShellData.h"
#include "HexShellParallel.h"
#include "HexShellHexQuality.h"
#include "sweep/HexSweep.h"
#include "sweep/HexUntangle.h"
#include "sweep/SweepDiagnosis.h"
#include "tracing/ShellTracer.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkShellHexSweep);

vtkShellHexSweep::vtkShellHexSweep()
{
  this->SetNumberOfInputPorts(2);
}

int vtkShellHexSweep::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

// The working data of one RequestData, phase by phase.
struct vtkShellHexSweep::Sweep
{
  vtkUnstructuredGrid* tets = nullptr;
  vtkPolyData* quadMesh = nullptr;
  hexshell::LevelsResult levels;
  int L = 0, nlev = 0; // layers, levels (L + 1)
  vtkIdType nt = 0;    // tets
  double diag = 0;     // the tet mesh's bounding-box diagonal

  hexshell::ShellTracer tracer;
  std::vector<double> xyz;         // the tet mesh's points
  std::vector<std::int64_t> m0Ids; // M0's triangles, 3 tet-mesh point ids each
  vtkNew<vtkStaticCellLocator> m0Locator;

  std::vector<vtkIdType> quadPoints; // the quad-mesh points that the quads use
  std::vector<std::int64_t> quads;   // 4 ids into quadPoints each
  vtkIdType nv = 0;                  // quad vertices
  std::int64_t nq = 0;               // quads
  std::vector<double> start;         // each quad vertex's closest point on M0
  std::vector<vtkIdType> startTri;   // ... and its M0 triangle

  std::vector<double> levelXyz; // nlev level points per quad vertex
  std::vector<std::int64_t> hexes;
  vtkIdType nh = 0;
  std::vector<double> hexXyz; // the hex vertices in the output's layout

  hexshell::UntangleResult untangled;
  vtkIdType outside = 0;  // interior hex vertices outside the tet mesh after the untangling
  hexshell::FarQuads far; // quads that do not follow M0

  const double* levelPoint(std::int64_t v, int k) const
  {
    return &levelXyz[3 * (static_cast<std::size_t>(v) * nlev + k)];
  }
  hexshell::SweptMeshView view() const
  {
    hexshell::SweptMeshView m;
    m.points = &hexXyz;
    m.hexes = &hexes;
    m.quads = &quads;
    m.numberOfQuadVertices = nv;
    m.numberOfLayers = L;
    return m;
  }
};

int vtkShellHexSweep::RequestData(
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

int vtkShellHexSweep::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Sweep s;
  s.tets = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  s.quadMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  // With the quads on M1, the sweep runs on a copy of the field turned upside down (f -> 1 - f),
  // so that every phase below starts on the quads' boundary.
  vtkNew<vtkUnstructuredGrid> reversed;
  if (this->QuadSurface == QUAD_SURFACE_M1 && s.tets && hexshell::reverseShellField(s.tets, reversed))
  {
    s.tets = reversed;
  }

  // Phase 1: validate the inputs and the levels; the quad mesh as readers give it, coincident
  // points merged (its order kept, so that QuadId refers to the user's quads).
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; s.quadMesh && s.quadMesh->GetNumberOfPolys() > 0 &&
    !prepared.prepare(s.quadMesh, why, { "Input 1 (the quad mesh of M0)", false, false, false }))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  s.quadMesh = prepared.surface() ? prepared.surface() : s.quadMesh;
  if (!this->CheckInputs(s))
  {
    return 0;
  }
  // Phase 2: the tracer (tracing/ShellTracer.h) over the tet mesh, and M0's triangles.
  if (!this->BuildTracer(s))
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  // Phase 3: the quads and their vertices' start points on M0.
  if (!this->CollectQuads(s) || !this->LocateQuadVertices(s))
  {
    return 0;
  }
  this->UpdateProgress(0.2);
  // Phase 4: the level points of every quad vertex's integral curve.
  if (!this->TraceLevelPoints(s))
  {
    return 0;
  }
  // Phase 5: the hexes, layer by layer.
  this->BuildHexes(s);
  this->UpdateProgress(0.85);
  // Phase 6: the untangling.
  if (this->Untangle && !this->UntangleSweep(s))
  {
    return 0;
  }
  this->UpdateProgress(0.9);
  // Phase 7: the output grid and its arrays.
  this->FillOutput(s, output);
  this->AddDomainCoordinates(s, output);
  if (this->QuadSurface == QUAD_SURFACE_M1)
  {
    this->ReverseLevels(s, output);
  }
  this->UpdateProgress(0.95);
  if (!this->QualitySummary)
  {
    this->UpdateProgress(1.0);
    return 1;
  }
  // Phase 8: the quality summary and the sweep's counts.
  const hexshell::HexQualitySummary q = hexshell::hexQuality(output);
  hexshell::addHexQualityFieldData(output->GetFieldData(), q);
  this->CountFarQuads(s);
  this->AddSweepFieldData(s, output, q.inverted);
  // Phase 9: the likely cause of inverted hexes (sweep/SweepDiagnosis.h).
  if (q.inverted)
  {
    vtkWarningMacro(<< q.inverted << " of " << s.nh
                    << " hexes are inverted (scaled Jacobian <= 0, min " << q.scaledJacobian[0]
                    << "): "
                    << hexshell::invertedHexesCause(
                         s.view(), s.far, this->Untangle ? &s.untangled : nullptr, q.inverted)
                    << ".");
  }
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkShellHexSweep::CheckInputs(Sweep& s)
{
  s.levels = hexshell::sweepLevels(this->NumberOfLayers,
    static_cast<hexshell::LayerSpacing>(this->LayerSpacing), this->FirstLayerThickness,
    this->GrowthRatio);
  if (!s.levels.ok())
  {
    vtkErrorMacro(<< s.levels.message);
    return false;
  }
  s.L = this->NumberOfLayers;
  s.nlev = s.L + 1;
  if (!s.tets || s.tets->GetNumberOfCells() == 0)
  {
    vtkErrorMacro(
      "Input 0 (the tet mesh) is empty or missing: connect ShellHarmonicField's output.");
    return false;
  }
  if (!s.quadMesh || s.quadMesh->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(
      "Input 1 (the quad mesh of M0) is empty or missing: connect PolycubeQuadMesh's output.");
    return false;
  }
  s.nt = s.tets->GetNumberOfCells();
  return true;
}

bool vtkShellHexSweep::BuildTracer(Sweep& s)
{
  std::string why;
  if (!hexshell::buildShellTracer(s.tets, s.tracer, why, &s.xyz))
  {
    vtkErrorMacro("Input 0 (the tet mesh): " << why);
    return false;
  }
  // M0 = the tet mesh's boundary faces on M0, for the closest-point queries.
  vtkNew<vtkCellArray> m0Tris;
  hexshell::tracerBoundaryTriangles(s.tracer, s.nt, 2, s.m0Ids, m0Tris);
  if (m0Tris->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The tet mesh has no boundary face on M0 (ShellBoundary 0 / HarmonicField 0): "
                  "give the output of ShellHarmonicField on a ShellTetMesh.");
    return false;
  }
  vtkNew<vtkPolyData> m0;
  m0->SetPoints(s.tets->GetPoints());
  m0->SetPolys(m0Tris);
  s.m0Locator->SetDataSet(m0);
  s.m0Locator->BuildLocator();
  double bounds[6];
  s.tets->GetBounds(bounds);
  s.diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  return true;
}

bool vtkShellHexSweep::CollectQuads(Sweep& s)
{
  // The quads over the quad-mesh points they use (unused points are dropped).
  std::vector<vtkIdType> compact(s.quadMesh->GetNumberOfPoints(), -1);
  auto it = vtk::TakeSmartPointer(s.quadMesh->GetPolys()->NewIterator());
  vtkIdType index = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 4)
    {
      vtkErrorMacro("Input 1 has a polygon of "
        << n << " points (polygon " << index
        << "): give an all-quad mesh of M0 (PolycubeQuadMesh).");
      return false;
    }
    for (int k = 0; k < 4; ++k)
    {
      if (compact[ids[k]] < 0)
      {
        compact[ids[k]] = static_cast<vtkIdType>(s.quadPoints.size());
        s.quadPoints.push_back(ids[k]);
      }
      s.quads.push_back(compact[ids[k]]);
    }
  }
  if (s.quadMesh->GetNumberOfVerts() || s.quadMesh->GetNumberOfLines() ||
    s.quadMesh->GetNumberOfStrips())
  {
    vtkWarningMacro("Input 1 has vertex, line or strip cells besides its quads: they are ignored.");
  }
  s.nv = static_cast<vtkIdType>(s.quadPoints.size());
  s.nq = static_cast<std::int64_t>(s.quads.size() / 4);
  return true;
}

bool vtkShellHexSweep::LocateQuadVertices(Sweep& s)
{
  const vtkIdType nv = s.nv;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    double x[3];
    s.quadMesh->GetPoint(s.quadPoints[v], x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro("Quad-mesh point " << s.quadPoints[v] << " has a non-finite coordinate.");
      return false;
    }
  }
  // The closest points on M0 in parallel (the locator's queries with a cell of their own are
  // thread-safe), then the count of far ones.
  s.start.resize(3 * static_cast<std::size_t>(nv));
  s.startTri.resize(nv);
  std::vector<double> distance(nv, 0.0);
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  hexshell::smpForInBlocks(nv,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkGenericCell* cell = cells.Local();
      for (vtkIdType v = begin; v < end; ++v)
      {
        double x[3], d2 = 0;
        s.quadMesh->GetPoint(s.quadPoints[v], x);
        vtkIdType cellId = -1;
        int subId = 0;
        s.m0Locator->FindClosestPoint(x, &s.start[3 * v], cell, cellId, subId, d2);
        s.startTri[v] = cellId;
        distance[v] = cellId < 0 ? std::numeric_limits<double>::infinity() : std::sqrt(d2);
      }
    });
  const double maxDistance = this->MaximumDistance * s.diag;
  vtkIdType farCount = 0, farExample = -1;
  double farthest = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    if (distance[v] > maxDistance)
    {
      ++farCount;
      if (distance[v] > farthest)
      {
        farthest = distance[v];
        farExample = s.quadPoints[v];
      }
    }
  }
  if (farCount)
  {
    vtkErrorMacro(
      << farCount << " of " << nv << " quad-mesh vertices lie farther than MaximumDistance ("
      << maxDistance << " = " << this->MaximumDistance << " x diagonal) from M0 (worst: point "
      << farExample << " at " << farthest
      << "): the quad mesh is not a mesh of this shell's M0. Mesh M0 itself (PolycubeQuadMesh "
         "on the same surface), or raise MaximumDistance if the offset is intended.");
    return false;
  }
  return true;
}

bool vtkShellHexSweep::TraceLevelPoints(Sweep& s)
{
  hexshell::TraceParams params;
  params.integrator = static_cast<hexshell::TracerIntegrator>(this->Integrator);
  params.stepLength = this->StepLength;
  params.maximumNumberOfSteps = this->MaximumNumberOfSteps;
  const vtkIdType nv = s.nv;
  const int nlev = s.nlev;
  s.levelXyz.resize(3 * static_cast<std::size_t>(nv) * nlev);
  std::vector<hexshell::LevelStatus> status(static_cast<std::size_t>(nv) * nlev);
  std::vector<signed char> reason(nv, 0);
  hexshell::smpForInBlocks(nv,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const std::int64_t* tri = &s.m0Ids[3 * s.startTri[v]];
        const hexshell::Termination t = s.tracer.levelPoints(&s.start[3 * v],
          hexshell::StartHint::triangle(tri[0], tri[1], tri[2]), s.levels.levels.data(), nlev,
          &s.levelXyz[3 * static_cast<std::size_t>(v) * nlev],
          &status[static_cast<std::size_t>(v) * nlev], params);
        reason[v] = static_cast<signed char>(t);
      }
    });
  this->UpdateProgress(0.8);
  vtkIdType failed = 0, example = -1, atSeed = 0, seedExample = -1;
  int counts[6] = { 0, 0, 0, 0, 0, 0 };
  for (vtkIdType v = 0; v < nv; ++v)
  {
    bool ok = true;
    for (int k = 1; k < nlev; ++k)
    {
      ok = ok && status[static_cast<std::size_t>(v) * nlev + k] == hexshell::LevelStatus::Ok;
    }
    if (!ok)
    {
      ++failed;
      example = example < 0 ? s.quadPoints[v] : example;
      ++counts[std::min(5, std::max(0, int(reason[v])))];
      // A curve that stagnated without leaving its seed: grad f vanishes there (to rounding).
      const double* end = s.levelPoint(v, nlev - 1);
      const double* seed = &s.start[3 * v];
      if (reason[v] == static_cast<signed char>(hexshell::Termination::Stagnated) && end[0] == seed[0] &&
        end[1] == seed[1] && end[2] == seed[2])
      {
        seedExample = seedExample < 0 ? v : seedExample;
        ++atSeed;
      }
    }
  }
  if (failed && atSeed == failed)
  {
    const double* x = &s.start[3 * seedExample];
    vtkErrorMacro(<< failed << " of " << nv
                  << " quad-vertex curves cannot start: the harmonic field is numerically zero at "
                     "their seeds on M0 (e.g. quad-mesh point "
                  << s.quadPoints[seedExample] << " at (" << x[0] << ", " << x[1] << ", " << x[2]
                  << ")). The other boundary M1 does not reach that part of the shell (a part of "
                     "the solid thinner, or parts closer, than twice the thickness), so no hex can "
                     "be swept there: use a smaller thickness or the other side, or give a second "
                     "surface that follows M0 there.");
    return false;
  }
  if (failed)
  {
    vtkErrorMacro(
      << failed << " of " << nv << " quad-vertex curves did not reach every level up to M1 (e.g. "
      << "quad-mesh point " << example << "; curves that left the mesh elsewhere: " << counts[3]
      << ", reached M0: " << counts[2] << ", step limit: " << counts[4]
      << ", stagnated: " << counts[5] << ", not traced: " << counts[0]
      << "). Refine the tet mesh, lower StepLength or raise MaximumNumberOfSteps, and check that "
         "the harmonic field has no interior extremum.");
    return false;
  }
  return true;
}

void vtkShellHexSweep::BuildHexes(Sweep& s)
{
  // Oriented by the quads' normals against the sweep direction (level 0 -> 1).
  const bool reverse = hexshell::quadsFaceAgainstSweep(
    s.quads, [&](std::int64_t v) { return s.levelPoint(v, 0); },
    [&](std::int64_t v) { return s.levelPoint(v, 1); });
  s.hexes = hexshell::layeredHexes(s.quads, s.nv, s.L, reverse);
  s.nh = static_cast<vtkIdType>(s.hexes.size() / 8);
  // Point v + k * nv = quad vertex v at level k.
  s.hexXyz.resize(3 * static_cast<std::size_t>(s.nv) * s.nlev);
  for (int k = 0; k < s.nlev; ++k)
  {
    for (vtkIdType v = 0; v < s.nv; ++v)
    {
      std::copy(s.levelPoint(v, k), s.levelPoint(v, k) + 3,
        &s.hexXyz[3 * static_cast<std::size_t>(v + k * s.nv)]);
    }
  }
}

namespace
{
// Each hex vertex's constraint and start triangle for the untangling: level 0 slides on M0
// (from its start triangle), level L on M1 (its M1 triangle, found near the point, which a
// curve may have reached short of M1: then snapped onto M1), the interior levels are free.
void slideConstraints(vtkIdType nv, int L, double diag, const std::vector<vtkIdType>& startTri,
  vtkStaticCellLocator* m1Locator, bool haveM1, std::vector<double>& hexXyz,
  std::vector<hexshell::VertexConstraint>& constraint, std::vector<std::int64_t>& triangle)
{
  constraint.assign(static_cast<std::size_t>(nv) * (L + 1), hexshell::VertexConstraint::Free);
  triangle.assign(static_cast<std::size_t>(nv) * (L + 1), -1);
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  hexshell::smpForInBlocks(nv,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkGenericCell* cell = cells.Local();
      for (vtkIdType v = begin; v < end; ++v)
      {
        constraint[v] = hexshell::VertexConstraint::OnM0;
        triangle[v] = startTri[v];
        const vtkIdType top = v + L * nv;
        constraint[top] = hexshell::VertexConstraint::Fixed;
        if (!haveM1)
        {
          continue;
        }
        double closest[3], d2 = 0;
        vtkIdType cellId = -1;
        int subId = 0;
        // The exit points lie on M1: a search within a small radius is enough (and faster).
        double* x = &hexXyz[3 * static_cast<std::size_t>(top)];
        if (!m1Locator->FindClosestPointWithinRadius(
              x, 1e-6 * diag, closest, cell, cellId, subId, d2))
        {
          // A curve can reach f = 1 on an interior face whose three vertices lie on M1 (a tet
          // that bridges a valley of M1), short of M1 itself: snap it onto M1, or it could
          // never slide there. vtkShellTetMesher splits such faces (RidgeFacesSplit); a tet
          // mesh from elsewhere may still have them.
          m1Locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
          if (cellId >= 0)
          {
            std::copy(closest, closest + 3, x);
          }
        }
        if (cellId >= 0)
        {
          constraint[top] = hexshell::VertexConstraint::OnM1;
          triangle[top] = cellId;
        }
      }
    });
}
}

bool vtkShellHexSweep::UntangleSweep(Sweep& s)
{
  // Where a quad is bent over a crease of M0 or squeezed next to a polycube corner, a hex over
  // it can fold although its curves are exact: the untangler (sweep/HexUntangle.h) moves its
  // vertices, sliding those on M0 and M1 along their surface.
  std::vector<std::int64_t> m1Ids;
  vtkNew<vtkCellArray> m1Tris;
  hexshell::tracerBoundaryTriangles(s.tracer, s.nt, 1, m1Ids, m1Tris);
  vtkNew<vtkPolyData> m1;
  m1->SetPoints(s.tets->GetPoints());
  m1->SetPolys(m1Tris);
  vtkNew<vtkStaticCellLocator> m1Locator;
  if (!m1Ids.empty())
  {
    m1Locator->SetDataSet(m1);
    m1Locator->BuildLocator();
  }
  std::vector<hexshell::VertexConstraint> constraint;
  std::vector<std::int64_t> triangle;
  slideConstraints(
    s.nv, s.L, s.diag, s.startTri, m1Locator, !m1Ids.empty(), s.hexXyz, constraint, triangle);
  const hexshell::SlideSurface s0(s.xyz.data(), s.m0Ids), s1(s.xyz.data(), m1Ids);
  // Interior vertices stay inside the shell (its tet mesh). Thread-safe (the untangler relaxes
  // the vertices of a wave in parallel): a cell per thread for vtkStaticCellLocator::FindCell.
  vtkNew<vtkStaticCellLocator> tetLocator;
  tetLocator->SetDataSet(s.tets);
  tetLocator->BuildLocator();
  vtkSMPThreadLocalObject<vtkGenericCell> tetCells;
  hexshell::UntangleParams up;
  up.insideShell = [&](const double* x)
  {
    int subId = 0;
    double pcoords[3], weights[4];
    return tetLocator->FindCell(
             const_cast<double*>(x), 0.0, tetCells.Local(), subId, pcoords, weights) >= 0;
  };
  up.parallelFor = hexshell::smpParallelFor();
  up.meanTarget = this->MeanQualityTarget;
  s.untangled = hexshell::untangleHexes(s.hexXyz, s.hexes, constraint, s0, s1, triangle, up);
  // The check (also of the curve points the untangling did not move).
  for (vtkIdType p = s.nv; p < s.L * s.nv; ++p)
  {
    if (!up.insideShell(&s.hexXyz[3 * static_cast<std::size_t>(p)]))
    {
      ++s.outside;
    }
  }
  if (!s.untangled.ok())
  {
    vtkErrorMacro("Untangling failed: " << s.untangled.message);
    return false;
  }
  return true;
}

void vtkShellHexSweep::FillOutput(const Sweep& s, vtkUnstructuredGrid* output)
{
  const vtkIdType nv = s.nv;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv * s.nlev);
  vtkNew<vtkDoubleArray> levelField;
  levelField->SetName("HarmonicField");
  levelField->SetNumberOfTuples(nv * s.nlev);
  for (int k = 0; k < s.nlev; ++k)
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      points->SetPoint(v + k * nv, &s.hexXyz[3 * static_cast<std::size_t>(v + k * nv)]);
      levelField->SetValue(v + k * nv, s.levels.levels[k]);
    }
  }
  vtkNew<vtkIntArray> layer, quadId;
  layer->SetName("Layer");
  quadId->SetName("QuadId");
  layer->SetNumberOfTuples(s.nh);
  quadId->SetNumberOfTuples(s.nh);
  for (vtkIdType h = 0; h < s.nh; ++h)
  {
    layer->SetValue(h, static_cast<int>(h / s.nq));
    quadId->SetValue(h, static_cast<int>(h % s.nq));
  }
  output->ShallowCopy(hexshell::hexGrid(points, s.hexes));
  output->GetPointData()->AddArray(levelField);
  output->GetCellData()->AddArray(layer);
  output->GetCellData()->AddArray(quadId);
}

void vtkShellHexSweep::CountFarQuads(Sweep& s)
{
  // A quad's centre farther from M0 than half its thickness (sweep/SweepDiagnosis.h). The
  // search is bounded: only whether the centre is within half a thickness matters (and, for
  // the message, how far up to two thicknesses); an unbounded search is slow off the surface.
  std::vector<double> ratios(s.nq, 0.0);
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  hexshell::smpForInBlocks(s.nq,
    [&](std::int64_t begin, std::int64_t end)
    {
      vtkGenericCell* cell = cells.Local();
      for (std::int64_t qd = begin; qd < end; ++qd)
      {
        const double *bottom[4], *top[4];
        for (int i = 0; i < 4; ++i)
        {
          bottom[i] = s.levelPoint(s.quads[4 * qd + i], 0);
          top[i] = s.levelPoint(s.quads[4 * qd + i], s.L);
        }
        double centre[3], thickness = 0, closest[3], d2 = 0;
        hexshell::quadCentreAndThickness(bottom, top, centre, thickness);
        vtkIdType cellId = -1;
        int subId = 0;
        if (thickness > 0)
        {
          ratios[qd] = s.m0Locator->FindClosestPointWithinRadius(
                         centre, 2 * thickness, closest, cell, cellId, subId, d2)
            ? std::sqrt(d2) / thickness
            : 2.0;
        }
      }
    });
  s.far = hexshell::countFarQuads(ratios);
}

void vtkShellHexSweep::AddSweepFieldData(
  const Sweep& s, vtkUnstructuredGrid* output, vtkIdType inverted)
{
  vtkFieldData* fd = output->GetFieldData();
  hexshell::setFieldId(fd, "QuadsFarFromM0", s.far.count);
  hexshell::setFieldId(fd, "UntangledVertices", s.untangled.movedVertices);
  hexshell::setFieldId(fd, "UntangledVerticesOutside", s.outside);
  hexshell::setFieldId(
    fd, "InvertedHexesBeforeUntangling", this->Untangle ? s.untangled.invertedBefore : inverted);
}

void vtkShellHexSweep::AddDomainCoordinates(const Sweep& s, vtkUnstructuredGrid* output)
{
  // Each hex vertex carries the domain position of its curve's foot: its quad vertex's.
  // (or its polycube coordinates, vtkPolycubeQuadMesher's lattice points on P0).
  vtkDataArray* given = s.quadMesh->GetPointData()->GetArray("DomainCoordinates");
  given = given ? given : s.quadMesh->GetPointData()->GetArray("PolycubeCoordinates");
  if (!given || given->GetNumberOfComponents() != 3)
  {
    return;
  }
  vtkNew<vtkDoubleArray> domain;
  domain->SetName("DomainCoordinates");
  domain->SetNumberOfComponents(3);
  domain->SetNumberOfTuples(s.nv * s.nlev);
  for (int k = 0; k < s.nlev; ++k)
  {
    for (vtkIdType v = 0; v < s.nv; ++v)
    {
      double x[3];
      given->GetTuple(s.quadPoints[v], x);
      domain->SetTuple(v + k * s.nv, x);
    }
  }
  output->GetPointData()->AddArray(domain);
}

void vtkShellHexSweep::ReverseLevels(const Sweep& s, vtkUnstructuredGrid* output)
{
  // The sweep ran on 1 - f: the levels back to f, the layers counted from M0.
  vtkDataArray* f = output->GetPointData()->GetArray("HarmonicField");
  for (vtkIdType i = 0; f && i < f->GetNumberOfTuples(); ++i)
  {
    f->SetComponent(i, 0, 1.0 - f->GetComponent(i, 0));
  }
  vtkDataArray* layer = output->GetCellData()->GetArray("Layer");
  for (vtkIdType h = 0; layer && h < s.nh; ++h)
  {
    layer->SetComponent(h, 0, s.L - 1 - layer->GetComponent(h, 0));
  }
  // Nodes 0-3 toward M0, as on a sweep from M0 (the exporters rely on it): the upper face
  // becomes the lower one, both reversed, so that the volume stays positive.
  vtkDataArray* conn = output->GetCells()->GetConnectivityArray();
  for (vtkIdType h = 0; h < s.nh && conn->GetNumberOfTuples() == 8 * s.nh; ++h)
  {
    double n[8];
    for (int i = 0; i < 8; ++i)
    {
      n[i] = conn->GetComponent(8 * h + i, 0);
    }
    const int order[8] = { 4, 7, 6, 5, 0, 3, 2, 1 };
    for (int i = 0; i < 8; ++i)
    {
      conn->SetComponent(8 * h + i, 0, n[order[i]]);
    }
  }
  output->GetCells()->Modified();
}

void vtkShellHexSweep::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLayers: " << this->NumberOfLayers << "\n";
  os << indent << "LayerSpacing: " << this->LayerSpacing << "\n";
  os << indent << "FirstLayerThickness: " << this->FirstLayerThickness << "\n";
  os << indent << "GrowthRatio: " << this->GrowthRatio << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "Integrator: " << this->Integrator << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "Untangle: " << (this->Untangle ? "On" : "Off") << "\n";
  os << indent << "MeanQualityTarget: " << this->MeanQualityTarget << "\n";
  os << indent << "QualitySummary: " << (this->QualitySummary ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "QuadSurface: " << (this->QuadSurface == QUAD_SURFACE_M1 ? "M1" : "M0") << "\n";
}
