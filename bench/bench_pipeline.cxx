// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// bench_pipeline: the whole HexShell pipeline (vtkHexShellMesher) on shared models, timed step
// by step, with the acceptance checks of HexShellMeshChecks, beside a peer measured in the
// same run on the same quad mesh: the naive normal extrusion that users run today (every
// quad-mesh vertex moved k d / L along its vertex normal, L layers), with its time, its
// inverted hexes, its scaled Jacobian and its volume error. Prints markdown tables (the
// README's results table is this output, see bench/update_readme_results.py).
//
//   bench_pipeline [--percent P] [--layers L] [--both-signs] [--table]
//                  [--quads auto|polycube|split] [model ...]
//
// A negative P runs only the inward shell, d = -|P|% (with --both-signs, both as for |P|).
//
// Defaults: P = 1 (|d| = 1% of the bounding-box diagonal), L = 3, models bunny.obj and
// skull.obj, d > 0 only (--both-signs adds d < 0). `--table` runs the judged models (bunny
// rocker-arm eight kitten bob blub moai fandisk fertility; armadillo and skull as a stretch)
// and the generated shapes (the hexshell tool's default torus; CubeSphere, BoxTorus,
// DoubleBoxTorus with their exact polycube maps) with both signs. A model name "shape:NAME"
// is a generated shape. A failure is one row naming the step and its reason; the run goes on.
// --quads sets vtkHexShellMesher's QuadMethod (default auto: the polycube lattice, split
// triangles where step 5 finds no valid map); the "quad lattice" column says "u/k" for the
// lattice and "split k" for the split triangles. Selects the STDThread SMP back-end unless
// VTK_SMP_BACKEND_IN_USE is set.
#include "HexShellErrorCatcher.h"
#include "HexShellHexQuality.h"
#include "HexShellMeshChecks.h"
#include "HexShellData.h"
#include "sweep/HexSweep.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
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
  if (std::fabs(v) > 1e6)
  {
    return v > 0 ? ">1e6" : "<-1e6"; // Oddy / condition of degenerate or inverted hexes
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(prec) << v;
  return s.str();
}

// A table cell must not contain '|' or line breaks; long reasons are cut.
std::string cell(std::string s, std::size_t maxLength)
{
  for (char& c : s)
  {
    c = (c == '|' || c == '\n') ? '/' : c;
  }
  return s.size() > maxLength ? s.substr(0, maxLength - 3) + "..." : s;
}

// The peer: the naive normal extrusion of the quad mesh into L layers of thickness d / L
// along the area-weighted vertex normals (vtkPolyDataNormals, no splitting), in the sweep's
// point layout; hexes oriented like the sweep's.
struct Extrusion
{
  vtkSmartPointer<vtkUnstructuredGrid> hexes;
  double seconds = 0;
};

