// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellHexSweep on the shell between two concentric cube-spheres (radius 1 and 0.5), the
// analytic harmonic field f = (1/r - 1/r0) / (1/r1 - 1/r0) and the cube-sphere's own quads:
// in both directions (M0 outside, sweeping in; M0 inside, sweeping out), every hex is
// positive, the curves are radial, level k lies at the radius where f = t_k, each layer has
// one hex per quad, the mesh is conforming with two closed genus-0 quad boundaries, and the
// hexes fill the tet mesh's volume within 2%. Graded layers follow FirstLayerThickness /
// GrowthRatio; zero layers and a quad mesh off M0 are errors with an empty output.
// Untangling: hexshell::untangleHexes on a folded slab between two planes (exact volume, the
// sliding vertices stay on their planes, hexScaledJacobian equals vtkMeshQuality's), and the
// filter on a quad mesh of the sphere folded at one vertex: inverted hexes without it, none
// with it, every level-0 / level-L vertex still on M0 / M1, and the volume kept.
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "sweep/HexSweep.h"
#include "sweep/HexUntangle.h"
#include "tetmesh/TetGenInput.h"
#include "vtkHexShellShapeSource.h"
#include "vtkShellHexSweep.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
struct ErrorCounter : public vtkCommand
{
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  int Count = 0;
  std::string Last;
};

vtkSmartPointer<vtkPolyData> sphere(double r, int res)
{
  vtkNew<vtkHexShellShapeSource> s;
  s->SetShapeToCubeSphere();
  s->SetRadius(r);
  s->SetResolution(res);
  s->Update();
  return s->GetOutput();
}

// The cube-sphere's triangles come in pairs (2i, 2i+1) that split one grid quad: merge them.
vtkSmartPointer<vtkPolyData> quadsOf(vtkPolyData* tri)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(tri->GetPoints());
  vtkNew<vtkCellArray> quads;
  for (vtkIdType c = 0; c + 1 < tri->GetNumberOfCells(); c += 2)
  {
    const vtkIdType *a, *b;
    vtkIdType na, nb;
    tri->GetCellPoints(c, na, a);
    tri->GetCellPoints(c + 1, nb, b);
    // Find the edge u->v of a that b runs v->u; insert b's third vertex between u and v.
    for (int i = 0; i < 3; ++i)
    {
      const vtkIdType u = a[i], v = a[(i + 1) % 3];
      for (int j = 0; j < 3; ++j)
      {
        if (b[j] == v && b[(j + 1) % 3] == u)
        {
          const vtkIdType q[4] = { u, b[(j + 2) % 3], v, a[(i + 2) % 3] };
          quads->InsertNextCell(4, q);
        }
      }
    }
  }
  out->SetPolys(quads);
  return out;
}

struct Shell
{
  vtkSmartPointer<vtkUnstructuredGrid> tets;
  double volume = 0;
};

// Tet mesh (TetGen, boundary preserved) of the shell between the spheres r0 (M0) and r1 (M1),
// with the analytic harmonic field of the two spheres.
Shell makeShell(vtkPolyData* s0, vtkPolyData* s1, double r0, double r1)
{
  const vtkIdType n0 = s0->GetNumberOfPoints(), n1 = s1->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<std::size_t>(n0 + n1));
  for (vtkIdType i = 0; i < n0 + n1; ++i)
  {
    (i < n0 ? s0 : s1)->GetPoint(i < n0 ? i : i - n0, &xyz[3 * i]);
  }
  const vtkIdType f0 = s0->GetNumberOfCells(), f1 = s1->GetNumberOfCells();
  std::vector<hexshell::Triangle> tris(static_cast<std::size_t>(f0 + f1));
  for (vtkIdType c = 0; c < f0 + f1; ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    (c < f0 ? s0 : s1)->GetCellPoints(c < f0 ? c : c - f0, n, ids);
    for (int k = 0; k < 3; ++k)
    {
      tris[c][k] = ids[k] + (c < f0 ? 0 : n0);
    }
  }
  tetgenio in, out;
  hexshell::fillTetGenInput(in, xyz, tris);
  in.numberofholes = 1;
  in.holelist = new REAL[3]{ 0, 0, 0 };
  char sw[] = "pYQq1.4a0.002";
  tetrahedralize(sw, &in, &out);

  Shell shell;
  shell.tets = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> f, g;
  f->SetName("HarmonicField");
  g->SetName("HarmonicGradient");
  g->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> sb;
  sb->SetName("ShellBoundary");
  // f = (1/r - 1/r0) / (1/r1 - 1/r0), clamped to [0, 1] where the polyhedral boundary cuts
  // inside the spheres.
  const double scale = 1.0 / (1.0 / r1 - 1.0 / r0);
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    const double* p = out.pointlist + 3 * i;
    pts->InsertNextPoint(p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const int b = i < n0 ? 0 : (i < n0 + n1 ? 1 : -1);
    sb->InsertNextValue(b);
    double v = b == 0 ? 0.0 : (b == 1 ? 1.0 : (1.0 / r - 1.0 / r0) * scale);
    f->InsertNextValue(std::min(1.0, std::max(0.0, v)));
    const double c = -scale / (r * r * r);
    g->InsertNextTuple3(c * p[0], c * p[1], c * p[2]);
  }
  shell.tets->SetPoints(pts);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    vtkIdType ids[4];
    for (int k = 0; k < 4; ++k)
    {
      ids[k] = out.tetrahedronlist[4 * t + k];
    }
    shell.tets->InsertNextCell(VTK_TETRA, 4, ids);
  }
  shell.tets->GetPointData()->AddArray(f);
  shell.tets->GetPointData()->AddArray(g);
  shell.tets->GetPointData()->AddArray(sb);
  vtkNew<vtkMeshQuality> mq;
  mq->SetInputData(shell.tets);
  mq->SetTetQualityMeasureToVolume();
  mq->Update();
  vtkDataArray* vol = mq->GetOutput()->GetCellData()->GetArray("Quality");
  for (vtkIdType c = 0; c < vol->GetNumberOfTuples(); ++c)
  {
    shell.volume += vol->GetTuple1(c);
  }
  return shell;
}

