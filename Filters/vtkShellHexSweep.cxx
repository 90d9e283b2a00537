// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShellHexSweep.h"

#include "HexShellHexQuality.h"
#include "HexShellData.h"
#include "sweep/HexSweep.h"
#include "tracing/ShellTracer.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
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
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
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

namespace
{
vtkDataArray* pointArray(vtkDataSet* ds, const char* name, int components)
{
  vtkDataArray* a = ds->GetPointData()->GetArray(name);
  return a && a->GetNumberOfComponents() == components &&
      a->GetNumberOfTuples() == ds->GetNumberOfPoints()
    ? a
    : nullptr;
}
}

int vtkShellHexSweep::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* tets = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPolyData* quadMesh = vtkPolyData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);

  // Phase 1: validate the inputs; the quad mesh as readers give it, coincident points merged.
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; quadMesh && quadMesh->GetNumberOfPolys() > 0 &&
    !prepared.prepare(quadMesh, why, { "Input 1 (the quad mesh of M0)", false, false, false }))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  quadMesh = prepared.surface() ? prepared.surface() : quadMesh;
  const hexshell::LevelsResult levels = hexshell::sweepLevels(this->NumberOfLayers,
    static_cast<hexshell::LayerSpacing>(this->LayerSpacing), this->FirstLayerThickness,
    this->GrowthRatio);
  if (!levels.ok())
  {
    vtkErrorMacro(<< levels.message);
    return 0;
  }
  const int L = this->NumberOfLayers;
  if (!tets || tets->GetNumberOfCells() == 0)
  {
    vtkErrorMacro(
      "Input 0 (the tet mesh) is empty or missing: connect ShellHarmonicField's output.");
    return 0;
  }
  if (!quadMesh || quadMesh->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(
      "Input 1 (the quad mesh of M0) is empty or missing: connect PolycubeQuadMesh's output.");
    return 0;
  }
  const vtkIdType nt = tets->GetNumberOfCells(), np = tets->GetNumberOfPoints();
  for (vtkIdType c = 0; c < nt; ++c)
  {
    if (tets->GetCellType(c) != VTK_TETRA)
    {
      vtkErrorMacro("Input 0 has a cell of VTK type "
        << tets->GetCellType(c) << " (cell " << c
        << "): a tet mesh (VTK_TETRA only) is expected, "
           "as ShellTetMesh gives it.");
      return 0;
    }
  }
  vtkDataArray* field = pointArray(tets, "HarmonicField", 1);
  vtkDataArray* vgrad = pointArray(tets, "HarmonicGradient", 3);
  if (!field || !vgrad)
  {
    vtkErrorMacro("Input 0 lacks point data " << (field ? "" : "'HarmonicField' (1 component) ")
                                              << (vgrad ? "" : "'HarmonicGradient' (3 components) ")
                                              << ": run ShellHarmonicField on the tet mesh first.");
    return 0;
  }
  vtkDataArray* cgrad = tets->GetCellData()->GetArray("HarmonicGradient");
  if (cgrad && (cgrad->GetNumberOfComponents() != 3 || cgrad->GetNumberOfTuples() != nt))
  {
    cgrad = nullptr;
  }
  vtkDataArray* boundary = pointArray(tets, "ShellBoundary", 1);

  // Phase 2: the tracer (Core/ShellTracer.h) over flat copies of the tet mesh.
  std::vector<double> xyz(3 * static_cast<std::size_t>(np)), f(np),
    vg(3 * static_cast<std::size_t>(np));
  std::vector<double> cg(cgrad ? 3 * static_cast<std::size_t>(nt) : 0);
  std::vector<int> sb(boundary ? np : 0);
  for (vtkIdType i = 0; i < np; ++i)
  {
    tets->GetPoint(i, &xyz[3 * i]);
    f[i] = field->GetTuple1(i);
    vgrad->GetTuple(i, &vg[3 * i]);
    if (boundary)
    {
      sb[i] = static_cast<int>(boundary->GetTuple1(i));
    }
  }
  std::vector<std::int64_t> conn(4 * static_cast<std::size_t>(nt));
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < nt; ++c)
    {
      tets->GetCellPoints(c, ids);
      for (int k = 0; k < 4; ++k)
      {
        conn[4 * c + k] = ids->GetId(k);
      }
      if (cgrad)
      {
        cgrad->GetTuple(c, &cg[3 * c]);
      }
    }
  }
  hexshell::TracerMesh tm;
  tm.points = xyz.data();
  tm.numberOfPoints = np;
  tm.tets = conn.data();
  tm.numberOfTets = nt;
  tm.field = f.data();
  tm.vertexGradient = vg.data();
  tm.cellGradient = cgrad ? cg.data() : nullptr;
  tm.boundary = boundary ? sb.data() : nullptr;
  hexshell::ShellTracer tracer;
  const hexshell::Result built = tracer.build(tm);
  if (!built.ok())
  {
    vtkErrorMacro("The tracer could not use the tet mesh: " << built.message);
    return 0;
  }
  this->UpdateProgress(0.1);

  // Phase 3: M0 = the tet mesh's boundary faces on M0; locate the quad vertices on it.
  vtkNew<vtkPolyData> m0;
  vtkNew<vtkCellArray> m0Tris;
  std::vector<std::int64_t> m0Ids; // 3 per triangle: tet-mesh point ids
  hexshell::tracerBoundaryTriangles(tracer, nt, 2, m0Ids, m0Tris);
  if (m0Tris->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The tet mesh has no boundary face on M0 (ShellBoundary 0 / HarmonicField 0): "
                  "give the output of ShellHarmonicField on a ShellTetMesh.");
    return 0;
  }
  m0->SetPoints(tets->GetPoints());
  m0->SetPolys(m0Tris);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(m0);
  locator->BuildLocator();

  // Quads, over the quad-mesh points they use (unused points are dropped).
  std::vector<vtkIdType> quadPoints;
  std::vector<vtkIdType> compact(quadMesh->GetNumberOfPoints(), -1);
  std::vector<std::int64_t> quads;
  {
    auto it = vtk::TakeSmartPointer(quadMesh->GetPolys()->NewIterator());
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
        return 0;
      }
      for (int k = 0; k < 4; ++k)
      {
        if (compact[ids[k]] < 0)
        {
          compact[ids[k]] = static_cast<vtkIdType>(quadPoints.size());
          quadPoints.push_back(ids[k]);
        }
        quads.push_back(compact[ids[k]]);
      }
    }
  }
  if (quadMesh->GetNumberOfVerts() || quadMesh->GetNumberOfLines() || quadMesh->GetNumberOfStrips())
  {
    vtkWarningMacro("Input 1 has vertex, line or strip cells besides its quads: they are ignored.");
  }
  const vtkIdType nv = static_cast<vtkIdType>(quadPoints.size());
  const std::int64_t nq = static_cast<std::int64_t>(quads.size() / 4);
  double bounds[6];
  tets->GetBounds(bounds);
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double maxDistance = this->MaximumDistance * diag;
  std::vector<double> start(3 * static_cast<std::size_t>(nv));
  std::vector<vtkIdType> startTri(nv);
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      double x[3];
      quadMesh->GetPoint(quadPoints[v], x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        vtkErrorMacro("Quad-mesh point " << quadPoints[v] << " has a non-finite coordinate.");
        return 0;
      }
    }
    // The closest points on M0 in parallel (the locator's queries with a cell of their own
    // are thread-safe), then the count of far ones.
    std::vector<double> distance(nv, 0.0);
    vtkSMPThreadLocalObject<vtkGenericCell> cells;
    vtkSMPTools::For(0, nv,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkGenericCell* cell = cells.Local();
        for (vtkIdType v = begin; v < end; ++v)
        {
          double x[3], d2 = 0;
          quadMesh->GetPoint(quadPoints[v], x);
          vtkIdType cellId = -1;
          int subId = 0;
          locator->FindClosestPoint(x, &start[3 * v], cell, cellId, subId, d2);
          startTri[v] = cellId;
          distance[v] = cellId < 0 ? std::numeric_limits<double>::infinity() : std::sqrt(d2);
        }
      });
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
          farExample = quadPoints[v];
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
      return 0;
    }
  }
  this->UpdateProgress(0.2);

  // Phase 4: the level points of every quad vertex's integral curve, in parallel.
  hexshell::TraceParams params;
  params.integrator = static_cast<hexshell::TracerIntegrator>(this->Integrator);
  params.stepLength = this->StepLength;
  params.maximumNumberOfSteps = this->MaximumNumberOfSteps;
  const int nlev = L + 1;
  std::vector<double> levelXyz(3 * static_cast<std::size_t>(nv) * nlev);
  std::vector<hexshell::LevelStatus> status(static_cast<std::size_t>(nv) * nlev);
  std::vector<signed char> reason(nv, 0);
  vtkSMPTools::For(0, nv,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const std::int64_t* tri = &m0Ids[3 * startTri[v]];
        const hexshell::Termination t =
          tracer.levelPoints(&start[3 * v], hexshell::StartHint::triangle(tri[0], tri[1], tri[2]),
            levels.levels.data(), nlev, &levelXyz[3 * static_cast<std::size_t>(v) * nlev],
            &status[static_cast<std::size_t>(v) * nlev], params);
        reason[v] = static_cast<signed char>(t);
      }
    });
  this->UpdateProgress(0.8);
  {
    vtkIdType failed = 0, example = -1;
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
        example = example < 0 ? quadPoints[v] : example;
        ++counts[std::min(5, std::max(0, int(reason[v])))];
      }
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
      return 0;
    }
  }

  // Phase 5: hexes. Orient by the quads' normals against the sweep direction (level 0 -> 1).
  auto levelPoint = [&](std::int64_t v, int k)
  { return &levelXyz[3 * (static_cast<std::size_t>(v) * nlev + k)]; };
  const bool reverse = hexshell::quadsFaceAgainstSweep(
    quads, [&](std::int64_t v) { return levelPoint(v, 0); },
    [&](std::int64_t v) { return levelPoint(v, 1); });
  const std::vector<std::int64_t> hexes = hexshell::layeredHexes(quads, nv, L, reverse);
  const vtkIdType nh = static_cast<vtkIdType>(hexes.size() / 8);

  // The hex vertices in the output's layout (point v + k * nv = quad vertex v at level k).
  std::vector<double> hexXyz(3 * static_cast<std::size_t>(nv) * nlev);
  for (int k = 0; k < nlev; ++k)
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      std::copy(
        levelPoint(v, k), levelPoint(v, k) + 3, &hexXyz[3 * static_cast<std::size_t>(v + k * nv)]);
    }
  }
  this->UpdateProgress(0.85);

  // Phase 5b: untangling. Where a quad is bent over a crease of M0 or squeezed next to a
  // polycube corner, a hex over it can fold although its curves are exact: the sweep cannot
  // represent it with these vertices. Gauss-Seidel moves (Core/HexSweep.h untangleHexes)
  // raise the worst scaled Jacobian: level-0 vertices slide on M0 and level-L vertices on M1
  // (every trial position is projected back onto the surface's triangles), interior ones
  // move within a ball of their curve point. The mesh's worst hex never gets worse.
  hexshell::UntangleResult untangled;
  vtkIdType outside = 0; // interior hex vertices outside the tet mesh after the untangling
  if (this->Untangle)
  {
    std::vector<std::int64_t> m1Ids;
    vtkNew<vtkCellArray> m1Tris;
    hexshell::tracerBoundaryTriangles(tracer, nt, 1, m1Ids, m1Tris);
    std::vector<hexshell::VertexConstraint> constraint(
      static_cast<std::size_t>(nv) * nlev, hexshell::VertexConstraint::Free);
    std::vector<std::int64_t> triangle(static_cast<std::size_t>(nv) * nlev, -1);
    vtkNew<vtkPolyData> m1;
    m1->SetPoints(tets->GetPoints());
    m1->SetPolys(m1Tris);
    vtkNew<vtkStaticCellLocator> m1Locator;
    if (!m1Ids.empty())
    {
      m1Locator->SetDataSet(m1);
      m1Locator->BuildLocator();
    }
    vtkSMPThreadLocalObject<vtkGenericCell> cells;
    vtkSMPTools::For(0, nv,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkGenericCell* cell = cells.Local();
        for (vtkIdType v = begin; v < end; ++v)
        {
          constraint[v] = hexshell::VertexConstraint::OnM0;
          triangle[v] = startTri[v];
          const vtkIdType top = v + L * nv;
          constraint[top] = hexshell::VertexConstraint::Fixed;
          if (m1Ids.empty())
          {
            continue;
          }
          double closest[3], d2 = 0;
          vtkIdType cellId = -1;
          int subId = 0;
          // The exit points lie on M1: a search within a small radius is enough (and much
          // faster).
          double* x = &hexXyz[3 * static_cast<std::size_t>(top)];
          if (!m1Locator->FindClosestPointWithinRadius(
                x, 1e-6 * diag, closest, cell, cellId, subId, d2))
          {
            // A curve can reach f = 1 on an interior face whose three vertices lie on M1 (a
            // tet that bridges a valley of M1), short of M1 itself: snap it onto M1, or it
            // could never slide there. vtkShellTetMesher splits such faces (RidgeFacesSplit;
            // fandisk +1% had 68 such points, up to 0.37 thicknesses short); a tet mesh from
            // elsewhere may still have them.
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
    const hexshell::SlideSurface s0(xyz.data(), m0Ids), s1(xyz.data(), m1Ids);
    // Interior vertices stay inside the shell (its tet mesh).
    vtkNew<vtkStaticCellLocator> tetLocator;
    tetLocator->SetDataSet(tets);
    tetLocator->BuildLocator();
    // Thread-safe (the untangler relaxes the vertices of one colour in parallel): a cell per
    // thread, vtkStaticCellLocator's FindCell with it.
    vtkSMPThreadLocalObject<vtkGenericCell> tetCells;
    hexshell::UntangleParams up;
    up.insideShell = [&](const double* x)
    {
      int subId = 0;
      double pcoords[3], weights[4];
      return tetLocator->FindCell(
               const_cast<double*>(x), 0.0, tetCells.Local(), subId, pcoords, weights) >= 0;
    };
    up.parallelFor = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body)
    { vtkSMPTools::For(0, n, [&body](std::int64_t b, std::int64_t e) { body(b, e); }); };
    untangled = hexshell::untangleHexes(hexXyz, hexes, constraint, s0, s1, triangle, up);
    // The check (also of the curve points the untangling did not move).
    for (vtkIdType p = nv; p < L * nv; ++p)
    {
      if (!up.insideShell(&hexXyz[3 * static_cast<std::size_t>(p)]))
      {
        ++outside;
      }
    }
    if (!untangled.ok())
    {
      vtkErrorMacro("Untangling failed: " << untangled.message);
      return 0;
    }
  }
  this->UpdateProgress(0.9);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv * nlev);
  vtkNew<vtkDoubleArray> levelField;
  levelField->SetName("HarmonicField");
  levelField->SetNumberOfTuples(nv * nlev);
  for (int k = 0; k < nlev; ++k)
  {
    for (vtkIdType v = 0; v < nv; ++v)
    {
      points->SetPoint(v + k * nv, &hexXyz[3 * static_cast<std::size_t>(v + k * nv)]);
      levelField->SetValue(v + k * nv, levels.levels[k]);
    }
  }
  vtkNew<vtkIntArray> layer, quadId;
  layer->SetName("Layer");
  quadId->SetName("QuadId");
  layer->SetNumberOfTuples(nh);
  quadId->SetNumberOfTuples(nh);
  for (vtkIdType h = 0; h < nh; ++h)
  {
    layer->SetValue(h, static_cast<int>(h / nq));
    quadId->SetValue(h, static_cast<int>(h % nq));
  }
  output->ShallowCopy(hexshell::hexGrid(points, hexes));
  output->GetPointData()->AddArray(levelField);
  output->GetCellData()->AddArray(layer);
  output->GetCellData()->AddArray(quadId);
  this->UpdateProgress(0.95);

  // Phase 6: the quality summary.
  const hexshell::HexQualitySummary q = hexshell::hexQuality(output);
  hexshell::addHexQualityFieldData(output->GetFieldData(), q);
  // Quads that do not follow M0: the bilinear quad's centre farther from M0 than half the
  // local shell thickness (a quad mesh too coarse for M0 there, e.g. where a polycube map
  // squeezes a feature into a few lattice cells); the hexes over them fold or lose volume.
  vtkIdType farQuads = 0, worstQuad = -1;
  double worstRatio = 0;
  {
    std::vector<double> ratios(nq, 0.0);
    vtkSMPThreadLocalObject<vtkGenericCell> cells;
    vtkSMPTools::For(0, nq,
      [&](std::int64_t begin, std::int64_t end)
      {
        vtkGenericCell* cell = cells.Local();
        for (std::int64_t qd = begin; qd < end; ++qd)
        {
          double centre[3] = { 0, 0, 0 }, thickness = 0;
          for (int i = 0; i < 4; ++i)
          {
            const double* a = levelPoint(quads[4 * qd + i], 0);
            const double* b = levelPoint(quads[4 * qd + i], L);
            for (int c = 0; c < 3; ++c)
            {
              centre[c] += a[c] / 4;
            }
            thickness += std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                           (b[2] - a[2]) * (b[2] - a[2])) /
              4;
          }
          double closest[3], d2 = 0;
          vtkIdType cellId = -1;
          int subId = 0;
          // Bounded: only whether the centre is within half a thickness matters (and, for the
          // message, how far up to two thicknesses); an unbounded search is slow off the
          // surface.
          if (thickness > 0)
          {
            ratios[qd] = locator->FindClosestPointWithinRadius(
                           centre, 2 * thickness, closest, cell, cellId, subId, d2)
              ? std::sqrt(d2) / thickness
              : 2.0;
          }
        }
      });
    for (std::int64_t qd = 0; qd < nq; ++qd)
    {
      if (ratios[qd] > 0.5)
      {
        ++farQuads;
      }
      if (ratios[qd] > worstRatio)
      {
        worstRatio = ratios[qd];
        worstQuad = static_cast<vtkIdType>(qd);
      }
    }
  }
  {
    vtkNew<vtkIdTypeArray> far;
    far->SetName("QuadsFarFromM0");
    far->InsertNextValue(farQuads);
    output->GetFieldData()->AddArray(far);
    vtkNew<vtkIdTypeArray> moved, before;
    moved->SetName("UntangledVertices");
    moved->InsertNextValue(untangled.movedVertices);
    output->GetFieldData()->AddArray(moved);
    vtkNew<vtkIdTypeArray> outsideArray;
    outsideArray->SetName("UntangledVerticesOutside");
    outsideArray->InsertNextValue(outside);
    output->GetFieldData()->AddArray(outsideArray);
    before->SetName("InvertedHexesBeforeUntangling");
    before->InsertNextValue(this->Untangle ? untangled.invertedBefore : q.inverted);
    output->GetFieldData()->AddArray(before);
  }
  if (q.inverted)
  {
    std::ostringstream why;
    // Where the quads follow M0: curves much longer than the typical one under the inverted
    // hexes mean that the shell fills a crevice of M0 narrower than twice the thickness there
    // (the skull at +1%: up to 4.8-6.5 times the median curve, widening sixfold toward M1), which
    // no quad mesh mends.
    bool crevices = false;
    if (!farQuads)
    {
      std::vector<double> chord(static_cast<std::size_t>(nv));
      for (vtkIdType v = 0; v < nv; ++v)
      {
        const double* a = &hexXyz[3 * static_cast<std::size_t>(v)];
        const double* b = &hexXyz[3 * static_cast<std::size_t>(v + L * nv)];
        chord[v] = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
          (b[2] - a[2]) * (b[2] - a[2]));
      }
      std::vector<double> sorted(chord);
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double median = sorted.empty() ? 0 : sorted[sorted.size() / 2];
      double longest = 0;
      for (vtkIdType h = 0; h < nh && median > 0; ++h)
      {
        const double* c[8];
        for (int i = 0; i < 8; ++i)
        {
          c[i] = &hexXyz[3 * static_cast<std::size_t>(hexes[8 * h + i])];
        }
        if (hexshell::hexScaledJacobian(c) <= 0)
        {
          for (int i = 0; i < 4; ++i)
          {
            longest = std::max(longest, chord[quads[4 * (h % nq) + i]] / median);
          }
        }
      }
      crevices = longest >= 2;
      if (crevices)
      {
        why << "the curves under them are up to " << std::setprecision(3) << longest
            << " times as long as the median curve: the shell is much thicker there than "
               "elsewhere, typically where it fills a crevice of M0 narrower than twice its "
               "thickness (a smaller thickness would avoid them)";
      }
    }
    if (farQuads)
    {
      why << farQuads
          << " quads do not follow M0 (their centres lie farther from M0 than half the shell's "
          << "thickness; worst: quad " << worstQuad << ", "
          << (worstRatio >= 2 ? "2 or more" : std::to_string(worstRatio))
          << " thicknesses): the quad mesh is too coarse for M0 there (a polycube map that "
             "squeezes a "
             "feature, or a feature thinner than the quads); give a finer or better quad mesh";
    }
    else if (!crevices)
    {
      why << "the quad mesh folds or the curves were traced too coarsely (lower StepLength)";
    }
    if (this->Untangle)
    {
      why << " (the untangling moved " << untangled.movedVertices << " vertices and left "
          << q.inverted << " of " << untangled.invertedBefore
          << " inverted: a layer of hexes over these quads cannot be untangled "
          << "with the vertices on M0 and M1)";
    }
    vtkWarningMacro(<< q.inverted << " of " << nh
                    << " hexes are inverted (scaled Jacobian <= 0, min " << q.scaledJacobian[0]
                    << "): " << why.str() << ".");
  }
  this->UpdateProgress(1.0);
  return 1;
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
}
