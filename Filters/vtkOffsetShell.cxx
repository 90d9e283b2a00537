// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOffsetShell.h"

#include "offset/CleanCoarsening.h"
#include "offset/EdgeCollapse.h"
#include "offset/LocalThickness.h"
#include "offset/MergePoints.h"
#include "HexShellData.h"
#include "offset/DistanceOracle.h"
#include "offset/OffsetGeometry.h"
#include "offset/TriangleIntersection.h"
#include "common/SurfaceCheck.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>

vtkStandardNewMacro(vtkOffsetShell);

namespace
{
// HEXSHELL_OFFSET_TIMING=1 prints the time of each phase to stderr (for tuning).
struct PhaseTimer
{
  bool on = std::getenv("HEXSHELL_OFFSET_TIMING") != nullptr;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void mark(const char* what)
  {
    if (on)
    {
      const auto t1 = std::chrono::steady_clock::now();
      std::cerr << "  [offset] " << what << ": " << std::chrono::duration<double>(t1 - t0).count() << " s\n";
      t0 = t1;
    }
  }
};
}

namespace
{
using hexshell::Triangle;
using Surface = hexshell::TriangleSurface;
using hexshell::DistanceOracle;
using hexshell::TriangleBins;
using Grid = hexshell::OffsetGrid;

Grid makeGrid(const Surface& m0, double d, double h)
{
  return hexshell::makeOffsetGrid(m0, d, h);
}

vtkSmartPointer<vtkPolyData> toPolyData(const Surface& s)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(s.xyz.size() / 3));
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    pts->SetPoint(i, &s.xyz[3 * i]);
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(s.tris.size()), 3 * static_cast<vtkIdType>(s.tris.size()));
  for (const Triangle& t : s.tris)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  return pd;
}

void flip(Surface& s)
{
  for (Triangle& t : s.tris)
  {
    std::swap(t[1], t[2]);
  }
}