double hexVolume(vtkUnstructuredGrid* hex, double& minVolume)
{
  vtkNew<vtkUnstructuredGrid> copy;
  copy->CopyStructure(hex);
  vtkNew<vtkMeshQuality> mq;
  mq->SetInputData(copy);
  mq->SetHexQualityMeasureToVolume();
  mq->Update();
  vtkDataArray* vol = mq->GetOutput()->GetCellData()->GetArray("Quality");
  double sum = 0;
  minVolume = 1e300;
  for (vtkIdType c = 0; c < vol->GetNumberOfTuples(); ++c)
  {
    sum += vol->GetTuple1(c);
    minVolume = std::min(minVolume, vol->GetTuple1(c));
  }
  return sum;
}

// Euler characteristic of a set of quads (4 ids each).
long eulerCharacteristic(const std::vector<std::int64_t>& quads)
{
  std::set<std::int64_t> v(quads.begin(), quads.end());
  std::set<std::pair<std::int64_t, std::int64_t>> e;
  for (std::size_t q = 0; q < quads.size() / 4; ++q)
    for (int i = 0; i < 4; ++i)
    {
      std::int64_t a = quads[4 * q + i], b = quads[4 * q + (i + 1) % 4];
      e.insert({ std::min(a, b), std::max(a, b) });
    }
  return long(v.size()) - long(e.size()) + long(quads.size() / 4);
}

