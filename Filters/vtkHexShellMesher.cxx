// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHexShellMesher.h"

#include "HexShellData.h"
#include "HexShellHexQuality.h"
#include "HexShellParallel.h"
#include "common/Abort.h"
#include "common/EdgeRefinement.h"
#include "vtkOffsetShell.h"
#include "vtkPolycubeMap.h"
#include "vtkPolycubeQuadMesher.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellHexSweep.h"
#include "vtkShellTetMesher.h"

#include "quadmesh/CylinderQuadMesh.h"
#include "quadmesh/SphereQuadMesh.h"
#include "tetmesh/ShellTetMesh.h"

#include "vtkCallbackCommand.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHexShellMesher);

struct vtkHexShellMesher::Internals
{
  vtkSmartPointer<vtkPolyData> Shell;
  vtkSmartPointer<vtkUnstructuredGrid> Tets;
  vtkSmartPointer<vtkPolyData> Quads;
};

namespace
{
// The share of the progress bar of each step, in the order the steps run.
struct ProgressRange
{
  double Lo, Hi;
};
constexpr ProgressRange OffsetRange{ 0.0, 0.15 };
constexpr ProgressRange TetRange{ 0.15, 0.40 };
constexpr ProgressRange HarmonicRange{ 0.40, 0.50 };
constexpr ProgressRange PolycubeRange{ 0.50, 0.65 };
constexpr ProgressRange QuadRange{ 0.65, 0.70 };
constexpr ProgressRange SweepRange{ 0.70, 1.0 };

// Runs the internal filters of one step: forwards their progress into the step's range of the
// outer filter (never backwards), forwards an abort of the outer filter to them, and collects
// their error and warning messages, so that they can be passed on with the step named.
struct StepMonitor
{
  vtkAlgorithm* Outer = nullptr;
  double Lo = 0, Hi = 1, Reported = 0;
  std::string Errors, Warnings;

  void Report(double p)
  {
    if (p > this->Reported)
    {
      this->Reported = p;
      this->Outer->UpdateProgress(p);
    }
  }
  static void OnProgress(vtkObject* caller, unsigned long, void* client, void*)
  {
    auto* self = static_cast<StepMonitor*>(client);
    auto* inner = static_cast<vtkAlgorithm*>(caller);
    self->Report(self->Lo + (self->Hi - self->Lo) * inner->GetProgress());
    if (self->Outer->GetAbortExecute())
    {
      inner->SetAbortExecute(1);
    }
  }
  static void OnMessage(vtkObject*, unsigned long event, void* client, void* call)
  {
    auto* self = static_cast<StepMonitor*>(client);
    const std::string msg = hexshell::vtkMessageText(call);
    std::string& into = event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings;
    into += (into.empty() ? "" : " | ") + msg;
  }
  void Attach(vtkAlgorithm* a)
  {
    vtkNew<vtkCallbackCommand> progress, message;
    progress->SetCallback(&StepMonitor::OnProgress);
    progress->SetClientData(this);
    message->SetCallback(&StepMonitor::OnMessage);
    message->SetClientData(this);
    a->AddObserver(vtkCommand::ProgressEvent, progress);
    a->AddObserver(vtkCommand::ErrorEvent, message);
    a->AddObserver(vtkCommand::WarningEvent, message);
    // The executive's "returned failure for request" adds nothing to the step's own message.
    vtkNew<vtkCallbackCommand> swallow;
    a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, swallow);
  }
  // Starts a step: its share of the bar and its name as progress text.
  void Begin(ProgressRange range, const char* label)
  {
    this->Lo = std::max(range.Lo, this->Reported);
    this->Hi = std::max(range.Hi, this->Lo);
    this->Errors.clear();
    this->Warnings.clear();
    this->Outer->SetProgressText(label);
    this->Report(this->Lo);
  }
};

// The input carries a valid polycube map (vtkPolycubeMap's output contract).
bool hasPolycubeMap(vtkPolyData* pd)
{
  vtkDataArray* coords = pd->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labels = pd->GetCellData()->GetArray("ChartLabel");
  return coords && coords->GetNumberOfComponents() == 3 &&
    coords->GetNumberOfTuples() == pd->GetNumberOfPoints() && labels &&
    labels->GetNumberOfTuples() == pd->GetNumberOfCells() &&
    hexshell::fieldValue(pd, "PolycubeLatticeSpacing") > 0 &&
    hexshell::fieldValue(pd, "PolycubeValid") == 1;
}

std::string shortened(std::string s, std::size_t n = 400)
{
  return s.size() > n ? s.substr(0, n) + " ..." : s;
}

std::string point(const double x[3])
{
  std::ostringstream os;
  os.precision(4);
  os << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return os.str();
}

// The triangles of the offset shell's boundary `which` (ShellBoundary 0 M0, 1 M1) over the
// points they use, facing outward as vtkOffsetShell gives them.
vtkSmartPointer<vtkPolyData> shellBoundary(vtkPolyData* shell, int which)
{
  vtkDataArray* label = shell->GetCellData()->GetArray("ShellBoundary");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> compact(shell->GetNumberOfPoints(), -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; label && c < shell->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(label->GetComponent(c, 0)) != which)
    {
      continue;
    }
    shell->GetCellPoints(c, ids);
    polys->InsertNextCell(ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      vtkIdType& id = compact[ids->GetId(k)];
      if (id < 0)
      {
        id = points->InsertNextPoint(shell->GetPoint(ids->GetId(k)));
      }
      polys->InsertCellPoint(id);
    }
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

}

// One run of the pipeline: the state that passes from step to step.
struct vtkHexShellMesher::Run
{
  vtkHexShellMesher* Self;
  StepMonitor Monitor;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  double Last = 0;
  vtkNew<vtkFieldData> Times;
  double Thickness = 0;  // signed, model units
  int Genus = 0;
  bool Split = false;    // triangle-split quads
  bool GivenMap = false; // the input's own polycube map
  vtkSmartPointer<vtkPolyData> M0, Mapped;
  vtkSmartPointer<vtkPolyData> TetM0; // M0 for steps 1-3: its long edges split (or M0 itself)
  vtkIdType EdgesSplit = 0;
  vtkNew<vtkOffsetShell> Offset;
  vtkNew<vtkShellTetMesher> TetMesher;
  vtkNew<vtkShellHarmonicField> Harmonic;
  vtkNew<vtkPolycubeQuadMesher> QuadMesher;
  vtkSmartPointer<vtkUnstructuredGrid> Hexes;
  double VolumeError = 0;
  int Refinement = 0;
  // The second surface, the quad-carrying boundary, and the sphere domain's quads.
  vtkSmartPointer<vtkPolyData> Second, Carrier, DomainQuads;
  int SphereResolution = 0;
  int CylinderColumns = 0, CylinderRows = 0;
  double SweepPeak = 0; // the largest expected peak of a sweep round (bytes)

