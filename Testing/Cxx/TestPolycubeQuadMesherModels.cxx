// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeQuadMesher on the automatic polycube maps of vtkPolycubeMap: a generated sphere
// and torus and the shared models cuboid_torus_with_step.stl, eight.off, bunny.obj, bob_tri.obj
// (genus 1) and fandisk.obj (through the single-cube fallback of vtkPolycubeMap), and the
// kitten and rocker-arm: the rocker-arm's map squeezes so much that h^-1 folds quads (the
// untangling must unfold them); the kitten's, since the distortion reduction of
// vtkPolycubeMap (Core/PolycubeDistortion.h), less (it must meet every criterion). Where
// vtkPolycubeMap reports PolycubeValid = 1, the quad mesh must meet every criterion of issue 4
// (only quads; closed, manifold, one component, M0's Euler characteristic; vertices on M0
// within 1e-6 of the diagonal; no folded quad, mean scaled Jacobian >= 0.9; irregular vertices
// only at corners) and halving TargetEdgeLength must multiply the quad count by 4 (+-15%). A
// map with PolycubeValid = 0 must be refused; that case is reported as skipped for the
// criteria. The whole test is skipped where vtkPolycubeMap is not built yet.
#include "HexShellTestUtilities.h"

#if __has_include("vtkPolycubeMap.h")
#include "QuadMeshChecks.h"
#include "common/SurfaceCheck.h"
#include "vtkHexShellShapeSource.h"
#include "vtkPolycubeMap.h"
#include "vtkPolycubeQuadMesher.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
int eulerOf(vtkPolyData* pd)
{
  std::vector<double> xyz(3 * pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    pd->GetPoint(i, &xyz[3 * i]);
  }
  std::vector<hexshell::Triangle> tris;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    pd->GetCellPoints(c, n, ids);
    if (n == 3)
    {
      tris.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  return hexshell::analyzeSurface(xyz, tris).eulerCharacteristic;
}

// Returns false on a failed criterion; counts the models whose map was valid. `folds` = 1: the
// map squeezes so that h^-1 folds quads: without smoothing and untangling the mesh must fold
// (minimum scaled Jacobian < 0), with the defaults every criterion holds and the minimum is at
// least `minimumSJ`; `folds` = 2: the minimum is at least `minimumSJ` with the defaults and
// every criterion holds with the untangling off too. `halved`: also the halved target, with
// free and fixed corners.
bool checkModel(const std::string& name, vtkPolyData* surface, int& meshed, int folds = 0,
  double minimumSJ = 0, bool halved = true)
{
  vtkNew<vtkPolycubeMap> map;
  map->SetInputData(surface);
  map->Update();
  vtkPolyData* m0 = map->GetOutput(0);
  vtkDataArray* valid = m0->GetFieldData()->GetArray("PolycubeValid");
  if (!valid || valid->GetTuple1(0) != 1)
  {
    std::cout << "SKIPPED part: " << name << ": vtkPolycubeMap gave PolycubeValid = "
              << (valid ? valid->GetTuple1(0) : -1) << "; checking only that it is refused\n";
    vtkNew<vtkPolycubeQuadMesher> qm;
    qm->SetInputData(m0);
    qm->Update();
    return check(name + ": an invalid map is refused", qm->GetOutput()->GetNumberOfCells() == 0);
  }
  ++meshed;
  const int chi = eulerOf(m0);
  vtkNew<vtkPolycubeQuadMesher> qm;
  qm->SetInputData(m0);
  qm->Update();
  const quadmesh_check::Numbers n = quadmesh_check::measure(qm->GetOutput(), m0);
  quadmesh_check::print(name + " (automatic)", n);
  bool ok = quadmesh_check::passes(name, n, chi);
  if (folds)
  {
    ok &= checkRange(name + ": untangled minimum scaled Jacobian", n.sjMin, minimumSJ, 1.0);
    if (folds == 1)
    {
      vtkNew<vtkPolycubeQuadMesher> raw;
      raw->SetInputData(m0);
      raw->UntangleOff();
      raw->SetSmoothingIterations(0);
      raw->Update();
      const quadmesh_check::Numbers f = quadmesh_check::measure(raw->GetOutput(), m0);
      quadmesh_check::print(name + " (h^-1 of the lattice, no smoothing or untangling)", f);
      ok &= checkRange(name + ": h^-1 of the lattice folds quads", f.sjMin, -1.0, 0.0);
    }
    else
    {
      vtkNew<vtkPolycubeQuadMesher> off;
      off->SetInputData(m0);
      off->UntangleOff();
      off->Update();
      const quadmesh_check::Numbers f = quadmesh_check::measure(off->GetOutput(), m0);
      quadmesh_check::print(name + " (untangling off)", f);
      ok &= quadmesh_check::passes(name + " untangling off", f, chi);
    }
  }
  if (!halved)
  {
    return ok;
  }
  // Halving the target: about four times the quads (exactly 4 when both spacings divide u).
  vtkDataArray* s = qm->GetOutput()->GetFieldData()->GetArray("LatticeSpacing");
  if (check(name + ": LatticeSpacing", s != nullptr))
  {
    vtkNew<vtkPolycubeQuadMesher> fine;
    fine->SetInputData(m0);
    fine->SetTargetEdgeLength(0.5 * s->GetTuple1(0));
    fine->Update();
    const quadmesh_check::Numbers f = quadmesh_check::measure(fine->GetOutput(), m0);
    quadmesh_check::print(name + " (target halved)", f);
    ok &= quadmesh_check::passes(name + " halved", f, chi);
    ok &= checkRange(name + ": quad count ratio at half the target", double(f.quads) / n.quads, 3.4, 4.6);
    // Fixed corners must meet the criteria too. (Moving them, the default, usually raises the
    // minimum scaled Jacobian, but not always: on the bunny's shape-following map at half the
    // target, 0.027 free against 0.068 fixed, both above 0.)
    vtkNew<vtkPolycubeQuadMesher> fixed;
    fixed->SetInputData(m0);
    fixed->SetTargetEdgeLength(0.5 * s->GetTuple1(0));
    fixed->FixCornersOn();
    fixed->Update();
    const quadmesh_check::Numbers fx = quadmesh_check::measure(fixed->GetOutput(), m0);
    quadmesh_check::print(name + " (target halved, corners fixed)", fx);
    ok &= quadmesh_check::passes(name + " halved, corners fixed", fx, chi);
  }
  return ok;
}
}

