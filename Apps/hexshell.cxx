// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell: the command-line tool, a plain VTK application over the HexShell::Filters module.
//
//   hexshell [INPUT] [--thickness D|P%] [--layers L] [--edge-length S] [-o OUT] ...
//
// Meshes the shell of thickness D (model units, or P% of the bounding-box diagonal; negative:
// inward) of the closed surface INPUT with L layers of hexes (vtkHexShellMesher) and writes
// OUT (.vtu, .inp for Abaqus/CalculiX, .msh for Gmsh, .exo/.e for Exodus II;
// vtkHexShellMeshWriter, never a partial file). Without INPUT it meshes the embedded default
// model (a round torus, genus 1, vtkHexShellShapeSource) into hexshell_default.vtu. Prints
// progress, a warning where the mesh misses a quality check, then one row of the paper's
// Table 1. Exits non-zero, with the
// reason, on any failure, and writes nothing then.
#include "HexShellData.h"
#include "common/Abort.h"
#include "tetmesh/ShellTetMesh.h"
#include "HexShellErrorCatcher.h"
#include "HexShellHexQuality.h"
#include "vtkHexShellMeshWriter.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <new>
#include <sstream>
#include <string>

namespace
{
void usage(std::ostream& os)
{
  os << "usage: hexshell [INPUT] [--thickness D|P%] [--layers L] [--edge-length S]\n"
        "                [--tet-edge-length S] [--adaptive-thickness on|off] [--min-thickness-ratio R]\n"
        "                [--thickness-array NAME] [--quads auto|polycube|split]\n"
        "                [--second-surface FILE] [--quad-surface input|second]\n"
        "                [--domain polycube|sphere|cylinder] [--require-valid] [-o OUT] [--msh-version 4.1|2.2]\n"
        "  INPUT            closed triangle surface (.stl .obj .ply .vtp .vtk .off); without it,\n"
        "                   the embedded default model (a round torus, genus 1)\n"
        "  --thickness D    signed shell thickness in model units, or P% of the bounding-box\n"
        "                   diagonal (> 0 outward, < 0 inward; 0 is refused). Default: 1%\n"
        "  --adaptive-thickness on|off\n"
        "                   on: keep D where the shell fits and reduce it smoothly only where\n"
        "                   the solid is thinner, or parts closer, than 2|D|; off: exactly D or\n"
        "                   an error naming where it does not fit. Default: on\n"
        "  --min-thickness-ratio R\n"
        "                   the adaptive thickness stays >= R |D|, R in (0, 1]. Default: 0.25\n"
        "  --thickness-array NAME\n"
        "                   a point-data array of INPUT with a per-vertex thickness (model\n"
        "                   units; the side is D's sign). Default: none\n"
        "  --layers L       number of hex layers, >= 1. Default: 3\n"
        "  --edge-length S  target quad edge length in model units (0 = automatic). Default: 0\n"
        "  --tet-edge-length S\n"
        "                   target tet edge length of the shell's tet mesh, model units (0 =\n"
        "                   automatic: about the thickness). Larger: fewer tets, less memory.\n"
        "                   Default: 0\n"
        "  Memory: a run whose estimated peak passes HEXSHELL_MEMORY_LIMIT (bytes, or with K,\n"
        "  M or G, e.g. 8G; default 80% of the physical memory) is refused before the step\n"
        "  that would need it, with the estimate and a remedy.\n"
        "  --quads M        where the quads come from: polycube (the polycube lattice, or\n"
        "                   fail), split (quads from INPUT's triangles: valid hexes, but\n"
        "                   irregular vertices), auto (polycube, split where INPUT has no valid\n"
        "                   polycube map). Default: auto\n"
        "  --second-surface FILE\n"
        "                   the other boundary of the shell instead of an offset: a closed\n"
        "                   surface of INPUT's topology enclosing it or inside it, disjoint\n"
        "                   from it (the thickness options are then unused). Default: none\n"
        "  --quad-surface input|second\n"
        "                   the boundary that carries the quads, swept to the other one.\n"
        "                   Default: input\n"
        "  --domain polycube|sphere|cylinder\n"
        "                   the parametric domain of that boundary: the polycube, the unit\n"
        "                   sphere (genus 0 only; a cube-sphere of quads) or a capped cylinder\n"
        "                   along the long axis (genus 0 only; a grid on the side, O-grids on\n"
        "                   the caps). Default: polycube\n"
        "  --require-valid  fail, writing nothing, where the mesh misses a quality check (mean\n"
        "                   scaled Jacobian under 0.9, worst under 0.1). A mesh with an inverted\n"
        "                   hex is never written.\n"
        "  -o OUT           output: .vtu, .inp (Abaqus/CalculiX), .msh (Gmsh), .exo or .e\n"
        "                   (Exodus II). Default: INPUT's name with .hex.vtu\n"
        "                   (hexshell_default.vtu for the default model)\n"
        "  --msh-version V  format of a .msh output: 4.1 or 2.2 (legacy). Default: 4.1\n";
}

// The command line, parsed.
struct Options
{
  std::string Input, Output;
  double Thickness = 1;      // in the units below
  bool ThicknessPercent = true;
  bool Adaptive = true;
  double MinimumRatio = 0.25;
  std::string ThicknessArray;
  int Layers = 3;
  double EdgeLength = 0;
  double TetEdgeLength = 0;
  int QuadMethod = vtkHexShellMesher::AUTOMATIC;
  std::string SecondSurface;
  int QuadSurface = vtkHexShellMesher::QUAD_SURFACE_M0;
  int Domain = vtkHexShellMesher::DOMAIN_POLYCUBE;
  bool RequireValid = false;
  bool Msh22 = false; // .msh in the legacy format 2.2 instead of 4.1
};

// Exit codes: 2 for a malformed command line, EXIT_FAILURE for a run that failed.
struct UsageError
{
  std::string Message;
};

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

// "--thickness": model units, or P% of the diagonal; finite and non-zero.
void parseThickness(const std::string& arg, Options& o)
{
  std::string s = arg;
  o.ThicknessPercent = !s.empty() && s.back() == '%';
  if (o.ThicknessPercent)
  {
    s.pop_back();
  }
  if (!parseDouble(s, o.Thickness) || !std::isfinite(o.Thickness))
  {
    throw UsageError{ "--thickness '" + arg +
      "' is not a finite number (give model units, or P% of the diagonal)" };
  }
  if (o.Thickness == 0)
  {
    throw UsageError{ "--thickness 0: a shell needs a non-zero thickness" };
  }
}

int parseQuadMethod(const std::string& s)
{
  if (s == "auto")
  {
    return vtkHexShellMesher::AUTOMATIC;
  }
  if (s == "polycube")
  {
    return vtkHexShellMesher::POLYCUBE_ONLY;
  }
  if (s == "split")
  {
    return vtkHexShellMesher::TRIANGLE_SPLIT;
  }
  throw UsageError{ "--quads '" + s + "' is not auto, polycube or split" };
}

bool parseOnOff(const std::string& option, const std::string& s)
{
  if (s == "on" || s == "off")
  {
    return s == "on";
  }
  throw UsageError{ option + " '" + s + "' is not on or off" };
}

// Reads one option (and its value) at argv[i]; returns false for -h.
bool parseOption(int argc, char* argv[], int& i, Options& o)
{
  const std::string a = argv[i];
  auto value = [&](const char* what) -> std::string
  {
    if (i + 1 >= argc)
    {
      throw UsageError{ a + " needs " + what };
    }
    return argv[++i];
  };
  double v = 0;
  if (a == "-h" || a == "--help")
  {
    return false;
  }
  else if (a == "--thickness" || a == "-d")
  {
    parseThickness(value("a thickness (model units, or P%)"), o);
  }
  else if (a == "--adaptive-thickness")
  {
    o.Adaptive = parseOnOff(a, value("on or off"));
  }
  else if (a == "--min-thickness-ratio")
  {
    const std::string s = value("a ratio in (0, 1]");
    if (!parseDouble(s, o.MinimumRatio) || !(o.MinimumRatio > 0 && o.MinimumRatio <= 1))
    {
      throw UsageError{ "--min-thickness-ratio '" + s + "' is not a ratio in (0, 1]" };
    }
  }
  else if (a == "--thickness-array")
  {
    o.ThicknessArray = value("the name of a point-data array");
  }
  else if (a == "--layers" || a == "-l" || a == "-L")
  {
    const std::string s = value("a number of layers");
    if (!parseDouble(s, v) || v != std::floor(v) || std::fabs(v) > 1e6)
    {
      throw UsageError{ "--layers '" + s + "' is not an integer number of layers" };
    }
    o.Layers = static_cast<int>(v);
  }
  else if (a == "--edge-length")
  {
    const std::string s = value("a length");
    if (!parseDouble(s, o.EdgeLength) || !std::isfinite(o.EdgeLength) || o.EdgeLength < 0)
    {
      throw UsageError{ "--edge-length '" + s + "' is not a length >= 0" };
    }
  }
  else if (a == "--tet-edge-length")
  {
    const std::string s = value("a length");
    if (!parseDouble(s, o.TetEdgeLength) || !std::isfinite(o.TetEdgeLength) ||
      o.TetEdgeLength < 0)
    {
      throw UsageError{ "--tet-edge-length '" + s + "' is not a length >= 0" };
    }
  }
  else if (a == "--quads")
  {
    o.QuadMethod = parseQuadMethod(value("auto, polycube or split"));
  }
  else if (a == "--second-surface")
  {
    o.SecondSurface = value("a surface file");
  }
  else if (a == "--quad-surface")
  {
    const std::string s = value("input or second");
    if (s != "input" && s != "second")
    {
      throw UsageError{ "--quad-surface '" + s + "' is not input or second" };
    }
    o.QuadSurface =
      s == "input" ? vtkHexShellMesher::QUAD_SURFACE_M0 : vtkHexShellMesher::QUAD_SURFACE_SECOND;
  }
  else if (a == "--domain")
  {
    const std::string s = value("polycube, sphere or cylinder");
    if (s != "polycube" && s != "sphere" && s != "cylinder")
    {
      throw UsageError{ "--domain '" + s + "' is not polycube, sphere or cylinder" };
    }
    o.Domain = s == "polycube" ? vtkHexShellMesher::DOMAIN_POLYCUBE
      : s == "sphere"          ? vtkHexShellMesher::DOMAIN_SPHERE
                               : vtkHexShellMesher::DOMAIN_CYLINDER;
  }
  else if (a == "--require-valid")
  {
    o.RequireValid = true;
  }
  else if (a == "-o" || a == "--output")
  {
    o.Output = value("an output file name");
  }
  else if (a == "--msh-version")
  {
    const std::string s = value("4.1 or 2.2");
    if (s != "4.1" && s != "2.2")
    {
      throw UsageError{ "--msh-version '" + s + "' is not 4.1 or 2.2" };
    }
    o.Msh22 = s == "2.2";
  }
  else if (!a.empty() && a[0] == '-' && a.size() > 1)
  {
    throw UsageError{ "unknown option '" + a + "'" };
  }
  else if (!o.Input.empty())
  {
    throw UsageError{ "more than one input given ('" + o.Input + "' and '" + a + "')" };
  }
  else
  {
    o.Input = a;
  }
  return true;
}

// The output's default name and its format.
void checkOutput(Options& o)
{
  if (o.Output.empty())
  {
    if (o.Input.empty())
    {
      o.Output = "hexshell_default.vtu";
    }
    else
    {
      const std::size_t slash = o.Input.find_last_of('/');
      std::string base = o.Input.substr(slash == std::string::npos ? 0 : slash + 1);
      o.Output = base.substr(0, base.find_last_of('.')) + ".hex.vtu";
    }
  }
  const std::string ext = lower(o.Output);
  if (!endsWith(ext, ".vtu") && !endsWith(ext, ".inp") && !endsWith(ext, ".msh") &&
    !endsWith(ext, ".exo") && !endsWith(ext, ".e"))
  {
    throw UsageError{ "unknown output format of '" + o.Output +
      "': use .vtu, .inp, .msh, .exo or .e" };
  }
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

// A surface file; nullptr (with a message) on failure.
vtkSmartPointer<vtkPolyData> readFile(const std::string& name)
{
  vtkNew<vtkHexShellSurfaceReader> reader;
  hexshell::ErrorCatcher errors;
  errors.attach(reader);
  reader->SetFileName(name.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> surface = reader->GetOutput();
  if (!surface || surface->GetNumberOfCells() == 0)
  {
    std::cerr << "hexshell: could not read a surface from '" << name << "'"
              << (errors.message().empty() ? "" : ": " + errors.message()) << "\n";
    return nullptr;
  }
  return surface;
}

// The surface: INPUT, or the embedded default model; nullptr (with a message) on failure.
vtkSmartPointer<vtkPolyData> readSurface(const Options& o, std::string& modelName)
{
  modelName = o.Input;
  if (o.Input.empty())
  {
    // The round torus meshes end to end with the automatic polycube.
    modelName = "default model (torus)";
    std::cout << "hexshell: no input given, meshing the embedded default model (round torus R=1, "
                 "r=0.4, genus 1)\n";
    vtkNew<vtkHexShellShapeSource> src;
    src->SetShapeToTorus();
    src->SetRadius(1.0);
    src->SetMinorRadius(0.4);
    src->SetResolution(8);
    src->Update();
    return src->GetOutput();
  }
  return readFile(o.Input);
}

// The mesh, or nullptr (with the step's message) on failure.
// Ctrl-C asks the run to stop: the steps poll it through Core's abort hook and return an empty
// mesh, so nothing is written. A second Ctrl-C ends the process at once.
volatile std::sig_atomic_t interrupted = 0;
void onInterrupt(int)
{
  interrupted = 1;
  std::signal(SIGINT, SIG_DFL);
}

vtkSmartPointer<vtkUnstructuredGrid> mesh(const Options& o, vtkPolyData* surface)
{
  vtkNew<vtkHexShellMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetThicknessUnits(
    o.ThicknessPercent ? vtkHexShellMesher::PERCENT_OF_DIAGONAL : vtkHexShellMesher::MODEL_UNITS);
  mesher->SetThickness(o.Thickness);
  mesher->SetAdaptiveThickness(o.Adaptive);
  mesher->SetMinimumThicknessRatio(o.MinimumRatio);
  mesher->SetThicknessArray(o.ThicknessArray.empty() ? nullptr : o.ThicknessArray.c_str());
  mesher->SetNumberOfLayers(o.Layers);
  mesher->SetTargetEdgeLength(o.EdgeLength);
  mesher->SetTetTargetEdgeLength(o.TetEdgeLength);
  mesher->SetQuadMethod(o.QuadMethod);
  mesher->SetQuadSurface(o.QuadSurface);
  mesher->SetDomain(o.Domain);
  if (!o.SecondSurface.empty())
  {
    vtkSmartPointer<vtkPolyData> second = readFile(o.SecondSurface);
    if (!second)
    {
      return nullptr;
    }
    mesher->SetSecondSurfaceData(second);
  }
  std::string lastStep;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(&onProgress);
  progress->SetClientData(&lastStep);
  mesher->AddObserver(vtkCommand::ProgressEvent, progress);
  hexshell::ErrorCatcher errors;
  errors.attach(mesher);
  std::signal(SIGINT, &onInterrupt);
  {
    hexshell::AbortHook interrupt([]() { return interrupted != 0; });
    mesher->Update();
  }
  std::signal(SIGINT, SIG_DFL);
  if (interrupted)
  {
    std::cerr << "hexshell: interrupted\n";
    return nullptr;
  }
  vtkSmartPointer<vtkUnstructuredGrid> hex = mesher->GetOutput();
  if (!hex || hex->GetNumberOfCells() == 0)
  {
    std::cerr << "hexshell: " << (errors.message().empty() ? "meshing failed" : errors.message())
              << "\n";
    return nullptr;
  }
  return hex;
}

// A mesh with an inverted hex is never written; with --require-valid, neither is one that
// misses another quality check. Prints one line per missed check.
bool qualityAccepted(const Options& o, vtkUnstructuredGrid* hex)
{
  hexshell::HexQualitySummary q;
  hexshell::readHexQualityFieldData(hex->GetFieldData(), q);
  if (q.inverted > 0)
  {
    std::cerr << "hexshell: " << q.inverted << " inverted hexes (scaled Jacobian <= 0)\n";
    return false;
  }
  const bool lowMean = q.scaledJacobian[1] < 0.9, lowWorst = q.scaledJacobian[0] < 0.1;
  if (lowMean || lowWorst)
  {
    std::cerr << "hexshell: " << (o.RequireValid ? "error" : "warning")
              << ": the mesh misses the quality checks (scaled Jacobian mean "
              << q.scaledJacobian[1] << ", check >= 0.9; worst " << q.scaledJacobian[0]
              << ", check >= 0.1; worst hex " << q.worstHex << ")"
              << (o.RequireValid ? "" : "; --require-valid makes this a failure") << "\n";
  }
  return !(o.RequireValid && (lowMean || lowWorst));
}

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

const char* quadMethodName(double method)
{
  return method == 1 ? "split triangles (no polycube map)"
    : method == 2    ? "cube-sphere (sphere domain)"
    : method == 3    ? "cylinder grid (cylinder domain)"
                     : "polycube lattice";
}

// One row of the paper's Table 1.
void printTableRow(const std::string& modelName, int genus, int layers, vtkUnstructuredGrid* hex)
{
  vtkFieldData* fd = hex->GetFieldData();
  auto field = [fd](const char* name) { return hexshell::fieldValue(fd, name); };
  auto count = [&](const char* name) { return std::to_string(static_cast<long long>(field(name))); };
  auto triple = [&](const char* name, bool bestIsMax)
  {
    const std::string lo = fixed(field((std::string(name) + "Min").c_str()), 3);
    const std::string hi = fixed(field((std::string(name) + "Max").c_str()), 3);
    const std::string mean = fixed(field((std::string(name) + "Mean").c_str()), 3);
    return (bestIsMax ? hi : lo) + " / " + mean + " / " + (bestIsMax ? lo : hi);
  };
  std::cout << "| model | genus | tet V | tets | L | hexes/layer | d | SJ best/mean/worst | Oddy "
               "best/mean/worst | cond best/mean/worst | t offset | t tet | t harmonic | t "
               "polycube | t quads | t sweep | t total | volume error |\n";
  std::cout
    << "|---|---:|---:|---:|---:|---:|---:|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::ostringstream d;
  d << std::setprecision(4) << field("Thickness");
  std::cout << "| " << modelName << " | " << genus << " | " << count("NumberOfTetPoints") << " | "
            << count("NumberOfTets") << " | " << layers << " | " << count("HexesPerLayer") << " | "
            << d.str() << " | " << triple("ScaledJacobian", true) << " | "
            << triple("Oddy", false) << " | " << triple("Condition", false) << " | "
            << fixed(field("TimeOffsetShell"), 2) << " | " << fixed(field("TimeShellTetMesh"), 2)
            << " | " << fixed(field("TimeShellHarmonicField"), 2) << " | "
            << fixed(field("TimePolycubeMap"), 2) << " | " << fixed(field("TimePolycubeQuadMesh"), 2)
            << " | " << fixed(field("TimeShellHexSweep"), 2) << " | " << fixed(field("TimeTotal"), 2)
            << " | " << fixed(100 * field("VolumeError"), 2) << "% |\n";
}

int run(const Options& o)
{
  std::string modelName;
  vtkSmartPointer<vtkPolyData> surface = readSurface(o, modelName);
  if (!surface)
  {
    return EXIT_FAILURE;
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
  const double d = o.ThicknessPercent ? 0.01 * o.Thickness * rep.diagonal : o.Thickness;
  if (o.SecondSurface.empty())
  {
    std::cout << "shell: thickness " << d << " (" << 100 * d / rep.diagonal
              << "% of the diagonal, " << (d > 0 ? "outward" : "inward")
              << (o.Adaptive ? ", adaptive" : "") << "), " << o.Layers << " layers\n";
  }
  else
  {
    std::cout << "shell: between the input and " << o.SecondSurface << ", " << o.Layers
              << " layers\n";
  }
  vtkSmartPointer<vtkUnstructuredGrid> hex = mesh(o, surface);
  if (!hex || !qualityAccepted(o, hex))
  {
    std::cerr << "hexshell: nothing written\n";
    return EXIT_FAILURE;
  }
  // Written to a temporary file and renamed: never a partial file.
  vtkNew<vtkHexShellMeshWriter> writer;
  writer->SetInputData(hex);
  writer->SetFileName(o.Output.c_str());
  writer->SetGmshFormat(o.Msh22 ? 1 : 0);
  if (writer->Write() != 1)
  {
    std::cerr << "hexshell: could not write '" << o.Output << "'\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << o.Output << ": " << hex->GetNumberOfCells() << " hexes, "
            << hex->GetNumberOfPoints() << " points; quads: "
            << quadMethodName(hexshell::fieldValue(hex->GetFieldData(), "QuadMeshMethod"))
            << "\n";
  vtkFieldData* fd = hex->GetFieldData();
  std::cout << "memory: estimated peak "
            << hexshell::formatBytes(hexshell::fieldValue(fd, "EstimatedPeakMemory"))
            << " (tet mesh: "
            << static_cast<long long>(hexshell::fieldValue(fd, "EstimatedTets")) << " tets, "
            << hexshell::formatBytes(hexshell::fieldValue(fd, "EstimatedTetMeshPeakMemory"))
            << "; hex sweep: "
            << hexshell::formatBytes(hexshell::fieldValue(fd, "EstimatedSweepPeakMemory"))
            << ")\n\n";
  printTableRow(modelName, static_cast<int>(rep.genus), o.Layers, hex);
  return EXIT_SUCCESS;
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
  Options o;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      if (!parseOption(argc, argv, i, o))
      {
        usage(std::cout);
        return EXIT_SUCCESS;
      }
    }
    checkOutput(o);
  }
  catch (const UsageError& e)
  {
    std::cerr << "hexshell: " << e.Message << "\n";
    usage(std::cerr);
    return 2;
  }
  if (o.Layers <= 0)
  {
    std::cerr << "hexshell: --layers " << o.Layers
              << " (zero layers): a hex shell needs at least one layer\n";
    return EXIT_FAILURE;
  }
  try
  {
    return run(o);
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "hexshell: out of memory; give a larger --tet-edge-length or --edge-length, or "
                 "a smaller model (or set HEXSHELL_MEMORY_LIMIT lower, to refuse such runs "
                 "before they start)\n"
                 "hexshell: nothing written\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "hexshell: " << e.what() << "\nhexshell: nothing written\n";
  }
  return EXIT_FAILURE;
}
