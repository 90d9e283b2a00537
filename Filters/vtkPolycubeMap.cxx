// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPolycubeMap.h"

#include "HexShellData.h"
#include "HexShellParallel.h"
#include "polycube/Polycube.h"
#include "polycube/PolycubeBijection.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPolycubeMap);

vtkPolycubeMap::vtkPolycubeMap()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

vtkPolycubeMap::~vtkPolycubeMap() = default;

namespace
{
// The user's labeling: the input cell array ChartLabel, checked (one integer 0..5 per
// triangle). Returns false with `why` set where it is not one.
bool readUserLabels(vtkDataArray* given, std::size_t numberOfTriangles, std::vector<int>& labels,
  std::string& why)
{
  std::ostringstream msg;
  if (given->GetNumberOfComponents() != 1 ||
    given->GetNumberOfTuples() != static_cast<vtkIdType>(numberOfTriangles))
  {
    msg << "The input cell array ChartLabel has " << given->GetNumberOfComponents()
        << " components and " << given->GetNumberOfTuples()
        << " tuples; expected 1 component per triangle (" << numberOfTriangles
        << "). Remove it or turn UseInputLabels off.";
    why = msg.str();
    return false;
  }
  labels.resize(numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const double v = given->GetComponent(static_cast<vtkIdType>(t), 0);
    if (v < 0 || v > 5 || v != static_cast<int>(v))
    {
      msg << "The input ChartLabel of triangle " << t << " is " << v
          << "; labels are integers 0..5 (+X,-X,+Y,-Y,+Z,-Z).";
      why = msg.str();
      return false;
    }
    labels[t] = static_cast<int>(v);
  }
  return true;
}

// Output 0: M0 (its triangles as oriented for the map) with PolycubeCoordinates, ChartLabel,
// ChartId and the field data; returns the field data, which output 1 shares.
vtkSmartPointer<vtkFieldData> attachMap(vtkPolyData* input, vtkPolyData* output,
  const std::vector<hexshell::Triangle>& tris, bool reoriented,
  const hexshell::PolycubeResult& res, vtkIntArray* labels, vtkIntArray* chartIds)
{
  output->ShallowCopy(input);
  if (reoriented)
  {
    vtkNew<vtkCellArray> polys;
    for (const auto& t : tris)
    {
      const vtkIdType ids[3] = { t[0], t[1], t[2] };
      polys->InsertNextCell(3, ids);
    }
    output->SetPolys(polys);
  }
  const vtkIdType np = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> coords;
  coords->SetName("PolycubeCoordinates");
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    coords->SetTypedTuple(i, &res.coordinates[3 * i]);
  }
  output->GetPointData()->AddArray(coords);
  labels->SetName("ChartLabel");
  chartIds->SetName("ChartId");
  labels->SetNumberOfTuples(static_cast<vtkIdType>(tris.size()));
  chartIds->SetNumberOfTuples(static_cast<vtkIdType>(tris.size()));
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    labels->SetValue(static_cast<vtkIdType>(t), res.labels[t]);
    chartIds->SetValue(static_cast<vtkIdType>(t), res.charts.chartOfTriangle[t]);
  }
  output->GetCellData()->RemoveArray("ChartLabel");
  output->GetCellData()->AddArray(labels);
  output->GetCellData()->AddArray(chartIds);
  vtkSmartPointer<vtkFieldData> fd = vtkSmartPointer<vtkFieldData>::New();
  fd->ShallowCopy(input->GetFieldData());
  hexshell::setFieldValue(fd, "PolycubeLatticeSpacing", res.latticeSpacing);
  hexshell::setFieldInt(fd, "PolycubeValid", res.valid ? 1 : 0);
  hexshell::setFieldInt(fd, "NumberOfCharts", res.charts.numberOfCharts());
  hexshell::setFieldInt(fd, "NumberOfCorners", static_cast<int>(res.charts.corners.size()));
  hexshell::setFieldInt(fd, "FlippedTriangles", static_cast<int>(res.flippedTriangles));
  hexshell::setFieldValue(fd, "AngleDistortionMean", res.angleDistortionMean);
  hexshell::setFieldValue(fd, "AngleDistortionMax", res.angleDistortionMax);
  hexshell::setFieldValue(fd, "AreaDistortionMean", res.areaDistortionMean);
  hexshell::setFieldValue(fd, "AreaDistortionMax", res.areaDistortionMax);
  hexshell::setFieldValue(fd, "PolycubeWork", res.work);
  hexshell::setFieldValue(fd, "PolycubeWorkBudget", res.workBudget);
  hexshell::setFieldInt(fd, "PolycubeBudgetSpent", res.budgetSpent ? 1 : 0);
  output->SetFieldData(fd);
  return fd;
}

// Output 1: P0, M0's triangles at their polycube positions.
void makePolycube(vtkPolyData* output, vtkPolyData* cube, const hexshell::PolycubeResult& res,
  vtkIntArray* labels, vtkIntArray* chartIds, vtkFieldData* fd)
{
  const vtkIdType np = output->GetNumberOfPoints();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    pts->SetPoint(i, &res.coordinates[3 * i]);
  }
  cube->SetPoints(pts);
  cube->SetPolys(output->GetPolys());
  cube->GetCellData()->AddArray(labels);
  cube->GetCellData()->AddArray(chartIds);
  cube->SetFieldData(fd);
}
}

int vtkPolycubeMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Under several processes: the inputs on process 0, which alone runs (HexShellParallel.h).
  hexshell::ProcessZeroInputs inputs(inputVector, this->GetNumberOfInputPorts());
  if (inputs.idleProcess(outputVector))
  {
    return 1;
  }
  return hexshell::runRequest(this, outputVector, 0,
    [&]() { return this->ExecuteRequest(inputs.vectors(), outputVector); });
}

int vtkPolycubeMap::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* cube = vtkPolyData::GetData(outputVector, 1);
  if (!input || !output || !cube)
  {
    vtkErrorMacro("No input surface or outputs: connect a vtkPolyData of triangles to port 0.");
    return 0;
  }

  // Validation: a closed surface (oriented outward), and the user's labeling if given.
  hexshell::SurfaceReport report;
  std::string why;
  hexshell::PreparedInput prepared(this, output);
  if (!prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  if (!hexshell::checkClosedSurface(input, "The input surface", report, why, xyz, tris))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const bool reoriented = report.signedVolume < 0;
  if (reoriented)
  {
    for (auto& t : tris)
    {
      std::swap(t[1], t[2]);
    }
  }
  std::vector<int> userLabels;
  vtkDataArray* given = input->GetCellData()->GetArray("ChartLabel");
  const bool haveUser = this->UseInputLabels && given;
  if (haveUser && !readUserLabels(given, tris.size(), userLabels, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }

  // The map in Core (labeling unless given, validation, positions, quantization, untangling,
  // distortion reduction, check), then the bijection check on the result.
  hexshell::PolycubeParams params;
  params.compactness = this->Compactness;
  params.minimumChartArea = this->MinimumChartArea;
  params.deformationIterations = this->NumberOfDeformationIterations;
  params.latticeSpacing = this->LatticeSpacing;
  params.maximumRepairIterations = this->MaximumNumberOfRepairIterations;
  params.automaticRetries = this->NumberOfRetries;
  params.cubeFallback = this->CubeFallback;
  params.distortionIterations = this->NumberOfDistortionIterations;
  params.squeezedAreaWeight = this->SqueezedAreaWeight;
  params.workPerTriangle = this->MaximumWorkPerTriangle;
  auto progress = [this](double p, const char* phase) {
    this->SetProgressText(phase);
    this->UpdateProgress(p);
  };
  this->UpdateProgress(0.0);
  hexshell::PolycubeResult res =
    hexshell::computePolycube(xyz, tris, params, haveUser ? &userLabels : nullptr, progress);
  if (!res.ok())
  {
    vtkErrorMacro(<< "The polycube map failed: " << res.message);
    return 0;
  }
  hexshell::checkBijection(tris, res);
  if (!res.valid && res.budgetSpent)
  {
    vtkWarningMacro(<< "No valid polycube: the labeling search stopped at its work budget ("
                    << this->MaximumWorkPerTriangle << " units per triangle, " << res.workBudget
                    << " for " << tris.size()
                    << " triangles) with no bijective map; PolycubeValid = 0. Raise "
                       "MaximumWorkPerTriangle (0 = no limit) to search longer, or give a "
                       "ChartLabel array.");
  }
  else if (!res.valid)
  {
    vtkWarningMacro(<< "No valid polycube for this " << (haveUser ? "given" : "automatic")
                    << " labeling (" << res.charts.numberOfCharts() << " charts, "
                    << res.charts.corners.size() << " corners, " << res.flippedTriangles
                    << " flipped triangles); PolycubeValid = 0. Invalid charts:\n"
                    << res.summary()
                    << "Try a higher Compactness or MinimumChartArea, more deformation "
                       "iterations, or give a ChartLabel array.");
  }

  // Outputs: M0 with the arrays, and P0.
  vtkNew<vtkIntArray> labels;
  vtkNew<vtkIntArray> chartIds;
  vtkSmartPointer<vtkFieldData> fd =
    attachMap(input, output, tris, reoriented, res, labels, chartIds);
  makePolycube(output, cube, res, labels, chartIds, fd);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPolycubeMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Compactness: " << this->Compactness << "\n";
  os << indent << "MinimumChartArea: " << this->MinimumChartArea << "\n";
  os << indent << "NumberOfDeformationIterations: " << this->NumberOfDeformationIterations << "\n";
  os << indent << "LatticeSpacing: " << this->LatticeSpacing << "\n";
  os << indent << "MaximumNumberOfRepairIterations: " << this->MaximumNumberOfRepairIterations
     << "\n";
  os << indent << "NumberOfRetries: " << this->NumberOfRetries << "\n";
  os << indent << "CubeFallback: " << (this->CubeFallback ? "On" : "Off") << "\n";
  os << indent << "NumberOfDistortionIterations: " << this->NumberOfDistortionIterations << "\n";
  os << indent << "SqueezedAreaWeight: " << this->SqueezedAreaWeight << "\n";
  os << indent << "MaximumWorkPerTriangle: " << this->MaximumWorkPerTriangle << "\n";
  os << indent << "UseInputLabels: " << (this->UseInputLabels ? "On" : "Off") << "\n";
}