/// Phases 1-2 of the method: the narrow-band signed distance on `g` and its iso-surface
/// s = d (unprojected; with a field, s = t(c)). Returns false with `why` on failure.
bool levelSet(const DistanceOracle& oracle, const Surface& m0, double d, const Grid& g, Surface& out,
  std::string& why, const hexshell::ThicknessField* field = nullptr)
{
  const double h = g.h;
  const vtkIdType nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::vector<double> values = hexshell::sampleNarrowBand(oracle, m0, d, g, field, hexshell::smpParallelFor());
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("SignedDistance");
  scalars->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), scalars->GetPointer(0));

  vtkNew<vtkImageData> image;
  image->SetDimensions(static_cast<int>(nx), static_cast<int>(ny), static_cast<int>(nz));
  image->SetOrigin(g.origin);
  image->SetSpacing(h, h, h);
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, d);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->InterpolateAttributesOff();
  contour->Update();
  vtkPolyData* iso = contour->GetOutput();

  out.xyz.resize(static_cast<std::size_t>(3 * iso->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < iso->GetNumberOfPoints(); ++i)
  {
    iso->GetPoint(i, &out.xyz[3 * i]);
  }
  out.tris.clear();
  out.tris.reserve(static_cast<std::size_t>(iso->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(iso->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType np;
    const vtkIdType* ids;
    it->GetCurrentCell(np, ids);
    if (np == 3 && ids[0] != ids[1] && ids[1] != ids[2] && ids[0] != ids[2])
    {
      out.tris.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  if (out.tris.empty())
  {
    why = "the offset surface is empty";
    return false;
  }
  return true;
}

vtkIdType countIntersections(const Surface& a, const Surface& b, const TriangleBins& bBins, bool same)
{
  return static_cast<vtkIdType>(hexshell::countIntersections(a, b, bBins, same, hexshell::smpParallelFor()));
}

/// True if the iso-surface at signed thickness t, on a grid of at most maxVoxels voxels, has
/// M0's components and Euler characteristic (no projection: only the topology is wanted).
bool topologyMatches(DistanceOracle& oracle, const Surface& m0, const hexshell::SurfaceReport& rep0,
  double t, double maxVoxels)
{
  double h = 0.5 * std::abs(t);
  Grid g = makeGrid(m0, t, h);
  if (g.voxels() > maxVoxels)
  {
    h *= std::cbrt(g.voxels() / maxVoxels) * 1.01;
    g = makeGrid(m0, t, h);
  }
  Surface s;
  std::string why;
  if (!levelSet(oracle, m0, t, g, s, why))
  {
    return false;
  }
  const hexshell::SurfaceReport r = hexshell::analyzeSurface(s.xyz, s.tris);
  // Degenerate triangles are allowed here: the slivers are only removed on the full path.
  return r.nonFinitePoints == 0 && r.boundaryEdges == 0 && r.nonManifoldEdges == 0 &&
    r.nonManifoldVertices == 0 && r.components == rep0.components &&
    r.eulerCharacteristic == rep0.eulerCharacteristic;
}

/// The largest thickness (same sign as d, |t| < |d|) whose offset keeps M0's topology, by
/// halving and then bisection on coarser grids; 0 if even |d| / 64 fails.
double safeThickness(DistanceOracle& oracle, const Surface& m0, const hexshell::SurfaceReport& rep0,
  double d, double maxVoxels)
{
  const double sign = d < 0 ? -1.0 : 1.0;
  double hi = std::abs(d), lo = 0.0, t = 0.5 * hi;
  for (int i = 0; i < 6 && lo == 0.0; ++i)
  {
    if (topologyMatches(oracle, m0, rep0, sign * t, maxVoxels))
    {
      lo = t;
    }
    else
    {
      hi = t;
      t *= 0.5;
    }
  }
  if (lo == 0.0)
  {
    return 0.0;
  }
  for (int i = 0; i < 5; ++i)
  {
    const double m = 0.5 * (lo + hi);
    (topologyMatches(oracle, m0, rep0, sign * m, maxVoxels) ? lo : hi) = m;
  }
  return sign * lo;
}

std::string num(double v)
{
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}

//------------------------------------------------------------------------------
vtkOffsetShell::vtkOffsetShell()
{
  this->SetNumberOfInputPorts(2);
}

vtkOffsetShell::~vtkOffsetShell()
{
  this->SetThicknessArray(nullptr);
}

int vtkOffsetShell::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
/// Convert a polydata to a surface: polygons and strips triangulated, vertex and line cells
/// dropped, exactly equal points merged and unused points removed (in first-use order; when
/// nothing needs merging or removing the points keep their ids).
bool prepareSurface(vtkPolyData* input, const std::string& what, Surface& s,
  hexshell::SurfaceReport& report, std::string& why, std::string& warning,
  std::vector<std::int64_t>* source)
{
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    why = what + " is empty: give a closed triangle surface.";
    return false;
  }
  if (input->GetNumberOfPolys() == 0 && input->GetNumberOfStrips() == 0)
  {
    std::ostringstream o;
    o << what << " has no polygons, only " << input->GetNumberOfVerts() << " vertex cells and "
      << input->GetNumberOfLines() << " lines: give a closed triangle surface.";
    why = o.str();
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream o;
      o << what << " has NaN or infinite coordinates (point " << i
        << " first): fix or remove those points.";
      why = o.str();
      return false;
    }
  }
  vtkSmartPointer<vtkPolyData> tri = input;
  bool needsTriangulation = input->GetNumberOfVerts() || input->GetNumberOfLines() || input->GetNumberOfStrips();
  if (!needsTriangulation)
  {
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal() && !needsTriangulation; it->GoToNextCell())
    {
      needsTriangulation = it->GetCurrentCell()->GetNumberOfIds() != 3;
    }
  }
  if (input->GetNumberOfVerts() || input->GetNumberOfLines())
  {
    std::ostringstream o;
    o << what << ": " << input->GetNumberOfVerts() << " vertex cells and " << input->GetNumberOfLines()
      << " lines are ignored (only its polygons make the surface).";
    warning = o.str();
  }
  if (needsTriangulation)
  {
    vtkNew<vtkPolyData> polysOnly;
    polysOnly->SetPoints(input->GetPoints());
    polysOnly->SetPolys(input->GetPolys());
    polysOnly->SetStrips(input->GetStrips());
    vtkNew<vtkTriangleFilter> tf;
    tf->SetInputData(polysOnly);
    tf->PassVertsOff();
    tf->PassLinesOff();
    tf->Update();
    tri = tf->GetOutput();
  }
  std::string conv;
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  if (!hexshell::polyDataToTriangles(tri, xyz, tris, conv))
  {
    why = what + " is not a triangle surface: " + conv + ".";
    return false;
  }
  hexshell::mergeEqualPoints(xyz, tris, s.xyz, source);
  // Drop triangles that merging made degenerate only if they are exact repeats; report others.
  s.tris.swap(tris);
  report = hexshell::analyzeSurface(s.xyz, s.tris);
  if (!report.isValidClosedSurface())
  {
    why = what + " is not a valid closed surface. " + report.describeProblems();
    return false;
  }
  return true;
}
}

namespace
{
/// The state of one run, passed from phase to phase.
struct OffsetRun
{
  Surface m0, m1, fine;
  hexshell::SurfaceReport rep0;
  DistanceOracle oracle0, oracle1;
  std::vector<std::int64_t> sourcePoint; ///< M0's point -> input point
  bool given = false;                    ///< M1 from the SecondSurface input
  bool percent = true;                   ///< Thickness in percent of the diagonal
  double d = 0.0;                        ///< signed nominal thickness, model units
  double h = 0.0;                        ///< grid spacing
  double userSpacing = 0.0, maxVoxels = 2e7, meanEdge0 = 0.0;
  hexshell::ThicknessField field;        ///< the local thickness (empty values: uniform d)
  std::vector<double> widths;            ///< free-space widths, when computed
  double maxDev = 0.0, meanDev = 0.0;
  /// Centroids (3 per point) of the candidate M1's triangles in the intersections that the
  /// last verifyM1 found; where a local repair or a lower thickness is needed.
  std::vector<double> crossings;
  /// How far the last candidate's topology was from M0's (|components difference| + |Euler
  /// characteristic difference|; 0 when it matched).
  std::int64_t topologyDefect = 0;
  std::vector<double> m1Thickness;       ///< the thickness at each M1 vertex's closest point
  std::string levelSetWhy;
  std::function<void(double)> progress;
  /// Adaptive rounds: stop after the projection when the topology is wrong already (the edge
  /// collapses keep it), leaving the projected contour in `fine` for the flagging.
  bool topologyFirst = false;
  bool topologyFailed = false;

