// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPolycubeQuadMesher.h"

#include "HexShellData.h"
#include "HexShellParallel.h"
#include "quadmesh/PolycubeQuadMesh.h"
#include "quadmesh/QuadSmoothing.h"
#include "quadmesh/TriangleSplit.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPolycubeQuadMesher);

namespace
{
// The quad mesh and what the output reports about it.
struct QuadMesh
{
  hexshell::PolycubeQuadResult res;
  double s = 0; // the lattice spacing (TriangleSplit: the mean quad edge length before smoothing)
  int k = 1;    // its subdivisions
};

// The polycube map of the input, checked: one position on P0 per point, one label per
// triangle and the lattice spacing u.
struct PolycubeInput
{
  std::vector<double> pc;
  std::vector<int> labels;
  double u = 0;
};

// TriangleSplit: three quads per triangle (or 2k x 2k per pair), each split k x k, k from the
// target edge length (1 when automatic: as fine as M0's own triangles).
bool splitTriangles(vtkPolyData* input, const std::vector<double>& xyz,
  const std::vector<hexshell::Triangle>& tris, double targetEdgeLength, QuadMesh& mesh,
  std::string& why)
{
  // A quad's edges at k = 1: half edges of M0 (and, in an unpaired triangle, two from the
  // midpoints to the centroid, about 0.29 of an edge): about half the mean edge.
  const double base = 0.5 * hexshell::meanEdgeLength(input);
  const double kReal = targetEdgeLength > 0 ? std::round(base / targetEdgeLength) : 1;
  std::ostringstream msg;
  if (!(3.0 * static_cast<double>(tris.size()) * kReal * kReal <= 5e7))
  {
    msg << "TargetEdgeLength " << targetEdgeLength << " would split each of the " << tris.size()
        << " triangles into " << 3 * kReal * kReal
        << " quads (more than 5e7 in all): give a larger TargetEdgeLength.";
    why = msg.str();
    return false;
  }
  mesh.k = std::max(1, static_cast<int>(kReal));
  mesh.s = base / mesh.k;
  mesh.res = hexshell::triangleSplitQuadMesh(xyz, tris, mesh.k);
  if (!mesh.res.ok())
  {
    why = "Cannot build the quad mesh: " + mesh.res.message + ".";
    return false;
  }
  return true;
}

// The arrays of vtkPolycubeMap's output, present and of the right size, PolycubeValid = 1.
bool checkPolycubeArrays(vtkPolyData* input, std::string& why)
{
  vtkDataArray* pcArray = input->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labelArray = input->GetCellData()->GetArray("ChartLabel");
  vtkDataArray* uArray = input->GetFieldData()->GetArray("PolycubeLatticeSpacing");
  vtkDataArray* validArray = input->GetFieldData()->GetArray("PolycubeValid");
  std::ostringstream msg;
  if (!pcArray || pcArray->GetNumberOfComponents() != 3 ||
    pcArray->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    msg << "The input has no point array PolycubeCoordinates with 3 components per point: "
           "give the output of Polycube Map (vtkPolycubeMap).";
  }
  else if (!labelArray || labelArray->GetNumberOfComponents() != 1 ||
    labelArray->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    msg << "The input has no cell array ChartLabel with one value per cell: give the "
           "output of Polycube Map (vtkPolycubeMap).";
  }
  else if (!uArray || uArray->GetNumberOfTuples() < 1 || !(uArray->GetTuple1(0) > 0))
  {
    msg << "The input has no positive field value PolycubeLatticeSpacing: give the "
           "output of Polycube Map (vtkPolycubeMap).";
  }
  else if (!validArray || validArray->GetNumberOfTuples() < 1)
  {
    msg << "The input has no field value PolycubeValid: give the output of Polycube Map "
           "(vtkPolycubeMap).";
  }
  else if (validArray->GetTuple1(0) != 1)
  {
    msg << "The polycube map is not valid (PolycubeValid = " << validArray->GetTuple1(0)
        << "): Polycube Map could not make every chart planar or h a bijection; fix the labeling "
           "(see its error messages) before meshing.";
  }
  why = msg.str();
  return why.empty();
}

// The polycube map's arrays as Core containers (checkPolycubeArrays first).
PolycubeInput readPolycubeMap(vtkPolyData* input, std::size_t numberOfTriangles)
{
  PolycubeInput map;
  vtkDataArray* pcArray = input->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labelArray = input->GetCellData()->GetArray("ChartLabel");
  const vtkIdType nPts = input->GetNumberOfPoints();
  map.pc.resize(static_cast<std::size_t>(3 * nPts));
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    pcArray->GetTuple(i, &map.pc[3 * i]);
  }
  map.labels.resize(numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    map.labels[t] = static_cast<int>(labelArray->GetTuple1(static_cast<vtkIdType>(t)));
  }
  map.u = input->GetFieldData()->GetArray("PolycubeLatticeSpacing")->GetTuple1(0);
  return map;
}

