// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeQuadMesher on the exact polycube maps of vtkHexShellShapeSource and on
// vtkPolycubeMap's maps of the shared models: time, quads, vertices, min/mean quad scaled
// Jacobian, irregular vertices off corners, all criteria of issue 4 met or not, without and
// with smoothing, with and without the untangling (column "unt"). The peer in the same run: locating the same quad vertices on P0 with VTK's
// vtkStaticCellLocator (FindClosestPoint over P0's triangles, build included), the generic
// alternative to the mesher's per-chart rasterisation.
//   bench_quadmesh [model ...]      (default: the shapes, then the models of issue 4)
#include "../Testing/Cxx/QuadMeshChecks.h"
#include "vtkHexShellShapeSource.h"
#include "vtkHexShellSurfaceReader.h"
#include "vtkPolycubeQuadMesher.h"
#if __has_include("vtkPolycubeMap.h")
#include "vtkPolycubeMap.h"
#define HEXSHELL_HAVE_POLYCUBE_MAP 1
#endif

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkTimerLog.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
struct Input
{
  std::string name;
  vtkSmartPointer<vtkPolyData> m0;
  double mapSeconds = 0;
  int valid = 0;
};

Input shape(const std::string& name, int which, int res, double warp)
{
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShape(which);
  src->SetResolution(res);
  src->SetWarp(warp);
  src->GeneratePolycubeMapOn();
  src->Update();
  return { name, src->GetOutput(), 0.0, 1 };
}

Input model(const std::string& name)
{
  Input in{ name, nullptr, 0.0, 0 };
#ifdef HEXSHELL_HAVE_POLYCUBE_MAP
  vtkSmartPointer<vtkPolyData> surface;
  if (name == "sphere" || name == "torus")
  {
    vtkNew<vtkHexShellShapeSource> src;
    src->SetShape(name == "sphere" ? 0 : 1);
    src->SetResolution(name == "sphere" ? 12 : 10);
    src->Update();
    surface = src->GetOutput();
  }
  else
  {
    const char* env = std::getenv("HEXSHELL_MODELS_DIR");
    const std::string dir = env ? env : HEXSHELL_DEFAULT_MODELS_DIR;
    vtkNew<vtkHexShellSurfaceReader> r;
    r->SetFileName((dir + "/" + name).c_str());
    r->Update();
    surface = r->GetOutput();
  }
  if (!surface || surface->GetNumberOfCells() == 0)
  {
    return in;
  }
  vtkNew<vtkPolycubeMap> map;
  map->SetInputData(surface);
  vtkNew<vtkTimerLog> t;
  t->StartTimer();
  map->Update();
  t->StopTimer();
  in.mapSeconds = t->GetElapsedTime();
  in.m0 = map->GetOutput(0);
  vtkDataArray* v = in.m0->GetFieldData()->GetArray("PolycubeValid");
  in.valid = v ? static_cast<int>(v->GetTuple1(0)) : 0;
#endif
  return in;
}

// Peer: VTK's generic locator on P0 for the same lattice points.
double peerSeconds(vtkPolyData* m0, vtkPolyData* quads)
{
  vtkNew<vtkPolyData> p0;
  p0->ShallowCopy(m0);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetData(m0->GetPointData()->GetArray("PolycubeCoordinates"));
  p0->SetPoints(pts);
  vtkDataArray* lattice = quads->GetPointData()->GetArray("PolycubeCoordinates");
  vtkNew<vtkTimerLog> t;
  t->StartTimer();
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(p0);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < lattice->GetNumberOfTuples(); ++i)
  {
    double x[3], cp[3], d2;
    lattice->GetTuple(i, x);
    vtkIdType cid;
    int sub;
    loc->FindClosestPoint(x, cp, cell, cid, sub, d2);
  }
  t->StopTimer();
  return t->GetElapsedTime();
}

