// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell: the command-line tool, a plain VTK application over the HexShell::Filters module.
//
//   hexshell [INPUT] [--thickness D|P%] [--layers L] [--edge-length S] [-o OUT]
//
// Meshes the shell of thickness D (model units, or P% of the bounding-box diagonal; negative:
// inward) of the closed surface INPUT with L layers of hexes (vtkHexShellMesher) and writes
// OUT (.vtu, .inp for Abaqus/CalculiX, .exo/.e for Exodus II; vtkHexShellMeshWriter, never a
// partial file). Without INPUT it meshes the embedded default model (a round torus, genus 1,
// vtkHexShellShapeSource) into hexshell_default.vtu. Prints progress, then one row
// of the paper's Table 1. Exits non-zero, with the reason, on any failure.
#include "HexShellErrorCatcher.h"
#include "HexShellHexQuality.h"
#include "HexShellData.h"
#include "vtkHexShellMeshWriter.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include "vtkSMPTools.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
void usage(std::ostream& os)
{
  os << "usage: hexshell [INPUT] [--thickness D|P%] [--layers L] [--edge-length S]\n"
        "                [--quads auto|polycube|split] [-o OUT]\n"
        "  INPUT            closed triangle surface (.stl .obj .ply .vtp .vtk .off); without it,\n"
        "                   the embedded default model (a round torus, genus 1)\n"
        "  --thickness D    signed shell thickness in model units, or P% of the bounding-box\n"
        "                   diagonal (> 0 outward, < 0 inward). Default: 1%\n"
        "  --layers L       number of hex layers, >= 1. Default: 3\n"
        "  --edge-length S  target quad edge length in model units (0 = automatic). Default: 0\n"
        "  --quads M        where the quads come from: polycube (the polycube lattice, or\n"
        "                   fail), split (three quads per triangle of INPUT: valid hexes, but\n"
        "                   irregular vertices), auto (polycube, split where INPUT has no valid\n"
        "                   polycube map). Default: auto\n"
        "  -o OUT           output: .vtu, .inp (Abaqus/CalculiX), .exo or .e (Exodus II).\n"
        "                   Default: INPUT's name with .vtu (hexshell_default.vtu for the default "
        "model)\n";
}

bool parseDouble(const std::string& s, double& v)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool endsWith(const std::string& s, const std::string& e)
{
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// Prints "[ 42%] <step>" whenever the mesher's step (progress text) changes.
void onProgress(vtkObject* caller, unsigned long, void* client, void*)
{
  auto* last = static_cast<std::string*>(client);
  auto* alg = static_cast<vtkAlgorithm*>(caller);
  const char* text = alg->GetProgressText();
  if (text && *last != text)
  {
    *last = text;
    std::cout << "[" << std::setw(3) << static_cast<int>(100 * alg->GetProgress() + 0.5) << "%] "
              << text << "\n"
              << std::flush;
  }
}

double field(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  return a ? a->GetTuple1(0) : std::nan("");
}
}

