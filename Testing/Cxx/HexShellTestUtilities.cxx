// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "HexShellTestUtilities.h"

#include "HexShellData.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkHexShellSurfaceReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace hexshell_test
{
std::string modelsDir()
{
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
  return env && *env ? std::string(env) : std::string(HEXSHELL_DEFAULT_MODELS_DIR);
}

double fieldValue(vtkDataObject* d, const char* name)
{
  return hexshell::fieldValue(d, name);
}

bool slowTestsEnabled(const std::string& what)
{
  if (std::getenv("HEXSHELL_RUN_SLOW_TESTS"))
  {
    return true;
  }
  std::cout << "SKIPPED: set HEXSHELL_RUN_SLOW_TESTS=1 to " << what << "\n";
  return false;
}

std::string dataDir()
{
  return HEXSHELL_DATA_DIR;
}

std::string findModel(const std::string& name)
{
  for (const std::string& dir : { dataDir(), modelsDir() })
  {
    const std::string path = dir + "/" + name;
    if (vtksys::SystemTools::FileExists(path, true))
    {
      return path;
    }
  }
  return std::string();
}

std::string modelPath(const std::string& name)
{
  const std::string path = findModel(name);
  if (path.empty())
  {
    std::cout << "SKIPPED: model " << name << " is neither in " << dataDir() << " nor in "
              << modelsDir() << " (set HEXSHELL_MODELS_DIR to the shared models folder)\n";
  }
  return path;
}

vtkSmartPointer<vtkPolyData> readSurface(const std::string& path)
{
  vtkNew<vtkHexShellSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
  {
    std::cout << "FAIL: could not read " << path << "\n";
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(reader->GetOutput());
  return out;
}

vtkSmartPointer<vtkPolyData> readModel(const std::string& name, int& exitCode)
{
  const std::string path = modelPath(name);
  if (path.empty())
  {
    exitCode = SKIPPED;
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> surface = readSurface(path);
  exitCode = surface ? EXIT_SUCCESS : EXIT_FAILURE;
  return surface;
}

std::string outputDir()
{
  return HEXSHELL_TEST_OUTPUT_DIR;
}

bool checkRange(const std::string& what, double v, double lo, double hi)
{
  if (!(v >= lo && v <= hi))
  {
    std::cout << "FAIL: " << what << " = " << v << ", expected in [" << lo << ", " << hi << "]\n";
    return false;
  }
  return true;
}

bool checkNear(const std::string& what, double v, double expected, double tol)
{
  if (!(std::fabs(v - expected) <= tol))
  {
    std::cout << "FAIL: " << what << " = " << v << ", expected " << expected << " +- " << tol << "\n";
    return false;
  }
  return true;
}

bool check(const std::string& what, bool cond)
{
  if (!cond)
  {
    std::cout << "FAIL: " << what << "\n";
  }
  return cond;
}
}