  const hexshell::ThicknessField* variable() const { return field.values.empty() ? nullptr : &field; }
  double reach() const
  {
    double r = std::abs(d);
    for (const double t : field.values)
    {
      r = std::max(r, std::abs(t));
    }
    return r;
  }
  std::string suggest(double value) const
  {
    return percent ? "Thickness = " + num(100.0 * value / rep0.diagonal) + " (percent of the diagonal)"
                   : "Thickness = " + num(value);
  }
  std::string where(std::int64_t v) const
  {
    return "(" + num(m0.xyz[3 * v]) + ", " + num(m0.xyz[3 * v + 1]) + ", " + num(m0.xyz[3 * v + 2]) + ")";
  }
};

/// The grid spacing: SampleSpacing, or |d| / 2 enlarged to respect the voxel budget.
bool chooseSpacing(OffsetRun& run, std::string& error, std::string& warning)
{
  const double ad = std::abs(run.d);
  double h = run.userSpacing > 0 ? run.userSpacing : 0.5 * ad;
  Grid grid = makeGrid(run.m0, run.d, h);
  if (grid.voxels() > run.maxVoxels)
  {
    if (run.userSpacing > 0)
    {
      error = "SampleSpacing " + num(h) + " needs a grid of " + num(grid.voxels()) +
        " voxels, more than MaximumNumberOfVoxels (" + num(run.maxVoxels) +
        "): increase SampleSpacing or MaximumNumberOfVoxels.";
      return false;
    }
    h *= std::cbrt(grid.voxels() / run.maxVoxels) * 1.01;
    if (h > ad)
    {
      error = "|Thickness| = " + num(ad) + " is too small for this model (bounding-box diagonal " +
        num(run.rep0.diagonal) + "): the grid spacing would have to be " + num(h) +
        " > |Thickness| to stay under MaximumNumberOfVoxels (" + num(run.maxVoxels) +
        "); increase |Thickness| or MaximumNumberOfVoxels.";
      return false;
    }
  }
  if (h > ad)
  {
    warning = "SampleSpacing " + num(h) + " is larger than |Thickness| " + num(ad) +
      ": thin parts of the offset may be missed.";
  }
  run.h = h;
  double meanEdge0 = 0.0;
  for (const Triangle& t : run.m0.tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double* a = &run.m0.xyz[3 * t[k]];
      const double* b = &run.m0.xyz[3 * t[(k + 1) % 3]];
      meanEdge0 += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  run.meanEdge0 = meanEdge0 / (3.0 * double(run.m0.tris.size()));
  return true;
}

/// run.m1: the fine M1 coarsened to edges of about |d| (or M0's mean edge, if shorter), each
/// merged vertex projected onto the offset, the coarsening undone where it would make M1 meet
/// M0 or itself.
void coarsen(OffsetRun& run)
{
  const double ad = run.variable() ? run.reach() : std::abs(run.d);
  const hexshell::ThicknessField* field = run.variable();
  const hexshell::CoarsenClearResult r = hexshell::coarsenClear(run.fine,
    std::max(0.2 * run.h, std::min(0.8 * ad, run.meanEdge0)),
    [&](double p[3]) { run.oracle0.project(p, run.d, 1.5 * ad, field); }, run.m0, run.oracle0.bins,
    hexshell::smpParallelFor(), run.m1);
  if (std::getenv("HEXSHELL_OFFSET_TIMING") && (r.retries > 0 || !r.ok()))
  {
    std::cerr << "  [offset] coarsening undone locally " << r.retries << " times, kept " << r.keptPoints
              << " points" << (r.wholeFine ? " (the fine M1 whole)" : "") << (r.ok() ? "" : "; the fine M1 crosses")
              << "\n";
  }
}

/// M1 from the level set on the grid of spacing run.h: contour, Newton projection of every
/// vertex onto the exact (or variable) offset, collapse of the slivers of marching cubes, then
/// coarsening to edges of about |d| (the fine M1 is kept in run.fine as a fallback).
bool makeM1(OffsetRun& run)
{
  const double d = run.d, ad = run.variable() ? run.reach() : std::abs(d), h = run.h;
  const hexshell::ThicknessField* field = run.variable();
  run.oracle0.searchRadius = 2 * ad + 4 * h;
  run.m1 = Surface();
  run.fine = Surface();
  PhaseTimer mt;
  if (!levelSet(run.oracle0, run.m0, d, makeGrid(run.m0, field ? std::copysign(ad, d) : d, h), run.m1,
        run.levelSetWhy, field))
  {
    return false;
  }
  run.progress(0.5);
  mt.mark("level set");
  vtkSMPTools::For(0, static_cast<vtkIdType>(run.m1.xyz.size() / 3), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      run.oracle0.project(&run.m1.xyz[3 * i], d, ad + 1.5 * h, field);
    }
  });
  run.progress(0.7);
  mt.mark("project");
  run.topologyFailed = false;
  if (run.topologyFirst)
  {
    const hexshell::SurfaceReport rep = hexshell::analyzeSurface(run.m1.xyz, run.m1.tris);
    if (rep.components != run.rep0.components || rep.eulerCharacteristic != run.rep0.eulerCharacteristic)
    {
      run.topologyFailed = true;
      run.fine = run.m1;
      return true;
    }
  }
  hexshell::collapseShortEdges(run.m1.xyz, run.m1.tris, 0.2 * h,
    [&](double p[3]) { run.oracle0.project(p, d, ad + 0.5 * h, field); });
  run.fine = run.m1;
  mt.mark("collapse fine");
  coarsen(run);
  run.progress(0.8);
  mt.mark("project+collapse");
  return true;
}