  // The quads that the sweep takes: the sphere domain's, or step 6's.
  vtkPolyData* Quads() const
  {
    return this->DomainQuads ? this->DomainQuads.GetPointer() : this->QuadMesher->GetOutput();
  }

  explicit Run(vtkHexShellMesher* self)
    : Self(self)
  {
    this->Monitor.Outer = self;
  }
  double Elapsed()
  {
    const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
    const double dt = now - this->Last;
    this->Last = now;
    return dt;
  }
  // This filter's abort or an outer one (common/Abort.h: the hooks of the calling thread).
  bool Aborted() const { return hexshell::abortRequested(); }
  // Reports a failed step (an error message of its filters, an empty output or `extra`);
  // false when the step succeeded.
  bool Failed(int step, const char* name, vtkDataObject* out, const std::string& extra = "");
  // Runs step `step`'s filter on a shallow copy of `input`, not a pipeline connection (a
  // finished step never runs again when a later one updates), and records its time; false
  // where it failed.
  bool Step(vtkAlgorithm* filter, vtkDataObject* input, ProgressRange range, const char* label,
    int step, const char* name, const char* timeName);
};

bool vtkHexShellMesher::Run::Step(vtkAlgorithm* filter, vtkDataObject* input, ProgressRange range,
  const char* label, int step, const char* name, const char* timeName)
{
  this->Monitor.Begin(range, label);
  this->Monitor.Attach(filter);
  vtkSmartPointer<vtkDataObject> copy = vtk::TakeSmartPointer(input->NewInstance());
  copy->ShallowCopy(input);
  filter->SetInputDataObject(copy);
  filter->Update();
  hexshell::setFieldValue(this->Times, timeName, this->Elapsed());
  return !this->Failed(step, name, filter->GetOutputDataObject(0));
}

bool vtkHexShellMesher::Run::Failed(
  int step, const char* name, vtkDataObject* out, const std::string& extra)
{
  if (this->Aborted())
  {
    return true;
  }
  const bool empty = !out || out->GetNumberOfElements(vtkDataObject::CELL) == 0;
  if (this->Monitor.Errors.empty() && !empty && extra.empty())
  {
    return false;
  }
  std::string msg = this->Monitor.Errors;
  if (!extra.empty())
  {
    msg += (msg.empty() ? "" : " | ") + extra;
  }
  if (msg.empty())
  {
    msg = "empty output" +
      (this->Monitor.Warnings.empty() ? std::string() : " (" + this->Monitor.Warnings + ")");
  }
  vtkErrorWithObjectMacro(this->Self, "Step " << step << " (" << name << ") failed: " << msg);
  return true;
}

vtkHexShellMesher::vtkHexShellMesher()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
}

vtkHexShellMesher::~vtkHexShellMesher()
{
  this->SetThicknessArray(nullptr);
  delete this->Internal;
}

vtkUnstructuredGrid* vtkHexShellMesher::GetTetMesh()
{
  return this->Internal->Tets;
}

vtkPolyData* vtkHexShellMesher::GetQuadMesh()
{
  return this->Internal->Quads;
}

vtkPolyData* vtkHexShellMesher::GetShellBoundaries()
{
  return this->Internal->Shell;
}

int vtkHexShellMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkHexShellMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return hexshell::runRequest(this, outputVector, this->NumberOfThreads,
    [&]() { return this->ExecuteRequest(inputVector, outputVector); });
}

int vtkHexShellMesher::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->Internal->Shell = nullptr;
  this->Internal->Tets = nullptr;
  this->Internal->Quads = nullptr;
  // Under several processes: the whole input surfaces on every one, first (collective calls,
  // before anything that could return); the pieces of the output below.
  vtkSmartPointer<vtkPolyData> whole =
    hexshell::gatherSurface(vtkPolyData::GetData(inputVector[0], 0));
  vtkSmartPointer<vtkPolyData> second;
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    second = hexshell::gatherSurface(vtkPolyData::GetData(inputVector[1], 0));
  }
  int piece = 0, pieces = 1;
  hexshell::requestedPiece(outputVector, piece, pieces);
  if (this->GatherOutput && pieces > 1 && piece != 0)
  {
    output->Initialize(); // the whole mesh goes to piece 0 only
    return 1;
  }
  vtkPolyData* input = whole;
  hexshell::SingleProcessScope steps; // the steps inside run on this process's whole surface
  Run run(this);

  // Phase 0: the surface as readers give it (triangulated, coincident points merged, in an
  // order that does not depend on the file's), then the settings (cheap checks first).
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; !prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();
  run.Second = second;
  if (!this->CheckInput(run, input))
  {
    return 0;
  }
  this->SplitLongEdges(run);
  // Phases 1-7: the steps in the order of their numbers; each returns false on failure or
  // abort (an aborted run returns an empty output and no error).
  // Steps 5-6: the quads of the quad-carrying boundary in its domain.
  auto quads = [&]
  {
    return this->Domain != DOMAIN_POLYCUBE
      ? this->RunSphereQuadMesh(run)
      : this->RunPolycubeMap(run, input) && this->RunQuadMesh(run);
  };
  const bool done = this->RunOffsetShell(run) && this->RunTetMesh(run) &&
    this->RunHarmonicField(run) && this->ChooseQuadSurface(run) && quads() &&
    this->RunSweep(run);
  if (!done)
  {
    return run.Aborted() ? 1 : 0;
  }
  // Phase 8: the output and its field data; the warnings a user must see.
  this->WarnAboutQuality(run);
  this->AssembleOutput(run, output);
  if (pieces > 1 && !this->GatherOutput)
  {
    // Phase 9: this piece's share of the hex columns (HexShellParallel.h).
    vtkNew<vtkUnstructuredGrid> all;
    all->ShallowCopy(output);
    hexshell::extractColumns(all, piece, pieces, output);
  }
  this->SetProgressText(nullptr);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkHexShellMesher::CheckInput(Run& run, vtkPolyData* input)
{
  if (this->NumberOfLayers <= 0)
  {
    vtkErrorMacro("NumberOfLayers is " << this->NumberOfLayers
                                       << " (zero layers): a hex shell needs at least one "
                                          "layer; set NumberOfLayers >= 1.");
    return false;
  }
  if (!run.Second && (!std::isfinite(this->Thickness) || this->Thickness == 0))
  {
    vtkErrorMacro("Thickness is " << this->Thickness
                                  << ": give a finite, non-zero signed shell thickness (> 0 "
                                     "outward, < 0 inward), in ThicknessUnits.");
    return false;
  }
  hexshell::SurfaceReport report;
  std::string why;
  if (!hexshell::checkClosedSurface(input, "The input surface", report, why))
  {
    vtkErrorMacro(<< why);
    return false;
  }
  run.Genus = static_cast<int>(report.genus);
  if (this->Domain != DOMAIN_POLYCUBE && run.Genus != 0)
  {
    vtkErrorMacro("Domain " << (this->Domain == DOMAIN_SPHERE ? "Sphere" : "Cylinder")
                            << " needs a boundary of genus 0, but the input surface has genus "
                            << run.Genus
                            << " (and the other boundary the same): use Domain Polycube for it.");
    return false;
  }
  run.Thickness = this->ThicknessUnits == PERCENT_OF_DIAGONAL
    ? 0.01 * this->Thickness * report.diagonal
    : this->Thickness;
  run.M0 = vtkSmartPointer<vtkPolyData>::New();
  run.M0->ShallowCopy(input);
  return this->CheckMemory(run, input, report.numberOfPoints);
}