void run(const Input& in, double target, int smoothing, bool untangle = true)
{
  vtkNew<vtkPolycubeQuadMesher> qm;
  qm->SetInputData(in.m0);
  qm->SetTargetEdgeLength(target);
  qm->SetSmoothingIterations(smoothing);
  qm->SetUntangle(untangle);
  vtkNew<vtkTimerLog> t;
  t->StartTimer();
  qm->Update();
  t->StopTimer();
  vtkPolyData* q = qm->GetOutput();
  if (q->GetNumberOfCells() == 0)
  {
    std::printf("%-28s %7s %4d %3s  mesher refused the map\n", in.name.c_str(), "", smoothing,
      untangle ? "on" : "off");
    return;
  }
  const quadmesh_check::Numbers n = quadmesh_check::measure(q, in.m0);
  std::vector<double> xyz(3 * in.m0->GetNumberOfPoints());
  const double s = q->GetFieldData()->GetArray("LatticeSpacing")->GetTuple1(0);
  int chi = 0;
  {
    std::vector<hexshell::Triangle> tris;
    for (vtkIdType i = 0; i < in.m0->GetNumberOfPoints(); ++i)
    {
      in.m0->GetPoint(i, &xyz[3 * i]);
    }
    for (vtkIdType c = 0; c < in.m0->GetNumberOfCells(); ++c)
    {
      const vtkIdType* ids;
      vtkIdType np;
      in.m0->GetCellPoints(c, np, ids);
      tris.push_back({ ids[0], ids[1], ids[2] });
    }
    chi = hexshell::analyzeSurface(xyz, tris).eulerCharacteristic;
  }
  std::cout.setstate(std::ios::failbit); // silence the FAIL lines; the table says it
  const bool ok = quadmesh_check::passes(in.name, n, chi);
  std::cout.clear();
  const double peer = smoothing == 0 ? peerSeconds(in.m0, q) : 0.0;
  std::printf("%-28s %7.4g %4d %3s %8ld %8ld %9.2f %9.2f %8.4f %8.4f %5ld %4s %8.2f\n",
    in.name.c_str(), s, smoothing, untangle ? "on" : "off", n.quads, n.vertices, 1e3 * t->GetElapsedTime(), 1e3 * peer, n.sjMin, n.sjMean,
    n.irregularNonCorner, ok ? "yes" : "NO", in.mapSeconds);
}
}

int main(int argc, char* argv[])
{
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i)
  {
    models.emplace_back(argv[i]);
  }
  std::printf("%-28s %7s %4s %3s %8s %8s %9s %9s %8s %8s %5s %4s %8s\n", "input", "s", "smth", "unt", "quads",
    "verts", "mesh ms", "peer ms", "SJ min", "SJ mean", "irr", "ok", "map s");
  if (models.empty())
  {
    const Input sphere = shape("cube-sphere n=32", 0, 32, 0);
    for (double target : { 0.25, 0.125, 0.0625, 0.03125 })
    {
      run(sphere, target, 0);
    }
    run(sphere, 0.0625, 10);
    const Input box = shape("box torus n=16", 2, 16, 0);
    run(box, 0.125, 0);
    run(box, 0.0625, 0);
    const Input dbox = shape("warped dbl box torus n=16", 3, 16, 0.08);
    run(dbox, 0.125, 0);
    run(dbox, 0.0625, 0);
    run(dbox, 0.0625, 10);
    models = { "sphere", "torus", "cuboid_torus_with_step.stl", "eight.off", "bunny.obj",
      "rocker-arm.obj", "kitten.nf20k.off", "fandisk.obj", "blub_triangulated.obj", "bob_tri.obj",
      "moai.obj", "fertility.off", "armadillo.obj" };
  }
#ifndef HEXSHELL_HAVE_POLYCUBE_MAP
  std::printf("(vtkPolycubeMap is not built in this tree: no model maps)\n");
  models.clear();
#endif
  for (const std::string& name : models)
  {
    const Input in = model(name);
    if (!in.m0)
    {
      std::printf("%-28s could not be read\n", name.c_str());
      continue;
    }
    if (!in.valid)
    {
      std::printf("%-28s PolycubeValid = 0 (map %.2f s): not meshed\n", name.c_str(), in.mapSeconds);
      continue;
    }
    run(in, 0.0, 10, false); // the smoothing alone (before the untangling existed)
    for (int smoothing : { 0, 10, 20 })
    {
      run(in, 0.0, smoothing);
    }
  }
  return 0;
}
