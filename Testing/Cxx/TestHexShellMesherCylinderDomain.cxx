// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher with Domain Cylinder on Data/goathead.obj (genus 0), the default thickness
// (+1%), L = 3. Judged: only hexes, none inverted, mean scaled Jacobian >= 0.9, every layer
// one hex per quad, conforming, two closed genus-0 boundaries (HexShellMeshChecks.h); the
// quad mesh (GetQuadMesh) all quads with exactly 8 irregular vertices, each of valence 3, all
// on the two caps of the domain within the caps' central squares (domain radius <= 0.65 sqrt
// 2; the side, every vertex with |z| < H/2, is entirely regular); DomainCoordinates on the
// capped cylinder (side radius 1, caps inside the unit disk, 1e-9); field data Domain 2,
// QuadMeshMethod 3, CylinderColumns a multiple of 4. The hex volume is asked within 20% of the
// shell's: the sphere map under the grid shrinks protrusions (the horns), and quads span them
// (bench/README.md: 14% here). Then a cylinder requested for a genus-1 surface: an error that
// names genus 0, and an empty output.
#include "HexShellMeshChecks.h"
#include "HexShellTestUtilities.h"
#include "OffsetShellTestTools.h"
#include "vtkHexShellMesher.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <vector>

using namespace hexshell_test;
using offset_test::ErrorCatcher;
using offset_test::torus;

namespace
{
double field(vtkUnstructuredGrid* hex, const char* name)
{
  vtkDataArray* a = hex->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : std::nan("");
}

bool checkQuadMesh(const std::string& what, vtkPolyData* quads)
{
  const vtkIdType nv = quads->GetNumberOfPoints();
  std::vector<int> valence(nv, 0);
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType nonQuads = 0;
  vtkCellArray* polys = quads->GetPolys();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    nonQuads += n != 4;
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % n];
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  for (const auto& e : edges)
  {
    ++valence[e.first];
    ++valence[e.second];
  }
  vtkDataArray* domain = quads->GetPointData()->GetArray("DomainCoordinates");
  bool ok = check(what + ": quad mesh DomainCoordinates", domain != nullptr);
  ok &= checkNear(what + ": non-quad cells", static_cast<double>(nonQuads), 0, 0);
  // Euler: V - E + F = 2 for the closed genus-0 quad mesh.
  ok &= checkNear(what + ": Euler characteristic",
    static_cast<double>(nv - static_cast<vtkIdType>(edges.size()) + quads->GetNumberOfPolys()), 2,
    0);
  if (!domain)
  {
    return false;
  }
  double halfHeight = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    halfHeight = std::max(halfHeight, std::fabs(domain->GetComponent(v, 2)));
  }
  int irregular = 0, valence3 = 0;
  double worstRadius = 0, offCylinder = 0, offCap = 0;
  for (vtkIdType v = 0; v < nv; ++v)
  {
    double d[3];
    domain->GetTuple(v, d);
    const double rho = std::hypot(d[0], d[1]);
    const bool cap = std::fabs(std::fabs(d[2]) - halfHeight) < 1e-12;
    offCylinder = std::max(offCylinder, cap ? std::max(0.0, rho - 1) : std::fabs(rho - 1));
    if (valence[v] != 4)
    {
      ++irregular;
      valence3 += valence[v] == 3;
      worstRadius = std::max(worstRadius, rho);
      offCap = std::max(offCap, halfHeight - std::fabs(d[2]));
    }
  }
  ok &= checkNear(what + ": irregular vertices", irregular, 8, 0);
  ok &= checkNear(what + ": of valence 3", valence3, 8, 0);
  ok &= checkRange(what + ": irregular vertices on the caps (H/2 - |z|)", offCap, 0, 1e-12);
  ok &= checkRange(what + ": irregular vertices in the central squares (domain radius)",
    worstRadius, 0, 0.65 * std::sqrt(2.0));
  ok &= checkRange(what + ": DomainCoordinates on the capped cylinder", offCylinder, 0, 1e-9);
  return ok;
}

bool goathead()
{
  int exitCode = 0;
  auto surface = readModel("goathead.obj", exitCode);
  if (!surface)
  {
    return false;
  }
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetDomainToCylinder();
  mesher->SetNumberOfLayers(3);
  mesher->Update();
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  if (!check("goathead, cylinder: hex mesh produced", hex->GetNumberOfCells() > 0))
  {
    return false;
  }
  const hexshell::HexShellCheck c =
    hexshell::checkHexShell(hex, mesher->GetTetMesh(), 0, 0.9, 0.2);
  std::cout << "goathead, cylinder: " << hex->GetNumberOfCells() << " hexes (" << c.hexesPerLayer
            << " per layer), SJ " << c.quality.scaledJacobian[0] << " / "
            << c.quality.scaledJacobian[1] << ", inverted " << c.quality.inverted << ", volume "
            << c.hexVolume << " vs " << c.shellVolume << ", columns "
            << field(hex, "CylinderColumns") << ", rows " << field(hex, "CylinderRows") << "\n";
  bool ok = check("goathead, cylinder: " + c.failures, c.ok());
  ok &= checkNear("goathead, cylinder: inverted", c.quality.inverted, 0, 0);
  ok &= checkRange("goathead, cylinder: mean scaled Jacobian", c.quality.scaledJacobian[1], 0.9, 1);
  ok &= checkNear("goathead, cylinder: Domain", field(hex, "Domain"), 2, 0);
  ok &= checkNear("goathead, cylinder: QuadMeshMethod", field(hex, "QuadMeshMethod"), 3, 0);
  ok &= checkNear("goathead, cylinder: columns a multiple of 4",
    std::fmod(field(hex, "CylinderColumns"), 4.0), 0, 0);
  ok &= check("goathead, cylinder: hex DomainCoordinates",
    hex->GetPointData()->GetArray("DomainCoordinates") != nullptr);
  ok &= checkQuadMesh("goathead, cylinder", mesher->GetQuadMesh());
  return ok;
}

bool torusRefused()
{
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(torus(1.0, 0.4));
  mesher->SetDomainToCylinder();
  vtkNew<ErrorCatcher> errors;
  mesher->AddObserver(vtkCommand::ErrorEvent, errors);
  mesher->Update();
  std::cout << "cylinder domain of a torus: " << errors->Text << "\n";
  bool ok = check("cylinder domain of a torus: empty output",
    mesher->GetOutput()->GetNumberOfCells() == 0);
  ok &= check("cylinder domain of a torus: the error names Cylinder and genus 0",
    errors->Text.find("Domain Cylinder needs a boundary of genus 0") != std::string::npos);
  return ok;
}
}

int TestHexShellMesherCylinderDomain(int, char*[])
{
  bool ok = torusRefused();
  ok &= goathead();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