// Bounded memory, first: an input whose shell's tet mesh cannot fit is refused in seconds,
// before the offset. A lower bound (4 tets per input point, and for an offset the volume bound
// over area x |thickness|; M1's points and the seeds not counted), so that only a run that
// step 2's own check (vtkShellTetMesher, on the real shell) would refuse is refused here.
bool vtkHexShellMesher::CheckMemory(Run& run, vtkPolyData* input, std::int64_t points)
{
  double shellVolume = 0, h = this->TetTargetEdgeLength;
  if (!run.Second)
  {
    double area = 0;
    vtkCellArray* polys = input->GetPolys();
    vtkPoints* pts = input->GetPoints();
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      double p[3][3];
      for (vtkIdType k = 2; k < n; ++k)
      {
        pts->GetPoint(ids[0], p[0]);
        pts->GetPoint(ids[k - 1], p[1]);
        pts->GetPoint(ids[k], p[2]);
        double u[3], v[3], c[3];
        for (int i = 0; i < 3; ++i)
        {
          u[i] = p[1][i] - p[0][i];
          v[i] = p[2][i] - p[0][i];
        }
        c[0] = u[1] * v[2] - u[2] * v[1];
        c[1] = u[2] * v[0] - u[0] * v[2];
        c[2] = u[0] * v[1] - u[1] * v[0];
        area += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      }
    }
    shellVolume = area * std::fabs(run.Thickness);
    if (h <= 0)
    {
      // Step 2's automatic edge: the estimated thickness (at most |d|), a third of it without
      // the seeds.
      h = this->InteriorSeeds ? std::fabs(run.Thickness) : std::fabs(run.Thickness) / 3;
    }
  }
  const double maxVolume = h > 0 ? h * h * h / (6 * std::sqrt(2.0)) : 0;
  const hexshell::ShellTetMeshEstimate lower =
    hexshell::estimateShellTetMesh(points, maxVolume > 0 ? shellVolume : 0, maxVolume);
  const hexshell::TetMeshMemoryCheck check = hexshell::checkTetMeshMemory(lower,
    maxVolume > 0 ? h : 0, hexshell::residentMemoryBytes(), hexshell::memoryLimitBytes(),
    "The tet mesh of this input's shell (step 2; a lower bound from the input's points and area)");
  if (!check.fits)
  {
    vtkErrorMacro(<< check.message << " Nothing was meshed.");
    return false;
  }
  return true;
}

namespace
{
// `surface` (triangles) refined by `r` (common/EdgeRefinement.h): point data interpolated at
// the midpoints, cell data copied from each triangle's source.
vtkSmartPointer<vtkPolyData> refinedPolyData(
  vtkPolyData* surface, const hexshell::EdgeRefinementResult& r)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType n0 = surface->GetNumberOfPoints();
  const vtkIdType n = static_cast<vtkIdType>(r.xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &r.xyz[3 * static_cast<std::size_t>(i)]);
  }
  out->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(r.triangles.size()), 3 * r.triangles.size());
  for (const hexshell::Triangle& t : r.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  out->SetPolys(polys);
  vtkPointData* inPD = surface->GetPointData();
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* in = inPD->GetArray(a);
    if (!in || in->GetNumberOfTuples() != n0)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> values = vtk::TakeSmartPointer(in->NewInstance());
    values->SetName(in->GetName());
    values->SetNumberOfComponents(in->GetNumberOfComponents());
    values->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n0; ++i)
    {
      values->SetTuple(i, i, in);
    }
    for (vtkIdType i = n0; i < n; ++i)
    {
      const auto& ab = r.parents[static_cast<std::size_t>(i - n0)];
      for (int c = 0; c < in->GetNumberOfComponents(); ++c)
      {
        values->SetComponent(
          i, c, 0.5 * (values->GetComponent(ab[0], c) + values->GetComponent(ab[1], c)));
      }
    }
    out->GetPointData()->AddArray(values);
  }
  vtkCellData* inCD = surface->GetCellData();
  out->GetCellData()->CopyAllocate(inCD, static_cast<vtkIdType>(r.triangles.size()));
  for (std::size_t t = 0; t < r.triangles.size(); ++t)
  {
    out->GetCellData()->CopyData(inCD, r.sourceTriangle[t], static_cast<vtkIdType>(t));
  }
  return out;
}
}

// Phase 0b: where M0 has an edge longer than 8 |d|, steps 1-3 get M0 with every edge longer
// than 4 |d| split (the same surface; see the class documentation). Where the split would need
// more than 2e6 triangles, M0 stays as it is.
void vtkHexShellMesher::SplitLongEdges(Run& run)
{
  run.TetM0 = run.M0;
  const double d = std::fabs(run.Thickness);
  if (run.Second || !(d > 0))
  {
    return;
  }
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  std::string why;
  if (!hexshell::polyDataToTriangles(run.M0, xyz, tris, why) ||
    hexshell::countLongEdges(xyz, tris, 8 * d) == 0)
  {
    return;
  }
  const hexshell::EdgeRefinementResult r =
    hexshell::refineLongEdges(xyz, tris, 4 * d, std::max<std::int64_t>(2000000, tris.size()));
  if (r.ok())
  {
    run.TetM0 = refinedPolyData(run.M0, r);
    run.EdgesSplit = r.splitEdges;
  }
}