Extrusion extrude(vtkPolyData* quadMesh, double d, int layers)
{
  const auto t0 = std::chrono::steady_clock::now();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(quadMesh);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->Update();
  vtkPolyData* withNormals = normals->GetOutput();
  vtkDataArray* n = withNormals->GetPointData()->GetNormals();
  const vtkIdType np = withNormals->GetNumberOfPoints();
  std::vector<std::int64_t> quads;
  auto it = vtk::TakeSmartPointer(withNormals->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType c;
    const vtkIdType* ids;
    it->GetCurrentCell(c, ids);
    if (c == 4)
    {
      quads.insert(quads.end(), ids, ids + 4);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np * (layers + 1));
  for (int k = 0; k <= layers; ++k)
  {
    for (vtkIdType p = 0; p < np; ++p)
    {
      double x[3], nn[3];
      withNormals->GetPoint(p, x);
      n->GetTuple(p, nn);
      for (int c = 0; c < 3; ++c)
      {
        x[c] += d * k / layers * nn[c];
      }
      points->SetPoint(p + k * np, x);
    }
  }
  // Oriented as in vtkShellHexSweep: the quads' normals against the extrusion direction.
  const double* xyz = vtkDoubleArray::FastDownCast(points->GetData())->GetPointer(0);
  const bool reverse = hexshell::quadsFaceAgainstSweep(
    quads, [&](std::int64_t v) { return &xyz[3 * v]; },
    [&](std::int64_t v) { return &xyz[3 * (v + np)]; });
  const std::vector<std::int64_t> hexes = hexshell::layeredHexes(quads, np, layers, reverse);
  Extrusion e;
  e.hexes = hexshell::hexGrid(points, hexes);
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

vtkSmartPointer<vtkPolyData> loadModel(const std::string& m, std::string& why)
{
  if (m.rfind("shape:", 0) == 0)
  {
    const std::string shape = m.substr(6);
    vtkNew<vtkHexShellShapeSource> src;
    if (shape == "Torus")
    {
      // The hexshell tool's default model.
      src->SetShapeToTorus();
      src->SetRadius(1.0);
      src->SetMinorRadius(0.4);
      src->SetResolution(8);
    }
    else if (shape == "CubeSphere" || shape == "BoxTorus" || shape == "DoubleBoxTorus")
    {
      src->SetShape(shape == "CubeSphere" ? 0 : shape == "BoxTorus" ? 2 : 3);
      src->GeneratePolycubeMapOn();
    }
    else
    {
      why = "unknown shape '" + shape + "' (Torus, CubeSphere, BoxTorus, DoubleBoxTorus)";
      return nullptr;
    }
    src->Update();
    return src->GetOutput();
  }
  const std::string path = m.find('/') == std::string::npos ? modelsDir() + "/" + m : m;
  if (!std::ifstream(path).good())
  {
    why = "file " + path + " not found";
    return nullptr;
  }
  vtkNew<vtkHexShellSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}
}

int main(int argc, char* argv[])
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  double percent = 1;
  int layers = 3;
  bool bothSigns = false;
  int quadMethod = vtkHexShellMesher::AUTOMATIC;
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
    else if (a == "--quads" && i + 1 < argc)
    {
      const std::string q = argv[++i];
      if (q != "auto" && q != "polycube" && q != "split")
      {
        std::cerr << "bench_pipeline: --quads takes auto, polycube or split\n";
        return 2;
      }
      quadMethod = q == "auto" ? vtkHexShellMesher::AUTOMATIC
        : q == "polycube"      ? vtkHexShellMesher::POLYCUBE_ONLY
                               : vtkHexShellMesher::TRIANGLE_SPLIT;
    }
    else if (a == "--table")
    {
      bothSigns = true;
      models = { "bunny.obj", "rocker-arm.obj", "eight.off", "kitten.nf20k.off", "bob_tri.obj",
        "blub_triangulated.obj", "moai.obj", "fandisk.obj", "fertility.off", "armadillo.obj",
        "skull.obj", "shape:Torus", "shape:CubeSphere", "shape:BoxTorus", "shape:DoubleBoxTorus" };
    }
    else if (!a.empty() && a[0] == '-')
    {
      std::cerr << "usage: bench_pipeline [--percent P] [--layers L] [--both-signs] [--table] "
                   "[--quads auto|polycube|split] [model ...]\n";
      return 2;
    }
    else
      models.push_back(a);
  }
  if (models.empty())
    models = { "bunny.obj", "skull.obj" };
  // A negative P means the inward shell only (d < 0), labelled "-P%".
  const bool inwardOnly = percent < 0;
  percent = std::fabs(percent);
  if (percent == 0 || !std::isfinite(percent))
  {
    std::cerr << "bench_pipeline: --percent must be a non-zero number (1 = 1% of the diagonal)\n";
    return 2;
  }

  std::ostringstream ours, peer, failed;
  ours << "| model | genus | d | tet V | tets | L | hexes/layer | quad lattice | SJ worst / mean | "
          "Oddy mean / worst | "
          "cond mean / worst | inverted | volume error | checks | t polycube | t quads | t offset "
          "| t tet | t harmonic "
          "| t sweep | t total (s) |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---|---|---|---:|---:|---|---:|---:|---:|---:|--"
          "-:|---:|---:|\n";
  peer
    << "| model | d | hexes | HexShell: inverted / SJ worst / mean / volume error / t sweep (s) | "
       "normal extrusion (peer): inverted / SJ worst / mean / volume error / t (s) |\n"
       "|---|---:|---:|---|---|\n";
  failed << "| model | genus | d | failed at | reason | t (s) |\n|---|---:|---:|---|---|---:|\n";
  int failures = 0, passed = 0, failedRows = 0;
  for (const std::string& m : models)
  {
    std::string why;
    vtkSmartPointer<vtkPolyData> surface = loadModel(m, why);
    hexshell::SurfaceReport rep;
    if (!surface || !hexshell::checkClosedSurface(surface, m, rep, why))
    {
      failed << "| " << m << " | - | - | reading | " << cell(why, 200) << " | - |\n";
      std::cerr << m << ": " << why << "\n";
      ++failures;
      ++failedRows;
      continue;
    }
    // Steps 5-6 (polycube map, quad mesh) do not depend on d: a failure there holds for both
    // signs.
    std::string polycubeFailure;
    for (double sign : { 1.0, -1.0 })
    {
      if (sign > 0 && inwardOnly && !bothSigns)
        continue;
      if (sign < 0 && !bothSigns && !inwardOnly)
        break;
      const double d = sign * percent * 0.01 * rep.diagonal;
      const std::string dText =
        (sign > 0 ? "+" : "-") + fmt(percent, percent == std::floor(percent) ? 0 : 2) + "%";
      if (!polycubeFailure.empty())
      {
        failed << "| " << m << " | " << rep.genus << " | " << dText << " | " << polycubeFailure
               << " (as for +; not run again: steps 5-6 do not depend on d) | - |\n";
        ++failures;
        ++failedRows;
        continue;
      }
      std::cerr << "== " << m << " d = " << dText << " (" << d << ")\n" << std::flush;
      vtkNew<vtkHexShellMesher> mesher;
      hexshell::ErrorCatcher errors;
      errors.attach(mesher);
      mesher->SetInputData(surface);
      mesher->SetThicknessUnitsToModelUnits();
      mesher->SetThickness(d);
      mesher->SetNumberOfLayers(layers);
      mesher->SetQuadMethod(quadMethod);
      const auto t0 = std::chrono::steady_clock::now();
      mesher->Update();
      const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      vtkUnstructuredGrid* hex = mesher->GetOutput();
      if (hex->GetNumberOfCells() == 0)
      {
        // "Step N (Name) failed: reason" -> where and why.
        std::string where = "-",
                    reason = errors.message().empty() ? "empty output" : errors.message();
        const std::size_t p = reason.find(" failed: ");
        if (reason.rfind("Step ", 0) == 0 && p != std::string::npos)
        {
          where = reason.substr(0, p);
          reason = reason.substr(p + 9);
        }
        failed << "| " << m << " | " << rep.genus << " | " << dText << " | " << where << " | "
               << cell(reason, 240) << " | " << fmt(wall, 2) << " |\n";
        if (where.rfind("Step 5 ", 0) == 0 || where.rfind("Step 6 ", 0) == 0)
        {
          polycubeFailure = where + " | " + cell(reason, 120);
        }
        std::cerr << "   failed: " << errors.message() << "\n";
        ++failures;
        ++failedRows;
        continue;
      }
      const hexshell::HexShellCheck c =
        hexshell::checkHexShell(hex, mesher->GetTetMesh(), rep.genus);
      vtkFieldData* fd = hex->GetFieldData();
      failures += c.ok() ? 0 : 1;
      passed += c.ok() ? 1 : 0;
      const double volumeError = (c.hexVolume - c.shellVolume) / std::fabs(c.shellVolume);
      ours << "| " << m << " | " << rep.genus << " | " << dText << " | "
           << static_cast<long long>(field(fd, "NumberOfTetPoints")) << " | "
           << static_cast<long long>(field(fd, "NumberOfTets")) << " | " << layers << " | "
           << c.hexesPerLayer << " | " << (field(fd, "QuadMeshMethod") == 1 ? "split " : "u/")
           << static_cast<int>(field(fd, "LatticeRefinement"))
           << (field(fd, "InputPolycubeMapUsed") == 1 ? " (exact map)" : "") << " | "
           << fmt(c.quality.scaledJacobian[0], 3) << " / " << fmt(c.quality.scaledJacobian[1], 3)
           << " | " << fmt(c.quality.oddy[1], 2) << " / " << fmt(c.quality.oddy[2], 2) << " | "
           << fmt(c.quality.condition[1], 2) << " / " << fmt(c.quality.condition[2], 2) << " | "
           << c.quality.inverted << " | " << fmt(100 * volumeError, 2) << "% | "
           << (c.ok() ? "pass" : cell(c.failures, 200)) << " | "
           << fmt(field(fd, "TimePolycubeMap"), 2) << " | "
           << fmt(field(fd, "TimePolycubeQuadMesh"), 2) << " | "
           << fmt(field(fd, "TimeOffsetShell"), 2) << " | " << fmt(field(fd, "TimeShellTetMesh"), 2)
           << " | " << fmt(field(fd, "TimeShellHarmonicField"), 2) << " | "
           << fmt(field(fd, "TimeShellHexSweep"), 2) << " | " << fmt(field(fd, "TimeTotal"), 2)
           << " |\n";

      // The peer on the same quad mesh and thickness.
      const Extrusion e = extrude(mesher->GetQuadMesh(), d, layers);
      const hexshell::HexQualitySummary pq = hexshell::hexQuality(e.hexes);
      const double peerVolumeError =
        (hexshell::meshVolume(e.hexes) - c.shellVolume) / std::fabs(c.shellVolume);
      peer << "| " << m << " | " << dText << " | " << hex->GetNumberOfCells() << " | "
           << c.quality.inverted << " / " << fmt(c.quality.scaledJacobian[0], 3) << " / "
           << fmt(c.quality.scaledJacobian[1], 3) << " / " << fmt(100 * volumeError, 2) << "% / "
           << fmt(field(fd, "TimeShellHexSweep"), 2) << " | " << pq.inverted << " / "
           << fmt(pq.scaledJacobian[0], 3) << " / " << fmt(pq.scaledJacobian[1], 3) << " / "
           << fmt(100 * peerVolumeError, 2) << "% / " << fmt(e.seconds, 3) << " |\n";
      std::cerr << "   done in " << fmt(wall, 2) << " s: " << (c.ok() ? "pass" : c.failures)
                << "\n";
    }
  }
  std::cout << "Meshed (L = " << layers << ", |d| = " << percent
            << "% of the bounding-box diagonal; times in seconds, "
            << "wall clock):\n\n"
            << ours.str()
            << "\nThe peer in the same run, on the same quad mesh (hexes = L x quads): the naive "
            << "normal extrusion moves every quad vertex k d / L along its area-weighted vertex "
               "normal; its volume "
            << "error is against the same tet mesh; its time excludes the quad mesh, as the "
               "sweep's does:\n\n"
            << peer.str();
  if (failedRows)
  {
    std::cout << "\nFailed (" << failedRows << " runs):\n\n" << failed.str();
  }
  std::cout << "\n" << passed << " runs passed every check, " << failures << " did not.\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
