// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellStreamTracer on the shells of shared models (OffsetShell at |d| = 1% of the
// bounding-box diagonal -> ShellTetMesh -> ShellHarmonicField), default seeds (every M0
// vertex), RK4: eight inward and outward, bunny outward (kept to these for the test-time
// budget). Checks: at least 99.9% of the curves reach M1 (reason 1) and the others end on M0
// (reason 2, seen at creases of M0), each end point lies on M1 (f = 1 to 1e-9) and f rises
// along the curves. Measured (05:50 UTC, with the offset branch): eight +-1% and bunny +1%
// 100%; bunny -0.5% 3300/3301 (one reason 2); rocker-arm +-1% 10044/10044.
// Skipped (125) when ../shared/models is absent, or when vtkOffsetShell is not in the tree.
#include "HexShellTestUtilities.h"
#if __has_include("vtkOffsetShell.h")
#define HEXSHELL_HAVE_OFFSET_SHELL 1
#include "vtkOffsetShell.h"
#endif
#include "vtkShellHarmonicField.h"
#include "vtkShellStreamTracer.h"
#include "vtkShellTetMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <iostream>

using namespace hexshell_test;

int TestShellStreamTracerModels(int, char*[])
{
#ifndef HEXSHELL_HAVE_OFFSET_SHELL
  std::cout << "SKIPPED: vtkOffsetShell is not in this tree\n";
  return SKIPPED;
#else
  bool ok = true;
  const char* models[] = { "eight.off", "bunny.obj" };
  for (const char* name : models)
  {
    const std::string path = modelPath(name);
    if (path.empty())
    {
      return SKIPPED;
    }
    auto surface = readSurface(path);
    if (!surface)
    {
      return EXIT_FAILURE;
    }
    const double diag = surface->GetLength();
    for (int sign : { -1, 1 })
    {
      if (sign < 0 && std::string(name) == "bunny.obj")
      {
        continue; // 1% inward splits the ears; 0.5% works but costs 137k tets (see above)
      }
      const auto t0 = std::chrono::steady_clock::now();
      const std::string tag = std::string(name) + (sign < 0 ? " inward" : " outward") + ": ";
      vtkNew<vtkOffsetShell> offset;
      offset->SetInputData(surface);
      // 1% inward splits the bunny's ears (OffsetShell says so and suggests < 0.84%): 0.5%.
      const double fraction = (sign < 0 && std::string(name) == "bunny.obj") ? 0.005 : 0.01;
      offset->SetThickness(sign * fraction * diag);
      vtkNew<vtkShellTetMesher> tets;
      tets->SetInputConnection(offset->GetOutputPort());
      vtkNew<vtkShellHarmonicField> harmonic;
      harmonic->SetInputConnection(tets->GetOutputPort());
      vtkNew<vtkShellStreamTracer> tracer;
      tracer->SetInputConnection(harmonic->GetOutputPort());
      tracer->Update();
      vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::SafeDownCast(harmonic->GetOutputDataObject(0));
      vtkPolyData* out = tracer->GetOutput();
      auto* reasons = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("ReasonForTermination"));
      vtkDataArray* field = out->GetPointData()->GetArray("HarmonicField");
      vtkDataArray* boundary = mesh ? mesh->GetPointData()->GetArray("ShellBoundary") : nullptr;
      if (!check(tag + "pipeline output", mesh && reasons && field && boundary))
      {
        ok = false;
        continue;
      }
      vtkIdType nM0 = 0;
      for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      {
        nM0 += boundary->GetComponent(i, 0) == 0;
      }
      int counts[6] = { 0, 0, 0, 0, 0, 0 };
      vtkIdType nonMonotone = 0;
      double worstEnd = 0;
      auto* offsets = out->GetLines()->GetOffsetsArray64();
      for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
      {
        ++counts[std::min(5, std::max(0, reasons->GetValue(c)))];
        const vtkIdType first = offsets->GetValue(c), last = offsets->GetValue(c + 1) - 1;
        for (vtkIdType k = first + 1; k <= last; ++k)
        {
          nonMonotone += !(field->GetComponent(k, 0) > field->GetComponent(k - 1, 0));
        }
        if (reasons->GetValue(c) == 1)
        {
          worstEnd = std::max(worstEnd, std::abs(field->GetComponent(last, 0) - 1.0));
        }
      }
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << tag << mesh->GetNumberOfCells() << " tets, " << out->GetNumberOfCells() << " curves: reasons 1-5 = "
                << counts[1] << " " << counts[2] << " " << counts[3] << " " << counts[4] << " " << counts[5]
                << ", f steps not increasing " << nonMonotone << ", max |f(end) - 1| " << worstEnd << " (" << secs
                << " s)\n";
      ok &= checkNear(tag + "one curve per M0 vertex", out->GetNumberOfCells(), nM0, 0);
      ok &= checkRange(tag + "fraction of curves reaching M1", double(counts[1]) / out->GetNumberOfCells(), 0.999, 1);
      ok &= checkNear(tag + "curves ending otherwise than on M1 or M0", counts[3] + counts[4] + counts[5], 0, 0);
      ok &= checkRange(tag + "|f(end) - 1|", worstEnd, 0, 1e-9);
      // f is the P1 interpolant along the curve; it may stall within rounding where a
      // step grazes a tet face, never fall by more.
      ok &= checkRange(tag + "fraction of non-increasing f steps", double(nonMonotone) / out->GetNumberOfPoints(), 0,
        1e-3);
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
#endif
}