// Step 1: the offset shell (M0 and M1); first, since a thickness that cannot work is found
// in seconds here.
bool vtkHexShellMesher::RunOffsetShell(Run& run)
{
  run.Offset->SetNumberOfThreads(this->NumberOfThreads);
  run.Offset->SetThicknessUnitsToModelUnits();
  run.Offset->SetThickness(run.Thickness);
  run.Offset->SetAdaptiveThickness(this->AdaptiveThickness);
  run.Offset->SetMinimumThicknessRatio(this->MinimumThicknessRatio);
  run.Offset->SetThicknessArray(this->ThicknessArray);
  if (run.Second)
  {
    vtkNew<vtkPolyData> second;
    second->ShallowCopy(run.Second);
    run.Offset->SetInputData(1, second);
  }
  return run.Step(run.Offset, run.TetM0, OffsetRange, "Step 1: offset shell", 1, "OffsetShell",
    "TimeOffsetShell");
}

// Step 2: the tet mesh of the shell, M0 kept exactly.
bool vtkHexShellMesher::RunTetMesh(Run& run)
{
  run.TetMesher->SetNumberOfThreads(this->NumberOfThreads);
  run.TetMesher->SetTargetEdgeLength(this->TetTargetEdgeLength);
  run.TetMesher->SetInteriorSeeds(this->InteriorSeeds);
  run.TetMesher->PreserveBoundaryOn();
  return run.Step(run.TetMesher, run.Offset->GetOutput(), TetRange, "Step 2: tet mesh", 2,
    "ShellTetMesh", "TimeShellTetMesh");
}

// Step 3: the harmonic field.
bool vtkHexShellMesher::RunHarmonicField(Run& run)
{
  run.Harmonic->SetNumberOfThreads(this->NumberOfThreads);
  return run.Step(run.Harmonic, run.TetMesher->GetOutput(), HarmonicRange,
    "Step 3: harmonic field", 3, "ShellHarmonicField", "TimeShellHarmonicField");
}

// The boundary that carries the quads: M0 (the input as given, for the polycube path), or the
// other boundary of the offset shell; the sphere domain takes either from the offset shell,
// where both face outward.
bool vtkHexShellMesher::ChooseQuadSurface(Run& run)
{
  const bool second = this->QuadSurface == QUAD_SURFACE_SECOND;
  run.Carrier = !second && this->Domain == DOMAIN_POLYCUBE
    ? run.M0
    : shellBoundary(run.Offset->GetOutput(), second ? 1 : 0);
  if (run.Carrier->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("Step 1 (OffsetShell) gave no triangles of the quad-carrying boundary.");
    return false;
  }
  return true;
}

// Steps 5-6 of the sphere and cylinder domains: the quad-carrying boundary mapped bijectively
// onto the unit sphere, and the cube-sphere's quads, or the capped cylinder's grid through the
// sphere, carried back onto it (quadmesh/SphereQuadMesh.h, quadmesh/CylinderQuadMesh.h).
bool vtkHexShellMesher::RunSphereQuadMesh(Run& run)
{
  run.Monitor.Begin(PolycubeRange, "Step 5: sphere map");
  run.Mapped = vtkSmartPointer<vtkPolyData>::New();
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  std::string why;
  if (!hexshell::polyDataToTriangles(run.Carrier, xyz, tris, why))
  {
    vtkErrorMacro("Step 5 (sphere map) failed: " << why);
    return false;
  }
  const hexshell::SphereMapResult map = hexshell::mapToSphere(xyz, tris);
  hexshell::setFieldValue(run.Times, "TimePolycubeMap", run.Elapsed());
  if (!map.ok())
  {
    vtkErrorMacro("Step 5 (sphere map) failed: "
      << map.message << ". Use Domain Polycube for this "
      << (this->QuadSurface == QUAD_SURFACE_M0 ? "surface." : "second surface."));
    return false;
  }
  if (this->Domain == DOMAIN_CYLINDER)
  {
    // Step 6 of the cylinder domain: the capped cylinder's grid through the sphere map, as
    // polydata of the sphere domain's layout with DomainCoordinates on the cylinder.
    run.Monitor.Begin(QuadRange, "Step 6: quad mesh (cylinder)");
    hexshell::CylinderQuadParams params;
    params.targetEdgeLength = this->TargetEdgeLength;
    hexshell::CylinderQuadResult grid = hexshell::cylinderQuadMesh(xyz, tris, map.sphere, params);
    hexshell::setFieldValue(run.Times, "TimePolycubeQuadMesh", run.Elapsed());
    if (!grid.ok())
    {
      vtkErrorMacro("Step 6 (cylinder quad mesh) failed: "
        << grid.message << ". Use Domain Polycube or Sphere for this "
        << (this->QuadSurface == QUAD_SURFACE_M0 ? "surface." : "second surface."));
      return false;
    }
    hexshell::SphereQuadResult quads;
    quads.xyz.swap(grid.xyz);
    quads.sphere.swap(grid.cylinder);
    quads.quads.swap(grid.quads);
    quads.triangle.swap(grid.triangle);
    run.DomainQuads = hexshell::sphereQuadPolyData(quads);
    run.CylinderColumns = grid.columns;
    run.CylinderRows = grid.rows;
    return !run.Aborted();
  }
  run.Monitor.Begin(QuadRange, "Step 6: quad mesh (cube-sphere)");
  hexshell::SphereQuadParams params;
  params.targetEdgeLength = this->TargetEdgeLength;
  const hexshell::SphereQuadResult quads = hexshell::sphereQuadMesh(xyz, tris, map.sphere, params);
  hexshell::setFieldValue(run.Times, "TimePolycubeQuadMesh", run.Elapsed());
  if (!quads.ok())
  {
    vtkErrorMacro("Step 6 (sphere quad mesh) failed: " << quads.message << ".");
    return false;
  }
  run.DomainQuads = hexshell::sphereQuadPolyData(quads);
  run.SphereResolution = quads.resolution;
  return !run.Aborted();
}

