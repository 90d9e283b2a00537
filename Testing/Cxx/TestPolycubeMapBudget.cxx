// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeMap's work budget on the generated round torus (resolution 10): with the default
// MaximumWorkPerTriangle the map is valid, PolycubeBudgetSpent 0 and PolycubeWork within
// PolycubeWorkBudget (6000 x 50,000 units); the same PolycubeWork on a second run; at 2 units per
// triangle the search stops: PolycubeValid 0, PolycubeBudgetSpent 1, PolycubeWorkBudget 1e5,
// every array still there, and the warning names the budget and the property to raise. A
// given ChartLabel is embedded without a budget (PolycubeWorkBudget 0).
#include "HexShellData.h"
#include "HexShellMessages.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellShapeSource.h"
#include "vtkPolycubeMap.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <iostream>
#include <string>

using namespace hexshell_test;

namespace
{
double field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}
}

int TestPolycubeMapBudget(int, char*[])
{
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> src;
  src->SetShapeToTorus();
  src->SetResolution(10);
  src->Update();
  vtkPolyData* torus = src->GetOutput();
  const double nt = static_cast<double>(torus->GetNumberOfCells());

  vtkNew<vtkPolycubeMap> map;
  map->SetInputData(torus);
  map->Update();
  vtkPolyData* out = map->GetOutput();
  const double work = field(out, "PolycubeWork");
  std::cout << "torus: " << nt << " triangles, " << work << " work units ("
            << work / nt << " per triangle)\n";
  ok &= checkNear("default: MaximumWorkPerTriangle", map->GetMaximumWorkPerTriangle(), 6000, 0);
  ok &= checkNear("default: PolycubeValid", field(out, "PolycubeValid"), 1, 0);
  ok &= checkNear("default: PolycubeBudgetSpent", field(out, "PolycubeBudgetSpent"), 0, 0);
  ok &= checkNear("default: PolycubeWorkBudget", field(out, "PolycubeWorkBudget"), 6000 * 50000.0, 0);
  ok &= checkRange("default: PolycubeWork within the budget", work, nt, 6000 * 50000.0);
  {
    vtkNew<vtkPolycubeMap> again;
    again->SetInputData(torus);
    again->Update();
    ok &= checkNear("a second run: the same PolycubeWork", field(again->GetOutput(), "PolycubeWork"),
      work, 0);
  }

  vtkNew<vtkPolycubeMap> small;
  vtkNew<Messages> warnings;
  small->AddObserver(vtkCommand::WarningEvent, warnings);
  small->SetInputData(torus);
  small->SetMaximumWorkPerTriangle(2);
  small->Update();
  vtkPolyData* s = small->GetOutput();
  ok &= checkNear("2 per triangle: PolycubeValid", field(s, "PolycubeValid"), 0, 0);
  ok &= checkNear("2 per triangle: PolycubeBudgetSpent", field(s, "PolycubeBudgetSpent"), 1, 0);
  ok &= checkNear("2 per triangle: PolycubeWorkBudget", field(s, "PolycubeWorkBudget"), 1e5, 0);
  ok &= checkRange("2 per triangle: PolycubeWork at the budget", field(s, "PolycubeWork"), 1e5,
    1e5 + 60 * nt);
  ok &= check("2 per triangle: the arrays are there",
    s->GetPointData()->GetArray("PolycubeCoordinates") &&
      s->GetCellData()->GetArray("ChartLabel") && s->GetCellData()->GetArray("ChartId") &&
      small->GetOutput(1)->GetNumberOfCells() == torus->GetNumberOfCells());
  ok &= check("2 per triangle: the warning names the budget (" + warnings->Text + ")",
    warnings->Text.find("work budget") != std::string::npos &&
      warnings->Text.find("MaximumWorkPerTriangle") != std::string::npos);

  // A given labeling (the automatic map's) is embedded as given: no search, no budget.
  vtkNew<vtkPolyData> labelled;
  labelled->ShallowCopy(torus);
  labelled->GetCellData()->AddArray(out->GetCellData()->GetArray("ChartLabel"));
  vtkNew<vtkPolycubeMap> given;
  given->SetInputData(labelled);
  given->SetMaximumWorkPerTriangle(2);
  given->Update();
  ok &= checkNear("given labels: PolycubeValid", field(given->GetOutput(), "PolycubeValid"), 1, 0);
  ok &= checkNear("given labels: no budget", field(given->GetOutput(), "PolycubeWorkBudget"), 0, 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
