// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// bench_abort: how fast vtkHexShellMesher stops when asked to. One full run of a model first
// (its time T and the progress text over time), then one run per fraction f of T: a second
// thread sets AbortExecute at f T (as ParaView's abort button does, between progress events),
// and the row gives the step that was running then, the time from the request to the return
// of Update, and whether the output is empty. With --progress, f is a fraction of the progress
// instead, and the abort is set by the progress observer once the progress passes f. Prints the
// load average.
//
//   bench_abort [--percent P] [--fractions N] [--progress] [model]
//
// Defaults: P = 1 (d = +1% of the bounding-box diagonal), N = 10 (f = 0.05, 0.15, ... 0.95),
// model bunny.obj of HEXSHELL_MODELS_DIR. Selects the STDThread SMP back-end unless
// VTK_SMP_BACKEND_IN_USE is set.
#include "vtkHexShellMesher.h"
#include "vtkHexShellSurfaceReader.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

namespace
{
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// The progress text of the run, readable from the thread that aborts.
struct TextLog : public vtkCommand
{
  static TextLog* New() { return new TextLog; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    auto* alg = static_cast<vtkAlgorithm*>(caller);
    const char* t = alg->GetProgressText();
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Text = t ? t : this->Text;
    if (this->AbortAt >= 0 && alg->GetProgress() > this->AbortAt && !alg->GetAbortExecute())
    {
      this->TextAtAbort = this->Text;
      this->Requested = Clock::now();
      alg->SetAbortExecute(1);
    }
  }
  std::string Current()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Text;
  }
  std::mutex Mutex;
  std::string Text = "(start)";
  double AbortAt = -1; // a progress fraction (--progress)
  std::string TextAtAbort;
  Clock::time_point Requested{};
};

std::string loadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}
}

int main(int argc, char* argv[])
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  double percent = 1;
  int fractions = 10;
  bool byProgress = false;
  std::string model = "bunny.obj";
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--percent" && i + 1 < argc)
      percent = std::atof(argv[++i]);
    else if (a == "--fractions" && i + 1 < argc)
      fractions = std::max(1, std::atoi(argv[++i]));
    else if (a == "--progress")
      byProgress = true;
    else if (!a.empty() && a[0] != '-')
      model = a;
    else
    {
      std::cerr << "usage: bench_abort [--percent P] [--fractions N] [--progress] [model]\n";
      return EXIT_FAILURE;
    }
  }
  const char* env = std::getenv("HEXSHELL_MODELS_DIR");
  const std::string dir = env && *env ? env : HEXSHELL_DEFAULT_MODELS_DIR;
  const std::string path = model.find('/') == std::string::npos ? dir + "/" + model : model;
  vtkNew<vtkHexShellSurfaceReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
  {
    std::cerr << "bench_abort: cannot read " << path << "\n";
    return EXIT_FAILURE;
  }
  // abortAfter: seconds (or a progress fraction with --progress); < 0: no abort.
  auto run = [&](double abortAfter, std::string& step, double& latency) -> vtkIdType
  {
    vtkNew<TextLog> log;
    log->AbortAt = byProgress ? abortAfter : -1;
    abortAfter = byProgress ? -1 : abortAfter;
    vtkNew<vtkHexShellMesher> mesher;
    mesher->AddObserver(vtkCommand::ProgressEvent, log);
    mesher->SetInputData(reader->GetOutput());
    mesher->SetThickness(percent);
    std::atomic<bool> finished{ false };
    Clock::time_point requested{};
    std::thread watcher(
      [&]()
      {
        const Clock::time_point start = Clock::now();
        while (abortAfter >= 0 && !finished && seconds(start, Clock::now()) < abortAfter)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (abortAfter >= 0 && !finished)
        {
          step = log->Current();
          requested = Clock::now();
          mesher->SetAbortExecute(1);
        }
      });
    mesher->Update();
    const Clock::time_point done = Clock::now();
    finished = true;
    watcher.join();
    if (log->Requested != Clock::time_point{})
    {
      requested = log->Requested;
      step = log->TextAtAbort;
    }
    latency = requested == Clock::time_point{} ? -1 : seconds(requested, done);
    return mesher->GetOutput()->GetNumberOfCells();
  };
  std::cout << "load average at start: " << loadAverage() << "\n";
  std::string step;
  double latency = 0;
  const Clock::time_point t0 = Clock::now();
  const vtkIdType hexes = run(-1, step, latency);
  const double total = seconds(t0, Clock::now());
  std::cout << model << " d = +" << percent << "%: full run " << std::fixed
            << std::setprecision(2) << total << " s, " << hexes << " hexes\n\n"
            << "| abort at " << (byProgress ? "(progress)" : "(s)")
            << " | step running | request to return (s) | output cells |\n"
            << "|---:|---|---:|---:|\n";
  double worst = 0;
  for (int k = 0; k < fractions; ++k)
  {
    const double at = (byProgress ? 1.0 : total) * (k + 0.5) / fractions;
    step.clear();
    const vtkIdType cells = run(at, step, latency);
    std::cout << "| " << std::setprecision(2) << at << " | " << (step.empty() ? "(done)" : step)
              << " | " << std::setprecision(3) << latency << " | " << cells << " |\n";
    worst = std::max(worst, latency);
  }
  std::cout << "\nworst request-to-return: " << std::setprecision(3) << worst
            << " s; load average at end: " << loadAverage() << "\n";
  return EXIT_SUCCESS;
}
