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
//                  [--reader hexshell|paraview] [--time-limit S]
//                  [--quads auto|polycube|split] [model ...]
//
// A negative P runs only the inward shell, d = -|P|% (with --both-signs, both as for |P|).
//
// Defaults: P = 1 (|d| = 1% of the bounding-box diagonal), L = 3, models bunny.obj and
// skull.obj, d > 0 only (--both-signs adds d < 0), reader hexshell, no time limit. `--table`
// runs every .obj .off .stl .ply .vtp of the models folder (smallest file first) and the
// generated shapes (the hexshell tool's default torus; CubeSphere, BoxTorus, DoubleBoxTorus
// with their exact polycube maps) with both signs, at most 300 s per run unless --time-limit
// says otherwise. A model name "shape:NAME" is a generated shape.
// --reader: "hexshell" reads the model as the tool does (vtkHexShellSurfaceReader: merged and
// sorted) and gives d in model units; "paraview" reads it with the VTK reader and settings that
// ParaView 5.11's OpenDataFile picks for its extension and gives that raw output, unmerged,
// to the mesher with d in percent of the diagonal, as a pvpython user does. Every table has a
// "reader" column.
// --time-limit S > 0 runs each (model, sign) in a child process killed after S seconds: a run
// past it is a failed row "over S s" naming the step it was in; a crash is a row too.
// A failure is one row naming the step and its reason; the run goes on.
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
#include "vtkOFFReader.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkDirectory.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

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

template <class Reader>
vtkSmartPointer<Reader> newReader(const std::string& path)
{
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(path.c_str());
  return r;
}

// The reader path: "hexshell" (vtkHexShellSurfaceReader: merged, sorted, what the tool reads)
// or "paraview" (the VTK reader and settings that ParaView 5.11's OpenDataFile picks for the
// extension, no Clean: vtkOBJReader; vtkSTLReader with ScalarTags on; vtkPLYReader with
// DuplicatePointsForFaceTexture on and FaceTextureTolerance 1e-6; vtkXMLPolyDataReader; the
// plugin's vtkOFFReader), whose raw output goes to the mesher.
vtkSmartPointer<vtkPolyData> readParaView(const std::string& path, std::string& why)
{
  std::string ext = path.substr(path.find_last_of('.') + 1);
  for (char& c : ext)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "obj")
  {
    reader = newReader<vtkOBJReader>(path);
  }
  else if (ext == "stl")
  {
    auto r = newReader<vtkSTLReader>(path);
    r->ScalarTagsOn();
    reader = r;
  }
  else if (ext == "ply")
  {
    auto r = newReader<vtkPLYReader>(path);
    r->SetDuplicatePointsForFaceTexture(true);
    r->SetFaceTextureTolerance(1e-6);
    reader = r;
  }
  else if (ext == "vtp")
  {
    reader = newReader<vtkXMLPolyDataReader>(path);
  }
  else if (ext == "off")
  {
    reader = newReader<vtkOFFReader>(path);
  }
  else
  {
    why = "no ParaView reader for ." + ext + " here (obj, stl, ply, vtp, off)";
    return nullptr;
  }
  hexshell::ErrorCatcher errors;
  errors.attach(reader);
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!out || out->GetNumberOfCells() == 0)
  {
    why = errors.message().empty() ? "the reader gave no cells" : errors.message();
    return nullptr;
  }
  return out;
}

