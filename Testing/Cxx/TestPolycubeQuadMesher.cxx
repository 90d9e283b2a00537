// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeQuadMesher on the exact polycube maps of vtkHexShellShapeSource (cube-sphere, box
// torus, warped double box torus): every criterion of issue 4 (only quads; closed, manifold,
// one component, M0's Euler characteristic; vertices on M0; no folded quad, mean scaled
// Jacobian >= 0.9; irregular vertices only at corners), the exact quad counts of the lattice
// (6 (2k)^2 on the cube-sphere, 4x when the target halves), and the refusals of bad input.
// Method TriangleSplit on the round torus without any map (T = 1024 triangles, the halves of
// its grid's quads): every triangle paired (P = 512), k^2 (4 P + 3 (T - 2P)) quads (k = 1
// automatic, k = 2 at TargetEdgeLength 0.25 e), closed, oriented, genus 1, every vertex on M0,
// no folded quad, mean quad scaled Jacobian >= 0.95 (measured 0.998: the pairs are the grid's
// quads; unpaired, the three quads per right triangle gave 0.65) and no irregular vertex;
// ChartLabel -1, no PolycubeCoordinates, LatticeSubdivisions k; an open surface refused.
#include "HexShellTestUtilities.h"
#include "QuadMeshChecks.h"
#include "vtkHexShellShapeSource.h"
#include "vtkPolycubeQuadMesher.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

using namespace hexshell_test;

namespace
{
struct ErrorCatcher
{
  std::string last;
  vtkNew<vtkCallbackCommand> cb;
  explicit ErrorCatcher(vtkObject* o)
  {
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject*, unsigned long, void* cd, void* data) {
      static_cast<ErrorCatcher*>(cd)->last = static_cast<const char*>(data);
    });
    o->AddObserver(vtkCommand::ErrorEvent, cb);
  }
};

vtkSmartPointer<vtkPolyData> shape(int which, double radius, int res, double warp)
{
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShape(which);
  src->SetRadius(radius);
  src->SetResolution(res);
  src->SetWarp(warp);
  src->GeneratePolycubeMapOn();
  src->Update();
  return src->GetOutput();
}

vtkSmartPointer<vtkPolyData> mesh(vtkPolyData* m0, double target, int smoothing = 10)
{
  vtkNew<vtkPolycubeQuadMesher> qm;
  qm->SetInputData(m0);
  qm->SetTargetEdgeLength(target);
  qm->SetSmoothingIterations(smoothing);
  qm->Update();
  return qm->GetOutput();
}