/// Checks of a candidate M1 (oriented outward first): 0 = fine; 1 = other topology than M0;
/// 2 = intersects M0 or itself (or its normals cannot be built).
int verifyM1(OffsetRun& run, Surface& cand, std::string& msg)
{
  if (hexshell::signedVolume(cand.xyz, cand.tris) < 0)
  {
    flip(cand);
  }
  const hexshell::SurfaceReport& rep0 = run.rep0;
  const hexshell::SurfaceReport rep1 = hexshell::analyzeSurface(cand.xyz, cand.tris);
  run.topologyDefect = std::abs(rep1.components - rep0.components) +
    std::abs(rep1.eulerCharacteristic - rep0.eulerCharacteristic);
  if (!run.given &&
    (!rep1.isValidClosedSurface() || rep1.components != rep0.components ||
      rep1.eulerCharacteristic != rep0.eulerCharacteristic))
  {
    std::ostringstream o;
    o << "Thickness " << run.d << " is too large for this model: the offset surface has "
      << rep1.components << " components and Euler characteristic " << rep1.eulerCharacteristic
      << " (genus " << rep1.genus << ") where the input has " << rep0.components << " and "
      << rep0.eulerCharacteristic << " (genus " << rep0.genus << ")";
    if (!rep1.isValidClosedSurface())
    {
      o << " and is not a valid closed surface (" << rep1.describeProblems() << ")";
    }
    o << ": the offset "
      << (run.d < 0 ? "splits or loses a handle where the solid is thinner than 2|d|"
                    : "merges or fills a handle where parts are closer than 2|d|");
    msg = o.str();
    return 1;
  }
  const hexshell::Result built = run.oracle1.build(cand);
  if (!built.ok())
  {
    msg = (run.given ? "The SecondSurface input: " : "The offset surface: ") + built.message;
    return 2;
  }
  const auto cross01 = hexshell::findIntersections(cand, run.m0, run.oracle0.bins, false, hexshell::smpParallelFor());
  const auto self1 = hexshell::findIntersections(cand, cand, run.oracle1.bins, true, hexshell::smpParallelFor());
  run.crossings.clear();
  const auto addCentroid = [&](std::int64_t t) {
    for (int k = 0; k < 3; ++k)
    {
      run.crossings.push_back((cand.xyz[3 * cand.tris[t][0] + k] + cand.xyz[3 * cand.tris[t][1] + k] +
                                cand.xyz[3 * cand.tris[t][2] + k]) / 3.0);
    }
  };
  for (const auto& pair : cross01)
  {
    addCentroid(pair[0]);
  }
  for (const auto& pair : self1)
  {
    addCentroid(pair[0]);
    addCentroid(pair[1]);
  }
  if (!run.crossings.empty())
  {
    std::ostringstream o;
    o << (run.given ? "The SecondSurface input" : "The offset surface") << " intersects the input "
      << "surface in " << cross01.size() << " triangle pairs and itself in " << self1.size()
      << ", the first near (" << num(run.crossings[0]) << ", " << num(run.crossings[1]) << ", "
      << num(run.crossings[2]) << ")";
    msg = o.str();
    return 2;
  }
  return 0;
}

/// The checks of run.m1 and, for a uniform offset whose fine M1 meets M0 or itself already
/// (coarsen() mends only what the coarsening did), one retry on a finer grid. Returns
/// verifyM1's status for the M1 kept.
int checkM1(OffsetRun& run, std::string& msg)
{
  const bool retryAllowed = !run.given && !run.variable() && run.userSpacing <= 0;
  PhaseTimer ct;
  int status = verifyM1(run, run.m1, msg);
  ct.mark("verify");
  const double h2 = run.h / 1.5;
  if (status == 2 && retryAllowed && makeGrid(run.m0, run.d, h2).voxels() <= run.maxVoxels)
  {
    // A fold of the fine M1 (where vertices from both sides of a crease of the offset were
    // projected onto it) is a sampling artefact: a finer grid resolves the crease.
    const double h = run.h;
    const std::vector<double> crossings = run.crossings;
    std::string msgRetry;
    run.h = h2;
    if (makeM1(run) && (status = verifyM1(run, run.m1, msgRetry)) == 0)
    {
      msg.clear();
    }
    else
    {
      status = 2;
      run.h = h;
      run.crossings = crossings; // the message and places of the first grid
    }
    ct.mark("finer grid");
  }
  return status;
}