// Step 5: the polycube map of M0, or the one the input carries; none with TriangleSplit, or
// where Automatic finds no valid map.
bool vtkHexShellMesher::RunPolycubeMap(Run& run, vtkPolyData* input)
{
  run.Monitor.Begin(PolycubeRange, "Step 5: polycube map");
  run.Mapped = vtkSmartPointer<vtkPolyData>::New();
  run.Split = this->QuadMethod == TRIANGLE_SPLIT;
  run.GivenMap = !run.Split && this->UseInputPolycubeMap &&
    this->QuadSurface == QUAD_SURFACE_M0 && hasPolycubeMap(input);
  if (run.GivenMap)
  {
    run.Mapped->ShallowCopy(input);
  }
  else if (!run.Split)
  {
    vtkNew<vtkPolycubeMap> polycube;
    run.Monitor.Attach(polycube);
    polycube->SetInputData(run.Carrier);
    polycube->SetSqueezedAreaWeight(this->SqueezedAreaWeight);
    polycube->SetMaximumWorkPerTriangle(this->PolycubeMaximumWorkPerTriangle);
    polycube->Update();
    const double valid = hexshell::fieldValue(polycube->GetOutput(), "PolycubeValid");
    const bool ok =
      valid == 1 && run.Monitor.Errors.empty() && polycube->GetOutput()->GetNumberOfCells() > 0;
    // Where the search stopped at its work budget, that is the reason (one line).
    const bool budget = hexshell::fieldValue(polycube->GetOutput(), "PolycubeBudgetSpent") == 1;
    std::ostringstream spent;
    spent << "the labeling search stopped at its work budget of "
          << hexshell::fieldValue(polycube->GetOutput(), "PolycubeWorkBudget") << " units ("
          << polycube->GetMaximumWorkPerTriangle() << " per triangle)";
    if (!ok && this->QuadMethod == AUTOMATIC && !std::isnan(valid) && !run.Aborted())
    {
      this->FallBackToSplitQuads(run, 5, "no valid polycube map of this surface",
        budget && run.Monitor.Errors.empty()
          ? spent.str()
          : (run.Monitor.Errors.empty() ? run.Monitor.Warnings : run.Monitor.Errors));
    }
    else if (run.Failed(5, "PolycubeMap", polycube->GetOutput(),
               ok ? ""
                  : "no valid polycube map of this surface (PolycubeValid = 0" +
                   (run.Monitor.Warnings.empty() ? std::string(")")
                                                 : "; " + run.Monitor.Warnings + ")")))
    {
      return false;
    }
    if (!run.Split)
    {
      run.Mapped->ShallowCopy(polycube->GetOutput(0));
    }
  }
  hexshell::setFieldValue(run.Times, "TimePolycubeMap", run.Elapsed());
  return true;
}

void vtkHexShellMesher::FallBackToSplitQuads(
  Run& run, int step, const char* what, const std::string& why)
{
  vtkWarningMacro("Step " << step << ": " << what << " (" << shortened(why)
                          << "); the quads are split triangles instead (QuadMethod Automatic): "
                             "not every vertex is regular, and the quality follows M0's "
                             "triangles. Set QuadMethod to PolycubeOnly to fail here instead.");
  run.Split = true;
}

// Step 6: the quad mesh of M0 (with the automatic size, step 7 may refine it). Where the
// lattice of a map cannot be built, Automatic falls back to the split quads.
bool vtkHexShellMesher::RunQuadMesh(Run& run)
{
  run.Monitor.Begin(QuadRange, "Step 6: quad mesh");
  run.Monitor.Attach(run.QuadMesher);
  run.QuadMesher->SetNumberOfThreads(this->NumberOfThreads);
  for (;;)
  {
    // The smoothing's trades (vtkPolycubeQuadMesher::SmoothingTradeFloor) only where the map
    // follows the shape (more than six charts: M0's creases lie along chart boundaries). The
    // single cube's charts cross M0's creases and thin parts, where a trade moves quads over
    // them and the hexes above fold; the split quads keep M0's triangles, creases included.
    const bool shapeFollowing =
      !run.Split && hexshell::fieldValue(run.Mapped, "NumberOfCharts") > 6;
    run.QuadMesher->SetSmoothingTradeFloor(shapeFollowing ? 0.7 : 1.0);
    run.QuadMesher->SetInputData(run.Split ? run.Carrier.GetPointer() : run.Mapped.GetPointer());
    run.QuadMesher->SetMethod(run.Split ? vtkPolycubeQuadMesher::TRIANGLE_SPLIT
                                        : vtkPolycubeQuadMesher::POLYCUBE_LATTICE);
    run.QuadMesher->SetTargetEdgeLength(this->TargetEdgeLength);
    run.QuadMesher->Update();
    const bool failed =
      !run.Monitor.Errors.empty() || run.QuadMesher->GetOutput()->GetNumberOfCells() == 0;
    if (!failed || run.Split || this->QuadMethod != AUTOMATIC || run.Aborted())
    {
      break;
    }
    this->FallBackToSplitQuads(
      run, 6, "the polycube lattice of this surface cannot be built", run.Monitor.Errors);
    run.Monitor.Errors.clear();
  }
  hexshell::setFieldValue(run.Times, "TimePolycubeQuadMesh", run.Elapsed());
  return !run.Failed(6, "PolycubeQuadMesh", run.QuadMesher->GetOutput());
}

// The sweep step's state across its rounds: one vtkShellHexSweep on the shell's harmonic
// field, swept again on refined lattices of the quad mesher.
struct vtkHexShellMesher::SweepRounds
{
  vtkNew<vtkShellHexSweep> Sweep;
  vtkNew<vtkUnstructuredGrid> Field;
  double ShellVolume = 0;
  double U = 0;                // the polycube's lattice spacing, or the split quads' at k = 1
  bool Refining = false;       // the automatic quad size: the lattice may be refined
  bool ShapeFollowing = false; // a refined lattice gets 3k times the smoothing
  int BaseSmoothing = 0;
  double TimeQuads = 0, TimeSweep = 0;
  std::string Warnings; // the last sweep's

  // Sweeps the quad mesher's output into run.Hexes (and its volume error); false where the
  // sweep failed, reported as step 7's error if `report`.
  bool Once(Run& run, bool untangle, bool report = true);
  // The quad mesh at spacing u / k; false where it failed, reported if `report`.
  bool Remesh(Run& run, int k, bool report = true);
  // The refinement k of the quad mesher's output (0 where unknown).
  int Refinement(Run& run) const
  {
    const double s = hexshell::fieldValue(run.Quads(), "LatticeSpacing");
    return s > 0 && this->U > 0 ? std::max(1, static_cast<int>(std::lround(this->U / s))) : 0;
  }
};

// The memory a sweep round adds per hex: the hexes, their points and quality arrays and the
// integral curves traced for them (bench/README.md, "Bounded memory").
constexpr double kSweepBytesPerHex = 1000.0;

