// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The sweep (step 7) alone, on the tet mesh and quad mesh of one run of the whole pipeline, so
// that the sweep and its untangling can be measured and compared without redoing steps 1-6:
//   bench_sweep save MODEL PERCENT PREFIX   vtkHexShellMesher (L = 3, defaults) on MODEL at
//       PERCENT % of the diagonal; writes PREFIX_tets.vtu (the harmonic field's tet mesh),
//       PREFIX_quads.vtp (the quad mesh the sweep used) and PREFIX_hex.vtu
//   bench_sweep run PREFIX [UNTANGLE]       vtkShellHexSweep (L = 3) on those two files,
//       untangling on (1, default) or off (0); writes PREFIX_sweep.vtu
// Both print the quality summary, the acceptance checks (HexShellMeshChecks.h) and the time.
#include "HexShellHexQuality.h"
#include "HexShellMeshChecks.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellSurfaceReader.h"
#include "vtkShellHexSweep.h"

#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTimerLog.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
double field(vtkUnstructuredGrid* g, const char* name)
{
  vtkDataArray* a = g->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : -1;
}

void report(vtkUnstructuredGrid* hex, vtkUnstructuredGrid* tets, double seconds)
{
  const hexshell::HexShellCheck c = hexshell::checkHexShell(hex, tets, -1);
  std::printf("hexes %lld, SJ worst %.3f mean %.4f, inverted %lld (before untangling %g, "
              "moved %g), volume %+.2f%%, %.1f s%s%s\n",
    static_cast<long long>(c.quality.numberOfHexes), c.quality.scaledJacobian[0],
    c.quality.scaledJacobian[1], static_cast<long long>(c.quality.inverted),
    field(hex, "InvertedHexesBeforeUntangling"), field(hex, "UntangledVertices"),
    c.shellVolume != 0 ? 100 * (c.hexVolume - c.shellVolume) / c.shellVolume : 0.0, seconds,
    c.failures.empty() ? "" : "; ", c.failures.c_str());
}

// Updates `a`; the wall-clock seconds it took.
double timedUpdate(vtkAlgorithm* a)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  a->Update();
  timer->StopTimer();
  return timer->GetElapsedTime();
}

template <class Writer, class Data>
void write(Data* data, const std::string& path)
{
  vtkNew<Writer> w;
  w->SetInputData(data);
  w->SetFileName(path.c_str());
  w->SetDataModeToBinary();
  w->Write();
}

int save(const std::string& model, double percent, const std::string& prefix)
{
  vtkNew<vtkHexShellSurfaceReader> reader;
  reader->SetFileName(model.c_str());
  reader->Update();
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetThickness(percent);
  mesher->SetNumberOfLayers(3);
  const double seconds = timedUpdate(mesher);
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  if (hex->GetNumberOfCells() == 0)
  {
    std::printf("%s %g%%: no mesh\n", model.c_str(), percent);
    return 1;
  }
  write<vtkXMLUnstructuredGridWriter>(mesher->GetTetMesh(), prefix + "_tets.vtu");
  write<vtkXMLPolyDataWriter>(mesher->GetQuadMesh(), prefix + "_quads.vtp");
  write<vtkXMLUnstructuredGridWriter>(hex, prefix + "_hex.vtu");
  std::printf("%s %g%%: lattice refinement %g, sweep %.1f s: ", model.c_str(), percent,
    field(hex, "LatticeRefinement"), field(hex, "TimeShellHexSweep"));
  report(hex, mesher->GetTetMesh(), seconds);
  return 0;
}

int run(const std::string& prefix, bool untangle)
{
  vtkNew<vtkXMLUnstructuredGridReader> tets;
  tets->SetFileName((prefix + "_tets.vtu").c_str());
  tets->Update();
  vtkNew<vtkXMLPolyDataReader> quads;
  quads->SetFileName((prefix + "_quads.vtp").c_str());
  quads->Update();
  vtkNew<vtkShellHexSweep> sweep;
  sweep->SetInputConnection(0, tets->GetOutputPort());
  sweep->SetInputConnection(1, quads->GetOutputPort());
  sweep->SetNumberOfLayers(3);
  sweep->SetUntangle(untangle);
  const double seconds = timedUpdate(sweep);
  vtkUnstructuredGrid* hex = sweep->GetOutput();
  if (hex->GetNumberOfCells() == 0)
  {
    std::printf("%s: no mesh\n", prefix.c_str());
    return 1;
  }
  write<vtkXMLUnstructuredGridWriter>(hex, prefix + "_sweep.vtu");
  std::printf("%s, untangling %s: ", prefix.c_str(), untangle ? "on" : "off");
  report(hex, tets->GetOutput(), seconds);
  return 0;
}
}

int main(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "save" && argc == 5)
  {
    return save(argv[2], std::atof(argv[3]), argv[4]);
  }
  if (mode == "run" && (argc == 3 || argc == 4))
  {
    return run(argv[2], argc == 3 || std::atoi(argv[3]) != 0);
  }
  std::fprintf(stderr,
    "usage: bench_sweep save MODEL PERCENT PREFIX\n       bench_sweep run PREFIX [UNTANGLE]\n");
  return 2;
}