/// Every M1 vertex at a positive distance from M0 and on one side; the deviations from the
/// offset (uniform: |d|; variable: the thickness at the closest point). 0 = fine, 3 = not.
int checkSide(OffsetRun& run, std::string& msg)
{
  const double ad = std::abs(run.d);
  const hexshell::ThicknessField* field = run.variable();
  const vtkIdType n1 = static_cast<vtkIdType>(run.m1.xyz.size() / 3);
  std::vector<double> sd(static_cast<std::size_t>(n1));
  run.m1Thickness.assign(static_cast<std::size_t>(n1), run.d);
  vtkSMPTools::For(0, n1, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      double c[3];
      std::int64_t tri = -1;
      sd[i] = run.oracle0.signedDistance(&run.m1.xyz[3 * i], c, &tri,
        run.given ? 0.0 : (field ? run.reach() : ad) * (1 + 1e-3));
      if (field && tri >= 0)
      {
        run.m1Thickness[i] = field->at(tri, c);
      }
    }
  });
  double minDist = VTK_DOUBLE_MAX, maxDev = 0.0, sumDev = 0.0;
  int side = 0;
  bool mixed = false;
  for (vtkIdType i = 0; i < n1; ++i)
  {
    const double s = sd[i];
    minDist = std::min(minDist, std::abs(s));
    const int sgn = s < 0 ? -1 : 1;
    if (side == 0)
    {
      side = sgn;
    }
    mixed |= sgn != side;
    if (!run.given)
    {
      const double t = field ? std::abs(run.m1Thickness[i]) : ad;
      const double dev = std::abs(std::abs(s) - t) / t;
      maxDev = std::max(maxDev, dev);
      sumDev += dev;
    }
  }
  run.maxDev = maxDev;
  run.meanDev = n1 > 0 ? sumDev / double(n1) : 0.0;
  if (minDist <= 0 || mixed)
  {
    msg = std::string(run.given ? "The SecondSurface input" : "The offset surface") +
      " touches or crosses the input surface (closest vertex distance " + num(minDist) +
      (mixed ? ", vertices on both sides" : "") + ")";
    return 3;
  }
  return 0;
}

/// One offset at the current thickness: 0 = M1 fine, else the failing check (4 = empty level
/// set) with its message.
int tryOffset(OffsetRun& run, std::string& msg)
{
  if (!makeM1(run))
  {
    msg = run.levelSetWhy;
    return 4;
  }
  if (run.topologyFailed)
  {
    return verifyM1(run, run.m1, msg);
  }
  const int status = checkM1(run, msg);
  return status != 0 ? status : checkSide(run, msg);
}

/// The grid spacing for a variable thickness: fine enough for its smallest value but not finer
/// than `coarsest`, within the voxel budget, never coarser than the uniform one.
void variableSpacing(OffsetRun& run, double uniformH, double coarsest)
{
  if (run.userSpacing > 0)
  {
    run.h = run.userSpacing;
    return;
  }
  double tmin = VTK_DOUBLE_MAX;
  for (const double t : run.field.values)
  {
    tmin = std::min(tmin, std::abs(t));
  }
  double h = std::min(uniformH, std::max(coarsest, 0.5 * tmin));
  const Grid g = makeGrid(run.m0, std::copysign(run.reach(), run.d), h);
  if (g.voxels() > run.maxVoxels)
  {
    h = std::min(uniformH, h * std::cbrt(g.voxels() / run.maxVoxels) * 1.01);
  }
  run.h = h;
}

/// The adaptive offset: rounds of (thickness field, offset, checks), lowering the thickness
/// where an offset fails, never below MinimumThicknessRatio |d|. `base` holds per-vertex
/// magnitudes to start from (a ThicknessArray) or is empty (|d| everywhere).
bool adaptiveOffset(OffsetRun& run, const hexshell::LocalThicknessOptions& o, const std::vector<double>& base,
  std::string& msg)
{
  const double uniformH = run.h;
  std::vector<double> t = hexshell::limitThickness(run.m0, run.widths, o);
  for (std::size_t v = 0; v < base.size(); ++v)
  {
    t[v] = std::min(t[v], base[v]);
  }
  run.topologyFirst = true;
  bool refine = !base.empty();
  double lastH = 0.0;
  std::int64_t lastDefect = -1;
  for (int round = 0; round < 6; ++round)
  {
    run.field.values.resize(t.size());
    for (std::size_t v = 0; v < t.size(); ++v)
    {
      run.field.values[v] = std::copysign(t[v], run.d);
    }
    // On the uniform grid until a round loses the topology (a narrow place the grid does not
    // resolve), then on one twice as fine; a given ThicknessArray: fine enough for its
    // smallest value from the start.
    variableSpacing(run, uniformH, !base.empty() ? 0.0 : refine ? 0.5 * uniformH : uniformH);
    PhaseTimer rt;
    const int status = tryOffset(run, msg);
    rt.mark(("adaptive round " + std::to_string(round) + " (grid spacing " + num(run.h) + ", status " +
      std::to_string(status) + (status ? ": " + msg.substr(0, 160) : std::string()) + ")").c_str());
    if (status == 0)
    {
      run.topologyFirst = false;
      return true;
    }
    // A round lowers the thickness only where the last one failed: when a round on the same
    // grid brings the topology no closer to M0's, lowering there does not reach it; stop.
    const std::int64_t defect = status == 1 ? run.topologyDefect : -1;
    if (status == 1 && run.h == lastH && lastDefect >= 0 && defect >= lastDefect)
    {
      break;
    }
    lastH = run.h;
    lastDefect = defect;
    refine |= status == 1;
    std::vector<char> flagged;
    if (!run.fine.tris.empty())
    {
      flagged = hexshell::flagFailures(run.oracle0, run.fine, run.field, run.rep0.components, 1e-3 * o.thickness, hexshell::smpParallelFor());
    }
    if (status == 2)
    {
      // Intersections that no local undo or finer grid removed: thinner there.
      flagged.resize(t.size(), 0);
      for (std::size_t i = 0; i < run.crossings.size() / 3; ++i)
      {
        double c[3];
        std::int64_t tri = -1;
        run.oracle0.signedDistance(&run.crossings[3 * i], c, &tri);
        for (int k = 0; k < 3 && tri >= 0; ++k)
        {
          flagged[run.m0.tris[tri][k]] = 1;
        }
      }
    }
    if (std::find(flagged.begin(), flagged.end(), 1) == flagged.end())
    {
      // Nowhere to point at: lower where the thickness is lowered already, or everywhere.
      flagged.assign(t.size(), 0);
      bool any = false;
      for (std::size_t v = 0; v < t.size(); ++v)
      {
        any |= (flagged[v] = t[v] < o.thickness) != 0;
      }
      if (!any)
      {
        flagged.assign(t.size(), 1);
      }
    }
    if (!hexshell::reduceThickness(run.m0, t, flagged, 0.6, o))
    {
      break;
    }
  }
  run.field.values.clear();
  run.topologyFirst = false;
  return false;
}