bool vtkHexShellMesher::SweepRounds::Once(Run& run, bool untangle, bool report)
{
  this->Sweep->SetUntangle(untangle);
  // A volume round that another sweep follows needs the hexes alone (their volume).
  this->Sweep->SetQualitySummary(untangle || !this->Refining);
  vtkNew<vtkPolyData> quads;
  quads->ShallowCopy(run.Quads());
  // Bounded memory: a round whose hexes would not fit is refused before it sweeps.
  const double hexes =
    static_cast<double>(quads->GetNumberOfCells()) * run.Self->GetNumberOfLayers();
  const double peak =
    static_cast<double>(hexshell::residentMemoryBytes()) + kSweepBytesPerHex * hexes;
  run.SweepPeak = std::max(run.SweepPeak, peak);
  const std::int64_t limit = hexshell::memoryLimitBytes();
  if (limit > 0 && peak > static_cast<double>(limit))
  {
    vtkErrorWithObjectMacro(run.Self,
      "Step 7 (ShellHexSweep) would make " << static_cast<std::int64_t>(hexes)
        << " hexes and need a peak of " << hexshell::formatBytes(peak)
        << " of memory, more than the " << hexshell::formatBytes(static_cast<double>(limit))
        << " allowed (HEXSHELL_MEMORY_LIMIT, default 80% of the physical memory): give a larger "
           "TargetEdgeLength (quad edge) or fewer layers.");
    return false;
  }
  this->Sweep->SetInputData(1, quads);
  this->Sweep->Modified();
  this->Sweep->Update();
  this->TimeSweep += run.Elapsed();
  if (report ? run.Failed(7, "ShellHexSweep", this->Sweep->GetOutput())
             : !run.Monitor.Errors.empty() || this->Sweep->GetOutput()->GetNumberOfCells() == 0)
  {
    return false;
  }
  this->Warnings = run.Monitor.Warnings;
  run.Hexes = vtkSmartPointer<vtkUnstructuredGrid>::New();
  run.Hexes->ShallowCopy(this->Sweep->GetOutput());
  run.VolumeError = this->ShellVolume != 0
    ? std::fabs(hexshell::meshVolume(run.Hexes) - this->ShellVolume) / std::fabs(this->ShellVolume)
    : 0;
  return true;
}

bool vtkHexShellMesher::SweepRounds::Remesh(Run& run, int k, bool report)
{
  run.QuadMesher->SetTargetEdgeLength(this->U / k);
  if (this->ShapeFollowing)
  {
    run.QuadMesher->SetSmoothingIterations(std::min(100, 3 * this->BaseSmoothing * k));
  }
  run.QuadMesher->Update();
  this->TimeQuads += run.Elapsed();
  return report ? !run.Failed(6, "PolycubeQuadMesh", run.QuadMesher->GetOutput())
                : run.Monitor.Errors.empty() && run.QuadMesher->GetOutput()->GetNumberOfCells() > 0;
}

// Step 7: the sweep, on the automatic lattice refined for the volume, then for the quality.
bool vtkHexShellMesher::RunSweep(Run& run)
{
  run.Monitor.Begin(SweepRange, "Step 7: hex sweep");
  SweepRounds rounds;
  run.Monitor.Attach(rounds.Sweep);
  rounds.Field->ShallowCopy(run.Harmonic->GetOutput());
  rounds.Sweep->SetInputData(0, rounds.Field);
  rounds.Sweep->SetNumberOfLayers(this->NumberOfLayers);
  rounds.Sweep->SetNumberOfThreads(this->NumberOfThreads);
  rounds.Sweep->SetQuadSurface(this->QuadSurface);
  // The check's mean scaled Jacobian: the untangled sweeps smooth the hexes below it, on the
  // polycube domain (the sphere domain's DomainCoordinates stay those of exact curve points).
  rounds.Sweep->SetMeanQualityTarget(this->Domain == DOMAIN_POLYCUBE ? 0.9 : 0.0);
  rounds.ShellVolume = hexshell::meshVolume(rounds.Field);
  rounds.U = run.Split ? hexshell::fieldValue(run.Quads(), "LatticeSpacing")
                       : hexshell::fieldValue(run.Mapped, "PolycubeLatticeSpacing");
  rounds.Refining = this->TargetEdgeLength == 0 && this->MaximumVolumeError > 0 && rounds.U > 0;
  // A refined lattice gets 3k times the smoothing where the map follows the shape (more than
  // six charts: M0's creases then lie along chart boundaries, which the smoothing keeps); the
  // single cube's charts cross creases, and more smoothing would pull quads over them.
  rounds.ShapeFollowing =
    !run.Split && hexshell::fieldValue(run.Mapped, "NumberOfCharts") > 6;
  rounds.BaseSmoothing = run.QuadMesher->GetSmoothingIterations();
  if (!this->RefineForVolume(run, rounds))
  {
    return false;
  }
  if (rounds.Refining)
  {
    run.Monitor.Begin({ run.Monitor.Reported, 1.0 }, "Step 7: hex sweep (untangling)");
    if (!rounds.Once(run, true) || !this->RefineForQuality(run, rounds))
    {
      return false;
    }
  }
  const double quadTime = hexshell::fieldValue(run.Times, "TimePolycubeQuadMesh");
  hexshell::setFieldValue(run.Times, "TimePolycubeQuadMesh", quadTime + rounds.TimeQuads);
  hexshell::setFieldValue(run.Times, "TimeShellHexSweep", rounds.TimeSweep);
  if (!rounds.Warnings.empty())
  {
    vtkWarningMacro("Step 7 (ShellHexSweep): " << rounds.Warnings);
  }
  if (this->MaximumVolumeError > 0 && run.VolumeError > this->MaximumVolumeError)
  {
    vtkWarningMacro("The hexes' volume differs from the shell's by "
      << 100 * run.VolumeError << "% (more than MaximumVolumeError "
      << 100 * this->MaximumVolumeError << "%)"
      << (this->TargetEdgeLength != 0 ? ": give a smaller TargetEdgeLength (or 0, automatic)."
                                      : "."));
  }
  return true;
}

