// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHexShellSurfaceReader.h"

#include "HexShellData.h"
#include "HexShellErrorCatcher.h"
#include "HexShellSurfaceFiles.h"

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
#include <new>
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
  std::string why;
  bool ok = false;
  // Any exception (an allocation that fails, in VTK's readers too) becomes an error.
  try
  {
    ok = this->ReadAndPrepare(output, why);
  }
  catch (const std::bad_alloc&)
  {
    why = "'" + std::string(this->FileName) +
      "': out of memory while reading it (a count in the file may be corrupt).";
  }
  catch (const std::exception& e)
  {
    why = "'" + std::string(this->FileName) + "': reading failed: " + e.what();
  }
  if (!ok)
  {
    vtkErrorMacro(<< why);
    output->Initialize();
    return 0;
  }
  return 1;
}

bool vtkHexShellSurfaceReader::ReadAndPrepare(vtkPolyData* output, std::string& why)
{
  // Phase 1: read: OBJ and STL by HexShellSurfaceFiles, which checks every count and index;
  // the others by VTK's readers, PLY once its structure is checked, each output checked.
  const std::string path = this->FileName;
  const std::string ext = lowerExtension(this->FileName);
  vtkNew<vtkPolyData> raw;
  std::string note;
  if (ext == ".obj" || ext == ".stl")
  {
    if (!(ext == ".obj" ? hexshell::readOBJ(path, raw, why) : hexshell::readSTL(path, raw, note, why)))
    {
      return false;
    }
  }
  else if (!this->ReadWithVTK(ext, raw, why))
  {
    return false;
  }
  if (!note.empty())
  {
    vtkWarningMacro(<< note);
  }
  const std::string what = "'" + path + "'";
  if (!hexshell::checkSurfaceData(raw, what, why))
  {
    return false;
  }
  if (raw->GetNumberOfPolys() == 0)
  {
    why = what + " holds no polygons (" + std::to_string(raw->GetNumberOfPoints()) + " points, " +
      std::to_string(raw->GetNumberOfCells()) + " cells): HexShell needs a closed triangle surface.";
    return false;
  }

  // Phase 2: the polygons as triangles, coincident points merged, in canonical order; an
  // open surface is read as it is (the filters refuse it, naming its holes).
  hexshell::SurfacePreparation report;
  hexshell::SurfacePreparationOptions options;
  options.what = what;
  options.requireClosed = false;
  if (!hexshell::prepareSurface(raw, output, report, why, options))
  {
    return false;
  }
  output->GetPointData()->Initialize();
  output->GetCellData()->Initialize();
  if (!report.note.empty())
  {
    vtkWarningMacro(<< report.note);
  }
  return true;
}

bool vtkHexShellSurfaceReader::ReadWithVTK(const std::string& ext, vtkPolyData* raw, std::string& why)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".ply")
  {
    if (!hexshell::checkPLY(this->FileName, why))
    {
      return false;
    }
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (ext == ".vtp")
  {
    if (!hexshell::checkVTP(this->FileName, why))
    {
      return false;
    }
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(this->FileName);
    reader = r;
  }
  else if (ext == ".vtk")
  {
    if (!hexshell::checkLegacyVTK(this->FileName, why))
    {
      return false;
    }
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
    why = "'" + std::string(this->FileName) + "': unknown extension '" + ext +
      "'; use .stl, .obj, .ply, .vtp, .vtk or .off.";
    return false;
  }
  // The inner reader's errors are passed on as this reader's. VTK's readers trust the
  // counts and offsets of their files: they run isolated (HexShellSurfaceFiles).
  const std::string path = this->FileName;
  auto read = [&](vtkPolyData* pd, std::string& message)
  {
    hexshell::ErrorCatcher errors;
    errors.attach(reader);
    reader->Update();
    vtkPolyData* out = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (!errors.message().empty())
    {
      const std::string& m = errors.message();
      message = m.find(path) == std::string::npos ? "'" + path + "': " + m : m;
      return false;
    }
    if (out)
    {
      pd->ShallowCopy(out);
    }
    return true;
  };
  if (ext == ".off")
  {
    return read(raw, why);
  }
  return hexshell::readIsolated(read, raw, "'" + path + "'", 30, why);
  return true;
}

void vtkHexShellSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