bool checkShape(const std::string& name, vtkPolyData* m0, double target, int euler,
  long expectedQuads)
{
  vtkSmartPointer<vtkPolyData> q = mesh(m0, target);
  const quadmesh_check::Numbers n = quadmesh_check::measure(q, m0);
  quadmesh_check::print(name, n);
  bool ok = quadmesh_check::passes(name, n, euler);
  if (expectedQuads > 0)
  {
    ok &= checkNear(name + " quad count", n.quads, expectedQuads, 0);
  }
  ok &= check(name + " has PolycubeCoordinates",
    q->GetPointData()->GetArray("PolycubeCoordinates") != nullptr);
  ok &= check(name + " has LatticeSpacing", q->GetFieldData()->GetArray("LatticeSpacing") != nullptr);
  // SurfaceCellId: the vertex lies on that triangle of M0 (distance to its plane and inside
  // its bounding box, to 1e-9 of the diagonal).
  vtkDataArray* tri = q->GetPointData()->GetArray("SurfaceCellId");
  if (check(name + " has SurfaceCellId", tri != nullptr))
  {
    double worst = 0;
    const double diag = std::sqrt(m0->GetLength2());
    for (vtkIdType i = 0; i < q->GetNumberOfPoints(); ++i)
    {
      const vtkIdType t = static_cast<vtkIdType>(tri->GetTuple1(i));
      double x[3], a[3], b[3], c[3];
      q->GetPoint(i, x);
      const vtkIdType* ids;
      vtkIdType np;
      m0->GetCellPoints(t, np, ids);
      m0->GetPoint(ids[0], a);
      m0->GetPoint(ids[1], b);
      m0->GetPoint(ids[2], c);
      double e1[3], e2[3], n[3], d[3];
      for (int k = 0; k < 3; ++k)
      {
        e1[k] = b[k] - a[k];
        e2[k] = c[k] - a[k];
        d[k] = x[k] - a[k];
      }
      n[0] = e1[1] * e2[2] - e1[2] * e2[1];
      n[1] = e1[2] * e2[0] - e1[0] * e2[2];
      n[2] = e1[0] * e2[1] - e1[1] * e2[0];
      const double ln = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      worst = std::max(worst, std::fabs(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / ln);
      for (int k = 0; k < 3; ++k)
      {
        const double lo = std::min({ a[k], b[k], c[k] }), hi = std::max({ a[k], b[k], c[k] });
        worst = std::max({ worst, lo - x[k], x[k] - hi });
      }
    }
    ok &= checkRange(name + " vertex on its SurfaceCellId triangle", worst, 0, 1e-9 * diag);
  }
  return ok;
}

bool refuses(const std::string& name, vtkPolyData* m0, const std::string& expectedWord)
{
  vtkNew<vtkPolycubeQuadMesher> qm;
  ErrorCatcher err(qm);
  qm->SetInputData(m0);
  qm->Update();
  const bool ok = qm->GetOutput()->GetNumberOfCells() == 0 &&
    err.last.find(expectedWord) != std::string::npos;
  if (!ok)
  {
    std::cout << "FAIL: " << name << " not refused as expected (error: '" << err.last
              << "', output cells " << qm->GetOutput()->GetNumberOfCells() << ")\n";
  }
  return ok;
}

// Smoothing never lowers the minimum quad scaled Jacobian and keeps the vertices on M0;
// without it every vertex is exactly h^-1 of its lattice point: on the cube-sphere the
// radial projection of the PolycubeCoordinates, at distance R from the centre.
bool checkSmoothing(vtkPolyData* sphere, double r)
{
  bool ok = true;
  const quadmesh_check::Numbers raw = quadmesh_check::measure(mesh(sphere, r / 6, 0), sphere);
  const quadmesh_check::Numbers sm = quadmesh_check::measure(mesh(sphere, r / 6, 30), sphere);
  quadmesh_check::print("cube-sphere k=6 no smoothing", raw);
  quadmesh_check::print("cube-sphere k=6 30 sweeps", sm);
  ok &= quadmesh_check::passes("cube-sphere k=6 no smoothing", raw, 2);
  ok &= quadmesh_check::passes("cube-sphere k=6 30 sweeps", sm, 2);
  ok &= checkRange("smoothing keeps the minimum", sm.sjMin - raw.sjMin, -1e-12, 1.0);
  ok &= checkRange("smoothing does not lower the mean much", sm.sjMean - raw.sjMean, -0.005, 1.0);
  vtkSmartPointer<vtkPolyData> q = mesh(sphere, r / 6, 0);
  vtkDataArray* pc = q->GetPointData()->GetArray("PolycubeCoordinates");
  double worst = 0;
  for (vtkIdType i = 0; i < q->GetNumberOfPoints(); ++i)
  {
    double x[3], p[3];
    q->GetPoint(i, x);
    pc->GetTuple(i, p);
    const double lp = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double lx = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    // The vertex lies on a chord of the sphere through the radial direction of p: its
    // direction is p's to the accuracy of the M0 triangulation (flat triangles, n = 8).
    const double cosang = (x[0] * p[0] + x[1] * p[1] + x[2] * p[2]) / (lx * lp);
    worst = std::max(worst, 1.0 - cosang);
  }
  ok &= checkRange("without smoothing, vertex direction = lattice point direction", worst, 0, 1e-3);
  return ok;
}

// Thread-count independence: one thread and the default give the same points (the point
// location writes to precomputed slots and the smoothing moves a colour at a time).
bool checkThreads(vtkPolyData* dbox, double a)
{
  bool ok = true;
  vtkSmartPointer<vtkPolyData> many = mesh(dbox, a / 4, 10);
  vtkSmartPointer<vtkPolyData> one;
  vtkSMPTools::Config config;
  config.MaxNumberOfThreads = 1;
  vtkSMPTools::LocalScope(config, [&]() { one = mesh(dbox, a / 4, 10); });
  double worst = many->GetNumberOfPoints() == one->GetNumberOfPoints() ? 0.0 : 1.0;
  for (vtkIdType i = 0; worst == 0.0 && i < many->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    many->GetPoint(i, x);
    one->GetPoint(i, y);
    worst = std::max({ worst, std::fabs(x[0] - y[0]), std::fabs(x[1] - y[1]), std::fabs(x[2] - y[2]) });
  }
  ok &= checkRange("same points with 1 thread and with " +
      std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) + " threads", worst, 0, 0);
  return ok;
}

