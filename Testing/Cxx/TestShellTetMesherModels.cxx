// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher with its defaults on the bunny's shell at +1% of the bounding-box diagonal
// (M1 from vtkOffsetShell): the case where, before the seeds followed M0's normals, one
// integral curve in a thousand crossed a single tet (at the ears' rims the closest point of
// M1 lies up to 60 degrees off the direction the curve leaves in), and where, with the seeds
// alone, 1.1% of the curves from M0's triangle centroids crossed two (a big M0 triangle
// under an M1 vertex). The integral curves of the harmonic field (vtkShellHarmonicField, then
// vtkShellStreamTracer) from every vertex of M0 and from every centroid of an M0 triangle must
// reach M1 and cross at least three tets, counted as the distinct tets that contain the
// curve's points sampled every |d|/64 (ends excluded; a lower bound; hexshell::cellsAlongCurve
// of Filters/HexShellTetCrossings.h, which bench_tetgen uses too). No tet may be made of
// three M0 vertices and one M1 vertex (the mesher splits them), the tets' volume must equal
// vol(M1) - vol(M0) to 1e-6, and the mesh must stay under 160k tets (111k measured with the
// face splits at M0 vertices facing an M1 edge, 90.9k before them; 238k with seed columns on
// the centroids too, 644k with those and the old bound). The rocker-arm inward at 1%, where
// 0.2% of the vertex curves crossed two tets before those splits, is measured in
// bench/bench_tetgen only (its mesh, field and 30k curves take over a minute on the loaded
// machine). No interior face may have its three vertices on M1 (a ridge of the field where
// curves end short of M1): checked on the bunny and on the fandisk's shell at +1%, which has
// such faces along its creases before the mesher splits them.
#include "HexShellTestUtilities.h"
#include "HexShellTetCrossings.h"
#include "vtkOffsetShell.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellStreamTracer.h"
#include "vtkShellTetMesher.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

using namespace hexshell_test;

namespace
{
// Interior faces (shared by two tets) whose three vertices lie on M1 (ShellBoundary 1): the
// harmonic field is 1 all over such a face, a ridge where integral curves would end short of
// M1; the mesher splits them (RidgeFacesSplit).
vtkIdType ridgeFaces(vtkUnstructuredGrid* mesh)
{
  vtkDataArray* pb = mesh->GetPointData()->GetArray("ShellBoundary");
  std::vector<std::array<vtkIdType, 3>> faces;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t)
  {
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(t, n, ids);
    for (int k = 0; k < 4; ++k)
    {
      std::array<vtkIdType, 3> f = { ids[(k + 1) % 4], ids[(k + 2) % 4], ids[(k + 3) % 4] };
      if (pb->GetTuple1(f[0]) == 1 && pb->GetTuple1(f[1]) == 1 && pb->GetTuple1(f[2]) == 1)
      {
        std::sort(f.begin(), f.end());
        faces.push_back(f);
      }
    }
  }
  std::sort(faces.begin(), faces.end());
  vtkIdType shared = 0;
  for (std::size_t i = 1; i < faces.size(); ++i)
  {
    shared += faces[i] == faces[i - 1];
  }
  return shared;
}

