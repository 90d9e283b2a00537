// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOffsetShell timings on the bunny and the skull (or the models named on the command line)
// at +-1% of the bounding-box diagonal, beside the peer measured in the same run: VTK's
// vtkImplicitPolyDataDistance sampled with vtkSampleFunction on the same grid (same origin,
// spacing and dimensions as the filter's automatic grid: bounds padded by |d| (outward) + 3h,
// h = |d| / 2), which gives the signed distance on every voxel. The filter's time includes
// everything (checks of M0, narrow band, contour, projection, coarsening, checks of M1); the
// peer's only the distance field. Also printed: M1's triangles and its vertices' deviation
// from the exact offset (max / mean, % of |d|). TetGen's time belongs to bench_tetmesh.
// Also ReducedAreaFraction (share of M0's area where the adaptive thickness is below |d|).
//   bench_offset [--in|--out] [--no-peer] [model ...]      (default: bunny.obj skull.obj, both signs)
#include "vtkHexShellSurfaceReader.h"
#include "vtkOffsetShell.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  std::vector<std::string> models;
  std::vector<int> signs = { -1, 1 };
  bool peer = true;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--in" || a == "--out")
    {
      signs = { a == "--in" ? -1 : 1 };
    }
    else if (a == "--no-peer")
    {
      peer = false;
    }
    else
    {
      models.emplace_back(a);
    }
  }
  if (models.empty())
  {
    models = { "bunny.obj", "skull.obj" };
  }
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
  const std::string dir = env ? env : HEXSHELL_DEFAULT_MODELS_DIR;

  std::printf("%-12s %4s %9s %16s %9s %9s %10s %10s %7s %9s %9s %9s %8s\n", "model", "sign", "|d|",
    "grid", "voxels", "M0 tris", "offset s", "peer s", "peer/off", "M1 tris", "maxdev %", "meandev %", "reduced");
  for (const std::string& name : models)
  {
    const std::string path = name.find('/') == std::string::npos ? dir + "/" + name : name;
    vtkNew<vtkHexShellSurfaceReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* m0 = reader->GetOutput();
    if (m0->GetNumberOfCells() == 0)
    {
      std::printf("%-12s could not be read (%s)\n", name.c_str(), path.c_str());
      continue;
    }
    double b[6];
    m0->GetBounds(b);
    const double diag = std::sqrt(
      (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    for (const int sign : signs)
    {
      const double d = sign * 0.01 * diag;
      vtkNew<vtkOffsetShell> f;
      f->SetInputData(m0);
      f->SetThickness(d);
      f->SetThicknessUnitsToModelUnits();
      vtkNew<vtkTimerLog> t;
      t->StartTimer();
      f->Update();
      t->StopTimer();
      const double offsetSeconds = t->GetElapsedTime();
      vtkPolyData* out = f->GetOutput();
      vtkDataArray* hArr = out->GetFieldData()->GetArray("SampleSpacing");
      const double h = hArr ? hArr->GetTuple1(0) : 0.5 * std::abs(d);

      // The same grid as the filter's.
      const double pad = (d > 0 ? d : 0.0) + 3 * h;
      int dims[3];
      double bounds[6];
      for (int k = 0; k < 3; ++k)
      {
        dims[k] = static_cast<int>(std::ceil((b[2 * k + 1] - b[2 * k] + 2 * pad) / h)) + 1;
        bounds[2 * k] = b[2 * k] - pad;
        bounds[2 * k + 1] = bounds[2 * k] + (dims[k] - 1) * h;
      }
      const double voxels = double(dims[0]) * dims[1] * dims[2];
      double peerSeconds = 0.0;
      if (peer)
      {
        vtkNew<vtkTimerLog> tp;
        tp->StartTimer();
        vtkNew<vtkImplicitPolyDataDistance> dist;
        dist->SetInput(m0);
        vtkNew<vtkSampleFunction> sample;
        sample->SetImplicitFunction(dist);
        sample->SetSampleDimensions(dims);
        sample->SetModelBounds(bounds);
        sample->SetOutputScalarTypeToDouble();
        sample->ComputeNormalsOff();
        sample->Update();
        tp->StopTimer();
        peerSeconds = tp->GetElapsedTime();
      }

      char grid[64];
      std::snprintf(grid, sizeof(grid), "%dx%dx%d", dims[0], dims[1], dims[2]);
      if (out->GetNumberOfCells() == 0)
      {
        std::printf("%-12s %4s %9.4g %16s %9.3g %9lld %10.2f %10.2f %7.1f %9s %9s %9s %8s\n", name.c_str(),
          sign < 0 ? "in" : "out", std::abs(d), grid, voxels, (long long)m0->GetNumberOfPolys(),
          offsetSeconds, peerSeconds, peerSeconds / offsetSeconds, "error", "-", "-", "-");
        continue;
      }
      std::printf("%-12s %4s %9.4g %16s %9.3g %9lld %10.2f %10.2f %7.1f %9lld %9.2e %9.2e %8.3f\n", name.c_str(),
        sign < 0 ? "in" : "out", std::abs(d), grid, voxels, (long long)m0->GetNumberOfPolys(), offsetSeconds,
        peerSeconds, peerSeconds / offsetSeconds, (long long)f->GetNumberOfOffsetTriangles(),
        100 * f->GetMaximumDeviation(), 100 * f->GetMeanDeviation(), f->GetReducedAreaFraction());
      std::fflush(stdout);
    }
  }
  return EXIT_SUCCESS;
}
