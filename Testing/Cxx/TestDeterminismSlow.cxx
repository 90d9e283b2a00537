// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The same output every time: vtkHexShellMesher on two models (Data/eight.off, genus 2, and
// the tool's default model, vtkHexShellShapeSource's torus), default settings, on
// vtkSMPTools' STDThread back-end with 1 thread, 2 threads and 2 threads again: the hex meshes
// (points, connectivity, cell types, and every point and cell array) must be bitwise
// identical. Slow (six full meshings).
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
// The mesh's content as bytes: coordinates, connectivity, cell types, then every array.
std::string meshBytes(vtkUnstructuredGrid* g)
{
  std::string b;
  auto add = [&b](vtkDataArray* a)
  {
    if (!a)
    {
      return;
    }
    b += a->GetName() ? a->GetName() : "(unnamed)";
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        const double v = a->GetComponent(i, c);
        b.append(reinterpret_cast<const char*>(&v), sizeof v);
      }
    }
  };
  add(g->GetPoints()->GetData());
  add(g->GetCells()->GetConnectivityArray());
  add(g->GetCells()->GetOffsetsArray());
  add(g->GetCellTypesArray());
  for (int i = 0; i < g->GetPointData()->GetNumberOfArrays(); ++i)
  {
    add(g->GetPointData()->GetArray(i));
  }
  for (int i = 0; i < g->GetCellData()->GetNumberOfArrays(); ++i)
  {
    add(g->GetCellData()->GetArray(i));
  }
  return b;
}

std::string meshWith(vtkPolyData* surface, int threads, vtkIdType& hexes)
{
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(surface);
  mesher->Update();
  hexes = mesher->GetOutput()->GetNumberOfCells();
  return hexes > 0 && mesher->GetOutput()->GetPoints() ? meshBytes(mesher->GetOutput()) : std::string();
}
}

int TestDeterminismSlow(int, char*[])
{
  if (!slowTestsEnabled("mesh two models three times each (1, 2, 2 threads)"))
  {
    return SKIPPED;
  }
  vtkSMPTools::SetBackend("STDThread");
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> torus;
  torus->Update();
  for (const char* model : { "eight.off", "default model" })
  {
    vtkSmartPointer<vtkPolyData> surface = model[0] == 'e' ? readSurface(dataDir() + "/" + model)
                                                           : vtkSmartPointer<vtkPolyData>(torus->GetOutput());
    if (!check(std::string(model) + " read", surface != nullptr))
    {
      ok = false;
      continue;
    }
    vtkIdType h1 = 0, h2 = 0, h3 = 0;
    const std::string one = meshWith(surface, 1, h1);
    const std::string two = meshWith(surface, 2, h2);
    const std::string again = meshWith(surface, 2, h3);
    std::cout << model << ": " << h1 << " / " << h2 << " / " << h3 << " hexes, " << one.size()
              << " bytes of mesh" << std::endl;
    ok &= check(std::string(model) + ": a mesh", h1 > 0);
    ok &= check(std::string(model) + ": 1 and 2 threads give the same mesh, bitwise", one == two);
    ok &= check(std::string(model) + ": two runs give the same mesh, bitwise", two == again);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