/// Phase 0: M0 converted, checked, oriented outward, with its distance oracle.
bool prepareInput(vtkOffsetShell* self, vtkPolyData* input, OffsetRun& run)
{
  std::string why, warning;
  if (!prepareSurface(input, "The input surface", run.m0, run.rep0, why, warning, &run.sourcePoint))
  {
    vtkErrorWithObjectMacro(self, << why);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  if (run.rep0.signedVolume < 0)
  {
    flip(run.m0);
  }
  const hexshell::Result built = run.oracle0.build(run.m0);
  if (!built.ok())
  {
    vtkErrorWithObjectMacro(self, << "The input surface: " << built.message);
    return false;
  }
  const vtkIdType crossings = countIntersections(run.m0, run.m0, run.oracle0.bins, true);
  if (crossings > 0)
  {
    vtkErrorWithObjectMacro(self, << "The input surface intersects itself (" << crossings
                  << " pairs of non-adjacent triangles cross): the inside of the solid and "
                     "the sign of the distance are undefined; repair the self-intersections "
                     "(for example with a remeshing or mesh-repair tool).");
    return false;
  }
  run.field.surface = &run.m0;
  return true;
}

/// Phase 1 with a given M1: its topology, disjointness and nesting.
bool acceptSecondSurface(vtkOffsetShell* self, vtkPolyData* second, OffsetRun& run)
{
  std::string why, warning;
  hexshell::SurfaceReport rep1;
  if (!prepareSurface(second, "The SecondSurface input", run.m1, rep1, why, warning, nullptr))
  {
    vtkErrorWithObjectMacro(self, << why);
    return false;
  }
  const hexshell::SurfaceReport& rep0 = run.rep0;
  if (rep1.components != rep0.components || rep1.eulerCharacteristic != rep0.eulerCharacteristic)
  {
    vtkErrorWithObjectMacro(self, << "The SecondSurface input has " << rep1.components << " components and Euler "
                  << "characteristic " << rep1.eulerCharacteristic << " (genus " << rep1.genus
                  << ") but the input surface has " << rep0.components << " and "
                  << rep0.eulerCharacteristic << " (genus " << rep0.genus
                  << "): give a second surface of the same topology.");
    return false;
  }
  if (rep1.signedVolume < 0)
  {
    flip(run.m1);
  }
  std::string msg;
  if (verifyM1(run, run.m1, msg) != 0 || checkSide(run, msg) != 0)
  {
    vtkErrorWithObjectMacro(self, << msg << ": give a second surface disjoint from the input surface.");
    return false;
  }
  double c[3];
  if (run.oracle0.signedDistance(&run.m1.xyz[0], c) > 0 && run.oracle1.signedDistance(&run.m0.xyz[0], c) >= 0)
  {
    vtkErrorWithObjectMacro(self, << "The SecondSurface input and the input surface are not nested (neither "
                     "lies inside the other): give a second surface that encloses the input "
                     "or lies inside it.");
    return false;
  }
  return true;
}

/// Phase 1: d in model units, the grid spacing, the ThicknessArray if any.
bool resolveThickness(vtkOffsetShell* self, vtkPolyData* input, OffsetRun& run)
{
  run.percent = self->GetThicknessUnits() == static_cast<int>(vtkOffsetShell::ThicknessUnitsType::PercentOfDiagonal);
  run.d = run.percent ? 0.01 * self->GetThickness() * run.rep0.diagonal : self->GetThickness();
  if (!std::isfinite(run.d) || run.d == 0.0)
  {
    vtkErrorWithObjectMacro(self, << "Thickness is " << num(self->GetThickness())
                  << (run.percent ? " percent of the diagonal" : " model units")
                  << ": give a non-zero thickness (negative grows the shell inward, positive "
                     "outward; for example Thickness = 1 with ThicknessUnits PercentOfDiagonal).");
    return false;
  }
  run.userSpacing = self->GetSampleSpacing();
  run.maxVoxels = self->GetMaximumNumberOfVoxels();
  std::string error, warning;
  if (!chooseSpacing(run, error, warning))
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  if (!self->GetThicknessArray() || !*self->GetThicknessArray())
  {
    return true;
  }
  vtkDataArray* array = input->GetPointData()->GetArray(self->GetThicknessArray());
  if (!array || array->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(self, << "ThicknessArray '" << self->GetThicknessArray() << "' is "
                  << (array ? "not a one-component point-data array" : "not a point-data array of the input")
                  << ": name a point-data array with one thickness (model units) per point, or "
                     "leave ThicknessArray empty.");
    return false;
  }
  run.field.values.resize(run.sourcePoint.size());
  for (std::size_t v = 0; v < run.sourcePoint.size(); ++v)
  {
    const double t = array->GetTuple1(static_cast<vtkIdType>(run.sourcePoint[v]));
    if (!std::isfinite(t) || t <= 0)
    {
      vtkErrorWithObjectMacro(self, << "ThicknessArray '" << self->GetThicknessArray() << "' has the value " << num(t)
                    << " at point " << run.sourcePoint[v]
                    << ": give a positive thickness magnitude at every point (the side is the sign "
                       "of Thickness).");
      return false;
    }
    run.field.values[v] = std::copysign(t, run.d);
  }
  return true;
}

/// The refusal of a uniform offset, with the largest safe thickness where the topology fails.
void reportUniformFailure(vtkOffsetShell* self, int status, const std::string& msg, OffsetRun& run)
{
  const double budget = std::min(run.maxVoxels, 4e6);
  if (status == 1 || status == 4)
  {
    self->UpdateProgress(0.85);
    const double safe = safeThickness(run.oracle0, run.m0, run.rep0, run.d, budget);
    std::ostringstream o;
    if (status == 4)
    {
      o << "Thickness " << run.d << " is too large for this model: " << msg
        << " (the solid is nowhere thicker than 2|d|).";
    }
    else
    {
      o << msg;
    }
    if (safe != 0.0)
    {
      o << " The largest safe thickness found is about " << num(safe)
        << " (bisection on a coarser grid); use for example " << run.suggest(0.9 * safe)
        << ", or turn AdaptiveThickness on.";
    }
    else
    {
      o << " No thickness down to |d|/64 keeps the topology: check the input surface.";
    }
    vtkErrorWithObjectMacro(self, << o.str());
    return;
  }
  vtkErrorWithObjectMacro(self, << msg << " Use a smaller |Thickness| or a smaller SampleSpacing, or turn "
                          "AdaptiveThickness on.");
}

/// Phases 2-5: the uniform (or ThicknessArray) offset; where it fails, the adaptive one.
bool buildOffset(vtkOffsetShell* self, OffsetRun& run)
{
  const double uniformH = run.h;
  std::string msg;
  int status = tryOffset(run, msg);
  if (status == 0)
  {
    return true;
  }
  hexshell::LocalThicknessOptions o;
  o.side = run.d < 0 ? -1 : 1;
  o.thickness = run.variable() ? run.reach() : std::abs(run.d);
  o.minimumRatio = self->GetMinimumThicknessRatio();
  // A fifth of the width stays free between the two sheets of M1 in a thin part: wide enough
  // for the uniform grid to resolve in most places, so the first round seldom needs a finer one.
  o.fraction = 0.4;
  PhaseTimer wt;
  run.widths = hexshell::freeSpaceWidths(run.oracle0, o, std::max(2.5, 1.1 / o.fraction) * o.thickness, hexshell::smpParallelFor());
  wt.mark("widths");
  double width = 0.0;
  const std::int64_t narrowest = hexshell::narrowestPlace(run.widths, width);
  const std::string place = width < 2 * o.thickness
    ? " The narrowest place is near " + run.where(narrowest) + ", " + num(width) + " wide."
    : std::string();
  if (self->GetAdaptiveThickness())
  {
    std::vector<double> base;
    for (const double t : run.field.values)
    {
      base.push_back(std::abs(t));
    }
    run.h = uniformH;
    std::string adaptiveMsg;
    if (adaptiveOffset(run, o, base, adaptiveMsg))
    {
      return true;
    }
    vtkErrorWithObjectMacro(self, << "No offset with a thickness of at least MinimumThicknessRatio ("
                  << num(o.minimumRatio) << ") x " << num(o.thickness)
                  << " keeps the input's topology and stays clear of it and of itself ("
                  << (adaptiveMsg.empty() ? msg : adaptiveMsg) << ")." << place
                  << " Lower MinimumThicknessRatio or |Thickness|, or thicken the model there.");
    return false;
  }
  run.h = uniformH;
  reportUniformFailure(self, status, msg + "." + place, run);
  return false;
}

/// Phase 6: M0 then M1, ShellBoundary, the thickness arrays and field data.
void writeOutput(vtkOffsetShell* self, vtkPolyData* output, OffsetRun& run)
{
  const Surface& m0 = run.m0;
  const Surface& m1 = run.m1;
  const std::size_t n0 = m0.xyz.size() / 3;
  Surface both = m0;
  both.xyz.insert(both.xyz.end(), m1.xyz.begin(), m1.xyz.end());
  for (Triangle t : m1.tris)
  {
    for (auto& v : t)
    {
      v += static_cast<std::int64_t>(n0);
    }
    both.tris.push_back(t);
  }
  vtkSmartPointer<vtkPolyData> pd = toPolyData(both);
  output->ShallowCopy(pd);
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("ShellBoundary");
  boundary->SetNumberOfValues(static_cast<vtkIdType>(both.tris.size()));
  for (std::size_t t = 0; t < both.tris.size(); ++t)
  {
    boundary->SetValue(static_cast<vtkIdType>(t), t < m0.tris.size() ? 0 : 1);
  }
  output->GetCellData()->AddArray(boundary);
  vtkFieldData* fd = output->GetFieldData();
  hexshell::setFieldValue(fd, "SampleSpacing", run.h);
  if (run.given)
  {
    return;
  }
  hexshell::setFieldValue(fd, "Thickness", run.d);
  hexshell::setFieldValue(fd, "OffsetDeviationMaximum", run.maxDev);
  hexshell::setFieldValue(fd, "OffsetDeviationMean", run.meanDev);
  // LocalThickness: the thickness used at M0's points; at M1's points, the value at their
  // closest point of M0.
  vtkNew<vtkDoubleArray> local;
  local->SetName("LocalThickness");
  local->SetNumberOfValues(static_cast<vtkIdType>(both.xyz.size() / 3));
  std::vector<double> t(n0, std::abs(run.d));
  for (std::size_t v = 0; v < n0; ++v)
  {
    const double value = run.variable() ? run.field.values[v] : run.d;
    t[v] = std::abs(value);
    local->SetValue(static_cast<vtkIdType>(v), value);
  }
  for (std::size_t i = 0; i < run.m1Thickness.size(); ++i)
  {
    local->SetValue(static_cast<vtkIdType>(n0 + i), run.m1Thickness[i]);
  }
  output->GetPointData()->AddArray(local);
  const hexshell::LocalThicknessSummary sum = hexshell::summarizeThickness(m0, t, std::abs(run.d));
  hexshell::setFieldValue(fd, "LocalThicknessMinimum", sum.minimum);
  hexshell::setFieldValue(fd, "LocalThicknessMean", sum.mean);
  hexshell::setFieldValue(fd, "ReducedAreaFraction", sum.reducedAreaFraction);
  if (sum.reducedAreaFraction > 0)
  {
    vtkWarningWithObjectMacro(self, << "Thickness reduced on " << num(100 * sum.reducedAreaFraction)
                    << "% of M0's area, down to " << num(sum.minimum) << " ("
                    << num(100 * sum.minimum / std::abs(run.d)) << "% of |d|) near "
                    << run.where(sum.minimumVertex) << ".");
  }
}

}