int TestPolycubeQuadMesherModels(int, char*[])
{
  bool ok = true;
  int meshed = 0;
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(sphere->GetOutputPort());
    tri->Update();
    ok &= checkModel("generated sphere", tri->GetOutput(), meshed);
  }
  {
    vtkNew<vtkHexShellShapeSource> torus;
    torus->SetShapeToTorus();
    torus->SetRadius(2.0);
    torus->SetMinorRadius(0.7);
    torus->SetResolution(10);
    torus->Update();
    ok &= checkModel("generated torus", torus->GetOutput(), meshed);
  }
  // A model that is absent is skipped; one that cannot be read fails the test.
  int code = EXIT_SUCCESS;
  for (const char* name : { "cuboid_torus_with_step.stl", "eight.off", "bunny.obj", "bob_tri.obj", "fandisk.obj" })
  {
    vtkSmartPointer<vtkPolyData> pd = readModel(name, code);
    ok &= pd ? checkModel(name, pd, meshed) : code == SKIPPED;
  }
  // The two maps that squeeze most. Rocker-arm: h^-1 folds quads and the untangling unfolds
  // them: minimum scaled Jacobian >= 0.1 (the untangling's margin). Kitten: >= 0.03 with and
  // without the untangling. The means by the criteria (>= 0.9). Both only at the automatic
  // target, to keep the test short (bench/README.md has the measured values).
  for (const char* name : { "kitten.nf20k.off", "rocker-arm.obj" })
  {
    vtkSmartPointer<vtkPolyData> pd = readModel(name, code);
    if (!pd)
    {
      ok &= code == SKIPPED;
      continue;
    }
    const bool kitten = std::string(name) == "kitten.nf20k.off";
    ok &= checkModel(name, pd, meshed, kitten ? 2 : 1, kitten ? 0.03 : 0.1, false);
  }
  std::cout << meshed << " of the surfaces had a valid polycube map and were quad-meshed\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
#else
#include <iostream>
int TestPolycubeQuadMesherModels(int, char*[])
{
  std::cout << "SKIPPED: vtkPolycubeMap is not built in this tree yet\n";
  return hexshell_test::SKIPPED;
}
#endif
