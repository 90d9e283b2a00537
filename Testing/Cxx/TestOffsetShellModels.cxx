// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkOffsetShell on shared models at |d| = 1% of the bounding-box diagonal, with the default
// sampling: eight (genus 2) and fertility (genus 4) at both signs, the bunny (genus 0)
// outward, the moai (genus 0, inward-facing) inward. Issue 2's targets: every M1 vertex within
// 10% of |d| of the exact offset distance, mean deviation under 2%; M1 closed, manifold, of
// M0's genus, facing outward, disjoint from M0 (no vertex, edge midpoint or centroid of M1
// closer than 0.5 |d| to M0, measured with an independent VTK locator). moai.obj faces inward:
// M0 must come out reoriented (positive volume), and d < 0 must still put M1 inside the solid
// (a sign turned by the reorientation would put it outside). The bunny's exact inward offset
// at 1% splits (its ears are thinner than 2|d|: 4 components at spacings |d|/2 and |d|/3):
// there the filter must refuse, name the topology change and give a safe thickness.
// Kept short for the test-time budget: it took 110-170 s on the loaded machine (27 s CPU) with
// rocker-arm, eight, kitten and moai at both signs and the bunny outward, refused inward and
// then inward at 0.7%; now about 13 s CPU. Dropped: rocker-arm and kitten (genus 1; the genus
// check is the fertility's and the eight's, genus-1 offsets of sharp shapes are in
// TestOffsetShellSharp; measured max / mean deviation in % of |d|: rocker-arm 8.5e-6 / 7.8e-8
// inward, 9.7e-6 / 5.6e-8 outward, kitten 7.9e-6 / 3.4e-8 and 9.4e-6 / 3.3e-8, 1.8-2.1 s CPU
// each), the moai outward (9.8e-6 / 1.7e-8, 2.4 s CPU; the inward run already tells whether
// the reorientation kept the sign's meaning) and the bunny inward at 0.7% after the refusal
// (6.9e-6 / 1.1e-7, 2.2 s CPU; a refusal naming the largest safe thickness is also checked on
// a torus in TestOffsetShellBadInput). bench/bench_offset measures any model.
#include "HexShellTestUtilities.h"
#include "OffsetShellTestTools.h"
#include "common/SurfaceCheck.h"
#include "vtkOffsetShell.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTimerLog.h"

#include <cstdio>
#include <ctime>
#include <iostream>

using namespace hexshell_test;

int TestOffsetShellModels(int, char*[])
{
  struct Model
  {
    const char* file;
    int genus;
    bool inwardSplits; // the exact offset at -1% of the diagonal is not of M0's topology: only
                       // the refusal is checked inward
    bool outward;      // check the outward offset too
  };
  const Model models[] = { { "bunny.obj", 0, true, true }, { "fertility.off", 4, false, true },
    { "eight.off", 2, false, true }, { "moai.obj", 0, false, false } };
  bool ok = true;
  int run = 0;
  std::printf("%-18s %6s %8s %8s %9s %9s %8s %8s %8s\n", "model", "sign", "|d|", "M0 tris",
    "M1 tris", "max dev%", "mean %", "time s", "CPU s");
  for (const Model& m : models)
  {
    const std::string path = modelPath(m.file);
    if (path.empty())
    {
      continue;
    }
    auto in = readSurface(path);
    if (!in)
    {
      ok = false;
      continue;
    }
    ++run;
    double b[6];
    in->GetBounds(b);
    const double diag =
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    for (const int sign : { -1, 1 })
    {
      if (sign > 0 && !m.outward)
      {
        continue;
      }
      double d = sign * 0.01 * diag;
      const std::string tag = std::string(m.file) + (sign < 0 ? " inward: " : " outward: ");
      if (sign < 0 && m.inwardSplits)
      {
        vtkNew<vtkOffsetShell> bad;
        vtkNew<offset_test::ErrorCatcher> errors;
        bad->AddObserver(vtkCommand::ErrorEvent, errors);
        bad->SetInputData(in);
        bad->SetThickness(d);
        bad->SetThicknessUnitsToModelUnits();
        bad->SetAdaptiveThickness(false);
        vtkNew<vtkTimerLog> refusal;
        refusal->StartTimer();
        const std::clock_t c0 = std::clock();
        bad->Update();
        refusal->StopTimer();
        std::printf("%s1%% refused in %.2f s (%.2f s CPU)\n", tag.c_str(), refusal->GetElapsedTime(),
          double(std::clock() - c0) / CLOCKS_PER_SEC);
        ok &= check(tag + "1% refused: " + errors->Text,
          errors->Count == 1 && bad->GetOutput()->GetNumberOfCells() == 0 &&
            errors->Text.find("components") != std::string::npos &&
            errors->Text.find("largest safe thickness") != std::string::npos);
        continue;
      }
      vtkNew<vtkOffsetShell> f;
      f->SetInputData(in);
      f->SetThickness(d);
      f->SetThicknessUnitsToModelUnits();
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      const std::clock_t c1 = std::clock();
      f->Update();
      timer->StopTimer();
      const double cpu = double(std::clock() - c1) / CLOCKS_PER_SEC;
      vtkPolyData* out = f->GetOutput();
      offset_test::Split s;
      if (!check(tag + "output with ShellBoundary", offset_test::split(out, s) && !s.m1.empty()))
      {
        ok = false;
        continue;
      }
      ok &= checkNear(tag + "M0 triangles", double(s.m0.size()), double(in->GetNumberOfPolys()), 0);
      const hexshell::SurfaceReport r0 = hexshell::analyzeSurface(s.xyz0, s.m0c);
      const hexshell::SurfaceReport r1 = hexshell::analyzeSurface(s.xyz1, s.m1c);
      ok &= check(tag + "M0 faces outward", r0.signedVolume > 0);
      ok &= check(tag + "M1 closed manifold: " + r1.describeProblems(), r1.isValidClosedSurface());
      ok &= checkNear(tag + "M1 genus", r1.genus, m.genus, 0);
      ok &= check(tag + "M1 faces outward", r1.signedVolume > 0);
      // Nesting: inward M1 encloses less volume than M0, outward more.
      ok &= check(tag + "M1 volume on the right side", sign < 0 ? r1.signedVolume < r0.signedVolume
                                                                : r1.signedVolume > r0.signedVolume);
      const offset_test::Deviation dev = offset_test::deviation(out, s, std::abs(d));
      ok &= checkRange(tag + "max deviation / |d|", dev.maxDev, 0, 0.10);
      ok &= checkRange(tag + "mean deviation / |d|", dev.meanDev, 0, 0.02);
      ok &= checkRange(tag + "min distance M1 to M0 / |d|", dev.minDist / std::abs(d), 0.5, 1.0 + 1e-6);
      std::printf("%-18s %6s %8.4g %8zu %9zu %9.3g %8.3g %8.2f %8.2f\n", m.file,
        sign < 0 ? "in" : "out", std::abs(d), s.m0.size(), s.m1c.size(), 100 * dev.maxDev,
        100 * dev.meanDev, timer->GetElapsedTime(), cpu);
    }
  }
  if (run == 0)
  {
    std::cout << "SKIPPED: no shared model found\n";
    return SKIPPED;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
