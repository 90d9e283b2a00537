// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkHexShellMesher's progress and abort, on the generated round torus (the tool's default
// model) at the default thickness (+1% of the diagonal):
// - progress never falls, starts at 0 and ends at 1, and its texts name the steps in the order
//   of their numbers (1 offset shell, 2 tet mesh, 3 harmonic field, 5 polycube map, 6 quad
//   mesh, 7 hex sweep);
// - an abort requested once the progress passes 10%, 40% or 70% stops the run: an empty
//   output, no error, the progress never falls, and no later step started (the time from the
//   request to the return is printed);
// - a zero thickness is an error that names it.
#include "HexShellTestUtilities.h"
#include "vtkHexShellMesher.h"
#include "vtkHexShellShapeSource.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
struct ProgressLog : public vtkCommand
{
  static ProgressLog* New() { return new ProgressLog; }
  void Execute(vtkObject* caller, unsigned long event, void* data) override
  {
    auto* alg = static_cast<vtkAlgorithm*>(caller);
    if (event == vtkCommand::ErrorEvent)
    {
      this->Errors.push_back(data ? static_cast<const char*>(data) : "");
      return;
    }
    this->Values.push_back(alg->GetProgress());
    const char* text = alg->GetProgressText();
    if (text && (this->Texts.empty() || this->Texts.back() != text))
    {
      this->Texts.emplace_back(text);
    }
    if (this->AbortAt >= 0 && alg->GetProgress() > this->AbortAt && !alg->GetAbortExecute())
    {
      this->TextAtAbort = text ? text : "";
      this->Requested = std::chrono::steady_clock::now();
      alg->SetAbortExecute(1);
    }
  }
  double AbortAt = -1;
  std::string TextAtAbort;
  std::chrono::steady_clock::time_point Requested{};
  std::vector<double> Values;
  std::vector<std::string> Texts;
  std::vector<std::string> Errors;
};

// The step number of a progress text "Step N: ...", or -1.
int stepOf(const std::string& text)
{
  return text.rfind("Step ", 0) == 0 && text.size() > 5 ? text[5] - '0' : -1;
}
}

int TestHexShellMesherProgress(int, char*[])
{
  bool ok = true;
  vtkNew<vtkHexShellShapeSource> torus;
  torus->SetShapeToTorus();
  torus->SetResolution(8);
  torus->Update();

  vtkNew<ProgressLog> log;
  vtkNew<vtkHexShellMesher> mesher;
  mesher->AddObserver(vtkCommand::ProgressEvent, log);
  mesher->SetInputData(torus->GetOutput());
  mesher->Update();
  ok &= check("a mesh", mesher->GetOutput()->GetNumberOfCells() > 0);
  bool monotone = true;
  for (std::size_t i = 1; i < log->Values.size(); ++i)
  {
    monotone &= log->Values[i] >= log->Values[i - 1];
  }
  ok &= check("progress never falls (" + std::to_string(log->Values.size()) + " events)", monotone);
  ok &= checkNear("progress starts at 0", log->Values.empty() ? -1 : log->Values.front(), 0, 0);
  ok &= checkNear("progress ends at 1", log->Values.empty() ? -1 : log->Values.back(), 1, 0);
  std::vector<int> steps;
  for (const std::string& t : log->Texts)
  {
    std::cout << "progress text: " << t << "\n";
    if (stepOf(t) > 0 && (steps.empty() || steps.back() != stepOf(t)))
    {
      steps.push_back(stepOf(t));
    }
  }
  ok &= check("the steps in the order of their numbers",
    steps == std::vector<int>{ 1, 2, 3, 5, 6, 7 });

  // Aborts once the progress passes 10% (the offset), 40% (the harmonic field) and 70% (the
  // sweep), on a coarser torus (a shorter test): an empty output, no error, no later step started. The time from
  // the request to the return is printed (not asserted: the machine's load decides it).
  vtkNew<vtkHexShellShapeSource> coarse;
  coarse->SetShapeToTorus();
  coarse->SetResolution(6);
  coarse->Update();
  for (const double at : { 0.10, 0.40, 0.70 })
  {
    vtkNew<ProgressLog> abortLog;
    abortLog->AbortAt = at;
    vtkNew<vtkHexShellMesher> aborted;
    aborted->AddObserver(vtkCommand::ProgressEvent, abortLog);
    aborted->AddObserver(vtkCommand::ErrorEvent, abortLog);
    aborted->SetInputData(coarse->GetOutput());
    aborted->Update();
    const auto returned = std::chrono::steady_clock::now();
    const std::string tag = "abort at " + std::to_string(at) + ": ";
    ok &= check(tag + "requested", abortLog->Requested != std::chrono::steady_clock::time_point{});
    std::cout << tag << "requested in '" << abortLog->TextAtAbort << "', returned after "
              << std::chrono::duration<double>(returned - abortLog->Requested).count() << " s\n";
    ok &= checkNear(tag + "empty output", aborted->GetOutput()->GetNumberOfCells(), 0, 0);
    ok &= checkNear(tag + "no error", static_cast<double>(abortLog->Errors.size()), 0, 0);
    bool monotone = true;
    for (std::size_t i = 1; i < abortLog->Values.size(); ++i)
    {
      monotone &= abortLog->Values[i] >= abortLog->Values[i - 1];
    }
    ok &= check(tag + "progress never falls", monotone);
    int last = 0;
    for (const std::string& t : abortLog->Texts)
    {
      last = std::max(last, stepOf(t));
    }
    ok &= check(tag + "no step after the one running at the abort started (last step " +
        std::to_string(last) + ")",
      last == stepOf(abortLog->TextAtAbort));
  }

  // A zero thickness is named.
  vtkNew<ProgressLog> zeroLog;
  vtkNew<vtkHexShellMesher> zero;
  zero->AddObserver(vtkCommand::ErrorEvent, zeroLog);
  zero->SetInputData(torus->GetOutput());
  zero->SetThickness(0);
  std::cout << "(an error expected next)\n";
  zero->Update();
  ok &= check("zero thickness: an error naming it",
    zero->GetOutput()->GetNumberOfCells() == 0 && !zeroLog->Errors.empty() &&
      zeroLog->Errors.back().find("Thickness is 0") != std::string::npos);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