// The lattice spacing s = u / k. Automatic target: about as many quad vertices as M0 has
// points (a closed quad mesh has about as many vertices as quads, area(P0) / s^2).
bool chooseLatticeSpacing(const PolycubeInput& map, const std::vector<hexshell::Triangle>& tris,
  std::int64_t numberOfPoints, double targetEdgeLength, QuadMesh& mesh, std::string& why)
{
  const double area = hexshell::polycubeArea(map.pc, tris);
  double target = targetEdgeLength;
  if (target <= 0)
  {
    target = std::sqrt(area / static_cast<double>(numberOfPoints));
  }
  const double kReal = std::round(map.u / target);
  std::ostringstream msg;
  if (!(kReal < 1e6))
  {
    msg << "TargetEdgeLength " << target << " is too small for the polycube lattice "
        << "spacing " << map.u << " (more than 1e6 subdivisions).";
    why = msg.str();
    return false;
  }
  mesh.k = std::max(1, static_cast<int>(kReal));
  mesh.s = map.u / mesh.k;
  if (area / (mesh.s * mesh.s) > 5e7)
  {
    msg << "TargetEdgeLength " << target << " would give about " << area / (mesh.s * mesh.s)
        << " quads (more than 5e7): give a larger TargetEdgeLength.";
    why = msg.str();
    return false;
  }
  return true;
}

// The output polydata: the quads, their vertices' arrays and the field data.
void writeQuadMesh(const QuadMesh& mesh, bool triangleSplit, vtkPolyData* output)
{
  const hexshell::PolycubeQuadResult& res = mesh.res;
  const vtkIdType nOut = static_cast<vtkIdType>(res.points.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nOut);
  vtkNew<vtkDoubleArray> outPc;
  outPc->SetName("PolycubeCoordinates");
  outPc->SetNumberOfComponents(3);
  outPc->SetNumberOfTuples(nOut);
  vtkNew<vtkIdTypeArray> outTri;
  outTri->SetName("SurfaceCellId");
  outTri->SetNumberOfTuples(nOut);
  for (vtkIdType i = 0; i < nOut; ++i)
  {
    points->SetPoint(i, &res.points[3 * i]);
    outPc->SetTuple(i, &res.polycube[3 * i]);
    outTri->SetValue(i, static_cast<vtkIdType>(res.vertexTriangle[i]));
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
  if (!triangleSplit)
  {
    output->GetPointData()->AddArray(outPc); // no polycube behind the split quads
  }
  output->GetPointData()->AddArray(outTri);
  output->GetCellData()->AddArray(outLabel);
  // AddArray replaces an array of the same name passed from the input where it stands.
  vtkFieldData* fd = output->GetFieldData();
  auto add = [fd](auto array, const char* name, auto value)
  {
    array->SetName(name);
    array->InsertNextValue(value);
    fd->AddArray(array);
  };
  add(vtkNew<vtkDoubleArray>(), "LatticeSpacing", mesh.s);
  add(vtkNew<vtkIntArray>(), "LatticeSubdivisions", mesh.k);
  add(vtkNew<vtkIntArray>(), "NumberOfCorners", static_cast<int>(res.numberOfCorners));
  if (triangleSplit)
  {
    add(vtkNew<vtkIntArray>(), "PairedTriangles", static_cast<int>(res.pairedTriangles));
  }
  add(vtkNew<vtkIntArray>(), "IrregularVertices", static_cast<int>(res.irregularVertices));
}
}

