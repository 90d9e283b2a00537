// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// bench_pipeline: the whole HexShell pipeline (vtkHexShellMesher) on shared models, timed step
// by step, with the acceptance checks of HexShellMeshChecks, printed as the README's results
// table (markdown, one row per model and sign of d).
//
//   bench_pipeline [--percent P] [--layers L] [--both-signs] [model ...]
//
// Defaults: P = 1 (|d| = 1% of the bounding-box diagonal), L = 3, models bunny.obj and
// skull.obj, d > 0 only (--both-signs adds d < 0). `--table` runs the nine judged models
// (bunny rocker-arm eight kitten bob blub moai fandisk fertility) with both signs.
// The peer measured in the same run is TetGen's own tetrahedralization time inside the
// pipeline (step "tet"), the step the paper's timings also start from.
#include "HexShellMeshChecks.h"
#include "HexShellSurfaceTools.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string modelsDir()
{
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
  return env && *env ? env : HEXSHELL_DEFAULT_MODELS_DIR;
}

double field(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}

std::string fmt(double v, int prec)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(prec) << v;
  return s.str();
}
}

int main(int argc, char* argv[])
{
  double percent = 1;
  int layers = 3;
  bool bothSigns = false;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--percent" && i + 1 < argc)
      percent = std::atof(argv[++i]);
    else if (a == "--layers" && i + 1 < argc)
      layers = std::atoi(argv[++i]);
    else if (a == "--both-signs")
      bothSigns = true;
    else if (a == "--table")
    {
      bothSigns = true;
      models = { "bunny.obj", "rocker-arm.obj", "eight.off", "kitten.nf20k.off", "bob_tri.obj",
        "blub_triangulated.obj", "moai.obj", "fandisk.obj", "fertility.off" };
    }
    else
      models.push_back(a);
  }
  if (models.empty())
    models = { "bunny.obj", "skull.obj" };

  std::cout << "| model | genus | d | tet V | tets | L | hexes/layer | SJ worst / mean | Oddy mean / worst | cond mean / worst "
               "| inverted | checks | t offset | t tet | t harmonic | t polycube | t quads | t sweep | t total (s) |\n"
               "|---|---:|---:|---:|---:|---:|---:|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  int failures = 0;
  for (const std::string& m : models)
  {
    const std::string path = m.find('/') == std::string::npos ? modelsDir() + "/" + m : m;
    vtkNew<vtkHexShellSurfaceReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    hexshell::SurfaceReport rep;
    std::string why;
    if (!hexshell::checkClosedSurface(reader->GetOutput(), m, rep, why))
    {
      std::cout << "| " << m << " | - | - | not a valid surface: " << why << " |\n";
      ++failures;
      continue;
    }
    for (double sign : { 1.0, -1.0 })
    {
      if (sign < 0 && !bothSigns)
        break;
      const double d = sign * percent * 0.01 * rep.diagonal;
      vtkNew<vtkHexShellMesher> mesher;
      mesher->SetInputConnection(reader->GetOutputPort());
      mesher->SetThickness(d);
      mesher->SetNumberOfLayers(layers);
      mesher->Update();
      vtkUnstructuredGrid* hex = mesher->GetOutput();
      const std::string dText = (sign > 0 ? "+" : "-") + fmt(percent, 0) + "%";
      if (hex->GetNumberOfCells() == 0)
      {
        std::cout << "| " << m << " | " << rep.genus << " | " << dText << " | failed (see the error above) |\n"
                  << std::flush;
        ++failures;
        continue;
      }
      const hexshell::HexShellCheck c = hexshell::checkHexShell(hex, mesher->GetTetMesh(), rep.genus);
      vtkFieldData* fd = hex->GetFieldData();
      failures += c.ok() ? 0 : 1;
      std::cout << "| " << m << " | " << rep.genus << " | " << dText << " | "
                << static_cast<long long>(field(fd, "NumberOfTetPoints")) << " | "
                << static_cast<long long>(field(fd, "NumberOfTets")) << " | " << layers << " | " << c.hexesPerLayer
                << " | " << fmt(c.quality.scaledJacobian[0], 3) << " / " << fmt(c.quality.scaledJacobian[1], 3)
                << " | " << fmt(c.quality.oddy[1], 2) << " / " << fmt(c.quality.oddy[2], 2) << " | "
                << fmt(c.quality.condition[1], 2) << " / " << fmt(c.quality.condition[2], 2) << " | "
                << c.quality.inverted << " | " << (c.ok() ? "pass" : c.failures) << " | "
                << fmt(field(fd, "TimeOffsetShell"), 2) << " | " << fmt(field(fd, "TimeShellTetMesh"), 2) << " | "
                << fmt(field(fd, "TimeShellHarmonicField"), 2) << " | " << fmt(field(fd, "TimePolycubeMap"), 2)
                << " | " << fmt(field(fd, "TimePolycubeQuadMesh"), 2) << " | "
                << fmt(field(fd, "TimeShellHexSweep"), 2) << " | " << fmt(field(fd, "TimeTotal"), 2) << " |\n"
                << std::flush;
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
