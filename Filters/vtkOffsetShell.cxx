// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOffsetShell.h"

#include "HexShellData.h"
#include "HexShellParallel.h"
#include "common/SurfaceCheck.h"
#include "offset/LocalThickness.h"
#include "offset/MergePoints.h"
#include "offset/ShellOffset.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

vtkStandardNewMacro(vtkOffsetShell);

namespace
{
using hexshell::Triangle;
using Surface = hexshell::TriangleSurface;
using hexshell::OffsetRun;

/// The iso-surface of grid samples with vtkFlyingEdges3D (hexshell::ContourFunction).
void flyingEdges(const std::vector<double>& values, const hexshell::OffsetGrid& g, double iso,
  std::vector<double>& xyz, std::vector<Triangle>& tris)
{
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("SignedDistance");
  scalars->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), scalars->GetPointer(0));
  vtkNew<vtkImageData> image;
  image->SetDimensions(static_cast<int>(g.dims[0]), static_cast<int>(g.dims[1]), static_cast<int>(g.dims[2]));
  image->SetOrigin(g.origin);
  image->SetSpacing(g.h, g.h, g.h);
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, iso);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->InterpolateAttributesOff();
  contour->Update();
  vtkPolyData* out = contour->GetOutput();
  xyz.resize(static_cast<std::size_t>(3 * out->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    out->GetPoint(i, &xyz[3 * i]);
  }
  tris.clear();
  tris.reserve(static_cast<std::size_t>(out->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType np;
    const vtkIdType* ids;
    it->GetCurrentCell(np, ids);
    if (np == 3)
    {
      tris.push_back({ ids[0], ids[1], ids[2] });
    }
  }
}

vtkSmartPointer<vtkPolyData> toPolyData(const Surface& s)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(s.xyz.size() / 3));
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    pts->SetPoint(i, &s.xyz[3 * i]);
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(s.tris.size()), 3 * static_cast<vtkIdType>(s.tris.size()));
  for (const Triangle& t : s.tris)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  return pd;
}
}

//------------------------------------------------------------------------------
vtkOffsetShell::vtkOffsetShell()
{
  this->SetNumberOfInputPorts(2);
}

vtkOffsetShell::~vtkOffsetShell()
{
  this->SetThicknessArray(nullptr);
}