// A hex mesh (8 ids each) over flat points, for vtkMeshQuality.
// untangleHexes on the slab 0 <= z <= 1 over the square [0, n-1]^2: an n x n vertex grid,
// two layers; the bottom vertex at (2, 2) is pushed past its neighbour (3, 2), which folds
// the bottom hexes around it. The outer ring is fixed, the bottom slides on z = 0, the top
// on z = 1, the middle level is free. After: no inverted hex, the planes kept exactly, the
// volume exactly (n-1)^2.
bool checkUntangleSlab()
{
  bool ok = true;
  const int n = 6, L = 2;
  const std::int64_t nv = n * n;
  std::vector<double> xyz;
  for (int k = 0; k <= L; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        xyz.insert(xyz.end(), { double(i), double(j), double(k) / L });
  std::vector<std::int64_t> quads;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      quads.insert(quads.end(), { j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i });
  const std::vector<std::int64_t> hexes = hexshell::layeredHexes(quads, nv, L, false);
  // The two planes' triangles (the grid's squares split), over the level-0 / level-L points.
  std::vector<std::int64_t> bottomTris, topTris;
  for (std::size_t q = 0; q < quads.size() / 4; ++q)
  {
    const std::int64_t* c = &quads[4 * q];
    for (const std::int64_t off : { std::int64_t(0), L * nv })
    {
      auto& t = off ? topTris : bottomTris;
      t.insert(t.end(), { c[0] + off, c[1] + off, c[2] + off, c[0] + off, c[2] + off, c[3] + off });
    }
  }
  std::vector<hexshell::VertexConstraint> constraint(
    xyz.size() / 3, hexshell::VertexConstraint::Free);
  std::vector<std::int64_t> triangle(xyz.size() / 3, -1);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    const std::int64_t i = v % n, j = v / n;
    const bool rim = i == 0 || j == 0 || i == n - 1 || j == n - 1;
    const std::int64_t tri =
      2 * (std::min<std::int64_t>(j, n - 2) * (n - 1) + std::min<std::int64_t>(i, n - 2));
    for (int k = 0; k <= L; ++k)
    {
      const std::int64_t p = v + k * nv;
      constraint[p] = rim
        ? hexshell::VertexConstraint::Fixed
        : (k == 0 ? hexshell::VertexConstraint::OnM0
                  : (k == L ? hexshell::VertexConstraint::OnM1 : hexshell::VertexConstraint::Free));
      triangle[p] = k == 0 || k == L ? tri : -1;
    }
  }
  const std::vector<double> flat = xyz; // the planes' triangles use the unfolded grid
  // Fold: bottom vertex (2, 2) to (3.6, 2.3, 0); its triangle is then that of square (3, 2).
  const std::int64_t folded = 2 * n + 2;
  xyz[3 * folded] = 3.6;
  xyz[3 * folded + 1] = 2.3;
  triangle[folded] = 2 * (2 * (n - 1) + 3);
  const std::vector<double> start = xyz;
  const hexshell::SlideSurface m0(flat.data(), bottomTris), m1(flat.data(), topTris);

  // hexScaledJacobian is vtkMeshQuality's scaled Jacobian (the folded mesh has negative ones).
  {
    auto ug = hexshell::hexGrid(xyz, hexes);
    vtkNew<vtkMeshQuality> mq;
    mq->SetInputData(ug);
    mq->SetHexQualityMeasureToScaledJacobian();
    mq->Update();
    vtkDataArray* q = mq->GetOutput()->GetCellData()->GetArray("Quality");
    double worstDiff = 0;
    for (std::size_t h = 0; h < hexes.size() / 8; ++h)
    {
      const double* c[8];
      for (int k = 0; k < 8; ++k)
        c[k] = &xyz[3 * hexes[8 * h + k]];
      worstDiff = std::max(worstDiff, std::fabs(hexshell::hexScaledJacobian(c) - q->GetTuple1(h)));
    }
    ok &= checkRange("slab: hexScaledJacobian - vtkMeshQuality", worstDiff, 0, 1e-12);
  }
  // In parallel waves (chunks of 2 attempts, run in reverse order): the serial result, to the
  // bit.
  std::vector<double> xyzWaves = xyz;
  hexshell::UntangleParams waves;
  waves.parallelFor =
    [](std::int64_t count, const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    for (std::int64_t b = ((count - 1) / 2) * 2; b >= 0; b -= 2)
      body(b, std::min(count, b + 2));
  };
  const hexshell::UntangleResult rw =
    hexshell::untangleHexes(xyzWaves, hexes, constraint, m0, m1, triangle, waves);
  const hexshell::UntangleResult r =
    hexshell::untangleHexes(xyz, hexes, constraint, m0, m1, triangle, hexshell::UntangleParams());
  ok &= check("slab: parallel waves give the serial positions exactly", xyzWaves == xyz);
  ok &= checkNear("slab: parallel waves, the same moves", double(rw.moves), double(r.moves), 0);
  ok &= checkNear("slab: parallel waves, the same passes", rw.passes, r.passes, 0);
  std::cout << "slab: inverted " << r.invertedBefore << " -> " << r.invertedAfter
            << ", worst scaled Jacobian " << r.minimumBefore << " -> " << r.minimumAfter << ", "
            << r.movedVertices << " vertices moved in " << r.passes << " passes\n";
  ok &= check("slab: untangleHexes ok (" + r.message + ")", r.ok());
  ok &= checkRange("slab: inverted before", double(r.invertedBefore), 1, 100);
  ok &= checkNear("slab: inverted after", double(r.invertedAfter), 0, 0);
  ok &= checkRange("slab: worst scaled Jacobian after", r.minimumAfter, 0.3, 1.0);
  ok &= checkRange("slab: moved vertices", double(r.movedVertices), 1, double(xyz.size() / 3));
  double planeError = 0, rimMove = 0, outside = 0;
  for (std::int64_t p = 0; p < static_cast<std::int64_t>(xyz.size() / 3); ++p)
  {
    const double* x = &xyz[3 * p];
    const int k = static_cast<int>(p / nv);
    if (k == 0 || k == L)
      planeError = std::max(planeError, std::fabs(x[2] - double(k) / L));
    if (constraint[p] == hexshell::VertexConstraint::Fixed)
      for (int c = 0; c < 3; ++c)
        rimMove = std::max(rimMove, std::fabs(x[c] - start[3 * p + c]));
    outside = std::max({ outside, -x[0], -x[1], x[0] - (n - 1), x[1] - (n - 1), -x[2], x[2] - 1 });
  }
  ok &= checkRange("slab: M0 / M1 vertices on their planes", planeError, 0, 1e-12);
  ok &= checkNear("slab: fixed vertices unmoved", rimMove, 0, 0);
  ok &= checkRange("slab: vertices inside the slab", outside, -1e300, 1e-12);
  auto ug = hexshell::hexGrid(xyz, hexes);
  double minVol;
  const double vol = hexVolume(ug, minVol);
  ok &= checkNear("slab: volume (n-1)^2", vol, double((n - 1) * (n - 1)), 1e-9);
  ok &= checkRange("slab: smallest hex volume", minVol, 1e-6, 1e300);
  // The mean phase (meanTarget 0.9) after the same untangling: a higher mean scaled Jacobian,
  // the worst and the planes and the volume kept, the serial result in parallel waves.
  {
    auto meanOf = [&](const std::vector<double>& pts, double& worst)
    {
      double sum = 0;
      worst = 1e300;
      for (std::size_t h = 0; h < hexes.size() / 8; ++h)
      {
        const double* c[8];
        for (int k = 0; k < 8; ++k)
          c[k] = &pts[3 * hexes[8 * h + k]];
        const double q = hexshell::hexScaledJacobian(c);
        sum += q;
        worst = std::min(worst, q);
      }
      return sum / double(hexes.size() / 8);
    };
    std::vector<double> smoothed = start, smoothedWaves = start;
    hexshell::UntangleParams mp;
    mp.meanTarget = 0.9;
    const hexshell::UntangleResult rm =
      hexshell::untangleHexes(smoothed, hexes, constraint, m0, m1, triangle, mp);
    mp.parallelFor = waves.parallelFor;
    hexshell::untangleHexes(smoothedWaves, hexes, constraint, m0, m1, triangle, mp);
    double worst0 = 0, worstM = 0;
    const double mean0 = meanOf(xyz, worst0), meanM = meanOf(smoothed, worstM);
    double planeM = 0;
    for (std::int64_t p = 0; p < static_cast<std::int64_t>(smoothed.size() / 3); ++p)
    {
      const int k = static_cast<int>(p / nv);
      if (k == 0 || k == L)
        planeM = std::max(planeM, std::fabs(smoothed[3 * p + 2] - double(k) / L));
    }
    double minVolM;
    const double volM = hexVolume(hexshell::hexGrid(smoothed, hexes), minVolM);
    std::cout << "slab, mean phase: mean scaled Jacobian " << mean0 << " -> " << meanM
              << ", worst " << worst0 << " -> " << worstM << "\n";
    ok &= check("slab mean phase: ok", rm.ok());
    ok &= check("slab mean phase: parallel waves give the serial positions", smoothedWaves == smoothed);
    ok &= checkNear("slab mean phase: inverted after", double(rm.invertedAfter), 0, 0);
    ok &= checkRange("slab mean phase: worst not lower", worstM, worst0 - 1e-12, 1.0);
    ok &= checkRange("slab mean phase: mean raised by >= 0.01", meanM, mean0 + 0.01, 1.0);
    ok &= checkRange("slab mean phase: M0 / M1 vertices on their planes", planeM, 0, 1e-12);
    ok &= checkNear("slab mean phase: volume (n-1)^2", volM, double((n - 1) * (n - 1)), 1e-9);
  }
  // insideShell: the free (middle-level) vertices may only go where it allows. Allowing only
  // x <= 2.5 keeps the middle vertices of column x = 3 (and beyond) at their start; the
  // untangling still succeeds by moving the others.
  {
    std::vector<double> bounded = start;
    hexshell::UntangleParams params;
    params.insideShell = [](const double* x) { return x[0] <= 2.5; };
    const hexshell::UntangleResult rb =
      hexshell::untangleHexes(bounded, hexes, constraint, m0, m1, triangle, params);
    double movedBeyond = 0;
    for (std::int64_t p = 0; p < static_cast<std::int64_t>(bounded.size() / 3); ++p)
    {
      if (constraint[p] == hexshell::VertexConstraint::Free && start[3 * p] > 2.5)
        for (int c = 0; c < 3; ++c)
          movedBeyond = std::max(movedBeyond, std::fabs(bounded[3 * p + c] - start[3 * p + c]));
    }
    std::cout << "slab with insideShell x <= 2.5: worst scaled Jacobian " << rb.minimumAfter
              << ", inverted " << rb.invertedAfter << "\n";
    ok &= check("slab insideShell: ok", rb.ok());
    ok &= checkNear("slab insideShell: free vertices outside x <= 2.5 unmoved", movedBeyond, 0, 0);
    ok &= checkNear("slab insideShell: inverted after", double(rb.invertedAfter), 0, 0);
  }
  // Bad input: a sliding vertex without a start triangle.
  std::vector<std::int64_t> noTriangle = triangle;
  noTriangle[folded] = -1;
  std::vector<double> again = start;
  ok &= check("slab: missing start triangle is InvalidInput",
    hexshell::untangleHexes(
      again, hexes, constraint, m0, m1, noTriangle, hexshell::UntangleParams())
        .status == hexshell::Status::InvalidInput);
  return ok;
}

