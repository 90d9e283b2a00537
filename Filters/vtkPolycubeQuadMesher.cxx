// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPolycubeQuadMesher.h"

#include "HexShellSurfaceTools.h"
#include "PolycubeQuadMesh.h"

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
#include "vtkSMPTools.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPolycubeQuadMesher);

int vtkPolycubeQuadMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output polydata.");
    return 0;
  }

  // Phase 1: validate the polycube map.
  this->SetProgressText("Checking the polycube map");
  vtkDataArray* pcArray = input->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labelArray = input->GetCellData()->GetArray("ChartLabel");
  vtkDataArray* uArray = input->GetFieldData()->GetArray("PolycubeLatticeSpacing");
  vtkDataArray* validArray = input->GetFieldData()->GetArray("PolycubeValid");
  if (!pcArray || pcArray->GetNumberOfComponents() != 3 ||
    pcArray->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The input has no point array PolycubeCoordinates with 3 components per point: "
                  "give the output of Polycube Map (vtkPolycubeMap).");
    return 0;
  }
  if (!labelArray || labelArray->GetNumberOfComponents() != 1 ||
    labelArray->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    vtkErrorMacro("The input has no cell array ChartLabel with one value per cell: give the "
                  "output of Polycube Map (vtkPolycubeMap).");
    return 0;
  }
  if (!uArray || uArray->GetNumberOfTuples() < 1 || !(uArray->GetTuple1(0) > 0))
  {
    vtkErrorMacro("The input has no positive field value PolycubeLatticeSpacing: give the "
                  "output of Polycube Map (vtkPolycubeMap).");
    return 0;
  }
  if (!validArray || validArray->GetNumberOfTuples() < 1)
  {
    vtkErrorMacro("The input has no field value PolycubeValid: give the output of Polycube Map "
                  "(vtkPolycubeMap).");
    return 0;
  }
  if (validArray->GetTuple1(0) != 1)
  {
    vtkErrorMacro("The polycube map is not valid (PolycubeValid = "
      << validArray->GetTuple1(0)
      << "): Polycube Map could not make every chart planar or h a bijection; fix the labeling "
         "(see its error messages) before meshing.");
    return 0;
  }
  hexshell::SurfaceReport report;
  std::string why;
  if (!hexshell::checkClosedSurface(input, "The input surface", report, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  if (!hexshell::polyDataToTriangles(input, xyz, tris, why))
  {
    vtkErrorMacro("The input surface is not made of triangles only: " << why);
    return 0;
  }
  const vtkIdType nPts = input->GetNumberOfPoints();
  std::vector<double> pc(static_cast<std::size_t>(3 * nPts));
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    pcArray->GetTuple(i, &pc[3 * i]);
  }
  std::vector<int> labels(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    labels[t] = static_cast<int>(labelArray->GetTuple1(static_cast<vtkIdType>(t)));
  }
  const double u = uArray->GetTuple1(0);
  this->UpdateProgress(0.1);

  // Phase 2: the lattice spacing. Automatic: about as many quad vertices as M0 has points
  // (a closed quad mesh has about as many vertices as quads, area(P0) / s^2).
  double target = this->TargetEdgeLength;
  if (target <= 0)
  {
    target = std::sqrt(hexshell::polycubeArea(pc, tris) / static_cast<double>(nPts));
  }
  const double kReal = std::round(u / target);
  if (!(kReal < 1e6))
  {
    vtkErrorMacro("TargetEdgeLength " << target << " is too small for the polycube lattice "
                                      << "spacing " << u << " (more than 1e6 subdivisions).");
    return 0;
  }
  const int k = std::max(1, static_cast<int>(kReal));
  const double s = u / k;

  // Phase 3: the lattice quads (Core), with the point location threaded.
  this->SetProgressText("Locating the lattice points on P0");
  hexshell::PolycubeQuadParams params;
  params.latticeSpacing = s;
  params.parallelFor = [](std::int64_t n,
                         const std::function<void(std::int64_t, std::int64_t)>& body) {
    vtkSMPTools::For(0, n, [&body](std::int64_t b, std::int64_t e) { body(b, e); });
  };
  params.progress = [this](double f) { this->UpdateProgress(0.1 + 0.7 * f); };
  hexshell::PolycubeQuadResult res = hexshell::polycubeQuadMesh(xyz, pc, tris, labels, u, params);
  if (!res.ok())
  {
    vtkErrorMacro("Cannot build the quad mesh: " << res.message << ".");
    return 0;
  }
  this->UpdateProgress(0.8);

  // Phase 4: the output polydata.
  this->SetProgressText("Writing the quad mesh");
  const vtkIdType nOut = static_cast<vtkIdType>(res.points.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nOut);
  vtkNew<vtkDoubleArray> outPc;
  outPc->SetName("PolycubeCoordinates");
  outPc->SetNumberOfComponents(3);
  outPc->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    points->SetPoint(i, &res.points[3 * i]);
    outPc->SetTuple(i, &res.polycube[3 * i]);
  }
  vtkNew<vtkCellArray> quads;
  quads->AllocateExact(static_cast<vtkIdType>(res.quads.size()), 4 * res.quads.size());
  vtkNew<vtkIntArray> outLabel;
  outLabel->SetName("ChartLabel");
  outLabel->SetNumberOfTuples(static_cast<vtkIdType>(res.quads.size()));
  for (std::size_t q = 0; q < res.quads.size(); ++q)
  {
    const vtkIdType ids[4] = { res.quads[q][0], res.quads[q][1], res.quads[q][2], res.quads[q][3] };
    quads->InsertNextCell(4, ids);
    outLabel->SetValue(static_cast<vtkIdType>(q), res.quadLabel[q]);
  }
  output->SetPoints(points);
  output->SetPolys(quads);
  output->GetPointData()->AddArray(outPc);
  output->GetCellData()->AddArray(outLabel);
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("LatticeSpacing");
  spacing->InsertNextValue(s);
  output->GetFieldData()->AddArray(spacing);
  vtkNew<vtkIntArray> subdiv;
  subdiv->SetName("LatticeSubdivisions");
  subdiv->InsertNextValue(k);
  output->GetFieldData()->AddArray(subdiv);
  vtkNew<vtkIntArray> corners;
  corners->SetName("NumberOfCorners");
  corners->InsertNextValue(static_cast<int>(res.numberOfCorners));
  output->GetFieldData()->AddArray(corners);
  vtkNew<vtkIntArray> irregular;
  irregular->SetName("IrregularVertices");
  irregular->InsertNextValue(static_cast<int>(res.irregularVertices));
  output->GetFieldData()->AddArray(irregular);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPolycubeQuadMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
}
