// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher after vtkOffsetShell on a shared model where step 2 used to fail with an
// internal message: sword.obj at -1% (the blade, thinner than twice the smallest adaptive
// thickness, has no M1 inside it) is refused in step 2 with an error that says the tets on M0
// are far from M1 and where (on the blade: z below 0.2, where M1 has no point), with no mesh.
// (The flat-tet repair is tested on small cases in TestCoreTetMeshRepairs; pipe_helix +1%, the
// shared model that had flat tets, takes over 200 s of CPU in steps 1-3 and is measured in
// bench/README.md instead.)
// Read with the project's reader; skipped without the shared models.
#include "HexShellTestUtilities.h"
#include "vtkOffsetShell.h"
#include "vtkShellTetMesher.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkUnstructuredGrid.h"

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
  if (!slowTestsEnabled("refuse sword -1% in step 2, naming where"))
  {
    return SKIPPED;
  }
  return sword() ? EXIT_SUCCESS : EXIT_FAILURE;
}