// The filter on the sphere shell with a folded quad mesh: one quad-mesh vertex of M0 (r = 1)
// moved 0.6 of an edge past its neighbour (projected back onto M0), so the quads around it
// fold and the raw sweep inverts hexes. With Untangle: none inverted, level-0 vertices on M0
// and level-L vertices on M1 within 1e-6 of the diagonal, the volume within 2% of the shell's.
bool checkUntangleFoldedSphere(vtkPolyData* outer, vtkPolyData* inner)
{
  bool ok = true;
  Shell shell = makeShell(outer, inner, 1.0, 0.5);
  vtkSmartPointer<vtkPolyData> quads = quadsOf(outer);
  vtkNew<vtkPolyData> folded;
  vtkNew<vtkPoints> pts;
  pts->DeepCopy(quads->GetPoints());
  folded->SetPoints(pts);
  folded->SetPolys(quads->GetPolys());
  // A vertex of valence 4 and its neighbour along the first quad that uses it.
  const vtkIdType* q0;
  vtkIdType n0;
  quads->GetCellPoints(quads->GetNumberOfCells() / 3, n0, q0);
  const vtkIdType v = q0[0], w = q0[1];
  double pv[3], pw[3], x[3], y[3];
  quads->GetPoint(v, pv);
  quads->GetPoint(w, pw);
  for (int c = 0; c < 3; ++c)
    x[c] = pw[c] + 0.6 * (pw[c] - pv[c]);
  vtkNew<vtkStaticCellLocator> onOuter, onInner;
  onOuter->SetDataSet(outer);
  onOuter->BuildLocator();
  onInner->SetDataSet(inner);
  onInner->BuildLocator();
  auto distance = [](vtkStaticCellLocator* loc, const double* p, double* closest)
  {
    vtkIdType cellId;
    int subId;
    double d2;
    double q[3] = { p[0], p[1], p[2] };
    loc->FindClosestPoint(q, closest, cellId, subId, d2);
    return std::sqrt(d2);
  };
  distance(onOuter, x, y);
  pts->SetPoint(v, y);

  vtkNew<vtkShellHexSweep> raw;
  raw->SetInputData(0, shell.tets);
  raw->SetQuadMeshData(folded);
  raw->UntangleOff();
  std::string warning;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&warning);
  onWarning->SetCallback([](vtkObject*, unsigned long, void* client, void* text)
    { *static_cast<std::string*>(client) = text ? static_cast<const char*>(text) : ""; });
  raw->AddObserver(vtkCommand::WarningEvent, onWarning);
  raw->Update();
  // The warning names the fold, not a crevice (the curves are all of one length here).
  ok &= check("folded sphere: the warning names the folded quads (" + warning + ")",
    warning.find("quad mesh folds") != std::string::npos &&
      warning.find("crevice") == std::string::npos);
  vtkNew<vtkShellHexSweep> sweep;
  sweep->SetInputData(0, shell.tets);
  sweep->SetQuadMeshData(folded);
  ok &= check("folded sphere: Untangle on by default", sweep->GetUntangle());
  sweep->Update();
  vtkUnstructuredGrid* hex = sweep->GetOutput();
  const double rawInverted = fieldValue(raw->GetOutput(), "InvertedHexes");
  std::cout << "folded sphere: inverted " << rawInverted << " -> "
            << fieldValue(hex, "InvertedHexes") << ", worst scaled Jacobian "
            << fieldValue(raw->GetOutput(), "ScaledJacobianMin") << " -> "
            << fieldValue(hex, "ScaledJacobianMin") << ", " << fieldValue(hex, "UntangledVertices")
            << " vertices moved\n";
  ok &= checkRange("folded sphere: inverted hexes without untangling", rawInverted, 1, 1000);
  ok &= checkNear("folded sphere: UntangledVertices without untangling",
    fieldValue(raw->GetOutput(), "UntangledVertices"), 0, 0);
  ok &= checkNear("folded sphere: InvertedHexes", fieldValue(hex, "InvertedHexes"), 0, 0);
  ok &= checkRange("folded sphere: InvertedHexesBeforeUntangling",
    fieldValue(hex, "InvertedHexesBeforeUntangling"), rawInverted, 1000);
  ok &=
    checkRange("folded sphere: ScaledJacobianMin", fieldValue(hex, "ScaledJacobianMin"), 0.3, 1.0);
  ok &= checkRange(
    "folded sphere: ScaledJacobianMean", fieldValue(hex, "ScaledJacobianMean"), 0.9, 1.0);
  ok &=
    checkRange("folded sphere: UntangledVertices", fieldValue(hex, "UntangledVertices"), 1, 200);
  ok &= checkNear("folded sphere: hexes", double(hex->GetNumberOfCells()),
    double(3 * quads->GetNumberOfCells()), 0);
  const vtkIdType nv = quads->GetNumberOfPoints();
  const double diag = 2 * std::sqrt(3.0);
  double off0 = 0, off1 = 0;
  for (vtkIdType p = 0; p < nv; ++p)
  {
    double a[3], b[3], c[3];
    hex->GetPoint(p, a);
    hex->GetPoint(p + 3 * nv, b);
    off0 = std::max(off0, distance(onOuter, a, c));
    off1 = std::max(off1, distance(onInner, b, c));
  }
  // The interior levels' vertices (moved or not) lie inside the shell's tet mesh.
  {
    vtkNew<vtkStaticCellLocator> tetLocator;
    tetLocator->SetDataSet(shell.tets);
    tetLocator->BuildLocator();
    vtkIdType outsideTets = 0;
    for (vtkIdType p = nv; p < 3 * nv; ++p)
    {
      double x[3];
      hex->GetPoint(p, x);
      outsideTets += tetLocator->FindCell(x) < 0 ? 1 : 0;
    }
    ok &= checkNear(
      "folded sphere: interior hex vertices outside the tet mesh", double(outsideTets), 0, 0);
    ok &= checkNear(
      "folded sphere: UntangledVerticesOutside", fieldValue(hex, "UntangledVerticesOutside"), 0, 0);
  }
  ok &= checkRange("folded sphere: level-0 vertices on M0 (x diagonal)", off0 / diag, 0, 1e-6);
  ok &= checkRange("folded sphere: level-L vertices on M1 (x diagonal)", off1 / diag, 0, 1e-6);
  double minVol;
  const double vol = hexVolume(hex, minVol);
  ok &= checkRange("folded sphere: hex volume / tet volume", vol / shell.volume, 0.98, 1.02);
  ok &= checkRange("folded sphere: smallest hex volume", minVol, 1e-12, 1e300);
  return ok;
}

