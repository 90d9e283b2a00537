// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkPolycubeMap on generated shapes and the shared models: time, charts, corners, flipped
// triangles, distortion, valid or not. The peer in the same run is the plain nearest-normal
// labeling (NumberOfDeformationIterations = 0, no retries), the labeling most polycube methods
// start from.
//   bench_polycube [--compactness c] [--min-chart-area a] [--work-per-triangle w] [--checksum]
//                  [model ...]
//   (default: all models of the issue, default settings; --checksum: the default method only,
//   with a hash of PolycubeCoordinates and ChartLabel, to compare two builds bit for bit;
//   --work-per-triangle: the search's budget, MaximumWorkPerTriangle, 0 = no limit). Per row:
//   wall and processor time, and the work units the search spent per triangle (budget spent:
//   "stop").
#include "vtkHexShellShapeSource.h"
#include "vtkHexShellSurfaceReader.h"
#include "vtkPolycubeMap.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
double field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1;
}

// FNV-1a over the bytes of the point coordinates on P0 and the chart labels.
unsigned long long checksum(vtkPolyData* pd)
{
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* p, std::size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i)
    {
      h = (h ^ b[i]) * 1099511628211ULL;
    }
  };
  vtkDataArray* pc = pd->GetPointData()->GetArray("PolycubeCoordinates");
  vtkDataArray* labels = pd->GetCellData()->GetArray("ChartLabel");
  for (vtkIdType i = 0; pc && i < pc->GetNumberOfTuples(); ++i)
  {
    double x[3];
    pc->GetTuple(i, x);
    mix(x, sizeof(x));
  }
  for (vtkIdType i = 0; labels && i < labels->GetNumberOfTuples(); ++i)
  {
    const int l = static_cast<int>(labels->GetTuple1(i));
    mix(&l, sizeof(l));
  }
  return static_cast<unsigned long long>(h);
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
  double compactness = -1, minArea = -1, work = -1;
  bool hash = false;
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
    else if (a == "--work-per-triangle" && i + 1 < argc)
    {
      work = std::atof(argv[++i]);
    }
    else if (a == "--checksum")
    {
      hash = true;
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
  std::printf("%-28s %-9s %8s %6s %6s %7s %6s %6s %8s %8s %8s %8s %5s %9s\n", "model", "method",
    "tris", "charts", "corner", "flipped", "time", "cpu", "angMean", "angMax", "areaMean",
    "areaMax", "valid", "work/tri");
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
      if (hash && deform == 0)
      {
        continue;
      }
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
      if (work >= 0)
      {
        f->SetMaximumWorkPerTriangle(work);
      }
      if (!std::getenv("HEXSHELL_POLYCUBE_DEBUG"))
      {
        f->GlobalWarningDisplayOff();
      }
      vtkNew<vtkTimerLog> timer;
      const std::clock_t c0 = std::clock();
      timer->StartTimer();
      f->Update();
      timer->StopTimer();
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      vtkPolyData* o = f->GetOutput();
      const double tris = static_cast<double>(pd->GetNumberOfCells());
      std::printf("%-28s %-9s %8lld %6d %6d %7d %6.2f %6.2f %8.3f %8.3g %8.3f %8.3g %5s %8.0f%s\n",
        m.c_str(), deform ? "deform" : "normals", static_cast<long long>(tris),
        static_cast<int>(field(o, "NumberOfCharts")), static_cast<int>(field(o, "NumberOfCorners")),
        static_cast<int>(field(o, "FlippedTriangles")), timer->GetElapsedTime(), cpu,
        field(o, "AngleDistortionMean"), field(o, "AngleDistortionMax"),
        field(o, "AreaDistortionMean"), field(o, "AreaDistortionMax"),
        field(o, "PolycubeValid") == 1 ? "yes" : "no", field(o, "PolycubeWork") / tris,
        field(o, "PolycubeBudgetSpent") == 1 ? " stop" : "");
      if (hash)
      {
        std::printf("%-28s checksum %016llx lattice %.17g\n", m.c_str(), checksum(o),
          field(o, "PolycubeLatticeSpacing"));
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
