// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher after vtkOffsetShell on two shared models where step 2 used to fail:
// - pipe_helix.stl at +1%, M0 as read (a CAD pipe of long thin triangles; the shell reduced to
//   0.25 |d| on most of it), where TetGen leaves slivers of nearly coplanar points: a mesh
//   (not an error) with flat tets repaired (FlatTetsRepaired > 0), none with four vertices on
//   one boundary, FlatTetsLeft equal to the tets under 6 V / h^3 = 1e-12 found here and to
//   the harmonic field's FlatTets, and fewer left than repaired;
// - sword.obj at -1% (the blade, thinner than twice the smallest adaptive thickness, has no M1
//   inside it): refused in step 2 with an error that says the tets on M0 are far from M1 and
//   where (on the blade: z below 0.2, where M1 has no point), with no mesh.
// Read with the project's reader; skipped without the shared models.
#include "HexShellTestUtilities.h"
#include "vtkOffsetShell.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellTetMesher.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

using namespace hexshell_test;

namespace
{
struct Errors
{
  std::string last;
  static void callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    static_cast<Errors*>(clientData)->last = callData ? static_cast<const char*>(callData) : "";
  }
};

bool pipeHelix()
{
  int code = 0;
  auto m0 = readModel("pipe_helix.stl", code);
  if (!m0)
  {
    return code == SKIPPED;
  }
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputData(m0);
  offset->SetThickness(1.0);
  vtkNew<vtkShellTetMesher> mesher;
  mesher->SetInputConnection(offset->GetOutputPort());
  vtkNew<vtkShellHarmonicField> field;
  field->SetInputConnection(mesher->GetOutputPort());
  field->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkDataArray* label = mesh->GetPointData()->GetArray("ShellBoundary");
  bool ok = checkRange("pipe_helix +1%: tets", static_cast<double>(mesh->GetNumberOfCells()), 1e4, 1e8);
  if (!label || mesh->GetNumberOfCells() == 0)
  {
    return false;
  }
  vtkIdType flat = 0, same = 0;
  double worst = 1e300;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(c, n, ids);
    double p[4][3];
    for (int k = 0; k < 4; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
    }
    double h2 = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        h2 = std::max(h2, (p[i][0] - p[j][0]) * (p[i][0] - p[j][0]) +
            (p[i][1] - p[j][1]) * (p[i][1] - p[j][1]) + (p[i][2] - p[j][2]) * (p[i][2] - p[j][2]));
      }
    }
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = p[k + 1][i] - p[0][i];
      }
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    const double q = det / (h2 * std::sqrt(h2));
    worst = std::min(worst, q);
    flat += !(q >= 1e-12);
    const int l = static_cast<int>(label->GetTuple1(ids[0]));
    bool one = l >= 0;
    for (int k = 1; k < 4; ++k)
    {
      one = one && static_cast<int>(label->GetTuple1(ids[k])) == l;
    }
    same += one;
  }
  std::cout << "pipe_helix +1%: " << mesh->GetNumberOfCells() << " tets, worst 6 V / h^3 "
            << worst << ", FlatTetsRepaired " << fieldValue(mesh, "FlatTetsRepaired")
            << ", FlatTetsLeft " << fieldValue(mesh, "FlatTetsLeft") << ", the field's FlatTets "
            << fieldValue(field->GetOutput(), "FlatTets") << "\n";
  const double left = fieldValue(mesh, "FlatTetsLeft");
  const double repaired = fieldValue(mesh, "FlatTetsRepaired");
  ok &= checkRange("pipe_helix +1%: flat tets repaired", repaired, 1, 1e6);
  ok &= checkRange("pipe_helix +1%: FlatTetsLeft = tets under 1e-12", left,
    static_cast<double>(flat), static_cast<double>(flat));
  ok &= checkRange("pipe_helix +1%: the field's FlatTets = FlatTetsLeft",
    fieldValue(field->GetOutput(), "FlatTets"), left, left);
  ok &= checkRange("pipe_helix +1%: fewer left than repaired", left, 0, repaired - 1);
  ok &= checkRange("pipe_helix +1%: tets on one boundary", static_cast<double>(same), 0, 0);
  return ok;
}

bool sword()
{
  int code = 0;
  auto m0 = readModel("sword.obj", code);
  if (!m0)
  {
    return code == SKIPPED;
  }
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputData(m0);
  offset->SetThickness(-1.0);
  vtkNew<vtkShellTetMesher> mesher;
  mesher->SetInputConnection(offset->GetOutputPort());
  Errors errors;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(Errors::callback);
  cb->SetClientData(&errors);
  mesher->AddObserver(vtkCommand::ErrorEvent, cb);
  mesher->Update();
  std::cout << "sword -1%: " << errors.last << "\n";
  bool ok = checkRange("sword -1%: no mesh", static_cast<double>(mesher->GetOutput()->GetNumberOfCells()), 0, 0);
  ok &= check("sword -1%: the tets on M0 are named far from M1",
    errors.last.find("tets with all four vertices on M0 lie more than 64 tets away") != std::string::npos &&
      errors.last.find("from the nearest point of M1") != std::string::npos);
  const std::size_t at = errors.last.find("one near (");
  ok &= check("sword -1%: where", at != std::string::npos);
  if (at != std::string::npos)
  {
    std::istringstream where(errors.last.substr(at + 10));
    double x = 0.0, y = 0.0, z = 0.0;
    char comma = 0;
    where >> x >> comma >> y >> comma >> z;
    ok &= checkRange("sword -1%: where (z, on the blade)", z, -0.47, 0.2);
  }
  return ok;
}
}

int TestShellTetMesherModelsRepairsSlow(int, char*[])
{
  if (!slowTestsEnabled("mesh pipe_helix +1% and refuse sword -1% in step 2"))
  {
    return SKIPPED;
  }
  bool ok = pipeHelix();
  ok &= sword();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
