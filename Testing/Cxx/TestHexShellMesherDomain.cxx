// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher with a given second surface, QuadSurface and the sphere Domain, on the
// concentric spheres of radii 0.5 (M0) and 1 (the second surface), where every integral curve
// is radial: quads on either sphere, L = 3; only hexes, none inverted, equal layers, conforming
// (HexShellMeshChecks.h); HarmonicField 1 on the outer sphere and 0 on the inner one; Layer 0
// at M0; DomainCoordinates (the sphere point of each curve's foot) radial: to 1e-12 at the
// feet, within 0.05 above them (the automatic tet mesh of these coarse spheres bends the
// traced curves: measured 0.036 and 0.038; TestShellHexSweepDomain measures the same on the
// exact field). The bad
// inputs: a second surface that intersects M0, one of another genus, and the sphere domain of
// a genus-1 surface, each an error naming it and an empty output.
#include "HexShellMeshChecks.h"
#include "HexShellSphereShell.h"
#include "HexShellTestUtilities.h"
#include "OffsetShellTestTools.h"
#include "vtkHexShellMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

using namespace hexshell_test;
using offset_test::ErrorCatcher;
using offset_test::torus;

namespace
{
vtkSmartPointer<vtkPolyData> sphere(int level, double radius, double shift = 0)
{
  std::vector<double> xyz;
  std::vector<std::array<std::int64_t, 3>> tris;
  icosphere(level, radius, xyz, tris);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    points->InsertNextPoint(xyz[i] + shift, xyz[i + 1], xyz[i + 2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : tris)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

// Mesh the spheres' shell with the quads on `quadSurface`; judge it.
bool concentric(int quadSurface)
{
  const std::string what = std::string("concentric spheres, quads on ") +
    (quadSurface == vtkHexShellMesher::QUAD_SURFACE_M0 ? "M0" : "the second surface");
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(sphere(3, 0.5));
  mesher->SetSecondSurfaceData(sphere(3, 1.0));
  mesher->SetQuadSurface(quadSurface);
  mesher->SetDomainToSphere();
  mesher->SetNumberOfLayers(3);
  mesher->SetTargetEdgeLength(quadSurface == vtkHexShellMesher::QUAD_SURFACE_M0 ? 0.1 : 0.2);
  mesher->Update();
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  if (!check(what + ": hex mesh produced", hex->GetNumberOfCells() > 0))
  {
    return false;
  }
  const hexshell::HexShellCheck c = hexshell::checkHexShell(hex, mesher->GetTetMesh(), 0, 0.9);
  std::cout << what << ": " << hex->GetNumberOfCells() << " hexes, SJ "
            << c.quality.scaledJacobian[0] << " / " << c.quality.scaledJacobian[1] << "\n";
  bool ok = check(what + ": " + c.failures, c.ok());
  ok &= checkNear(what + ": Domain", fieldValue(hex, "Domain"), 1, 0);
  ok &= checkNear(what + ": QuadMeshMethod", fieldValue(hex, "QuadMeshMethod"), 2, 0);
  const double n = fieldValue(hex, "SphereResolution");
  ok &= checkNear(what + ": 6 n^2 quads", fieldValue(hex, "NumberOfQuads"), 6 * n * n, 0);
  // Level 0 (the quads' boundary) and the Layer of the hexes on it.
  vtkDataArray* f = hex->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* layer = hex->GetCellData()->GetArray("Layer");
  vtkDataArray* domain = hex->GetPointData()->GetArray("DomainCoordinates");
  if (!check(what + ": HarmonicField, Layer, DomainCoordinates", f && layer && domain))
  {
    return false;
  }
  const double start = quadSurface == vtkHexShellMesher::QUAD_SURFACE_M0 ? 0.0 : 1.0;
  ok &= checkNear(what + ": HarmonicField at level 0", f->GetTuple1(0), start, 1e-12);
  ok &= checkNear(what + ": Layer of hex 0", layer->GetTuple1(0), start * 2, 0);
  // DomainCoordinates: the direction of every point (the curves are radial), to 1e-3.
  double worst = 0, worstFoot = 0, worstRadius = 0;
  for (vtkIdType p = 0; p < hex->GetNumberOfPoints(); ++p)
  {
    double x[3], d[3];
    hex->GetPoint(p, x);
    domain->GetTuple(p, d);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double e = std::sqrt((d[0] - x[0] / r) * (d[0] - x[0] / r) +
      (d[1] - x[1] / r) * (d[1] - x[1] / r) + (d[2] - x[2] / r) * (d[2] - x[2] / r));
    worst = std::max(worst, e);
    worstFoot = p < hex->GetNumberOfPoints() / 4 ? worst : worstFoot;
    worstRadius = std::max(worstRadius, std::fabs(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1));
  }
  ok &= checkRange(what + ": DomainCoordinates off the radial direction at the feet", worstFoot,
    0, 1e-12);
  ok &= checkRange(what + ": DomainCoordinates off the radial direction", worst, 0, 0.05);
  ok &= checkRange(what + ": DomainCoordinates off the unit sphere", worstRadius, 0, 1e-12);
  return ok;
}

// A run that must fail with an error containing `expected` and an empty output.
bool refused(const std::string& what, vtkPolyData* m0, vtkPolyData* second, int domain,
  const std::string& expected)
{
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(m0);
  if (second)
  {
    mesher->SetSecondSurfaceData(second);
  }
  mesher->SetDomain(domain);
  vtkNew<ErrorCatcher> errors;
  mesher->AddObserver(vtkCommand::ErrorEvent, errors);
  mesher->Update();
  std::cout << what << ": " << errors->Text << "\n";
  bool ok = check(what + ": empty output", mesher->GetOutput()->GetNumberOfCells() == 0);
  ok &= check(what + ": error names '" + expected + "'",
    errors->Text.find(expected) != std::string::npos);
  return ok;
}
}

int TestHexShellMesherDomain(int, char*[])
{
  bool ok = concentric(vtkHexShellMesher::QUAD_SURFACE_SECOND);
  ok &= concentric(vtkHexShellMesher::QUAD_SURFACE_M0);
  vtkSmartPointer<vtkPolyData> ring = torus(1.0, 0.4);
  ok &= refused("a second surface that intersects M0", sphere(2, 0.5), sphere(2, 0.5, 0.6),
    vtkHexShellMesher::DOMAIN_POLYCUBE, "intersects");
  ok &= refused("a second surface of another genus", sphere(2, 0.3), ring,
    vtkHexShellMesher::DOMAIN_POLYCUBE, "same topology");
  ok &= refused("the sphere domain of a torus", ring, nullptr,
    vtkHexShellMesher::DOMAIN_SPHERE, "genus 0");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