int vtkPolycubeQuadMesher::RequestData(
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

int vtkPolycubeQuadMesher::ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output polydata.");
    return 0;
  }
  // Phase 0: the surface as readers give it (triangulated, coincident points merged, in an
  // order that does not depend on the file's); its polycube arrays follow their points.
  hexshell::PreparedInput prepared(this, output);
  if (std::string why; !prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();
  const bool triangleSplit = this->Method == vtkPolycubeQuadMesher::TRIANGLE_SPLIT;
  hexshell::SurfaceReport report;
  std::vector<double> xyz;
  std::vector<hexshell::Triangle> tris;
  QuadMesh mesh;
  std::string why;
  if (triangleSplit)
  {
    // Phases 1-3 (TriangleSplit): the surface, checked, split into quads.
    this->SetProgressText("Splitting the triangles into quads");
    if (!hexshell::checkClosedSurface(input, "The input surface", report, why, xyz, tris) ||
      !splitTriangles(input, xyz, tris, this->TargetEdgeLength, mesh, why))
    {
      vtkErrorMacro(<< why);
      return 0;
    }
  }
  else
  {
    // Phase 1: validate the polycube map and the surface.
    this->SetProgressText("Checking the polycube map");
    if (!checkPolycubeArrays(input, why) ||
      !hexshell::checkClosedSurface(input, "The input surface", report, why, xyz, tris))
    {
      vtkErrorMacro(<< why);
      return 0;
    }
    const PolycubeInput map = readPolycubeMap(input, tris.size());
    this->UpdateProgress(0.1);

    // Phase 2: the lattice spacing.
    if (!chooseLatticeSpacing(
          map, tris, input->GetNumberOfPoints(), this->TargetEdgeLength, mesh, why))
    {
      vtkErrorMacro(<< why);
      return 0;
    }

    // Phase 3: the lattice quads (Core), with the point location threaded.
    this->SetProgressText("Locating the lattice points on P0");
    hexshell::PolycubeQuadParams params;
    params.latticeSpacing = mesh.s;
    params.parallelFor = hexshell::smpParallelFor();
    params.progress = [this](double f) { this->UpdateProgress(0.1 + 0.7 * f); };
    mesh.res = hexshell::polycubeQuadMesh(xyz, map.pc, tris, map.labels, map.u, params);
    if (!mesh.res.ok())
    {
      vtkErrorMacro("Cannot build the quad mesh: " << mesh.res.message << ".");
      return 0;
    }
  }
  this->UpdateProgress(0.8);

  // Phase 4: optional fold-free smoothing and untangling on M0 (Core).
  if (this->Untangle || this->SmoothingIterations > 0)
  {
    this->SetProgressText("Untangling and smoothing the quad mesh on the surface");
    hexshell::QuadSmoothingParams params;
    params.smoothingIterations = this->SmoothingIterations;
    params.tradeFloor = this->SmoothingTradeFloor;
    params.fixCorners = this->FixCorners;
    params.untangle = this->Untangle;
    params.parallelFor = hexshell::smpParallelFor();
    params.progress = [this](double f) { this->UpdateProgress(0.8 + 0.2 * f); };
    hexshell::smoothQuadMesh(xyz, tris, mesh.res, params);
  }

  // Phase 5: the output polydata.
  this->SetProgressText("Writing the quad mesh");
  writeQuadMesh(mesh, triangleSplit, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPolycubeQuadMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: "
     << (this->Method == vtkPolycubeQuadMesher::TRIANGLE_SPLIT ? "TriangleSplit"
                                                               : "PolycubeLattice")
     << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "SmoothingTradeFloor: " << this->SmoothingTradeFloor << "\n";
  os << indent << "FixCorners: " << this->FixCorners << "\n";
  os << indent << "Untangle: " << this->Untangle << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