bool checkSweep(
  const std::string& name, vtkPolyData* s0, vtkPolyData* s1, double r0, double r1, int L)
{
  bool ok = true;
  Shell shell = makeShell(s0, s1, r0, r1);
  vtkSmartPointer<vtkPolyData> quads = quadsOf(s0);
  const vtkIdType nq = quads->GetNumberOfCells();
  ok &= checkNear(name + ": quads of M0", double(nq), double(s0->GetNumberOfCells() / 2), 0);
  vtkNew<vtkShellHexSweep> sweep;
  sweep->SetInputData(0, shell.tets);
  sweep->SetQuadMeshData(quads);
  sweep->SetNumberOfLayers(L);
  sweep->Update();
  vtkUnstructuredGrid* hex = sweep->GetOutput();
  ok &= checkNear(name + ": hexes", double(hex->GetNumberOfCells()), double(nq * L), 0);
  ok &= checkNear(name + ": points", double(hex->GetNumberOfPoints()),
    double(s0->GetNumberOfPoints() * (L + 1)), 0);
  if (!ok)
  {
    return false;
  }
  bool onlyHex = true;
  for (vtkIdType c = 0; c < hex->GetNumberOfCells(); ++c)
  {
    onlyHex = onlyHex && hex->GetCellType(c) == VTK_HEXAHEDRON;
  }
  ok &= check(name + ": only VTK_HEXAHEDRON", onlyHex);
  ok &= checkNear(name + ": InvertedHexes", fieldValue(hex, "InvertedHexes"), 0, 0);
  ok &= checkRange(name + ": ScaledJacobianMin", fieldValue(hex, "ScaledJacobianMin"), 0.5, 1.0);
  ok &= checkRange(name + ": ScaledJacobianMean", fieldValue(hex, "ScaledJacobianMean"), 0.9, 1.0);
  ok &= checkRange(name + ": ConditionMax", fieldValue(hex, "ConditionMax"), 1.0, 3.0);
  ok &= check(name + ": OddyMean present", std::isfinite(fieldValue(hex, "OddyMean")));
  double minVol;
  const double vol = hexVolume(hex, minVol);
  ok &= checkRange(name + ": smallest hex volume", minVol, 1e-12, 1e300);
  ok &= checkRange(name + ": hex volume / tet volume", vol / shell.volume, 0.98, 1.02);

  // Layers and quads.
  vtkDataArray* layer = hex->GetCellData()->GetArray("Layer");
  vtkDataArray* quadId = hex->GetCellData()->GetArray("QuadId");
  ok &= check(name + ": Layer and QuadId arrays", layer && quadId);
  if (layer && quadId)
  {
    std::vector<long> perLayer(L, 0);
    bool quadOk = true;
    for (vtkIdType c = 0; c < hex->GetNumberOfCells(); ++c)
    {
      const int l = static_cast<int>(layer->GetTuple1(c));
      if (l >= 0 && l < L)
        ++perLayer[l];
      quadOk = quadOk && quadId->GetTuple1(c) == double(c % nq);
    }
    for (int l = 0; l < L; ++l)
      ok &= checkNear(
        name + ": hexes in layer " + std::to_string(l), double(perLayer[l]), double(nq), 0);
    ok &= check(name + ": QuadId", quadOk);
  }

  // Radial curves, level radii where f = t_k (exact sphere field: 1/r = 1/r0 + t (1/r1 - 1/r0)).
  double worstAngle = 0, worstRadius = 0;
  vtkDataArray* hf = hex->GetPointData()->GetArray("HarmonicField");
  ok &= check(name + ": HarmonicField point data", hf != nullptr);
  const vtkIdType nv = s0->GetNumberOfPoints();
  for (vtkIdType v = 0; v < nv && hf; ++v)
  {
    double p0[3];
    hex->GetPoint(v, p0);
    const double n0 = std::sqrt(p0[0] * p0[0] + p0[1] * p0[1] + p0[2] * p0[2]);
    for (int k = 1; k <= L; ++k)
    {
      double p[3];
      hex->GetPoint(v + k * nv, p);
      const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      const double dot = (p[0] * p0[0] + p[1] * p0[1] + p[2] * p0[2]) / (n * n0);
      worstAngle = std::max(worstAngle, std::acos(std::min(1.0, dot)));
      const double t = hf->GetTuple1(v + k * nv);
      const double r = 1.0 / (1.0 / r0 + t * (1.0 / r1 - 1.0 / r0));
      worstRadius = std::max(worstRadius, std::fabs(n - r) / std::fabs(r1 - r0));
    }
  }
  std::cout << name << ": worst angle to the radial line " << worstAngle
            << " rad, worst level radius error " << worstRadius << " x thickness, hex/tet volume "
            << vol / shell.volume << ", scaled Jacobian " << fieldValue(hex, "ScaledJacobianMin")
            << " / " << fieldValue(hex, "ScaledJacobianMean") << "\n";
  ok &= checkRange(name + ": curves radial (rad)", worstAngle, 0, 0.02);
  // The level points are exact for the P1 interpolant of f; its error against 1/r on this mesh is a
  // few percent of the thickness.
  ok &= checkRange(name + ": level radii (fraction of thickness)", worstRadius, 0, 0.08);

  // Conforming, with two closed genus-0 quad boundaries of nq quads each.
  std::vector<std::int64_t> conn;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < hex->GetNumberOfCells(); ++c)
  {
    hex->GetCellPoints(c, ids);
    for (int k = 0; k < 8; ++k)
      conn.push_back(ids->GetId(k));
  }
  const hexshell::HexFaceReport faces = hexshell::hexFaces(conn);
  ok &= checkNear(name + ": non-conforming faces", double(faces.nonConformingFaces), 0, 0);
  ok &= checkNear(name + ": boundary quads", double(faces.boundaryFaces), double(2 * nq), 0);
  std::vector<std::int64_t> bottom, top;
  for (std::size_t q = 0; q < faces.boundaryQuads.size() / 4; ++q)
  {
    auto& side = faces.boundaryQuads[4 * q] < nv ? bottom : top;
    side.insert(
      side.end(), faces.boundaryQuads.begin() + 4 * q, faces.boundaryQuads.begin() + 4 * q + 4);
  }
  ok &= checkNear(name + ": M0 boundary quads", double(bottom.size() / 4), double(nq), 0);
  ok &= checkNear(
    name + ": M0 boundary Euler characteristic", double(eulerCharacteristic(bottom)), 2, 0);
  ok &=
    checkNear(name + ": M1 boundary Euler characteristic", double(eulerCharacteristic(top)), 2, 0);
  return ok;
}
}

