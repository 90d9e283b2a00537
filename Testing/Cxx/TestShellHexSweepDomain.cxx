// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellHexSweep's QuadSurface and DomainCoordinates on the paper's Fig. 5 shell (concentric
// spheres of radii 1 (M0) and 0.5 (M1), the exact f(r) at the vertices, HexShellSphereShell.h):
// the cube-sphere quads of the sphere domain (quadmesh/SphereQuadMesh.h) of either sphere,
// swept to the other, L = 3. Every curve is radial, so each hex point's DomainCoordinates (its
// curve's foot on the unit sphere) must be its own direction: to 1e-12 at the feet (the
// central projection of the sphere domain), and above them within the tracer's accuracy on
// this mesh (1e-2: the tracer's own test allows 0.5 degree; measured 5.1e-3 here, 1.7e-3 on a
// mesh with tets ten times smaller, where the vertex gradients limit it); only hexes, none
// inverted, every layer one hex per quad; HarmonicField at level k = t_k from the quads'
// boundary (1 - t_k from M1); Layer 0 at M0 and hex nodes 0-3 toward M0 either way.
#include "HexShellData.h"
#include "HexShellSphereShell.h"
#include "HexShellSphereShellGrid.h"
#include "HexShellTestUtilities.h"
#include "quadmesh/SphereQuadMesh.h"
#include "vtkShellHexSweep.h"

#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

using namespace hexshell_test;

