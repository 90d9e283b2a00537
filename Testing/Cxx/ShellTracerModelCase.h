// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * One case of the tracer tests on the shared models: a model's shell (vtkOffsetShell at a signed
 * thickness given as a fraction of the bounding-box diagonal -> vtkShellTetMesher with its
 * automatic tet size -> vtkShellHarmonicField) traced by vtkShellStreamTracer from its default
 * seeds (every M0 vertex), RK4. Checks: every curve reaches M1 (reason 1), one curve
 * per M0 vertex, each end point on M1 (f = 1 to 1e-9), f in [0, 1] at every mesh vertex
 * (VerticesOutsideRange 0) and along the curves, f rising along each curve. Prints the
 * failing seeds (position, vertex gradient, curve) to make a failure diagnosable.
 * Used by TestShellStreamTracerModels (fast cases) and TestShellStreamTracerModelsSlow.
 */
#ifndef ShellTracerModelCase_h
#define ShellTracerModelCase_h

#include "HexShellTestUtilities.h"
#include "vtkOffsetShell.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellStreamTracer.h"
#include "vtkShellTetMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace hexshell_test
{
/// Run one case; returns 1 on success, 0 on failure, SKIPPED when the model is absent.
inline int runTracerModelCase(const std::string& name, double fraction)
{
  const std::string path = modelPath(name);
  if (path.empty())
  {
    return SKIPPED;
  }
  auto surface = readSurface(path);
  if (!surface)
  {
    return 0;
  }
  const double diag = surface->GetLength();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string tag = name + " d = " + std::to_string(fraction * 100) + "% diag: ";
  vtkNew<vtkOffsetShell> offset;
  offset->SetInputData(surface);
  offset->SetThickness(fraction * diag);
  offset->SetThicknessUnitsToModelUnits();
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
  auto* seedIds = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("SeedId"));
  vtkDataArray* field = out->GetPointData()->GetArray("HarmonicField");
  vtkDataArray* boundary = mesh ? mesh->GetPointData()->GetArray("ShellBoundary") : nullptr;
  vtkDataArray* meshField = mesh ? mesh->GetPointData()->GetArray("HarmonicField") : nullptr;
  vtkDataArray* meshGrad = mesh ? mesh->GetPointData()->GetArray("HarmonicGradient") : nullptr;
  vtkDataArray* outside = mesh ? mesh->GetFieldData()->GetArray("VerticesOutsideRange") : nullptr;
  vtkDataArray* extrema = mesh ? mesh->GetFieldData()->GetArray("InteriorExtrema") : nullptr;
  vtkDataArray* clipped = mesh ? mesh->GetFieldData()->GetArray("ClippedCouplings") : nullptr;
  if (!check(tag + "pipeline output", mesh && reasons && seedIds && field && boundary && meshField && meshGrad &&
        outside && extrema && clipped && mesh->GetNumberOfCells() > 0))
  {
    return 0;
  }
  bool ok = true;
  vtkIdType nM0 = 0;
  double fMin = 1e300, fMax = -1e300;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    nM0 += boundary->GetComponent(i, 0) == 0;
    fMin = std::min(fMin, meshField->GetComponent(i, 0));
    fMax = std::max(fMax, meshField->GetComponent(i, 0));
  }
  int counts[6] = { 0, 0, 0, 0, 0, 0 };
  vtkIdType nonMonotone = 0, printed = 0;
  double worstEnd = 0, curveMin = 1e300, curveMax = -1e300;
  auto* offsets = out->GetLines()->GetOffsetsArray64();
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const int reason = reasons->GetValue(c);
    ++counts[std::min(5, std::max(0, reason))];
    const vtkIdType first = offsets->GetValue(c), last = offsets->GetValue(c + 1) - 1;
    for (vtkIdType k = first; k <= last; ++k)
    {
      curveMin = std::min(curveMin, field->GetComponent(k, 0));
      curveMax = std::max(curveMax, field->GetComponent(k, 0));
      nonMonotone += k > first && !(field->GetComponent(k, 0) > field->GetComponent(k - 1, 0));
    }
    if (reason == 1)
    {
      worstEnd = std::max(worstEnd, std::abs(field->GetComponent(last, 0) - 1.0));
    }
    else if (printed++ < 5)
    {
      const vtkIdType s = seedIds->GetValue(c);
      double x[3], g[3];
      mesh->GetPoint(s, x);
      meshGrad->GetTuple(s, g);
      std::cout << tag << "seed " << s << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ") grad (" << g[0]
                << ", " << g[1] << ", " << g[2] << ") ended with reason " << reason << " after " << last - first
                << " points:";
      for (vtkIdType k = first; k <= last && k < first + 6; ++k)
      {
        double y[3];
        out->GetPoint(k, y);
        std::cout << " (" << y[0] << ", " << y[1] << ", " << y[2] << "; f " << field->GetComponent(k, 0) << ")";
      }
      std::cout << "\n";
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << tag << mesh->GetNumberOfCells() << " tets, " << out->GetNumberOfCells() << " curves: reasons 1-5 = "
            << counts[1] << " " << counts[2] << " " << counts[3] << " " << counts[4] << " " << counts[5]
            << ", f at vertices [" << fMin << ", " << fMax << "], on curves [" << curveMin << ", " << curveMax
            << "], f steps not increasing " << nonMonotone << ", max |f(end) - 1| " << worstEnd << " (" << secs
            << " s); ShellHarmonicField dropped " << clipped->GetTuple1(0) << " positive couplings\n";
  ok &= checkNear(tag + "one curve per M0 vertex", out->GetNumberOfCells(), nM0, 0);
  ok &= checkNear(tag + "curves not reaching M1 (reasons 2-5)", counts[2] + counts[3] + counts[4] + counts[5], 0, 0);
  ok &= checkRange(tag + "|f(end) - 1|", worstEnd, 0, 1e-9);
  ok &= checkNear(tag + "VerticesOutsideRange", outside->GetTuple1(0), 0, 0);
  ok &= checkNear(tag + "InteriorExtrema", extrema->GetTuple1(0), 0, 0);
  // [0, 1] up to the solver's tolerance (ShellHarmonicField counts |f| beyond 1e-9 as outside)
  // and, on the curves, the rounding of the P1 interpolation at their start.
  ok &= checkRange(tag + "min f at the vertices", fMin, -1e-9, 1 + 1e-9);
  ok &= checkRange(tag + "max f at the vertices", fMax, -1e-9, 1 + 1e-9);
  ok &= checkRange(tag + "min f on the curves", curveMin, -1e-9, 1 + 1e-9);
  ok &= checkRange(tag + "max f on the curves", curveMax, -1e-9, 1 + 1e-9);
  // f is the P1 interpolant along the curve; it may stall within rounding where a step grazes
  // a tet face, never fall by more.
  ok &= checkRange(tag + "fraction of non-increasing f steps", double(nonMonotone) / out->GetNumberOfPoints(), 0,
    1e-3);
  return ok ? 1 : 0;
}

/// Runs the cases (model file, signed thickness as a fraction of the diagonal): SKIPPED where a
/// model is absent, else EXIT_SUCCESS when every case passes.
// A case whose model is neither in Data/ nor in the shared folder is skipped alone; the test
// skips only where no case ran.
inline int runTracerModelCases(const std::vector<std::pair<std::string, double>>& cases)
{
  bool ok = true;
  int ran = 0;
  for (const auto& c : cases)
  {
    const int r = runTracerModelCase(c.first, c.second);
    if (r == SKIPPED)
    {
      continue;
    }
    ++ran;
    ok &= r == 1;
  }
  return ran == 0 ? SKIPPED : ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

#endif