/// The tets of a shell: positive volumes summing to the shell's volume, none of three M0 and
/// one M1 vertices, no interior face with three M1 vertices.
bool checkTets(vtkUnstructuredGrid* mesh, vtkPolyData* shell)
{
  bool ok = true;
  const vtkIdType nTets = mesh->GetNumberOfCells();
  vtkDataArray* pb = mesh->GetPointData()->GetArray("ShellBoundary");
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->SetTetQualityMeasureToVolume();
  quality->Update();
  vtkDataArray* volumes = quality->GetOutput()->GetCellData()->GetArray("Quality");
  double total = 0.0, smallest = VTK_DOUBLE_MAX;
  vtkIdType spanning = 0;
  for (vtkIdType t = 0; t < nTets; ++t)
  {
    const double v = volumes->GetTuple1(t);
    total += v;
    smallest = std::min(smallest, v);
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(t, n, ids);
    int on0 = 0, on1 = 0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      on0 += pb->GetTuple1(ids[k]) == 0;
      on1 += pb->GetTuple1(ids[k]) == 1;
    }
    spanning += on0 == 3 && on1 == 1;
  }
  ok &= check("every tet of positive volume", smallest > 0);
  ok &= checkNear("tets of three M0 and one M1 vertices", static_cast<double>(spanning), 0, 0);
  ok &= checkNear("interior faces with three M1 vertices", static_cast<double>(ridgeFaces(mesh)), 0, 0);
  // The shell's volume from the two surfaces (divergence theorem over ShellBoundary 0 and 1).
  double vol[2] = { 0, 0 };
  vtkDataArray* sb = shell->GetCellData()->GetArray("ShellBoundary");
  for (vtkIdType c = 0; c < shell->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    shell->GetCellPoints(c, n, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      shell->GetPoint(ids[k], p[k]);
    }
    double cr[3];
    vtkMath::Cross(p[1], p[2], cr);
    vol[static_cast<int>(sb->GetTuple1(c))] += vtkMath::Dot(p[0], cr) / 6.0;
  }
  ok &= checkNear("tet volume / (vol(M1) - vol(M0))", total / (vol[1] - vol[0]), 1.0, 1e-6);

  return ok;
}

/// Integral curves of the harmonic field from every M0 vertex (the first n0 points of the
/// shell) and every M0 triangle centroid reach M1 across at least three tets.
bool checkCurves(vtkUnstructuredGrid* mesh, vtkPolyData* shell, vtkIdType n0, double d)
{
  bool ok = true;
  vtkDataArray* sb = shell->GetCellData()->GetArray("ShellBoundary");
  vtkNew<vtkShellHarmonicField> harmonic;
  harmonic->SetInputData(mesh);
  vtkNew<vtkPoints> seedPoints;
  seedPoints->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < n0; ++i)
  {
    seedPoints->InsertNextPoint(shell->GetPoint(i));
  }
  for (vtkIdType c = 0; c < shell->GetNumberOfCells(); ++c)
  {
    if (sb->GetTuple1(c) != 0)
    {
      continue;
    }
    double x[3];
    hexshell::cellCentroid(shell, c, x);
    seedPoints->InsertNextPoint(x);
  }
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(seedPoints);
  vtkNew<vtkShellStreamTracer> tracer;
  tracer->SetInputConnection(0, harmonic->GetOutputPort());
  tracer->SetInputData(1, seeds);
  tracer->Update();
  vtkPolyData* curves = tracer->GetOutput();
  vtkDataArray* reason = curves->GetCellData()->GetArray("ReasonForTermination");
  vtkDataArray* seedId = curves->GetCellData()->GetArray("SeedId");
  ok &= check("curves with ReasonForTermination and SeedId", reason && seedId);
  ok &= checkNear("curves", static_cast<double>(curves->GetNumberOfCells()),
    static_cast<double>(seedPoints->GetNumberOfPoints()), 0);
  if (!reason || !seedId)
  {
    return false;
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  int fewest[2] = { 1 << 30, 1 << 30 };
  vtkIdType under3[2] = { 0, 0 }, notReached = 0;
  for (vtkIdType c = 0; c < curves->GetNumberOfCells(); ++c)
  {
    if (reason->GetTuple1(c) != 1)
    {
      ++notReached;
      continue;
    }
    const int kind = seedId->GetTuple1(c) < n0 ? 0 : 1;
    const int crossed = hexshell::cellsAlongCurve(curves, c, locator, d / 64.0);
    fewest[kind] = std::min(fewest[kind], crossed);
    under3[kind] += crossed < 3;
  }
  std::cout << "curves from " << n0 << " vertices: fewest " << fewest[0] << " tets, " << under3[0]
            << " under 3; from " << seedPoints->GetNumberOfPoints() - n0
            << " centroids: fewest " << fewest[1] << ", " << under3[1] << " under 3; "
            << notReached << " did not reach M1\n";
  ok &= checkNear("curves that did not reach M1", static_cast<double>(notReached), 0, 0);
  ok &= checkRange("fewest tets crossed, curves from M0's vertices", fewest[0], 3, 1e9);
  ok &= checkRange("fewest tets crossed, curves from M0's triangle centroids", fewest[1], 3, 1e9);

  return ok;
}

