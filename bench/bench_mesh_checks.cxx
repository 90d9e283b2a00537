// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// bench_mesh_checks: the acceptance checks of HexShellMeshChecks on a saved hex shell mesh, for
// runs made elsewhere (bench/bench_paraview_models.py saves what pvpython's HexShellMesh gives).
//
//   bench_mesh_checks MESH.vtu MODEL
//
// MODEL (a path, or a name in $HEXSHELL_MODELS_DIR) gives M0's genus: vtkHexShellSurfaceReader,
// then the closed-surface check. The mesh is checked with hexshell::checkHexShell (only hexes,
// none inverted, mean scaled Jacobian >= 0.9, equal layers, conforming, two closed boundary
// sheets of M0's genus). The volume check (hexes against the shell within 2%) reads the mesh's
// field data VolumeError, which vtkHexShellMesher computes against its own tet mesh of the shell
// (the tet mesh is not part of its output); a mesh without VolumeError fails that check.
// Prints one tab-separated line:
//   pass|fail  hexes  SJ-worst  SJ-mean  inverted  volume-error(%)  failures
// Exit code 0 when every check passed, 1 when one did not, 2 when the files cannot be read.
#include "HexShellData.h"
#include "HexShellHexQuality.h"
#include "HexShellMeshChecks.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: bench_mesh_checks MESH.vtu MODEL\n";
    return 2;
  }
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  const std::string meshPath = argv[1];
  std::string model = argv[2];
  if (model.find('/') == std::string::npos)
  {
    const char* env = std::getenv("HEXSHELL_MODELS_DIR");
    model = std::string(env && *env ? env : HEXSHELL_DEFAULT_MODELS_DIR) + "/" + model;
  }
  if (!std::ifstream(meshPath).good() || !std::ifstream(model).good())
  {
    std::cout << "fail\t-\t-\t-\t-\t-\tcannot read " << meshPath << " or " << model << "\n";
    return 2;
  }
  vtkNew<vtkHexShellSurfaceReader> surfaceReader;
  surfaceReader->SetFileName(model.c_str());
  surfaceReader->Update();
  hexshell::SurfaceReport rep;
  std::string why;
  if (!hexshell::checkClosedSurface(surfaceReader->GetOutput(), model, rep, why))
  {
    std::cout << "fail\t-\t-\t-\t-\t-\tM0 (" << why << ")\n";
    return 2;
  }
  vtkNew<vtkXMLUnstructuredGridReader> meshReader;
  meshReader->SetFileName(meshPath.c_str());
  meshReader->Update();
  vtkUnstructuredGrid* hex = meshReader->GetOutput();
  hexshell::HexShellCheck c = hexshell::checkHexShell(hex, nullptr, rep.genus);
  vtkDataArray* volumeError = hex->GetFieldData()->GetArray("VolumeError");
  const double ve = volumeError ? volumeError->GetTuple1(0) : NAN;
  std::ostringstream failures;
  failures << c.failures;
  if (!volumeError)
  {
    failures << "no VolumeError field data; ";
  }
  else if (!(std::fabs(ve) <= 0.02))
  {
    failures << "hex volume differs from the shell's by " << 100 * ve << "% (> 2%); ";
  }
  const bool ok = failures.str().empty();
  std::cout << std::fixed << (ok ? "pass" : "fail") << "\t" << hex->GetNumberOfCells() << "\t"
            << std::setprecision(3) << c.quality.scaledJacobian[0] << "\t"
            << c.quality.scaledJacobian[1] << "\t" << c.quality.inverted << "\t"
            << std::setprecision(2) << 100 * ve << "\t" << failures.str() << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
