// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHexShellMeshWriter.h"

#include "common/HexMeshExport.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExodusIIWriter.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkHexShellMeshWriter);

vtkHexShellMeshWriter::~vtkHexShellMeshWriter()
{
  this->SetFileName(nullptr);
}

vtkUnstructuredGrid* vtkHexShellMeshWriter::GetInput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->Superclass::GetInput());
}

int vtkHexShellMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkHexShellMeshWriter::GetResolvedFileFormat()
{
  if (this->FileFormat != static_cast<int>(Format::Automatic))
  {
    return this->FileFormat;
  }
  std::string name = this->FileName ? this->FileName : "";
  std::transform(
    name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  auto endsWith = [&](const std::string& e)
  { return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0; };
  if (endsWith(".inp"))
  {
    return static_cast<int>(Format::Abaqus);
  }
  if (endsWith(".msh"))
  {
    return static_cast<int>(Format::Gmsh);
  }
  if (endsWith(".exo") || endsWith(".e") || endsWith(".ex2"))
  {
    return static_cast<int>(Format::Exodus);
  }
  return static_cast<int>(Format::VTU);
}

namespace
{
// The input as writeAbaqusInp's and writeGmshMsh's flat arrays (`layer` filled only where the
// input has cell data Layer); false, with `why`, at the first cell that is not a hexahedron.
bool hexArrays(vtkUnstructuredGrid* input, std::vector<double>& xyz,
  std::vector<std::int64_t>& hexes, std::vector<int>& layer, bool& hasLayer, std::string& why)
{
  const vtkIdType nc = input->GetNumberOfCells(), np = input->GetNumberOfPoints();
  xyz.resize(3 * static_cast<std::size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, &xyz[3 * i]);
  }
  hexes.resize(8 * static_cast<std::size_t>(nc));
  vtkDataArray* layerArray = input->GetCellData()->GetArray("Layer");
  hasLayer = layerArray != nullptr;
  layer.resize(layerArray ? nc : 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < nc; ++c)
  {
    if (input->GetCellType(c) != VTK_HEXAHEDRON)
    {
      std::ostringstream s;
      s << "Cell " << c << " is of VTK type " << input->GetCellType(c)
        << ", not a hexahedron (12): the .inp and .msh exports write hexes only. "
           "Write a .vtu for mixed meshes.";
      why = s.str();
      return false;
    }
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 8; ++k)
    {
      hexes[8 * c + k] = ids->GetId(k);
    }
    if (layerArray)
    {
      layer[c] = static_cast<int>(layerArray->GetTuple1(c));
    }
  }
  return true;
}

// The input through VTK's Exodus II or XML writer, atomically.
hexshell::Result writeWithVTK(vtkUnstructuredGrid* input, bool exodus, const std::string& path)
{
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(input);
  return hexshell::writeAtomically(path,
    [&](const std::string& tmp)
    {
      hexshell::Result w;
      int ok = 0;
      if (exodus)
      {
        vtkNew<vtkExodusIIWriter> ex;
        ex->SetInputData(copy);
        ex->SetFileName(tmp.c_str());
        ex->WriteAllTimeStepsOff();
        ok = ex->Write();
        ok = ok && ex->GetErrorCode() == 0;
      }
      else
      {
        vtkNew<vtkXMLUnstructuredGridWriter> xml;
        xml->SetInputData(copy);
        xml->SetFileName(tmp.c_str());
        xml->SetDataModeToAppended();
        xml->SetCompressorTypeToZLib();
        ok = xml->Write();
        ok = ok && xml->GetErrorCode() == 0;
      }
      if (!ok)
      {
        w.fail(hexshell::Status::Failed,
          "The " + std::string(exodus ? "Exodus II" : "VTU") + " writer failed on '" + tmp +
            "': check that the folder exists and is writable.");
      }
      return w;
    });
}
}

void vtkHexShellMeshWriter::WriteData()
{
  vtkUnstructuredGrid* input = this->GetInput();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the output file (.vtu, .inp, .msh, .exo).");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input mesh is empty: nothing written to '"
      << this->FileName << "'. Check the upstream filter's errors.");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const int format = this->GetResolvedFileFormat();
  hexshell::Result r;
  if (format == static_cast<int>(Format::Abaqus) || format == static_cast<int>(Format::Gmsh))
  {
    std::vector<double> xyz;
    std::vector<std::int64_t> hexes;
    std::vector<int> layer;
    bool hasLayer = false;
    std::string why;
    if (!hexArrays(input, xyz, hexes, layer, hasLayer, why))
    {
      vtkErrorMacro(<< why);
      this->SetErrorCode(vtkErrorCode::UnknownError);
      return;
    }
    hexshell::HexMeshView view;
    view.points = xyz.data();
    view.numberOfPoints = input->GetNumberOfPoints();
    view.hexes = hexes.data();
    view.numberOfHexes = input->GetNumberOfCells();
    view.layer = hasLayer ? layer.data() : nullptr;
    r = format == static_cast<int>(Format::Gmsh)
      ? hexshell::writeGmshMsh(this->FileName, view,
          this->GmshFormat == static_cast<int>(MshFormat::Msh22) ? hexshell::GmshVersion::V22
                                                                  : hexshell::GmshVersion::V41)
      : hexshell::writeAbaqusInp(this->FileName, view, "HexShell layered hex shell mesh");
  }
  else
  {
    r = writeWithVTK(input, format == static_cast<int>(Format::Exodus), this->FileName);
  }
  if (!r.ok())
  {
    vtkErrorMacro(<< r.message);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkHexShellMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileFormat: " << this->FileFormat << "\n";
  os << indent << "GmshFormat: " << (this->GmshFormat ? "2.2" : "4.1") << "\n";
}
