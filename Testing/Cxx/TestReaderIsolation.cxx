// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell::readIsolated, the child process that VTK's readers run in: a read that computes
// past its limit of 1 s of CPU time is stopped with an error that says so; one that waits
// 1.5 s in wall time (a busy machine) but computes little still returns its surface; one
// that waits without end is stopped by the wall-time backstop (10 times the limit); a crash
// is an error, not the end of the program.
#include "HexShellSurfaceFiles.h"
#include "HexShellTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <chrono>
#include <csignal>
#include <string>
#include <thread>

using namespace hexshell_test;

namespace
{
/// One triangle.
bool triangle(vtkPolyData* out, std::string&)
{
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  out->SetPoints(pts);
  out->SetPolys(polys);
  return true;
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

int TestReaderIsolation(int, char*[])
{
#if defined(__unix__) || defined(__APPLE__)
  bool ok = true;
  std::string why;
  vtkNew<vtkPolyData> out;

  const bool spun = hexshell::readIsolated(
    [](vtkPolyData*, std::string&) {
      volatile double x = 0;
      for (;;)
      {
        x = x + 1;
      }
      return false;
    },
    out, "'spin.stl'", 1, why);
  ok &= check("a read that computes without end is stopped: " + why,
    !spun && contains(why, "'spin.stl'") && contains(why, "within 1 s of CPU time"));

  why.clear();
  const bool slow = hexshell::readIsolated(
    [](vtkPolyData* pd, std::string& w) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      return triangle(pd, w);
    },
    out, "'slow.stl'", 1, why);
  ok &= check("a read that waits 1.5 s and computes little returns its surface: " + why,
    slow && out->GetNumberOfPoints() == 3 && out->GetNumberOfPolys() == 1);

  why.clear();
  const auto t0 = std::chrono::steady_clock::now();
  const bool waited = hexshell::readIsolated(
    [](vtkPolyData*, std::string&) {
      for (;;)
      {
        std::this_thread::sleep_for(std::chrono::seconds(1));
      }
      return false;
    },
    out, "'fifo.stl'", 0.3, why);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ok &= check("a read that waits without end is stopped after 10 x the limit: " + why,
    !waited && contains(why, "did not finish within 3 s") && wall < 30);

  why.clear();
  const bool crashed = hexshell::readIsolated(
    [](vtkPolyData*, std::string&) {
      std::raise(SIGSEGV);
      return false;
    },
    out, "'crash.stl'", 5, why);
  ok &= check("a crashing read is an error: " + why, !crashed && contains(why, "crashed ("));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
#else
  std::cout << "no fork() here: reads are not isolated\n";
  return 125;
#endif
}