int main(int argc, char* argv[])
{
  // Debian's ParaView-bundled VTK starts vtkSMPTools on its Sequential back-end; the tool uses
  // every core unless the user chose a back-end with VTK_SMP_BACKEND_IN_USE.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  std::string input, output, thicknessArg = "1%";
  int layers = 3;
  double edgeLength = 0;
  int quadMethod = vtkHexShellMesher::AUTOMATIC;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "hexshell: " << a << " needs " << what << "\n";
        usage(std::cerr);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help")
    {
      usage(std::cout);
      return EXIT_SUCCESS;
    }
    else if (a == "--thickness" || a == "-d")
    {
      thicknessArg = value("a thickness (model units, or P%)");
    }
    else if (a == "--layers" || a == "-l" || a == "-L")
    {
      const std::string s = value("a number of layers");
      double v;
      if (!parseDouble(s, v) || v != std::floor(v) || std::fabs(v) > 1e6)
      {
        std::cerr << "hexshell: --layers '" << s << "' is not an integer number of layers\n";
        return 2;
      }
      layers = static_cast<int>(v);
    }
    else if (a == "--edge-length")
    {
      const std::string s = value("a length");
      if (!parseDouble(s, edgeLength) || !std::isfinite(edgeLength) || edgeLength < 0)
      {
        std::cerr << "hexshell: --edge-length '" << s << "' is not a length >= 0\n";
        return 2;
      }
    }
    else if (a == "--quads")
    {
      const std::string s = value("auto, polycube or split");
      if (s == "auto")
      {
        quadMethod = vtkHexShellMesher::AUTOMATIC;
      }
      else if (s == "polycube")
      {
        quadMethod = vtkHexShellMesher::POLYCUBE_ONLY;
      }
      else if (s == "split")
      {
        quadMethod = vtkHexShellMesher::TRIANGLE_SPLIT;
      }
      else
      {
        std::cerr << "hexshell: --quads '" << s << "' is not auto, polycube or split\n";
        return 2;
      }
    }
    else if (a == "-o" || a == "--output")
    {
      output = value("an output file name");
    }
    else if (!a.empty() && a[0] == '-' && a.size() > 1)
    {
      std::cerr << "hexshell: unknown option '" << a << "'\n";
      usage(std::cerr);
      return 2;
    }
    else if (!input.empty())
    {
      std::cerr << "hexshell: more than one input given ('" << input << "' and '" << a << "')\n";
      return 2;
    }
    else
    {
      input = a;
    }
  }
  if (layers <= 0)
  {
    std::cerr << "hexshell: --layers " << layers
              << " (zero layers): a hex shell needs at least one layer\n";
    return EXIT_FAILURE;
  }
  if (output.empty())
  {
    if (input.empty())
    {
      output = "hexshell_default.vtu";
    }
    else
    {
      std::string base = input.substr(
        input.find_last_of('/') == std::string::npos ? 0 : input.find_last_of('/') + 1);
      base = base.substr(0, base.find_last_of('.'));
      output = base + ".hex.vtu";
    }
  }
  const std::string ext = lower(output);
  if (!endsWith(ext, ".vtu") && !endsWith(ext, ".inp") && !endsWith(ext, ".exo") &&
    !endsWith(ext, ".e"))
  {
    std::cerr << "hexshell: unknown output format of '" << output
              << "': use .vtu, .inp, .exo or .e\n";
    return 2;
  }

  // The surface.
  vtkSmartPointer<vtkPolyData> surface;
  std::string modelName = input;
  if (input.empty())
  {
    // The round torus meshes end to end with the automatic polycube (the box shapes' concave
    // edges are harder on the offset).
    modelName = "default model (torus)";
    std::cout << "hexshell: no input given, meshing the embedded default model (round torus R=1, "
                 "r=0.4, genus 1)\n";
    vtkNew<vtkHexShellShapeSource> src;
    src->SetShapeToTorus();
    src->SetRadius(1.0);
    src->SetMinorRadius(0.4);
    src->SetResolution(8);
    src->Update();
    surface = src->GetOutput();
  }
  else
  {
    vtkNew<vtkHexShellSurfaceReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    surface = reader->GetOutput();
    if (!surface || surface->GetNumberOfCells() == 0)
    {
      std::cerr << "hexshell: could not read a surface from '" << input << "'\n";
      return EXIT_FAILURE;
    }
  }
  hexshell::SurfaceReport rep;
  std::string why;
  if (!hexshell::checkClosedSurface(surface, "The input surface", rep, why))
  {
    std::cerr << "hexshell: " << why << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "surface: " << rep.numberOfPoints << " vertices, " << rep.numberOfTriangles
            << " triangles, genus " << rep.genus << ", bounding-box diagonal " << rep.diagonal
            << (rep.signedVolume < 0 ? ", inward-facing (will be reoriented)" : "") << "\n";

  // The thickness: model units, or a percentage of the diagonal.
  double thickness;
  {
    std::string s = thicknessArg;
    const bool percent = !s.empty() && s.back() == '%';
    if (percent)
    {
      s.pop_back();
    }
    if (!parseDouble(s, thickness) || !std::isfinite(thickness))
    {
      std::cerr << "hexshell: --thickness '" << thicknessArg
                << "' is not a finite number (give model units, or P% of the diagonal)\n";
      return EXIT_FAILURE;
    }
    if (percent)
    {
      thickness *= 0.01 * rep.diagonal;
    }
    if (thickness == 0)
    {
      std::cerr << "hexshell: --thickness 0: a shell needs a non-zero thickness\n";
      return EXIT_FAILURE;
    }
  }
  std::cout << "shell: thickness " << thickness << " (" << 100 * thickness / rep.diagonal
            << "% of the diagonal, " << (thickness > 0 ? "outward" : "inward") << "), " << layers
            << " layers\n";

  // The pipeline.
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetThickness(thickness);
  mesher->SetNumberOfLayers(layers);
  mesher->SetTargetEdgeLength(edgeLength);
  mesher->SetQuadMethod(quadMethod);
  std::string lastStep;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(&onProgress);
  progress->SetClientData(&lastStep);
  mesher->AddObserver(vtkCommand::ProgressEvent, progress);
  hexshell::ErrorCatcher errors;
  errors.attach(mesher);
  mesher->Update();
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  if (!hex || hex->GetNumberOfCells() == 0)
  {
    std::cerr << "hexshell: " << (errors.message().empty() ? "meshing failed" : errors.message())
              << "\nhexshell: nothing written\n";
    return EXIT_FAILURE;
  }
  vtkFieldData* fd = hex->GetFieldData();
  hexshell::HexQualitySummary q;
  hexshell::readHexQualityFieldData(fd, q);
  if (q.inverted > 0)
  {
    std::cerr << "hexshell: " << q.inverted
              << " inverted hexes (scaled Jacobian <= 0); nothing written\n";
    return EXIT_FAILURE;
  }

  // The output file (written to a temporary file and renamed: never partial).
  vtkNew<vtkHexShellMeshWriter> writer;
  writer->SetInputData(hex);
  writer->SetFileName(output.c_str());
  if (writer->Write() != 1)
  {
    std::cerr << "hexshell: could not write '" << output << "'\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << ": " << hex->GetNumberOfCells() << " hexes, "
            << hex->GetNumberOfPoints() << " points; quads: "
            << (field(fd, "QuadMeshMethod") == 1 ? "split triangles (no polycube map)"
                                                 : "polycube lattice")
            << "\n\n";

  // One row of the paper's Table 1.
  std::ostringstream row;
  row << std::fixed;
  std::cout << "| model | genus | tet V | tets | L | hexes/layer | d | SJ best/mean/worst | Oddy "
               "best/mean/worst | "
               "cond best/mean/worst | t offset | t tet | t harmonic | t polycube | t quads | t "
               "sweep | t total | "
               "volume error |\n";
  std::cout
    << "|---|---:|---:|---:|---:|---:|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto f3 = [](double v)
  {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << v;
    return s.str();
  };
  auto f2 = [](double v)
  {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << v;
    return s.str();
  };
  std::cout << "| " << modelName << " | " << rep.genus << " | "
            << static_cast<long long>(field(fd, "NumberOfTetPoints")) << " | "
            << static_cast<long long>(field(fd, "NumberOfTets")) << " | " << layers << " | "
            << static_cast<long long>(field(fd, "HexesPerLayer")) << " | " << std::setprecision(4)
            << thickness << " | " << f3(q.scaledJacobian[2]) << " / " << f3(q.scaledJacobian[1])
            << " / " << f3(q.scaledJacobian[0]) << " | " << f3(q.oddy[0]) << " / " << f3(q.oddy[1])
            << " / " << f3(q.oddy[2]) << " | " << f3(q.condition[0]) << " / " << f3(q.condition[1])
            << " / " << f3(q.condition[2]) << " | " << f2(field(fd, "TimeOffsetShell")) << " | "
            << f2(field(fd, "TimeShellTetMesh")) << " | " << f2(field(fd, "TimeShellHarmonicField"))
            << " | " << f2(field(fd, "TimePolycubeMap")) << " | "
            << f2(field(fd, "TimePolycubeQuadMesh")) << " | " << f2(field(fd, "TimeShellHexSweep"))
            << " | " << f2(field(fd, "TimeTotal")) << " | " << f2(100 * field(fd, "VolumeError"))
            << "% |\n";
  return EXIT_SUCCESS;
}
