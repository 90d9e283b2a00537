// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeMap on generated shapes and the shared models: time, charts, corners, flipped
// triangles, distortion, valid or not. The peer in the same run is the plain nearest-normal
// labeling (NumberOfDeformationIterations = 0, no retries), the labeling most polycube methods
// start from.
//   bench_polycube [--compactness c] [--min-chart-area a] [model ...]
//   (default: all models of the issue, default settings)
#include "vtkHexShellShapeSource.h"
#include "vtkHexShellSurfaceReader.h"
#include "vtkPolycubeMap.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}

vtkSmartPointer<vtkPolyData> load(const std::string& name)
{
  if (name == "sphere" || name == "torus")
  {
    vtkNew<vtkHexShellShapeSource> src;
    src->SetShape(name == "sphere" ? 0 : 1);
    src->SetResolution(name == "sphere" ? 12 : 10);
    src->Update();
    return src->GetOutput();
  }
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
  const std::string dir = env ? env : HEXSHELL_DEFAULT_MODELS_DIR;
  vtkNew<vtkHexShellSurfaceReader> r;
  r->SetFileName((dir + "/" + name).c_str());
  r->Update();
  return r->GetOutput();
}
}

int main(int argc, char* argv[])
{
  std::vector<std::string> models;
  double compactness = -1, minArea = -1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--compactness" && i + 1 < argc)
    {
      compactness = std::atof(argv[++i]);
    }
    else if (a == "--min-chart-area" && i + 1 < argc)
    {
      minArea = std::atof(argv[++i]);
    }
    else
    {
      models.push_back(a);
    }
  }
  if (models.empty())
  {
    models = { "sphere", "torus", "cuboid_torus_with_step.stl", "eight.off", "bunny.obj",
      "rocker-arm.obj", "kitten.nf20k.off", "fandisk.obj", "blub_triangulated.obj", "bob_tri.obj",
      "moai.obj", "fertility.off", "armadillo.obj", "skull.obj" };
  }
  std::printf("%-28s %-9s %8s %6s %6s %7s %6s %8s %8s %8s %8s %5s\n", "model", "method", "tris",
    "charts", "corner", "flipped", "time", "angMean", "angMax", "areaMean", "areaMax", "valid");
  for (const auto& m : models)
  {
    vtkSmartPointer<vtkPolyData> pd = load(m);
    if (!pd || pd->GetNumberOfCells() == 0)
    {
      std::printf("%-28s could not be read\n", m.c_str());
      continue;
    }
    for (int deform : { 6, 0 })
    {
      vtkNew<vtkPolycubeMap> f;
      f->SetInputData(pd);
      f->SetNumberOfDeformationIterations(deform);
      if (deform == 0)
      {
        f->SetNumberOfRetries(0);
      }
      if (compactness >= 0)
      {
        f->SetCompactness(compactness);
      }
      if (minArea >= 0)
      {
        f->SetMinimumChartArea(minArea);
      }
      if (!std::getenv("HEXSHELL_POLYCUBE_DEBUG"))
      {
        f->GlobalWarningDisplayOff();
      }
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      f->Update();
      timer->StopTimer();
      vtkPolyData* o = f->GetOutput();
      std::printf("%-28s %-9s %8lld %6d %6d %7d %6.2f %8.3f %8.3g %8.3f %8.3g %5s\n", m.c_str(),
        deform ? "deform" : "normals", static_cast<long long>(pd->GetNumberOfCells()),
        static_cast<int>(field(o, "NumberOfCharts")), static_cast<int>(field(o, "NumberOfCorners")),
        static_cast<int>(field(o, "FlippedTriangles")), timer->GetElapsedTime(),
        field(o, "AngleDistortionMean"), field(o, "AngleDistortionMax"),
        field(o, "AreaDistortionMean"), field(o, "AreaDistortionMax"),
        field(o, "PolycubeValid") == 1 ? "yes" : "no");
      std::fflush(stdout);
    }
  }
  return 0;
}