// A copy of src without the named array of its point (0), cell (1) or field (2) data.
vtkSmartPointer<vtkPolyData> without(vtkPolyData* src, int where, const char* name)
{
  vtkSmartPointer<vtkPolyData> bad = vtkSmartPointer<vtkPolyData>::New();
  bad->DeepCopy(src);
  vtkFieldData* data = where == 0 ? bad->GetPointData()
    : where == 1                  ? static_cast<vtkFieldData*>(bad->GetCellData())
                                  : bad->GetFieldData();
  data->RemoveArray(name);
  return bad;
}

bool checkRefusals(vtkPolyData* sphere, vtkPolyData* box, double r)
{
  bool ok = true;
  {
    vtkSmartPointer<vtkPolyData> bad = without(sphere, 2, "PolycubeValid");
    vtkNew<vtkIntArray> v;
    v->SetName("PolycubeValid");
    v->InsertNextValue(0);
    bad->GetFieldData()->AddArray(v);
    ok &= refuses("PolycubeValid = 0", bad, "not valid");
  }
  ok &= refuses("no PolycubeCoordinates", without(sphere, 0, "PolycubeCoordinates"),
    "PolycubeCoordinates");
  ok &= refuses("no ChartLabel", without(sphere, 1, "ChartLabel"), "ChartLabel");
  ok &= refuses("no PolycubeLatticeSpacing", without(sphere, 2, "PolycubeLatticeSpacing"),
    "PolycubeLatticeSpacing");
  {
    // Move one P0 vertex off its chart's plane (a point inside the +X face, x = R).
    vtkNew<vtkPolyData> bad;
    bad->DeepCopy(sphere);
    vtkDataArray* pc = bad->GetPointData()->GetArray("PolycubeCoordinates");
    vtkIdType moved = -1;
    for (vtkIdType i = 0; i < pc->GetNumberOfTuples() && moved < 0; ++i)
    {
      double p[3];
      pc->GetTuple(i, p);
      if (std::fabs(p[0] - r) < 1e-12 && std::fabs(p[1]) < 0.5 * r && std::fabs(p[2]) < 0.5 * r)
      {
        p[0] += 0.01 * r;
        pc->SetTuple(i, p);
        moved = i;
      }
    }
    ok &= check("found a +X face point to move", moved >= 0);
    ok &= refuses("non-planar chart", bad, "not planar");
  }
  {
    // A quad among the triangles.
    vtkNew<vtkPolyData> bad;
    bad->DeepCopy(box);
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(bad->GetPolys());
    const vtkIdType q[4] = { 0, 1, 2, 3 };
    polys->InsertNextCell(4, q);
    bad->SetPolys(polys);
    bad->GetCellData()->GetArray("ChartLabel")->InsertNextTuple1(0);
    ok &= refuses("non-triangle cell", bad, "triangle");
  }
  return ok;
}

