// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellTetMesher after vtkOffsetShell on a shared model where step 2 used to fail with an
// internal message: sword.obj at -1% (the blade, thinner than twice the smallest adaptive
// thickness, can have no M1 inside it). Step 2 then refused it saying that the tets on M0 are
// far from M1; step 1 now refuses it first, before its adaptive rounds, saying that the solid is
// thinner than twice the floor thickness and where (on the blade: z below 0.2), and the tet
// mesher makes no mesh. (The flat-tet repair is tested on small cases in TestCoreTetMeshRepairs;
// pipe_helix +1%, the shared model that had flat tets, takes over 200 s of CPU in steps 1-3 and
// is measured in bench/README.md instead.)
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
  offset->AddObserver(vtkCommand::ErrorEvent, cb);
  mesher->Update();
  std::cout << "sword -1%: " << errors.last << "\n";
  bool ok = checkRange("sword -1%: no mesh", static_cast<double>(mesher->GetOutput()->GetNumberOfCells()), 0, 0);
  ok &= check("sword -1%: step 1 says the solid is too thin for the floor thickness",
    errors.last.find("follows the input surface") != std::string::npos &&
      errors.last.find("the solid is thinner than twice that") != std::string::npos);
  const std::size_t at = errors.last.find("near (");
  ok &= check("sword -1%: where", at != std::string::npos);
  if (at != std::string::npos)
  {
    std::istringstream where(errors.last.substr(at + 6));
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
  if (!slowTestsEnabled("refuse sword -1% in step 1, naming where"))
  {
    return SKIPPED;
  }
  return sword() ? EXIT_SUCCESS : EXIT_FAILURE;
}