vtkSmartPointer<vtkPolyData> loadShape(const std::string& shape, std::string& why)
{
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

// The surface given to the mesher, and in `rep` M0 as the mesher sees it (genus, diagonal).
// A ParaView reader's raw output is prepared here only for `rep`; where that fails the raw
// surface is still returned (with `why` and rep.genus -1), for the mesher to say what it says.
vtkSmartPointer<vtkPolyData> loadModel(const std::string& m, const std::string& readerPath,
  hexshell::SurfaceReport& rep, std::string& why)
{
  if (m.rfind("shape:", 0) == 0)
  {
    vtkSmartPointer<vtkPolyData> shape = loadShape(m.substr(6), why);
    return shape && hexshell::checkClosedSurface(shape, m, rep, why) ? shape : nullptr;
  }
  const std::string path = m.find('/') == std::string::npos ? modelsDir() + "/" + m : m;
  if (!std::ifstream(path).good())
  {
    why = "file " + path + " not found";
    return nullptr;
  }
  if (readerPath == "paraview")
  {
    vtkSmartPointer<vtkPolyData> raw = readParaView(path, why);
    if (!raw)
    {
      return nullptr;
    }
    vtkNew<vtkPolyData> prepared;
    hexshell::SurfacePreparation prep;
    if (!hexshell::prepareSurface(raw, prepared, prep, why) ||
      !hexshell::checkClosedSurface(prepared, m, rep, why))
    {
      rep.genus = -1;
    }
    return raw;
  }
  vtkNew<vtkHexShellSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> surface = reader->GetOutput();
  return hexshell::checkClosedSurface(surface, m, rep, why) ? surface : nullptr;
}

// Every surface file of the models folder, smallest first (name order among equal sizes).
std::vector<std::string> allModels()
{
  vtkNew<vtkDirectory> dir;
  std::vector<std::pair<std::size_t, std::string>> found;
  if (dir->Open(modelsDir().c_str()))
  {
    for (vtkIdType i = 0; i < dir->GetNumberOfFiles(); ++i)
    {
      const std::string name = dir->GetFile(i);
      const std::size_t dot = name.find_last_of('.');
      const std::string ext = dot == std::string::npos ? "" : name.substr(dot + 1);
      if (ext != "obj" && ext != "off" && ext != "stl" && ext != "ply" && ext != "vtp")
      {
        continue;
      }
      std::ifstream f(modelsDir() + "/" + name, std::ios::binary | std::ios::ate);
      found.emplace_back(static_cast<std::size_t>(f.tellg()), name);
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (const auto& f : found)
  {
    names.push_back(f.second);
  }
  return names;
}

struct Options
{
  double percent = 1;
  int layers = 3;
  bool bothSigns = false;
  bool inwardOnly = false;
  int quadMethod = vtkHexShellMesher::AUTOMATIC;
  std::string reader = "hexshell";
  double timeLimit = 0; ///< seconds per (model, sign) run; 0: no limit, in this process
  std::vector<std::string> models;
};

// The rows of the three tables and the counts; a run in a child process sends them back.
struct Rows
{
  std::string ours, peer, failed;
  int passed = 0, failures = 0, failedRows = 0;
  std::string polycubeFailure; ///< steps 5-6 failed at the first sign: the second is not run
  bool unreadable = false;     ///< the model could not be read: no run of another sign
  int genus = -1;
  void fail(const std::string& row)
  {
    this->failed += row;
    ++this->failures;
    ++this->failedRows;
  }
};

std::string signText(double sign, double percent)
{
  return (sign > 0 ? "+" : "-") + fmt(percent, percent == std::floor(percent) ? 0 : 2) + "%";
}

std::string genusText(int genus)
{
  return genus < 0 ? "-" : std::to_string(genus);
}

// Where a child process sends what step the mesher is in (-1: not in a child).
int progressPipe = -1;

// One record to the parent, if this is a child process.
void tellParent(const std::string& key, const std::string& value)
{
  const std::string line = key + "\t" + value + "\n";
  if (progressPipe >= 0 && ::write(progressPipe, line.data(), line.size()) < 0)
  {
    progressPipe = -1;
  }
}

void onProgress(vtkObject* caller, unsigned long, void*, void*)
{
  static std::string last;
  const char* text = vtkAlgorithm::SafeDownCast(caller)->GetProgressText();
  if (text && last != text)
  {
    last = text;
    tellParent("step", last);
  }
}

// The meshed and peer rows of one run that gave hexes.
void meshedRows(const Options& o, const std::string& m, const std::string& dText, double d,
  const hexshell::SurfaceReport& rep, vtkHexShellMesher* mesher, double wall, Rows& rows)
{
  vtkUnstructuredGrid* hex = mesher->GetOutput();
  const hexshell::HexShellCheck c = hexshell::checkHexShell(hex, mesher->GetTetMesh(), rep.genus);
  vtkFieldData* fd = hex->GetFieldData();
  rows.failures += c.ok() ? 0 : 1;
  rows.passed += c.ok() ? 1 : 0;
  const double volumeError = (c.hexVolume - c.shellVolume) / std::fabs(c.shellVolume);
  std::ostringstream ours, peer;
  ours << "| " << m << " | " << o.reader << " | " << rep.genus << " | " << dText << " | "
       << static_cast<long long>(field(fd, "NumberOfTetPoints")) << " | "
       << static_cast<long long>(field(fd, "NumberOfTets")) << " | " << o.layers << " | "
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
  const Extrusion e = extrude(mesher->GetQuadMesh(), d, o.layers);
  const hexshell::HexQualitySummary pq = hexshell::hexQuality(e.hexes);
  const double peerVolumeError =
    (hexshell::meshVolume(e.hexes) - c.shellVolume) / std::fabs(c.shellVolume);
  peer << "| " << m << " | " << o.reader << " | " << dText << " | " << hex->GetNumberOfCells()
       << " | " << c.quality.inverted << " / " << fmt(c.quality.scaledJacobian[0], 3) << " / "
       << fmt(c.quality.scaledJacobian[1], 3) << " / " << fmt(100 * volumeError, 2) << "% / "
       << fmt(field(fd, "TimeShellHexSweep"), 2) << " | " << pq.inverted << " / "
       << fmt(pq.scaledJacobian[0], 3) << " / " << fmt(pq.scaledJacobian[1], 3) << " / "
       << fmt(100 * peerVolumeError, 2) << "% / " << fmt(e.seconds, 3) << " |\n";
  rows.ours += ours.str();
  rows.peer += peer.str();
  std::cerr << "   done in " << fmt(wall, 2) << " s: " << (c.ok() ? "pass" : c.failures) << "\n";
}

// One run of the mesher on `surface` at the given sign; its rows into `rows`.
void runSign(const Options& o, const std::string& m, vtkPolyData* surface,
  const hexshell::SurfaceReport& rep, double sign, Rows& rows)
{
  const std::string dText = signText(sign, o.percent);
  const std::string head = "| " + m + " | " + o.reader + " | " + genusText(rep.genus) + " | " +
    dText + " | ";
  if (!rows.polycubeFailure.empty())
  {
    rows.fail(head + rows.polycubeFailure +
      " (as for +; not run again: steps 5-6 do not depend on d) | - |\n");
    return;
  }
  // The tool's path gives d in model units; ParaView's is the user's: percent of the diagonal.
  const double d = sign * o.percent * 0.01 * rep.diagonal;
  std::cerr << "== " << m << " (" << o.reader << ") d = " << dText << " (" << d << ")\n"
            << std::flush;
  vtkNew<vtkHexShellMesher> mesher;
  hexshell::ErrorCatcher errors;
  errors.attach(mesher);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(onProgress);
  mesher->AddObserver(vtkCommand::ProgressEvent, progress);
  mesher->SetInputData(surface);
  if (o.reader == "paraview")
  {
    mesher->SetThicknessUnitsToPercentOfDiagonal();
    mesher->SetThickness(sign * o.percent);
  }
  else
  {
    mesher->SetThicknessUnitsToModelUnits();
    mesher->SetThickness(d);
  }
  mesher->SetNumberOfLayers(o.layers);
  mesher->SetQuadMethod(o.quadMethod);
  const auto t0 = std::chrono::steady_clock::now();
  mesher->Update();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (mesher->GetOutput()->GetNumberOfCells() > 0)
  {
    meshedRows(o, m, dText, d, rep, mesher, wall, rows);
    return;
  }
  // "Step N (Name) failed: reason" -> where and why.
  std::string where = "-", reason = errors.message().empty() ? "empty output" : errors.message();
  const std::size_t p = reason.find(" failed: ");
  if (reason.rfind("Step ", 0) == 0 && p != std::string::npos)
  {
    where = reason.substr(0, p);
    reason = reason.substr(p + 9);
  }
  rows.fail(head + where + " | " + cell(reason, 240) + " | " + fmt(wall, 2) + " |\n");
  if (where.rfind("Step 5 ", 0) == 0 || where.rfind("Step 6 ", 0) == 0)
  {
    rows.polycubeFailure = where + " | " + cell(reason, 120);
  }
  std::cerr << "   failed: " << errors.message() << "\n";
}

// Reads model `m` and runs it at each of `signs`.
void runModel(const Options& o, const std::string& m, const std::vector<double>& signs, Rows& rows)
{
  std::string why;
  hexshell::SurfaceReport rep;
  vtkSmartPointer<vtkPolyData> surface = loadModel(m, o.reader, rep, why);
  rows.genus = rep.genus;
  // The parent's row names the genus even when it has to kill this run.
  tellParent("genus", std::to_string(rep.genus));
  if (!surface)
  {
    rows.fail("| " + m + " | " + o.reader + " | - | - | reading | " + cell(why, 200) + " | - |\n");
    rows.unreadable = true;
    std::cerr << m << ": " << why << "\n";
    return;
  }
  for (double sign : signs)
  {
    runSign(o, m, surface, rep, sign, rows);
  }
}

// The child's records: "key\tvalue\n", a table row being one line.
void sendRows(int fd, const Rows& rows)
{
  std::ostringstream s;
  auto lines = [&](const char* key, const std::string& text)
  {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
    {
      s << key << "\t" << line << "\n";
    }
  };
  lines("ours", rows.ours);
  lines("peer", rows.peer);
  lines("failed", rows.failed);
  s << "counts\t" << rows.passed << " " << rows.failures << " " << rows.failedRows << " "
    << (rows.unreadable ? 1 : 0) << " " << rows.genus << "\n";
  if (!rows.polycubeFailure.empty())
  {
    s << "polycube\t" << rows.polycubeFailure << "\n";
  }
  const std::string text = s.str();
  for (std::size_t done = 0; done < text.size();)
  {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0)
    {
      break;
    }
    done += static_cast<std::size_t>(n);
  }
}

// Adds the child's records to `rows`; returns the last step it named and whether it sent its
// counts (the end of a finished run).
bool receiveRows(const std::string& text, Rows& rows, std::string& step)
{
  std::istringstream in(text);
  bool finished = false;
  for (std::string line; std::getline(in, line);)
  {
    const std::size_t tab = line.find('\t');
    const std::string key = line.substr(0, tab), value = line.substr(tab + 1);
    if (key == "step")
      step = value;
    else if (key == "genus")
      rows.genus = std::atoi(value.c_str());
    else if (key == "ours")
      rows.ours += value + "\n";
    else if (key == "peer")
      rows.peer += value + "\n";
    else if (key == "failed")
      rows.failed += value + "\n";
    else if (key == "polycube")
      rows.polycubeFailure = value;
    else if (key == "counts")
    {
      int passed = 0, failures = 0, failedRows = 0, unreadable = 0, genus = -1;
      std::istringstream(value) >> passed >> failures >> failedRows >> unreadable >> genus;
      rows.passed += passed;
      rows.failures += failures;
      rows.failedRows += failedRows;
      rows.unreadable = unreadable != 0;
      rows.genus = genus;
      finished = true;
    }
  }
  return finished;
}

// Runs model `m` at one sign in a child process (its own process group, with TetGen's
// children), killed after o.timeLimit seconds: a run past it, or one that crashes, is a row.
void runModelInChild(const Options& o, const std::string& m, double sign, Rows& rows)
{
  int fds[2];
  if (::pipe(fds) != 0)
  {
    rows.fail("| " + m + " | " + o.reader + " | - | " + signText(sign, o.percent) +
      " | - | no pipe for the child process | - |\n");
    return;
  }
  std::cout << std::flush;
  std::cerr << std::flush;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    ::setpgid(0, 0);
    ::close(fds[0]);
    progressPipe = fds[1];
    if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
    {
      vtkSMPTools::SetBackend("STDThread");
    }
    Rows childRows;
    childRows.polycubeFailure = rows.polycubeFailure;
    runModel(o, m, { sign }, childRows);
    childRows.polycubeFailure =
      childRows.polycubeFailure == rows.polycubeFailure ? "" : childRows.polycubeFailure;
    sendRows(fds[1], childRows);
    ::close(fds[1]);
    std::cerr << std::flush;
    ::_exit(0);
  }
  ::close(fds[1]);
  if (pid > 0)
  {
    ::setpgid(pid, pid);
  }
  std::string text;
  bool overTime = false;
  while (pid > 0)
  {
    const double left = o.timeLimit -
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0)
    {
      overTime = true;
      ::kill(-pid, SIGKILL);
      break;
    }
    pollfd pfd = { fds[0], POLLIN, 0 };
    if (::poll(&pfd, 1, static_cast<int>(std::min(left, 1.0) * 1000) + 1) > 0)
    {
      char buffer[4096];
      const ssize_t n = ::read(fds[0], buffer, sizeof(buffer));
      if (n <= 0)
      {
        break; // the child closed its end: finished or crashed
      }
      text.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(fds[0]);
  int status = 0;
  if (pid > 0)
  {
    ::waitpid(pid, &status, 0);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string step;
  if (receiveRows(text, rows, step))
  {
    return;
  }
  const std::string where = step.empty() ? "" : " in " + step;
  const std::string what = pid < 0 ? "no child process (fork failed)"
    : overTime ? "over " + fmt(o.timeLimit, 0) + " s"
    : WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                          : "exited " + std::to_string(WEXITSTATUS(status)) + " without rows";
  rows.fail("| " + m + " | " + o.reader + " | " + genusText(rows.genus) + " | " +
    signText(sign, o.percent) + " | " + what + " | " + what + where + " | " + fmt(wall, 2) +
    " |\n");
  std::cerr << "== " << m << " " << signText(sign, o.percent) << ": " << what << where << "\n";
}

int usage()
{
  std::cerr << "usage: bench_pipeline [--percent P] [--layers L] [--both-signs] [--table] "
               "[--reader hexshell|paraview] [--time-limit S] [--quads auto|polycube|split] "
               "[model ...]\n";
  return 2;
}

bool parseOptions(int argc, char* argv[], Options& o)
{
  bool table = false, timeLimitGiven = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--percent" && hasValue)
      o.percent = std::atof(argv[++i]);
    else if (a == "--layers" && hasValue)
      o.layers = std::atoi(argv[++i]);
    else if (a == "--both-signs")
      o.bothSigns = true;
    else if (a == "--time-limit" && hasValue)
    {
      o.timeLimit = std::atof(argv[++i]);
      timeLimitGiven = true;
    }
    else if (a == "--reader" && hasValue)
    {
      o.reader = argv[++i];
      if (o.reader != "hexshell" && o.reader != "paraview")
      {
        std::cerr << "bench_pipeline: --reader takes hexshell or paraview\n";
        return false;
      }
    }
    else if (a == "--quads" && hasValue)
    {
      const std::string q = argv[++i];
      if (q != "auto" && q != "polycube" && q != "split")
      {
        std::cerr << "bench_pipeline: --quads takes auto, polycube or split\n";
        return false;
      }
      o.quadMethod = q == "auto" ? vtkHexShellMesher::AUTOMATIC
        : q == "polycube"        ? vtkHexShellMesher::POLYCUBE_ONLY
                                 : vtkHexShellMesher::TRIANGLE_SPLIT;
    }
    else if (a == "--table")
      table = true;
    else if (!a.empty() && a[0] == '-')
      return usage() == 0;
    else
      o.models.push_back(a);
  }
  if (table)
  {
    o.bothSigns = true;
    o.timeLimit = timeLimitGiven ? o.timeLimit : 300;
    o.models = allModels();
    for (const char* shape : { "Torus", "CubeSphere", "BoxTorus", "DoubleBoxTorus" })
    {
      o.models.push_back(std::string("shape:") + shape);
    }
  }
  if (o.models.empty())
    o.models = { "bunny.obj", "skull.obj" };
  // A negative P means the inward shell only (d < 0), labelled "-P%".
  o.inwardOnly = o.percent < 0;
  o.percent = std::fabs(o.percent);
  if (o.percent == 0 || !std::isfinite(o.percent))
  {
    std::cerr << "bench_pipeline: --percent must be a non-zero number (1 = 1% of the diagonal)\n";
    return false;
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  Options o;
  if (!parseOptions(argc, argv, o))
  {
    return 2;
  }
  std::vector<double> signs;
  if (!o.inwardOnly || o.bothSigns)
    signs.push_back(1.0);
  if (o.inwardOnly || o.bothSigns)
    signs.push_back(-1.0);
  // In-process runs select the back-end here; a child process selects it itself (no threads
  // may run in the parent when it forks).
  if (o.timeLimit <= 0 && !std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  Rows rows;
  for (const std::string& m : o.models)
  {
    Rows modelRows;
    if (o.timeLimit <= 0)
    {
      runModel(o, m, signs, modelRows);
    }
    else
    {
      for (double sign : signs)
      {
        runModelInChild(o, m, sign, modelRows);
        if (modelRows.unreadable)
          break;
      }
    }
    rows.ours += modelRows.ours;
    rows.peer += modelRows.peer;
    rows.failed += modelRows.failed;
    rows.passed += modelRows.passed;
    rows.failures += modelRows.failures;
    rows.failedRows += modelRows.failedRows;
  }
  std::cout << "Meshed (L = " << o.layers << ", |d| = " << o.percent
            << "% of the bounding-box diagonal; reader path: " << o.reader
            << (o.timeLimit > 0 ? "; at most " + fmt(o.timeLimit, 0) + " s per run" : "")
            << "; times in seconds, wall clock):\n\n"
            << "| model | reader | genus | d | tet V | tets | L | hexes/layer | quad lattice | "
               "SJ worst / mean | Oddy mean / worst | cond mean / worst | inverted | volume "
               "error | checks | t polycube | t quads | t offset | t tet | t harmonic | t sweep "
               "| t total (s) |\n"
               "|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|---|---:|---:|---|---:|---:|"
               "---:|---:|---:|---:|---:|\n"
            << rows.ours
            << "\nThe peer in the same run, on the same quad mesh (hexes = L x quads): the naive "
            << "normal extrusion moves every quad vertex k d / L along its area-weighted vertex "
               "normal; its volume "
            << "error is against the same tet mesh; its time excludes the quad mesh, as the "
               "sweep's does:\n\n"
            << "| model | reader | d | hexes | HexShell: inverted / SJ worst / mean / volume error "
               "/ t sweep (s) | normal extrusion (peer): inverted / SJ worst / mean / volume "
               "error / t (s) |\n|---|---|---:|---:|---|---|\n"
            << rows.peer;
  if (rows.failedRows)
  {
    std::cout << "\nFailed (" << rows.failedRows << " runs):\n\n"
              << "| model | reader | genus | d | failed at | reason | t (s) |\n"
                 "|---|---|---:|---:|---|---|---:|\n"
              << rows.failed;
  }
  std::cout << "\n" << rows.passed << " runs passed every check, " << rows.failures
            << " did not.\n";
  return rows.failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