// Mean edge length of a triangle surface.
double meanEdge(vtkPolyData* surface)
{
  const vtkIdType nt = surface->GetNumberOfCells();
  double edges = 0;
  for (vtkIdType c = 0; c < nt; ++c)
  {
    const vtkIdType* ids;
    vtkIdType np;
    surface->GetCellPoints(c, np, ids);
    for (int e = 0; e < 3; ++e)
    {
      double a[3], b[3];
      surface->GetPoint(ids[e], a);
      surface->GetPoint(ids[(e + 1) % 3], b);
      edges += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
  }
  return edges / (3.0 * nt);
}

// Triangle split of the torus at k subdivisions: no map needed.
bool checkSplit(vtkPolyData* torus, int k, double meanEdge)
{
  bool ok = true;
  const vtkIdType nt = torus->GetNumberOfCells();
  const double MIN_PAIRS = nt / 2.0;
  const std::string name = "torus triangle split k=" + std::to_string(k);
  vtkNew<vtkPolycubeQuadMesher> qm;
  qm->SetInputData(torus);
  qm->SetMethodToTriangleSplit();
  qm->SetTargetEdgeLength(k == 1 ? 0.0 : 0.25 * meanEdge);
  qm->Update();
  vtkPolyData* q = qm->GetOutput();
  const quadmesh_check::Numbers n = quadmesh_check::measure(q, torus);
  quadmesh_check::print(name, n);
  // P pairs give 4 k^2 quads each, the T - 2P other triangles 3 k^2.
  const double pairs = fieldValue(q, "PairedTriangles") / 2;
  ok &= checkNear(name + " quad count k^2 (4 P + 3 (T - 2P))", n.quads,
    k * k * (4 * pairs + 3 * (nt - 2 * pairs)), 0);
  ok &= checkRange(name + " pairs", pairs, MIN_PAIRS, nt / 2.0);
  ok &= check(name + " closed manifold, one component, genus 1",
    n.closedManifold && n.components == 1 && n.euler == 0 && n.nonQuads == 0);
  ok &= checkRange(name + " oriented like M0 (signed volume)", n.signedVolume, 1e-9, 1e300);
  ok &= checkRange(name + " vertices on M0", n.maxDistance, 0, 1e-6 * n.diagonal);
  ok &= checkRange(name + " no folded quad", n.sjMin, 1e-6, 1.0);
  ok &= checkRange(name + " mean quad scaled Jacobian", n.sjMean, 0.95, 1.0);
  ok &= checkNear(name + " no irregular vertex", n.irregular, 0, 0);
  ok &= check(name + " has no PolycubeCoordinates",
    q->GetPointData()->GetArray("PolycubeCoordinates") == nullptr);
  vtkDataArray* label = q->GetCellData()->GetArray("ChartLabel");
  ok &= check(
    name + " ChartLabel -1", label && label->GetRange()[0] == -1 && label->GetRange()[1] == -1);
  ok &= checkNear(name + " LatticeSubdivisions", fieldValue(q, "LatticeSubdivisions"), k, 0);
  ok &= checkNear(name + " LatticeSpacing = 0.5 e / k", fieldValue(q, "LatticeSpacing"),
    0.5 * meanEdge / k, 1e-12 * meanEdge);
  vtkDataArray* tri = q->GetPointData()->GetArray("SurfaceCellId");
  ok &= check(
    name + " has SurfaceCellId", tri && tri->GetRange()[0] >= 0 && tri->GetRange()[1] < nt);
  return ok;
}

bool checkTriangleSplit()
{
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShapeToTorus();
  src->SetResolution(8);
  src->Update();
  vtkPolyData* torus = src->GetOutput();
  const double e = meanEdge(torus);
  for (const int k : { 1, 2 })
  {
    ok &= checkSplit(torus, k, e);
  }
  vtkNew<vtkPolyData> open;
  open->DeepCopy(torus);
  open->DeleteCell(0);
  open->RemoveDeletedCells();
  vtkNew<vtkPolycubeQuadMesher> qm;
  ErrorCatcher err(qm);
  qm->SetInputData(open);
  qm->SetMethodToTriangleSplit();
  qm->Update();
  ok &= check("triangle split of an open surface refused (" + err.last + ")",
    qm->GetOutput()->GetNumberOfCells() == 0 && !err.last.empty());
  return ok;
}

// The XML default equals the C++ in-class default.
bool checkXmlDefaults()
{
  bool ok = true;
  std::string root = HEXSHELL_DATA_DIR; // <source>/Data, which need not exist
  root = root.substr(0, root.find_last_of('/'));
  std::ifstream xml(root + "/Plugin/XML/PolycubeQuadMesh.xml");
  std::stringstream text;
  text << xml.rdbuf();
  const std::string t = text.str();
  vtkNew<vtkPolycubeQuadMesher> qm;
  const std::pair<const char*, double> defaults[] = {
    { "TargetEdgeLength", qm->GetTargetEdgeLength() },
    { "FixCorners", qm->GetFixCorners() ? 1.0 : 0.0 },
    { "SmoothingIterations", static_cast<double>(qm->GetSmoothingIterations()) },
    { "SmoothingTradeFloor", qm->GetSmoothingTradeFloor() },
    { "Method", static_cast<double>(qm->GetMethod()) },
    { "Untangle", qm->GetUntangle() ? 1.0 : 0.0 },
  };
  for (const auto& d : defaults)
  {
    std::smatch m;
    const bool found = std::regex_search(t, m,
      std::regex(std::string("name=\"") + d.first + "\"[^>]*default_values=\"([^\"]*)\""));
    ok &= check(std::string("XML declares ") + d.first, found);
    if (found)
    {
      ok &= checkNear(std::string("XML default ") + d.first, std::stod(m[1]), d.second, 0);
    }
  }
  return ok;
}
}

