// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher where step 5's labeling search spends its work budget: on the round torus
// (resolution 8, +1%) with PolycubeMaximumWorkPerTriangle = 2 (1e5 units, below what the
// labeling's deformation alone costs) QuadMethod Automatic falls back to split quads, with one
// warning line that names the budget; the mesh is the one QuadMethod TriangleSplit gives (the
// same hexes per layer), with no polycube charts.
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <string>

using namespace hexshell_test;

namespace
{
struct Messages : public vtkCommand
{
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Lines.push_back(hexshell::vtkMessageText(data));
  }
  std::vector<std::string> Lines;
};
}

int TestHexShellMesherPolycubeBudget(int, char*[])
{
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> torus;
  torus->SetShapeToTorus();
  torus->SetResolution(8);
  torus->Update();
  const double d = 0.01 * torus->GetOutput()->GetLength();

  vtkNew<vtkHexShellMesher> mesher;
  vtkNew<Messages> warnings;
  mesher->AddObserver(vtkCommand::WarningEvent, warnings);
  mesher->SetInputConnection(torus->GetOutputPort());
  mesher->SetThicknessUnitsToModelUnits();
  mesher->SetThickness(d);
  ok &= checkNear("default PolycubeMaximumWorkPerTriangle",
    mesher->GetPolycubeMaximumWorkPerTriangle(), 6000, 0);
  mesher->SetPolycubeMaximumWorkPerTriangle(2);
  mesher->Update();
  std::string fallback;
  for (const std::string& w : warnings->Lines)
  {
    if (w.find("split triangles instead") != std::string::npos)
    {
      fallback = w;
    }
  }
  std::cout << "fallback warning: " << fallback << "\n";
  ok &= check("Automatic falls back to split quads", !fallback.empty());
  ok &= check("the fallback names the budget",
    fallback.find("work budget of 100000 units (2 per triangle)") != std::string::npos);
  ok &= check("the fallback is one line", fallback.find('\n') == std::string::npos);
  vtkUnstructuredGrid* out = mesher->GetOutput();
  ok &= checkNear("no polycube charts", fieldValue(out, "PolycubeCharts"), 0, 0);

  vtkNew<vtkHexShellMesher> split;
  split->SetInputConnection(torus->GetOutputPort());
  split->SetThicknessUnitsToModelUnits();
  split->SetThickness(d);
  split->SetQuadMethod(vtkHexShellMesher::TRIANGLE_SPLIT);
  split->Update();
  const double perLayer = fieldValue(split->GetOutput(), "HexesPerLayer");
  ok &= checkRange("TriangleSplit: hexes per layer", perLayer, 1, 1e7);
  ok &= checkNear("the fallback's mesh is TriangleSplit's: hexes per layer",
    fieldValue(out, "HexesPerLayer"), perLayer, 0);
  ok &= checkNear("the fallback's mesh is TriangleSplit's: cells",
    static_cast<double>(out->GetNumberOfCells()),
    static_cast<double>(split->GetOutput()->GetNumberOfCells()), 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
