// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHexShellSurfaceReader.h"

#include "HexShellData.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cctype>
#include <string>

vtkStandardNewMacro(vtkHexShellSurfaceReader);

namespace
{
std::string lowerExtension(const char* fileName)
{
  std::string ext = vtksys::SystemTools::GetFilenameLastExtension(fileName ? fileName : "");
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}
}

vtkHexShellSurfaceReader::vtkHexShellSurfaceReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkHexShellSurfaceReader::~vtkHexShellSurfaceReader()
{
  this->SetFileName(nullptr);
}

bool vtkHexShellSurfaceReader::IsSupportedExtension(const char* fileName)
{
  const std::string ext = lowerExtension(fileName);
  return ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".vtp" || ext == ".vtk" ||
    ext == ".off";
}

int vtkHexShellSurfaceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name: set FileName to a surface file (.stl .obj .ply .vtp .vtk .off).");
    return 0;
  }
  if (!vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro("Cannot open '" << this->FileName << "': no such file.");
    return 0;
  }

  // Phase 1: read with the reader that the extension names.
  const std::string ext = lowerExtension(this->FileName);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(this->FileName);
    r->MergingOff(); // merged below, exactly, with the other formats
    reader = r;
  }
  else if (ext == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (ext == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (ext == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (ext == ".vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (ext == ".off")
  {
    auto r = vtkSmartPointer<vtkOFFReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else
  {
    vtkErrorMacro("'" << this->FileName << "': unknown extension '" << ext
                      << "'; use .stl, .obj, .ply, .vtp, .vtk or .off.");
    return 0;
  }
  reader->Update();
  vtkPolyData* raw = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!raw || raw->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("'" << this->FileName << "' holds no polygons (" << (raw ? raw->GetNumberOfPoints() : 0)
                      << " points, " << (raw ? raw->GetNumberOfCells() : 0)
                      << " cells): HexShell needs a closed triangle surface.");
    return 0;
  }

  // Phase 2: the polygons as triangles, coincident points merged, in canonical order; an
  // open surface is read as it is (the filters refuse it, naming its holes).
  hexshell::SurfacePreparation report;
  std::string why;
  hexshell::SurfacePreparationOptions options;
  options.what = "'" + std::string(this->FileName) + "'";
  options.requireClosed = false;
  if (!hexshell::prepareSurface(raw, output, report, why, options))
  {
    vtkErrorMacro(<< why);
    output->Initialize();
    return 0;
  }
  output->GetPointData()->Initialize();
  output->GetCellData()->Initialize();
  if (!report.note.empty())
  {
    vtkWarningMacro(<< report.note);
  }
  return 1;
}

void vtkHexShellSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