// quadsFaceAgainstSweep + layeredHexes on a 3 x 3 grid of unit squares in z = 0 (wound
// counter-clockwise seen from +z): a sweep toward +z keeps the winding, one toward -z reverses
// it, as do reversed quads toward +z; in all four cases every hex of the one layer is a unit
// cube (scaled Jacobian 1, to rounding), so the orientation gives positive volume.
bool checkQuadOrientation()
{
  bool ok = true;
  const int n = 4;
  const std::int64_t nv = n * n;
  std::vector<std::int64_t> ccw, cw;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
    {
      ccw.insert(ccw.end(), { j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i });
      cw.insert(cw.end(), { j * n + i, (j + 1) * n + i, (j + 1) * n + i + 1, j * n + i + 1 });
    }
  for (const double dz : { 1.0, -1.0 })
  {
    std::vector<double> xyz;
    for (int k = 0; k <= 1; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          xyz.insert(xyz.end(), { double(i), double(j), k * dz });
    auto bottom = [&](std::int64_t v) { return &xyz[3 * v]; };
    auto top = [&](std::int64_t v) { return &xyz[3 * (v + nv)]; };
    for (const bool reversedQuads : { false, true })
    {
      const auto& quads = reversedQuads ? cw : ccw;
      const bool against = hexshell::quadsFaceAgainstSweep(quads, bottom, top);
      const bool expected = (dz < 0) != reversedQuads;
      const std::string what = std::string(dz > 0 ? "toward +z" : "toward -z") +
        (reversedQuads ? ", reversed quads" : "");
      ok &= check("quadsFaceAgainstSweep " + what, against == expected);
      const std::vector<std::int64_t> hexes = hexshell::layeredHexes(quads, nv, 1, against);
      double worst = 2;
      for (std::size_t h = 0; h + 7 < hexes.size(); h += 8)
      {
        const double* x[8];
        for (int c = 0; c < 8; ++c)
        {
          x[c] = &xyz[3 * hexes[h + c]];
        }
        worst = std::min(worst, hexshell::hexScaledJacobian(x));
      }
      ok &= checkNear("scaled Jacobian of the oriented hexes, " + what, worst, 1, 1e-12);
    }
  }
  return ok;
}

int TestShellHexSweep(int, char*[])
{
  bool ok = true;
  const int res = 6;
  auto outer = sphere(1.0, res);
  auto inner = sphere(0.5, res);
  ok &= checkSweep("inward shell (M0 r=1, M1 r=0.5)", outer, inner, 1.0, 0.5, 3);
  ok &= checkSweep("outward shell (M0 r=0.5, M1 r=1)", inner, outer, 0.5, 1.0, 2);
  ok &= checkUntangleSlab();
  ok &= checkQuadOrientation();
  ok &= checkUntangleFoldedSphere(outer, inner);

  // Levels: uniform and graded.
  auto lv = hexshell::sweepLevels(4, hexshell::LayerSpacing::Graded, 0.1, 2.0);
  ok &= check("graded levels", lv.ok() && lv.levels.size() == 5);
  if (lv.ok())
  {
    ok &= checkNear("graded t1", lv.levels[1], 0.1, 1e-15);
    ok &= checkNear("graded t2", lv.levels[2], 0.3, 1e-15);
    ok &= checkNear("graded t3", lv.levels[3], 0.7, 1e-15);
    ok &= checkNear("graded t4", lv.levels[4], 1.0, 0);
  }
  ok &= check("graded levels that overfill fail",
    !hexshell::sweepLevels(4, hexshell::LayerSpacing::Graded, 0.3, 2.0).ok());

  Shell shell = makeShell(outer, inner, 1.0, 0.5);
  auto quads = quadsOf(outer);
  {
    vtkNew<vtkShellHexSweep> graded;
    graded->SetInputData(0, shell.tets);
    graded->SetQuadMeshData(quads);
    graded->SetNumberOfLayers(3);
    graded->SetLayerSpacingToGraded();
    graded->SetFirstLayerThickness(0.2);
    graded->SetGrowthRatio(1.5);
    graded->Update();
    vtkDataArray* hf = graded->GetOutput()->GetPointData()->GetArray("HarmonicField");
    const vtkIdType nv = outer->GetNumberOfPoints();
    ok &= check("graded sweep output",
      hf && graded->GetOutput()->GetNumberOfCells() == 3 * quads->GetNumberOfCells());
    if (hf)
    {
      ok &= checkNear("graded sweep t1", hf->GetTuple1(nv), 0.2, 1e-15);
      ok &= checkNear("graded sweep t2", hf->GetTuple1(2 * nv), 0.5, 1e-15);
      ok &=
        checkNear("InvertedHexes (graded)", fieldValue(graded->GetOutput(), "InvertedHexes"), 0, 0);
    }
  }

  // Errors: zero layers; a quad mesh that is not on M0 (scaled by 1.1).
  std::cout << "(errors expected next)" << std::endl;
  {
    vtkNew<ErrorCounter> errors;
    vtkNew<vtkShellHexSweep> bad;
    bad->AddObserver(vtkCommand::ErrorEvent, errors);
    bad->SetInputData(0, shell.tets);
    bad->SetQuadMeshData(quads);
    bad->SetNumberOfLayers(0);
    bad->Update();
    ok &= check("zero layers: empty output", bad->GetOutput()->GetNumberOfCells() == 0);
    ok &= check("zero layers: error names it (" + errors.GetPointer()->Last + ")",
      errors->Count > 0 && errors->Last.find("zero layers") != std::string::npos);

    vtkNew<vtkPolyData> off;
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    for (vtkIdType i = 0; i < quads->GetNumberOfPoints(); ++i)
    {
      double p[3];
      quads->GetPoint(i, p);
      pts->InsertNextPoint(1.1 * p[0], 1.1 * p[1], 1.1 * p[2]);
    }
    off->SetPoints(pts);
    off->SetPolys(quads->GetPolys());
    errors->Count = 0;
    bad->SetNumberOfLayers(3);
    bad->SetQuadMeshData(off);
    bad->Update();
    ok &= check("quads off M0: empty output", bad->GetOutput()->GetNumberOfCells() == 0);
    ok &= check("quads off M0: error names MaximumDistance (" + errors->Last + ")",
      errors->Count > 0 && errors->Last.find("MaximumDistance") != std::string::npos);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