/// The fandisk's shell at +1%: M1's valleys along the creases hold tets that bridge them, with
/// interior faces on M1 (RidgeFacesSplit 12 measured; before the splits, 68 integral curves
/// from the quad mesh's vertices ended on such faces, up to 0.37 thicknesses short of M1).
/// Where the shared models are absent, Data/'s cube minus a sphere (sharp edges where the
/// spherical cut meets the flat faces) takes its place.
bool checkRidgeFaces()
{
  bool ok = true;
  const std::string fandiskPath =
    findModel("fandisk.obj").empty() ? modelPath("cube_minus_sphere.obj") : modelPath("fandisk.obj");
  auto fandisk = fandiskPath.empty() ? nullptr : readSurface(fandiskPath);
  if (!fandisk)
  {
    return false;
  }
  double b[6];
  fandisk->GetBounds(b);
  vtkNew<vtkOffsetShell> fandiskOffset;
  fandiskOffset->SetInputData(fandisk);
  fandiskOffset->SetThickness(0.01 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4])));
  fandiskOffset->SetThicknessUnitsToModelUnits();
  vtkNew<vtkShellTetMesher> fandiskMesher;
  fandiskMesher->SetInputConnection(fandiskOffset->GetOutputPort());
  fandiskMesher->Update();
  vtkUnstructuredGrid* fm = fandiskMesher->GetOutput();
  vtkDataArray* ridgeSplit = fm->GetFieldData()->GetArray("RidgeFacesSplit");
  std::cout << "fandisk +1%: " << fm->GetNumberOfCells() << " tets, ridge faces split "
            << (ridgeSplit ? ridgeSplit->GetTuple1(0) : -1) << "\n";
  ok &= check("fandisk +1% tet mesh", fm->GetNumberOfCells() > 0 && ridgeSplit);
  if (fm->GetNumberOfCells() > 0 && ridgeSplit)
  {
    ok &= checkRange("fandisk: ridge faces split", ridgeSplit->GetTuple1(0), 1, 1000);
    ok &= checkNear("fandisk: interior faces with three M1 vertices",
      static_cast<double>(ridgeFaces(fm)), 0, 0);
  }
  return ok;
}
}

int TestShellTetMesherModels(int, char*[])
{
  int exitCode = 0;
  // The bunny where the shared models are; else a genus-0 organic model of Data/ of the same
  // size (goathead.obj, 5522 triangles) for the same checks.
  auto m0 = readModel(findModel("bunny.obj").empty() ? "goathead.obj" : "bunny.obj", exitCode);
  if (!m0)
  {
    return exitCode;
  }
  bool ok = true;
  double b[6];
  m0->GetBounds(b);
  const double diag =
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const double d = 0.01 * diag;
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputData(m0);
  offset->SetThickness(d);
  offset->SetThicknessUnitsToModelUnits();
  offset->Update();
  vtkPolyData* shell = offset->GetOutput();
  ok &= check("offset shell", shell->GetNumberOfCells() > m0->GetNumberOfCells());
  if (!ok)
  {
    return EXIT_FAILURE;
  }

  vtkNew<vtkShellTetMesher> mesher;
  mesher->SetInputData(shell);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  mesher->Update();
  timer->StopTimer();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const vtkIdType nTets = mesh->GetNumberOfCells();
  std::cout << "bunny +1%: " << nTets << " tets, " << mesh->GetNumberOfPoints() << " points in "
            << timer->GetElapsedTime() << " s; seeds "
            << mesh->GetFieldData()->GetArray("InteriorSeedsUsed")->GetTuple1(0)
            << ", spanning tets split "
            << mesh->GetFieldData()->GetArray("SpanningTetsSplit")->GetTuple1(0)
            << ", M0-vertex/M1-edge faces split "
            << mesh->GetFieldData()->GetArray("CrossingFacesSplit")->GetTuple1(0) << "\n";
  ok &= checkRange("tets", static_cast<double>(nTets), 50000, 160000);
  if (nTets == 0)
  {
    return EXIT_FAILURE;
  }

  ok &= checkTets(mesh, shell);
  ok &= checkCurves(mesh, shell, m0->GetNumberOfPoints(), d);
  ok &= checkRidgeFaces();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
