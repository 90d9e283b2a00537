// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHexShellMesher.h"

#include "HexShellHexQuality.h"
#include "HexShellData.h"
#include "vtkOffsetShell.h"
#include "vtkPolycubeMap.h"
#include "vtkPolycubeQuadMesher.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellHexSweep.h"
#include "vtkShellTetMesher.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkHexShellMesher);

struct vtkHexShellMesher::Internals
{
  vtkSmartPointer<vtkPolyData> Shell;
  vtkSmartPointer<vtkUnstructuredGrid> Tets;
  vtkSmartPointer<vtkPolyData> Quads;
};

namespace
{
// Runs one internal filter: forwards its progress into [lo, hi] of the outer filter and
// collects its error (and warning) messages, so that they can be passed on with the step named.
struct StepMonitor
{
  vtkAlgorithm* Outer = nullptr;
  double Lo = 0, Hi = 1;
  std::string Errors, Warnings;

  static void OnProgress(vtkObject* caller, unsigned long, void* client, void*)
  {
    auto* self = static_cast<StepMonitor*>(client);
    const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
    self->Outer->UpdateProgress(self->Lo + (self->Hi - self->Lo) * p);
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
};

// The input carries a valid polycube map (vtkPolycubeMap's output contract).
bool hasPolycubeMap(vtkPolyData* pd)
{
  vtkDataArray* coords = pd->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labels = pd->GetCellData()->GetArray("ChartLabel");
  vtkDataArray* u = pd->GetFieldData()->GetArray("PolycubeLatticeSpacing");
  vtkDataArray* valid = pd->GetFieldData()->GetArray("PolycubeValid");
  return coords && coords->GetNumberOfComponents() == 3 &&
    coords->GetNumberOfTuples() == pd->GetNumberOfPoints() && labels &&
    labels->GetNumberOfTuples() == pd->GetNumberOfCells() && u && u->GetTuple1(0) > 0 && valid &&
    valid->GetTuple1(0) == 1;
}

}

vtkHexShellMesher::vtkHexShellMesher()
  : Internal(new Internals)
{
}

vtkHexShellMesher::~vtkHexShellMesher()
{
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

int vtkHexShellMesher::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkHexShellMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->Internal->Shell = nullptr;
  this->Internal->Tets = nullptr;
  this->Internal->Quads = nullptr;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();

  // Phase 0: validate (cheap checks first, so that a bad call fails before any meshing).
  if (this->NumberOfLayers <= 0)
  {
    vtkErrorMacro("NumberOfLayers is "
      << this->NumberOfLayers
      << " (zero layers): a hex shell needs at least one layer; set "
         "NumberOfLayers >= 1.");
    return 0;
  }
  if (!std::isfinite(this->Thickness))
  {
    vtkErrorMacro(
      "Thickness is not a finite number: give the signed shell thickness in model units "
      "(> 0 outward, < 0 inward, 0 automatic).");
    return 0;
  }
  hexshell::SurfaceReport report;
  std::string why;
  if (!hexshell::checkClosedSurface(input, "The input surface", report, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const double thickness = this->Thickness != 0 ? this->Thickness : 0.01 * report.diagonal;

  vtkFieldData* times = vtkFieldData::New();
  auto finishTimes = [&]() { times->Delete(); };
  double last = 0;
  auto elapsed = [&]()
  {
    const double now = std::chrono::duration<double>(Clock::now() - t0).count();
    const double dt = now - last;
    last = now;
    return dt;
  };
  StepMonitor monitor;
  monitor.Outer = this;
  auto failed = [&](int step, const char* name, vtkDataObject* out, const std::string& extra)
  {
    const bool empty = !out || out->GetNumberOfElements(vtkDataObject::CELL) == 0;
    if (!monitor.Errors.empty() || empty || !extra.empty())
    {
      std::string msg = monitor.Errors;
      if (!extra.empty())
      {
        msg += (msg.empty() ? "" : " | ") + extra;
      }
      if (msg.empty())
      {
        msg = "empty output" +
          (monitor.Warnings.empty() ? std::string() : " (warnings: " + monitor.Warnings + ")");
      }
      vtkErrorMacro("Step " << step << " (" << name << ") failed: " << msg);
      return true;
    }
    return false;
  };
  auto begin = [&](double lo, double hi, const char* label)
  {
    monitor.Lo = lo;
    monitor.Hi = hi;
    monitor.Errors.clear();
    monitor.Warnings.clear();
    this->SetProgressText(label);
    this->UpdateProgress(lo);
  };

  vtkNew<vtkPolyData> m0;
  m0->ShallowCopy(input);
  // Phase 1: the polycube map of M0 (first: it is cheap, and with PolycubeOnly a surface
  // without a valid polycube fails before any volume meshing), or the one the input carries;
  // none with TriangleSplit, or where Automatic finds no valid map.
  begin(0.0, 0.1, "Polycube map");
  vtkSmartPointer<vtkPolyData> mapped = vtkSmartPointer<vtkPolyData>::New();
  bool split = this->QuadMethod == vtkHexShellMesher::TRIANGLE_SPLIT;
  const bool givenMap = !split && this->UseInputPolycubeMap && hasPolycubeMap(input);
  if (givenMap)
  {
    mapped->ShallowCopy(input);
  }
  else if (!split)
  {
    vtkNew<vtkPolycubeMap> polycube;
    monitor.Attach(polycube);
    polycube->SetInputData(m0);
    polycube->SetSqueezedAreaWeight(this->SqueezedAreaWeight);
    polycube->Update();
    vtkDataArray* valid = polycube->GetOutput()->GetFieldData()->GetArray("PolycubeValid");
    const bool ok = valid && valid->GetTuple1(0) == 1 && monitor.Errors.empty() &&
      polycube->GetOutput()->GetNumberOfCells() > 0;
    if (!ok && this->QuadMethod == vtkHexShellMesher::AUTOMATIC && valid)
    {
      // No valid map (the labeling's charts cannot all be made planar): the split quads.
      std::string why = monitor.Errors.empty() ? monitor.Warnings : monitor.Errors;
      if (why.size() > 400)
      {
        why = why.substr(0, 400) + " ...";
      }
      vtkWarningMacro("Step 1 (PolycubeMap): no valid polycube map of this surface ("
        << why
        << "); the quads are split triangles instead (QuadMethod Automatic): not every "
           "vertex is regular, and the quality follows M0's triangles. Set QuadMethod to "
           "PolycubeOnly to fail here instead.");
      split = true;
    }
    else if (failed(1, "PolycubeMap", polycube->GetOutput(),
               ok ? ""
                  : "no valid polycube map of this surface (PolycubeValid = 0" +
                   (monitor.Warnings.empty() ? std::string(")") : "; " + monitor.Warnings + ")")))
    {
      finishTimes();
      return 0;
    }
    if (!split)
    {
      mapped->ShallowCopy(polycube->GetOutput(0));
    }
  }
  hexshell::setFieldValue(times, "TimePolycubeMap", elapsed());

  // Phase 2: the quad mesh of M0 (automatic size: the lattice may be refined in phase 6).
  // A refined lattice (u / k) gets k times the quad smoothing iterations (at most 100), so that
  // the smoothing still reaches as far on M0, where the map follows the shape (more than 6
  // charts: M0's creases then lie mostly along chart boundaries, which the smoothing keeps).
  // On the single cube, creases cross the charts and more smoothing pulls quads over them
  // (fandisk -1%: inverted hexes), so there the smoothing stays as it is.
  vtkDataArray* chartsArray = mapped->GetFieldData()->GetArray("NumberOfCharts");
  const bool shapeFollowing = !split && chartsArray && chartsArray->GetTuple1(0) > 6;
  begin(0.1, 0.15, "Quad mesh");
  vtkNew<vtkPolycubeQuadMesher> quadMesher;
  monitor.Attach(quadMesher);
  quadMesher->SetInputData(split ? m0.GetPointer() : mapped.GetPointer());
  quadMesher->SetMethod(
    split ? vtkPolycubeQuadMesher::TRIANGLE_SPLIT : vtkPolycubeQuadMesher::POLYCUBE_LATTICE);
  quadMesher->SetTargetEdgeLength(this->TargetEdgeLength);
  const int baseSmoothing = quadMesher->GetSmoothingIterations();
  quadMesher->Update();
  double timeQuads = elapsed();
  if (failed(2, "PolycubeQuadMesh", quadMesher->GetOutput(), ""))
  {
    finishTimes();
    return 0;
  }

  // Phase 3: the offset shell (M0 and M1).
  begin(0.15, 0.35, "Offset shell");
  vtkNew<vtkOffsetShell> offset;
  monitor.Attach(offset);
  offset->SetInputData(m0);
  offset->SetThickness(thickness);
  offset->SetThicknessUnitsToModelUnits();
  offset->SetAdaptiveThickness(false);
  offset->Update();
  hexshell::setFieldValue(times, "TimeOffsetShell", elapsed());
  if (failed(3, "OffsetShell", offset->GetOutput(), ""))
  {
    finishTimes();
    return 0;
  }

  // Phase 4: the tet mesh of the shell, M0 kept exactly.
  begin(0.35, 0.7, "Tet mesh");
  vtkNew<vtkShellTetMesher> tetMesher;
  monitor.Attach(tetMesher);
  // Each step gets a shallow copy of the previous output, not a pipeline connection: a
  // finished step never runs again when a later one updates.
  vtkNew<vtkPolyData> shell;
  shell->ShallowCopy(offset->GetOutput());
  tetMesher->SetInputData(shell);
  tetMesher->SetTargetEdgeLength(this->TetTargetEdgeLength);
  tetMesher->SetInteriorSeeds(this->InteriorSeeds);
  tetMesher->PreserveBoundaryOn();
  tetMesher->Update();
  hexshell::setFieldValue(times, "TimeShellTetMesh", elapsed());
  if (failed(4, "ShellTetMesh", tetMesher->GetOutput(), ""))
  {
    finishTimes();
    return 0;
  }

  // Phase 5: the harmonic field.
  begin(0.7, 0.85, "Harmonic field");
  vtkNew<vtkShellHarmonicField> harmonic;
  monitor.Attach(harmonic);
  vtkNew<vtkUnstructuredGrid> tets;
  tets->ShallowCopy(tetMesher->GetOutput());
  harmonic->SetInputData(tets);
  harmonic->Update();
  hexshell::setFieldValue(times, "TimeShellHarmonicField", elapsed());
  if (failed(5, "ShellHarmonicField", harmonic->GetOutput(), ""))
  {
    finishTimes();
    return 0;
  }

  // Phase 6: the sweep. With the automatic quad size, the quads' bilinear faces are chords
  // of the curved M0 and M1, and a lattice that suits M0's triangulation can be too coarse
  // for a thin shell: the chords then cut off several percent of its volume (eight.off at
  // +1%: -3.5%). The lattice is refined (s = u / k, k = 2, 3, ...; the chord error falls
  // as 1/k^2) until the hexes keep the shell's (tet mesh) volume within MaximumVolumeError.
  begin(0.85, 1.0, "Hex sweep");
  vtkNew<vtkShellHexSweep> sweep;
  monitor.Attach(sweep);
  vtkNew<vtkUnstructuredGrid> field;
  field->ShallowCopy(harmonic->GetOutput());
  sweep->SetInputData(0, field);
  sweep->SetNumberOfLayers(this->NumberOfLayers);
  const double shellVolume = hexshell::meshVolume(field);
  // u: the polycube's lattice spacing, or the split quads' spacing at k = 1 (each is refined
  // as u / k).
  vtkDataArray* latticeArray = split
    ? quadMesher->GetOutput()->GetFieldData()->GetArray("LatticeSpacing")
    : mapped->GetFieldData()->GetArray("PolycubeLatticeSpacing");
  const double u = latticeArray ? latticeArray->GetTuple1(0) : 0;
  vtkSmartPointer<vtkPolyData> quads = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkUnstructuredGrid> hexes;
  double timeSweep = 0, volumeError = 0, previousError = 0;
  int refinement = 0;
  std::string sweepWarnings;
  // The refinement rounds measure the chord error only, so they sweep without the untangling
  // (the most expensive part of the sweep, and it barely changes the volume: fandisk +1%,
  // 4 rounds); the lattice chosen is then swept once more with it.
  const bool refining = this->TargetEdgeLength == 0 && this->MaximumVolumeError > 0 && u > 0;
  auto runSweep = [&](bool untangle) -> bool
  {
    sweep->SetUntangle(untangle);
    quads = vtkSmartPointer<vtkPolyData>::New();
    quads->ShallowCopy(quadMesher->GetOutput());
    sweep->SetInputData(1, quads);
    sweep->Modified();
    sweep->Update();
    timeSweep += elapsed();
    if (failed(6, "ShellHexSweep", sweep->GetOutput(), ""))
    {
      return false;
    }
    sweepWarnings = monitor.Warnings;
    hexes = vtkSmartPointer<vtkUnstructuredGrid>::New();
    hexes->ShallowCopy(sweep->GetOutput());
    volumeError = shellVolume != 0
      ? std::fabs(hexshell::meshVolume(hexes) - shellVolume) / std::fabs(shellVolume)
      : 0;
    return true;
  };
  for (int round = 0;; ++round)
  {
    if (!runSweep(!refining))
    {
      finishTimes();
      return 0;
    }
    vtkDataArray* sArray = quadMesher->GetOutput()->GetFieldData()->GetArray("LatticeSpacing");
    const double s = sArray ? sArray->GetTuple1(0) : 0;
    const int k = s > 0 && u > 0 ? std::max(1, static_cast<int>(std::lround(u / s))) : 0;
    refinement = k;
    // Stop also when a refinement did not pay (the error fell by less than a third: it is not
    // the chords', e.g. quads that do not follow M0 at all; see QuadsFarFromM0).
    const bool converging = round == 0 || volumeError < (2.0 / 3.0) * previousError;
    previousError = volumeError;
    if (!refining || volumeError <= this->MaximumVolumeError || k == 0 || round >= 3 || !converging)
    {
      break;
    }
    // The next k from the 1/k^2 law (aiming at 70% of the tolerance), at least k + 1; at most
    // 4x the quads of the previous round and 2e6 quads in all.
    const vtkIdType nq = quads->GetNumberOfPolys();
    int next =
      static_cast<int>(std::ceil(k * std::sqrt(volumeError / (0.7 * this->MaximumVolumeError))));
    next = std::min(std::max(next, k + 1), 2 * k);
    if (static_cast<double>(nq) * next * next / (static_cast<double>(k) * k) > 2e6)
    {
      break;
    }
    begin(0.85, 1.0, "Hex sweep (finer quads)");
    quadMesher->SetTargetEdgeLength(u / next);
    if (shapeFollowing)
    {
      quadMesher->SetSmoothingIterations(std::min(100, baseSmoothing * next));
    }
    quadMesher->Update();
    timeQuads += elapsed();
    if (failed(2, "PolycubeQuadMesh", quadMesher->GetOutput(), ""))
    {
      finishTimes();
      return 0;
    }
  }
  if (refining)
  {
    begin(0.85, 1.0, "Hex sweep (untangling)");
    if (!runSweep(true))
    {
      finishTimes();
      return 0;
    }
  }
  hexshell::setFieldValue(times, "TimePolycubeQuadMesh", timeQuads);
  hexshell::setFieldValue(times, "TimeShellHexSweep", timeSweep);
  if (!sweepWarnings.empty())
  {
    vtkWarningMacro("Step 6 (ShellHexSweep): " << sweepWarnings);
  }
  if (this->MaximumVolumeError > 0 && volumeError > this->MaximumVolumeError)
  {
    vtkWarningMacro("The hexes' volume differs from the shell's by "
      << 100 * volumeError << "% (more than "
      << "MaximumVolumeError " << 100 * this->MaximumVolumeError << "%)"
      << (this->TargetEdgeLength != 0 ? ": give a smaller TargetEdgeLength (or 0, automatic)."
                                      : "."));
  }

  output->ShallowCopy(hexes);
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(hexes->GetFieldData());
  for (int i = 0; i < times->GetNumberOfArrays(); ++i)
  {
    fd->AddArray(times->GetAbstractArray(i));
  }
  finishTimes();
  hexshell::setFieldValue(fd, "TimeTotal", std::chrono::duration<double>(Clock::now() - t0).count());
  hexshell::setFieldValue(fd, "Thickness", thickness);
  hexshell::setFieldInt(fd, "NumberOfLayers", this->NumberOfLayers);
  hexshell::setFieldInt(fd, "Genus", static_cast<int>(report.genus));
  hexshell::setFieldId(fd, "NumberOfTetPoints", tetMesher->GetOutput()->GetNumberOfPoints());
  hexshell::setFieldId(fd, "NumberOfTets", tetMesher->GetOutput()->GetNumberOfCells());
  hexshell::setFieldId(fd, "HexesPerLayer", quadMesher->GetOutput()->GetNumberOfCells());
  hexshell::setFieldId(fd, "NumberOfQuads", quadMesher->GetOutput()->GetNumberOfCells());
  if (vtkDataArray* s = quadMesher->GetOutput()->GetFieldData()->GetArray("LatticeSpacing"))
  {
    hexshell::setFieldValue(fd, "LatticeSpacing", s->GetTuple1(0));
  }
  hexshell::setFieldInt(fd, "InputPolycubeMapUsed", givenMap ? 1 : 0);
  hexshell::setFieldInt(fd, "PolycubeCharts", !split && chartsArray ? static_cast<int>(chartsArray->GetTuple1(0)) : 0);
  hexshell::setFieldInt(fd, "QuadMeshMethod", quadMesher->GetMethod());
  hexshell::setFieldInt(fd, "LatticeRefinement", refinement);
  hexshell::setFieldInt(fd, "QuadSmoothingIterations", quadMesher->GetSmoothingIterations());
  hexshell::setFieldValue(fd, "VolumeError", volumeError);
  output->SetFieldData(fd);
  this->Internal->Shell = offset->GetOutput();
  this->Internal->Tets = harmonic->GetOutput();
  this->Internal->Quads = quadMesher->GetOutput();
  this->SetProgressText(nullptr);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkHexShellMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "NumberOfLayers: " << this->NumberOfLayers << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TetTargetEdgeLength: " << this->TetTargetEdgeLength << "\n";
  os << indent << "InteriorSeeds: " << (this->InteriorSeeds ? "On" : "Off") << "\n";
  os << indent << "UseInputPolycubeMap: " << this->UseInputPolycubeMap << "\n";
  os << indent << "MaximumVolumeError: " << this->MaximumVolumeError << "\n";
  os << indent << "SqueezedAreaWeight: " << this->SqueezedAreaWeight << "\n";
  os << indent << "QuadMethod: "
     << (this->QuadMethod == AUTOMATIC          ? "Automatic"
            : this->QuadMethod == POLYCUBE_ONLY ? "PolycubeOnly"
                                                : "TriangleSplit")
     << "\n";
}