int vtkOffsetShell::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
/// Convert a polydata to a surface: polygons and strips triangulated, vertex and line cells
/// dropped, exactly equal points merged and unused points removed (in first-use order; when
/// nothing needs merging or removing the points keep their ids).
bool prepareSurface(vtkPolyData* input, const std::string& what, Surface& s,
  hexshell::SurfaceReport& report, std::string& why, std::string& warning,
  std::vector<std::int64_t>* source)
{
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    why = what + " is empty: give a closed triangle surface.";
    return false;
  }
  if (input->GetNumberOfPolys() == 0 && input->GetNumberOfStrips() == 0)
  {
    std::ostringstream o;
    o << what << " has no polygons, only " << input->GetNumberOfVerts() << " vertex cells and "
      << input->GetNumberOfLines() << " lines: give a closed triangle surface.";
    why = o.str();
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream o;
      o << what << " has NaN or infinite coordinates (point " << i
        << " first): fix or remove those points.";
      why = o.str();
      return false;
    }
  }
  vtkSmartPointer<vtkPolyData> tri = input;
  bool needsTriangulation = input->GetNumberOfVerts() || input->GetNumberOfLines() || input->GetNumberOfStrips();
  if (!needsTriangulation)
  {
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal() && !needsTriangulation; it->GoToNextCell())
    {
      needsTriangulation = it->GetCurrentCell()->GetNumberOfIds() != 3;
    }
  }
  if (input->GetNumberOfVerts() || input->GetNumberOfLines())
  {
    std::ostringstream o;
    o << what << ": " << input->GetNumberOfVerts() << " vertex cells and " << input->GetNumberOfLines()
      << " lines are ignored (only its polygons make the surface).";
    warning = o.str();
  }
  if (needsTriangulation)
  {
    vtkNew<vtkPolyData> polysOnly;
    polysOnly->SetPoints(input->GetPoints());
    polysOnly->SetPolys(input->GetPolys());
    polysOnly->SetStrips(input->GetStrips());
    vtkNew<vtkTriangleFilter> tf;
    tf->SetInputData(polysOnly);
    tf->PassVertsOff();
    tf->PassLinesOff();
    tf->Update();
    tri = tf->GetOutput();
  }
  std::string conv;
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  if (!hexshell::polyDataToTriangles(tri, xyz, tris, conv))
  {
    why = what + " is not a triangle surface: " + conv + ".";
    return false;
  }
  hexshell::mergeEqualPoints(xyz, tris, s.xyz, source);
  // Drop triangles that merging made degenerate only if they are exact repeats; report others.
  s.tris.swap(tris);
  report = hexshell::analyzeSurface(s.xyz, s.tris);
  if (!report.isValidClosedSurface())
  {
    why = what + " is not a valid closed surface. " + report.describeProblems();
    return false;
  }
  return true;
}
}
namespace
{
/// Phase 0: M0 converted, checked, oriented outward, with its distance oracle.
bool prepareInput(vtkOffsetShell* self, vtkPolyData* input, OffsetRun& run, std::vector<std::int64_t>& sourcePoint)
{
  std::string why, warning;
  if (!prepareSurface(input, "The input surface", run.m0, run.rep0, why, warning, &sourcePoint))
  {
    vtkErrorWithObjectMacro(self, << why);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  if (!hexshell::prepareM0(run, why))
  {
    vtkErrorWithObjectMacro(self, << why);
    return false;
  }
  return true;
}

/// Phase 1 with a given M1: its topology, disjointness and nesting.
bool acceptSecondSurface(vtkOffsetShell* self, vtkPolyData* second, OffsetRun& run)
{
  std::string why, warning;
  hexshell::SurfaceReport rep1;
  if (!prepareSurface(second, "The SecondSurface input", run.m1, rep1, why, warning, nullptr) ||
    !hexshell::acceptSecondSurface(run, rep1, why))
  {
    vtkErrorWithObjectMacro(self, << why);
    return false;
  }
  return true;
}

/// Phase 1: d in model units, the grid spacing, the ThicknessArray if any.
bool resolveThickness(vtkOffsetShell* self, vtkPolyData* input, const std::vector<std::int64_t>& sourcePoint,
  OffsetRun& run, hexshell::OffsetSettings& s)
{
  s.percent = self->GetThicknessUnits() == static_cast<int>(vtkOffsetShell::ThicknessUnitsType::PercentOfDiagonal);
  s.thickness = s.percent ? 0.01 * self->GetThickness() * run.rep0.diagonal : self->GetThickness();
  s.sampleSpacing = self->GetSampleSpacing();
  s.maximumVoxels = self->GetMaximumNumberOfVoxels();
  s.adaptive = self->GetAdaptiveThickness() != 0;
  s.minimumThicknessRatio = self->GetMinimumThicknessRatio();
  run.d = s.thickness;
  if (!std::isfinite(s.thickness) || s.thickness == 0.0)
  {
    vtkErrorWithObjectMacro(self, << "Thickness is " << hexshell::formatNumber(self->GetThickness())
                  << (s.percent ? " percent of the diagonal" : " model units")
                  << ": give a non-zero thickness (negative grows the shell inward, positive "
                     "outward; for example Thickness = 1 with ThicknessUnits PercentOfDiagonal).");
    return false;
  }
  std::string error, warning;
  if (!hexshell::chooseSpacing(run, s, error, warning))
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  if (!self->GetThicknessArray() || !*self->GetThicknessArray())
  {
    return true;
  }
  vtkDataArray* array = input->GetPointData()->GetArray(self->GetThicknessArray());
  if (!array || array->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(self, << "ThicknessArray '" << self->GetThicknessArray() << "' is "
                  << (array ? "not a one-component point-data array" : "not a point-data array of the input")
                  << ": name a point-data array with one thickness (model units) per point, or "
                     "leave ThicknessArray empty.");
    return false;
  }
  run.field.values.resize(sourcePoint.size());
  for (std::size_t v = 0; v < sourcePoint.size(); ++v)
  {
    const double t = array->GetTuple1(static_cast<vtkIdType>(sourcePoint[v]));
    if (!std::isfinite(t) || t <= 0)
    {
      vtkErrorWithObjectMacro(self, << "ThicknessArray '" << self->GetThicknessArray() << "' has the value " << hexshell::formatNumber(t)
                    << " at point " << sourcePoint[v]
                    << ": give a positive thickness magnitude at every point (the side is the sign "
                       "of Thickness).");
      return false;
    }
    run.field.values[v] = std::copysign(t, run.d);
  }
  return true;
}

/// Phase 6: M0 then M1, ShellBoundary, the thickness arrays and field data.
void writeOutput(vtkOffsetShell* self, vtkPolyData* output, OffsetRun& run)
{
  const Surface& m0 = run.m0;
  const Surface& m1 = run.m1;
  const std::size_t n0 = m0.xyz.size() / 3;
  Surface both = m0;
  both.xyz.insert(both.xyz.end(), m1.xyz.begin(), m1.xyz.end());
  for (Triangle t : m1.tris)
  {
    for (auto& v : t)
    {
      v += static_cast<std::int64_t>(n0);
    }
    both.tris.push_back(t);
  }
  vtkSmartPointer<vtkPolyData> pd = toPolyData(both);
  output->ShallowCopy(pd);
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("ShellBoundary");
  boundary->SetNumberOfValues(static_cast<vtkIdType>(both.tris.size()));
  for (std::size_t t = 0; t < both.tris.size(); ++t)
  {
    boundary->SetValue(static_cast<vtkIdType>(t), t < m0.tris.size() ? 0 : 1);
  }
  output->GetCellData()->AddArray(boundary);
  vtkFieldData* fd = output->GetFieldData();
  hexshell::setFieldValue(fd, "SampleSpacing", run.h);
  if (run.given)
  {
    return;
  }
  hexshell::setFieldValue(fd, "Thickness", run.d);
  hexshell::setFieldValue(fd, "OffsetDeviationMaximum", run.maxDev);
  hexshell::setFieldValue(fd, "OffsetDeviationMean", run.meanDev);
  // LocalThickness: the thickness used at M0's points; at M1's points, the value at their
  // closest point of M0.
  vtkNew<vtkDoubleArray> local;
  local->SetName("LocalThickness");
  local->SetNumberOfValues(static_cast<vtkIdType>(both.xyz.size() / 3));
  std::vector<double> t(n0, std::abs(run.d));
  for (std::size_t v = 0; v < n0; ++v)
  {
    const double value = run.variable() ? run.field.values[v] : run.d;
    t[v] = std::abs(value);
    local->SetValue(static_cast<vtkIdType>(v), value);
  }
  for (std::size_t i = 0; i < run.m1Thickness.size(); ++i)
  {
    local->SetValue(static_cast<vtkIdType>(n0 + i), run.m1Thickness[i]);
  }
  output->GetPointData()->AddArray(local);
  const hexshell::LocalThicknessSummary sum = hexshell::summarizeThickness(m0, t, std::abs(run.d));
  hexshell::setFieldValue(fd, "LocalThicknessMinimum", sum.minimum);
  hexshell::setFieldValue(fd, "LocalThicknessMean", sum.mean);
  hexshell::setFieldValue(fd, "ReducedAreaFraction", sum.reducedAreaFraction);
  if (sum.reducedAreaFraction > 0)
  {
    vtkWarningWithObjectMacro(self, << "Thickness reduced on " << hexshell::formatNumber(100 * sum.reducedAreaFraction)
                    << "% of M0's area, down to " << hexshell::formatNumber(sum.minimum) << " ("
                    << hexshell::formatNumber(100 * sum.minimum / std::abs(run.d)) << "% of |d|) near "
                    << run.where(sum.minimumVertex) << "."
                    << (run.bubbles > 0 ? " " + std::to_string(run.bubbles) +
                            " closed pockets of the offset, each at most 2|d| across, were left out "
                            "(the shell fills them)."
                                        : std::string()));
  }
}
}

//------------------------------------------------------------------------------
int vtkOffsetShell::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Under several processes: the inputs on process 0, which alone runs (HexShellParallel.h).
  hexshell::ProcessZeroInputs inputs(inputVector, this->GetNumberOfInputPorts());
  if (inputs.idleProcess(outputVector))
  {
    return 1;
  }
  return hexshell::runRequest(this, outputVector, this->NumberOfThreads,
    [&]() { return this->ExecuteRequest(inputs.vectors(), outputVector); });
}