int TestPolycubeQuadMesher(int, char*[])
{
  bool ok = true;
  const double r = 1.3;

  // Cube-sphere, u = R: each cube face [-R, R]^2 carries (2k)^2 quads.
  vtkSmartPointer<vtkPolyData> sphere = shape(0, r, 8, 0);
  ok &= checkShape("cube-sphere k=4", sphere, r / 4, 2, 6 * 8 * 8);
  ok &= checkShape("cube-sphere k=8", sphere, r / 8, 2, 6 * 16 * 16);
  ok &= checkShape("cube-sphere k=3 (off the input grid)", sphere, r / 3, 2, 6 * 6 * 6);
  ok &= checkShape("cube-sphere automatic", sphere, 0, 2, 6 * 8 * 8);

  // Box torus: 8 cubes of edge a, u = a/2; 32 unit faces of the cube ring, each (2k)^2 quads.
  const double a = 0.8;
  vtkSmartPointer<vtkPolyData> box = shape(2, a, 4, 0);
  ok &= checkShape("box torus k=1", box, a / 2, 0, 32 * 4);
  ok &= checkShape("box torus k=3", box, a / 6, 0, 32 * 36);
  vtkSmartPointer<vtkPolyData> wbox = shape(2, a, 6, 0.05);
  ok &= checkShape("warped box torus k=2", wbox, a / 4, 0, 32 * 16);

  // Double box torus (13 cubes, genus 2: 2*13 + 2*(5+3) + 2*4 = 50 unit faces), warped.
  vtkSmartPointer<vtkPolyData> dbox = shape(3, a, 4, 0.08);
  ok &= checkShape("warped double box torus k=2", dbox, a / 4, -2, 50 * 16);

  ok &= checkSmoothing(sphere, r);
  ok &= checkThreads(dbox, a);
  ok &= checkRefusals(sphere, box, r);
  ok &= checkTriangleSplit();
  ok &= checkXmlDefaults();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