namespace
{
// The sphere-domain quads of one boundary of the shell: its triangles (outward), mapped.
vtkSmartPointer<vtkPolyData> sphereQuads(const SphereShell& s, bool outer, std::string& why)
{
  const auto& src = outer ? s.outerTriangles : s.innerTriangles;
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  std::vector<std::int64_t> local(s.numberOfPoints(), -1);
  for (auto t : src)
  {
    if (!outer)
    {
      std::swap(t[1], t[2]); // M1's triangles face the centre; the map takes outward ones
    }
    hexshell::Triangle u;
    for (int k = 0; k < 3; ++k)
    {
      if (local[t[k]] < 0)
      {
        local[t[k]] = static_cast<std::int64_t>(xyz.size() / 3);
        xyz.insert(xyz.end(), &s.points[3 * t[k]], &s.points[3 * t[k]] + 3);
      }
      u[k] = local[t[k]];
    }
    tris.push_back(u);
  }
  const hexshell::SphereMapResult map = hexshell::mapToSphere(xyz, tris);
  hexshell::SphereQuadParams params;
  params.targetEdgeLength = outer ? 0.2 : 0.1;
  const hexshell::SphereQuadResult q = hexshell::sphereQuadMesh(xyz, tris, map.sphere, params);
  if (!map.ok() || !q.ok() || map.method != hexshell::SphereMapMethod::CentralProjection)
  {
    why = map.message + q.message + " (or not the central projection)";
    return nullptr;
  }
  return hexshell::sphereQuadPolyData(q);
}

bool sweepFrom(const SphereShell& s, vtkUnstructuredGrid* grid, bool fromM1)
{
  const std::string what = fromM1 ? "quads on M1 (r = 0.5)" : "quads on M0 (r = 1)";
  std::string why;
  vtkSmartPointer<vtkPolyData> quads = sphereQuads(s, !fromM1, why);
  if (!check(what + ": sphere-domain quads " + why, quads != nullptr))
  {
    return false;
  }
  const int L = 3;
  vtkNew<vtkShellHexSweep> sweep;
  sweep->SetInputData(0, grid);
  sweep->SetQuadMeshData(quads);
  sweep->SetNumberOfLayers(L);
  sweep->SetQuadSurface(
    fromM1 ? vtkShellHexSweep::QUAD_SURFACE_M1 : vtkShellHexSweep::QUAD_SURFACE_M0);
  sweep->Update();
  vtkUnstructuredGrid* hex = sweep->GetOutput();
  const vtkIdType nq = quads->GetNumberOfPolys(), nv = quads->GetNumberOfPoints();
  bool ok = checkNear(what + ": hexes", hex->GetNumberOfCells(), L * nq, 0);
  if (!ok)
  {
    return false;
  }
  for (vtkIdType h = 0; h < hex->GetNumberOfCells(); ++h)
  {
    ok &= hex->GetCellType(h) == VTK_HEXAHEDRON;
  }
  ok &= check(what + ": only hexes", ok);
  ok &= checkNear(what + ": inverted hexes", fieldValue(hex, "InvertedHexes"), 0, 0);
  std::cout << what << ": " << hex->GetNumberOfCells() << " hexes, SJ min/mean "
            << fieldValue(hex, "ScaledJacobianMin") << " / " << fieldValue(hex, "ScaledJacobianMean")
            << "\n";
  vtkDataArray* f = hex->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* layer = hex->GetCellData()->GetArray("Layer");
  vtkDataArray* domain = hex->GetPointData()->GetArray("DomainCoordinates");
  if (!check(what + ": HarmonicField, Layer, DomainCoordinates", f && layer && domain))
  {
    return false;
  }
  // Levels and layers: level k of the sweep at f = k / L from the quads' side.
  for (int k = 0; k <= L; ++k)
  {
    const double t = static_cast<double>(k) / L;
    ok &= checkNear(what + ": HarmonicField at level " + std::to_string(k),
      f->GetTuple1(k * nv), fromM1 ? 1 - t : t, 1e-12);
  }
  std::vector<vtkIdType> perLayer(L, 0);
  for (vtkIdType h = 0; h < hex->GetNumberOfCells(); ++h)
  {
    const int l = static_cast<int>(layer->GetTuple1(h));
    const int expected = static_cast<int>(h / nq);
    ok &= l == (fromM1 ? L - 1 - expected : expected);
    perLayer[std::min(L - 1, std::max(0, l))]++;
  }
  ok &= check(what + ": Layer counted from M0", ok);
  // Nodes 0-3 on the level toward M0 (r = 1), 4-7 on the one toward M1.
  vtkIdType wrongSide = 0;
  for (vtkIdType h = 0; h < hex->GetNumberOfCells(); ++h)
  {
    vtkCell* cell = hex->GetCell(h);
    double lower = 0, upper = 0;
    for (int i = 0; i < 8; ++i)
    {
      double x[3];
      hex->GetPoint(cell->GetPointId(i), x);
      (i < 4 ? lower : upper) += std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    }
    wrongSide += lower <= upper;
  }
  ok &= checkNear(what + ": hexes whose nodes 0-3 are not toward M0", wrongSide, 0, 0);
  for (int l = 0; l < L; ++l)
  {
    ok &= checkNear(what + ": hexes of layer " + std::to_string(l), perLayer[l], nq, 0);
  }
  // The curves are radial: DomainCoordinates = the point's direction; exactly at the feet
  // (level 0, the domain map itself), within the tracing's accuracy above them.
  double worst = 0, worstFoot = 0;
  for (vtkIdType p = 0; p < hex->GetNumberOfPoints(); ++p)
  {
    double x[3], d[3];
    hex->GetPoint(p, x);
    domain->GetTuple(p, d);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    worst = std::max(worst,
      std::sqrt((d[0] - x[0] / r) * (d[0] - x[0] / r) + (d[1] - x[1] / r) * (d[1] - x[1] / r) +
        (d[2] - x[2] / r) * (d[2] - x[2] / r)));
    worstFoot = p < nv ? worst : worstFoot;
  }
  std::cout << what << ": DomainCoordinates' largest distance from the radial direction "
            << worst << "\n";
  ok &= checkRange(what + ": DomainCoordinates off the radial direction at the feet", worstFoot,
    0, 1e-12);
  ok &= checkRange(what + ": DomainCoordinates off the radial direction", worst, 0, 1e-2);
  return ok;
}
}

int TestShellHexSweepDomain(int, char*[])
{
  SphereShell shell;
  std::string why;
  const bool made = makeSphereShell(4, 4, 5e-5, shell, 1.5, &why);
  if (!check("the sphere shell: " + why, made))
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkUnstructuredGrid> tets = sphereShellGrid(shell);
  const bool fromM0 = sweepFrom(shell, tets, false);
  const bool fromM1 = sweepFrom(shell, tets, true);
  return fromM0 && fromM1 ? EXIT_SUCCESS : EXIT_FAILURE;
}