//------------------------------------------------------------------------------
int vtkOffsetShell::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return hexshell::runRequest(this, outputVector, this->NumberOfThreads,
    [&]() { return this->ExecuteRequest(inputVector, outputVector); });
}

int vtkOffsetShell::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* second = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ThicknessUsed = 0.0;
  this->MaximumDeviation = 0.0;
  this->MeanDeviation = 0.0;
  this->LocalThicknessMinimum = 0.0;
  this->ReducedAreaFraction = 0.0;
  this->NumberOfOffsetTriangles = 0;
  PhaseTimer timer;
  OffsetRun run;
  run.progress = [this](double f) { this->UpdateProgress(f); };
  run.given = second != nullptr;
  this->UpdateProgress(0.0);

  // Phase 0: M0 as readers give it (triangulated, coincident points merged, in an order that
  // does not depend on the file's), checked and oriented outward.
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; !prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();
  if (!prepareInput(this, input, run))
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  timer.mark("input checks");
  if (run.given)
  {
    // Phase 1 (given M1): checks of the SecondSurface input.
    if (!acceptSecondSurface(this, second, run))
    {
      return 0;
    }
  }
  else
  {
    // Phase 1: the thickness in model units, the grid, the per-vertex thickness if given.
    const bool resolved = resolveThickness(this, input, run);
    this->ThicknessUsed = std::isfinite(run.d) ? run.d : 0.0;
    if (!resolved)
    {
      return 0;
    }
    // Phases 2-5: level set, projection, coarsening, checks; adaptive where uniform fails.
    if (!buildOffset(this, run))
    {
      return 0;
    }
  }
  timer.mark("M1");
  this->UpdateProgress(0.95);

  // Phase 6: output, M0 then M1, with the thickness used.
  writeOutput(this, output, run);
  this->NumberOfOffsetTriangles = static_cast<vtkIdType>(run.m1.tris.size());
  if (!run.given)
  {
    this->MaximumDeviation = run.maxDev;
    this->MeanDeviation = run.meanDev;
    this->LocalThicknessMinimum = hexshell::fieldValue(output->GetFieldData(), "LocalThicknessMinimum");
    this->ReducedAreaFraction = hexshell::fieldValue(output->GetFieldData(), "ReducedAreaFraction");
  }
  this->UpdateProgress(1.0);
  timer.mark("output");
  return 1;
}

//------------------------------------------------------------------------------
void vtkOffsetShell::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "ThicknessUnits: "
     << (this->ThicknessUnits == static_cast<int>(ThicknessUnitsType::ModelUnits) ? "ModelUnits"
                                                                                   : "PercentOfDiagonal")
     << "\n";
  os << indent << "ThicknessUsed: " << this->ThicknessUsed << "\n";
  os << indent << "AdaptiveThickness: " << (this->AdaptiveThickness ? "on" : "off") << "\n";
  os << indent << "MinimumThicknessRatio: " << this->MinimumThicknessRatio << "\n";
  os << indent << "ThicknessArray: " << (this->ThicknessArray ? this->ThicknessArray : "(none)") << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
  os << indent << "MaximumDeviation: " << this->MaximumDeviation << "\n";
  os << indent << "MeanDeviation: " << this->MeanDeviation << "\n";
  os << indent << "NumberOfOffsetTriangles: " << this->NumberOfOffsetTriangles << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