// With the automatic quad size, the quads' bilinear faces are chords of the curved M0 and M1,
// and a lattice that suits M0's triangulation can be too coarse for a thin shell: the lattice
// is refined (s = u / k; the chord error falls as 1/k^2) until the hexes keep the shell's
// volume within MaximumVolumeError. These rounds measure the chord error only, so they sweep
// without the untangling (the sweep's most expensive part, which barely changes the volume);
// RunSweep sweeps the lattice chosen once more with it. Without refinement, the one sweep.
bool vtkHexShellMesher::RefineForVolume(Run& run, SweepRounds& rounds)
{
  double previousError = 0;
  for (int round = 0;; ++round)
  {
    if (!rounds.Once(run, !rounds.Refining))
    {
      return false;
    }
    const int k = rounds.Refinement(run);
    run.Refinement = k;
    // Stop also when a refinement did not pay (the error fell by less than a third: it is
    // not the chords', e.g. quads that do not follow M0 at all; see QuadsFarFromM0).
    const bool converging = round == 0 || run.VolumeError < (2.0 / 3.0) * previousError;
    previousError = run.VolumeError;
    if (!rounds.Refining || run.VolumeError <= this->MaximumVolumeError || k == 0 ||
      round >= 3 || !converging)
    {
      return true;
    }
    // The next k from the 1/k^2 law (aiming at 70% of the tolerance), at least k + 1; at
    // most 4x the quads of the previous round and 2e6 quads in all.
    const double nq = static_cast<double>(run.QuadMesher->GetOutput()->GetNumberOfPolys());
    int next = static_cast<int>(
      std::ceil(k * std::sqrt(run.VolumeError / (0.7 * this->MaximumVolumeError))));
    next = std::min(std::max(next, k + 1), 2 * k);
    if (nq * next * next / (static_cast<double>(k) * k) > 2e6)
    {
      return true;
    }
    const double from = run.Monitor.Reported;
    run.Monitor.Begin({ from, from + 0.5 * (1 - from) }, "Step 7: hex sweep (finer quads)");
    if (!rounds.Remesh(run, next))
    {
      return false;
    }
  }
}

namespace
{
// The project's quality checks that a finer lattice can mend: no inverted hex, mean scaled
// Jacobian >= 0.9.
bool missesQualityChecks(const hexshell::HexQualitySummary& q)
{
  return q.inverted > 0 || q.scaledJacobian[1] < 0.9;
}
}

// Over a crease of M0 the curves leave along the bisector, so the hexes there lean by up to
// half the dihedral angle, and the larger the quads are against the layer height, the more of
// the hexes are such: a finer lattice leaves fewer of them. Where the untangled mesh misses
// the checks, the lattice is refined k -> k + 1 (up to three times, while a layer stays under
// 2e5 quads: a larger mesh would take minutes a round), each round swept with the untangling
// and kept only if it is better: fewer inverted hexes, or as many and a mean scaled Jacobian
// higher by 1e-3, with the volume within MaximumVolumeError (or no farther off than before)
// and the worst hex not below 0.1 (or, if it was already, not below it). The best is kept.
bool vtkHexShellMesher::RefineForQuality(Run& run, SweepRounds& rounds)
{
  struct State
  {
    vtkSmartPointer<vtkUnstructuredGrid> Hexes;
    double VolumeError;
    int Refinement;
    std::string Warnings;
    hexshell::HexQualitySummary Quality;
  };
  auto current = [&]()
  {
    State s{ run.Hexes, run.VolumeError, run.Refinement, rounds.Warnings, {} };
    hexshell::readHexQualityFieldData(run.Hexes->GetFieldData(), s.Quality);
    return s;
  };
  State best = current();
  for (int round = 0; round < 3 && best.Refinement > 0 && missesQualityChecks(best.Quality) &&
       !run.Aborted();
       ++round)
  {
    const int k = best.Refinement, next = k + 1;
    const double nq = static_cast<double>(run.QuadMesher->GetOutput()->GetNumberOfPolys());
    if (nq * next * next / (static_cast<double>(k) * k) > 2e5)
    {
      break;
    }
    const double from = run.Monitor.Reported;
    run.Monitor.Begin({ from, from + 0.5 * (1 - from) }, "Step 7: hex sweep (finer quads)");
    run.Refinement = next; // from here on, the quad mesher's output is not the best's
    if (!rounds.Remesh(run, next, false) || !rounds.Once(run, true, false))
    {
      break;
    }
    const State s = current();
    const double* q = s.Quality.scaledJacobian;
    const bool volumeKept = this->MaximumVolumeError <= 0 ||
      s.VolumeError <= std::max(this->MaximumVolumeError, best.VolumeError);
    const bool worstKept = q[0] >= std::min(0.1, best.Quality.scaledJacobian[0]);
    const bool better = s.Quality.inverted < best.Quality.inverted ||
      (s.Quality.inverted == best.Quality.inverted &&
        q[1] > best.Quality.scaledJacobian[1] + 1e-3);
    if (!volumeKept || !worstKept || !better)
    {
      break;
    }
    best = s;
  }
  if (run.Aborted())
  {
    return false;
  }
  if (run.Refinement != best.Refinement)
  {
    // Back to the best lattice (the quad mesher is deterministic: the same quads again).
    run.Monitor.Begin({ run.Monitor.Reported, 1.0 }, "Step 7: hex sweep");
    if (!rounds.Remesh(run, best.Refinement))
    {
      return false;
    }
    run.Hexes = best.Hexes;
    run.VolumeError = best.VolumeError;
    run.Refinement = best.Refinement;
    rounds.Warnings = best.Warnings;
  }
  return true;
}

// One line where the mesh misses a check of the project's targets, naming its worst hex.
void vtkHexShellMesher::WarnAboutQuality(Run& run)
{
  hexshell::HexQualitySummary q;
  if (!hexshell::readHexQualityFieldData(run.Hexes->GetFieldData(), q))
  {
    return;
  }
  const bool poor = q.inverted > 0 || q.scaledJacobian[1] < 0.9 || q.scaledJacobian[0] < 0.1;
  hexshell::setFieldInt(run.Hexes->GetFieldData(), "QualityWarning", poor ? 1 : 0);
  if (!poor || q.worstHex < 0 || q.worstHex >= run.Hexes->GetNumberOfCells())
  {
    return;
  }
  double centre[3] = { 0, 0, 0 };
  vtkCell* cell = run.Hexes->GetCell(q.worstHex);
  for (vtkIdType i = 0; i < cell->GetNumberOfPoints(); ++i)
  {
    double x[3];
    run.Hexes->GetPoint(cell->GetPointId(i), x);
    for (int c = 0; c < 3; ++c)
    {
      centre[c] += x[c] / cell->GetNumberOfPoints();
    }
  }
  vtkWarningMacro("The hex mesh misses the quality checks: "
    << q.inverted << " inverted hexes, scaled Jacobian mean " << q.scaledJacobian[1]
    << " (check: >= 0.9), worst " << q.scaledJacobian[0] << " (check: >= 0.1); the worst hex, "
    << q.worstHex << ", is at " << point(centre) << ".");
}