int vtkOffsetShell::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* second = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ThicknessUsed = 0.0;
  this->MaximumDeviation = 0.0;
  this->MeanDeviation = 0.0;
  this->LocalThicknessMinimum = 0.0;
  this->ReducedAreaFraction = 0.0;
  this->NumberOfOffsetTriangles = 0;
  OffsetRun run;
  run.contour = flyingEdges;
  run.parallelFor = hexshell::smpParallelFor();
  run.progress = [this](double f) { this->UpdateProgress(f); };
  run.given = second != nullptr;
  std::vector<std::int64_t> sourcePoint; // M0's point -> input point
  this->UpdateProgress(0.0);

  // Phase 0: M0 as readers give it (triangulated, coincident points merged, in an order that
  // does not depend on the file's), checked and oriented outward.
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; !prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();
  if (!prepareInput(this, input, run, sourcePoint))
  {
    return 0;
  }
  this->UpdateProgress(0.1);
  if (run.given)
  {
    // Phase 1 (given M1): checks of the SecondSurface input.
    if (!acceptSecondSurface(this, second, run))
    {
      return 0;
    }
  }
  else
  {
    // Phase 1: the thickness in model units, the grid, the per-vertex thickness if given.
    hexshell::OffsetSettings settings;
    const bool resolved = resolveThickness(this, input, sourcePoint, run, settings);
    this->ThicknessUsed = std::isfinite(run.d) ? run.d : 0.0;
    if (!resolved)
    {
      return 0;
    }
    // Phases 2-5: level set, projection, coarsening, checks; adaptive where uniform fails.
    if (std::string error; !hexshell::buildOffset(run, settings, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  this->UpdateProgress(0.95);

  // Phase 6: output, M0 then M1, with the thickness used.
  writeOutput(this, output, run);
  this->NumberOfOffsetTriangles = static_cast<vtkIdType>(run.m1.tris.size());
  if (!run.given)
  {
    this->MaximumDeviation = run.maxDev;
    this->MeanDeviation = run.meanDev;
    this->LocalThicknessMinimum = hexshell::fieldValue(output->GetFieldData(), "LocalThicknessMinimum");
    this->ReducedAreaFraction = hexshell::fieldValue(output->GetFieldData(), "ReducedAreaFraction");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOffsetShell::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "ThicknessUnits: "
     << (this->ThicknessUnits == static_cast<int>(ThicknessUnitsType::ModelUnits) ? "ModelUnits"
                                                                                   : "PercentOfDiagonal")
     << "\n";
  os << indent << "ThicknessUsed: " << this->ThicknessUsed << "\n";
  os << indent << "AdaptiveThickness: " << (this->AdaptiveThickness ? "on" : "off") << "\n";
  os << indent << "MinimumThicknessRatio: " << this->MinimumThicknessRatio << "\n";
  os << indent << "ThicknessArray: " << (this->ThicknessArray ? this->ThicknessArray : "(none)") << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
  os << indent << "MaximumDeviation: " << this->MaximumDeviation << "\n";
  os << indent << "MeanDeviation: " << this->MeanDeviation << "\n";
  os << indent << "NumberOfOffsetTriangles: " << this->NumberOfOffsetTriangles << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