void vtkHexShellMesher::AssembleOutput(Run& run, vtkUnstructuredGrid* output)
{
  output->ShallowCopy(run.Hexes);
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(run.Hexes->GetFieldData());
  const char* times[] = { "TimePolycubeMap", "TimeOffsetShell", "TimeShellTetMesh",
    "TimeShellHarmonicField", "TimePolycubeQuadMesh", "TimeShellHexSweep" };
  for (const char* name : times)
  {
    hexshell::setFieldValue(fd, name, hexshell::fieldValue(run.Times, name));
  }
  hexshell::setFieldValue(fd, "TimeTotal",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - run.Start).count());
  if (!run.Second)
  {
    hexshell::setFieldValue(fd, "Thickness", run.Thickness);
  }
  hexshell::setFieldInt(fd, "NumberOfLayers", this->NumberOfLayers);
  hexshell::setFieldInt(fd, "NumberOfThreads", hexshell::numberOfThreadsInUse());
  hexshell::setFieldInt(fd, "Genus", run.Genus);
  hexshell::setFieldId(fd, "InputEdgesSplit", run.EdgesSplit);
  vtkPolyData* quads = run.Quads();
  hexshell::setFieldId(fd, "NumberOfTetPoints", run.TetMesher->GetOutput()->GetNumberOfPoints());
  hexshell::setFieldId(fd, "NumberOfTets", run.TetMesher->GetOutput()->GetNumberOfCells());
  hexshell::setFieldId(fd, "HexesPerLayer", quads->GetNumberOfCells());
  hexshell::setFieldId(fd, "NumberOfQuads", quads->GetNumberOfCells());
  const double s = hexshell::fieldValue(quads, "LatticeSpacing");
  if (!std::isnan(s))
  {
    hexshell::setFieldValue(fd, "LatticeSpacing", s);
  }
  const double charts = hexshell::fieldValue(run.Mapped, "NumberOfCharts");
  hexshell::setFieldInt(fd, "InputPolycubeMapUsed", run.GivenMap ? 1 : 0);
  hexshell::setFieldInt(
    fd, "PolycubeCharts", !run.Split && !std::isnan(charts) ? static_cast<int>(charts) : 0);
  hexshell::setFieldInt(
    fd, "QuadMeshMethod", run.DomainQuads ? this->Domain + 1 : run.QuadMesher->GetMethod());
  hexshell::setFieldInt(fd, "QuadSurface", this->QuadSurface);
  hexshell::setFieldInt(fd, "Domain", this->Domain);
  if (run.DomainQuads && this->Domain == DOMAIN_SPHERE)
  {
    hexshell::setFieldInt(fd, "SphereResolution", run.SphereResolution);
  }
  if (run.DomainQuads && this->Domain == DOMAIN_CYLINDER)
  {
    hexshell::setFieldInt(fd, "CylinderColumns", run.CylinderColumns);
    hexshell::setFieldInt(fd, "CylinderRows", run.CylinderRows);
  }
  hexshell::setFieldInt(fd, "LatticeRefinement", run.Refinement);
  hexshell::setFieldInt(fd, "QuadSmoothingIterations", run.QuadMesher->GetSmoothingIterations());
  hexshell::setFieldValue(fd, "VolumeError", run.VolumeError);
  // The memory estimates made before step 2 (TetGen) and before each sweep round; the larger
  // is the run's expected peak.
  vtkFieldData* tetFd = run.TetMesher->GetOutput()->GetFieldData();
  const double tetPeak = hexshell::fieldValue(tetFd, "EstimatedPeakMemory");
  hexshell::setFieldId(fd, "EstimatedTets",
    static_cast<vtkIdType>(std::max(0.0, hexshell::fieldValue(tetFd, "EstimatedTets"))));
  hexshell::setFieldValue(fd, "EstimatedTetMeshPeakMemory", tetPeak);
  hexshell::setFieldValue(fd, "EstimatedSweepPeakMemory", run.SweepPeak);
  hexshell::setFieldValue(fd, "EstimatedPeakMemory",
    std::max(std::isnan(tetPeak) ? 0.0 : tetPeak, run.SweepPeak));
  output->SetFieldData(fd);
  this->Internal->Shell = run.Offset->GetOutput();
  this->Internal->Tets = run.Harmonic->GetOutput();
  this->Internal->Quads = quads;
}

void vtkHexShellMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "ThicknessUnits: "
     << (this->ThicknessUnits == PERCENT_OF_DIAGONAL ? "PercentOfDiagonal" : "ModelUnits") << "\n";
  os << indent << "AdaptiveThickness: " << (this->AdaptiveThickness ? "On" : "Off") << "\n";
  os << indent << "MinimumThicknessRatio: " << this->MinimumThicknessRatio << "\n";
  os << indent << "ThicknessArray: " << (this->ThicknessArray ? this->ThicknessArray : "(none)")
     << "\n";
  os << indent << "NumberOfLayers: " << this->NumberOfLayers << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TetTargetEdgeLength: " << this->TetTargetEdgeLength << "\n";
  os << indent << "InteriorSeeds: " << (this->InteriorSeeds ? "On" : "Off") << "\n";
  os << indent << "UseInputPolycubeMap: " << this->UseInputPolycubeMap << "\n";
  os << indent << "MaximumVolumeError: " << this->MaximumVolumeError << "\n";
  os << indent << "SqueezedAreaWeight: " << this->SqueezedAreaWeight << "\n";
  os << indent << "PolycubeMaximumWorkPerTriangle: " << this->PolycubeMaximumWorkPerTriangle
     << "\n";
  os << indent << "QuadMethod: "
     << (this->QuadMethod == AUTOMATIC          ? "Automatic"
            : this->QuadMethod == POLYCUBE_ONLY ? "PolycubeOnly"
                                                : "TriangleSplit")
     << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "GatherOutput: " << (this->GatherOutput ? "On" : "Off") << "\n";
  os << indent << "QuadSurface: " << (this->QuadSurface == QUAD_SURFACE_M0 ? "M0" : "Second")
     << "\n";
  os << indent << "Domain: "
     << (this->Domain == DOMAIN_SPHERE         ? "Sphere"
            : this->Domain == DOMAIN_CYLINDER ? "Cylinder"
                                              : "Polycube")
     << "\n";
}

