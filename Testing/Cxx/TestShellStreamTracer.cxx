// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkShellStreamTracer on the sphere shell (the paper's Fig. 5: radii 1 = M0 and 0.5 = M1,
// analytic f at the vertices): default seeds (every M0 vertex) all reach M1 with every
// Integrator, end points on M1 within 1e-9 of the diagonal, f rising along each curve, the
// largest angle to the radial direction under 0.5 degree for 1 and 2 and smaller for 2 than 0;
// the output is bit-for-bit the same with 1 and 2 threads; seeds outside the mesh get
// reason 3 on their own curves only; bad input gives an error and no output.
#include "HexShellSphereShellGrid.h"
#include "HexShellTestUtilities.h"
#include "vtkShellHarmonicField.h"
#include "vtkShellStreamTracer.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <iostream>

using namespace hexshell_test;

namespace
{
struct ErrorCatcher : public vtkCommand
{
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++errors;
    message = static_cast<const char*>(data);
  }
  int errors = 0;
  std::string message;
};

bool sameOutput(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (std::memcmp(p, q, sizeof(p)) != 0)
    {
      return false;
    }
    const double fa = a->GetPointData()->GetArray("HarmonicField")->GetComponent(i, 0);
    const double fb = b->GetPointData()->GetArray("HarmonicField")->GetComponent(i, 0);
    if (std::memcmp(&fa, &fb, sizeof(double)) != 0)
    {
      return false;
    }
  }
  for (const char* name : { "SeedId", "ReasonForTermination" })
  {
    for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
    {
      if (a->GetCellData()->GetArray(name)->GetComponent(c, 0) != b->GetCellData()->GetArray(name)->GetComponent(c, 0))
      {
        return false;
      }
    }
  }
  auto* oa = a->GetLines()->GetOffsetsArray64();
  auto* ob = b->GetLines()->GetOffsetsArray64();
  return oa && ob && oa->GetNumberOfTuples() == ob->GetNumberOfTuples() &&
    std::equal(oa->GetPointer(0), oa->GetPointer(0) + oa->GetNumberOfTuples(), ob->GetPointer(0));
}

// Default seeds (the M0 vertices), the three integrators: every curve reaches M1, ends on it,
// f rises along it, small angles to the radial direction.
bool checkIntegrators(const SphereShell& s, vtkUnstructuredGrid* grid, vtkIdType nM0)
{
  bool ok = true;
  const double diag = grid->GetLength();
  std::vector<double> centroids;
  for (const auto& t : s.innerTriangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      centroids.push_back((s.points[3 * t[0] + c] + s.points[3 * t[1] + c] + s.points[3 * t[2] + c]) / 3.0);
    }
  }

  double maxAngle[3] = { 0, 0, 0 };
  for (int integ = 0; integ < 3; ++integ)
  {
    vtkNew<vtkShellStreamTracer> tracer;
    tracer->SetInputData(grid);
    tracer->SetIntegrator(integ);
    tracer->SetStepLength(0.5); // the step the angle bounds were set with (default 0.2)
    tracer->Update();
    vtkPolyData* out = tracer->GetOutput();
    auto* reasons = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("ReasonForTermination"));
    auto* seedIds = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("SeedId"));
    auto* field = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("HarmonicField"));
    const std::string tag = "integrator " + std::to_string(integ) + ": ";
    ok &= check(tag + "output arrays", reasons && seedIds && field);
    if (!reasons || !seedIds || !field)
    {
      return false;
    }
    ok &= checkNear(tag + "curves", out->GetNumberOfCells(), nM0, 0);
    int reached = 0, nonMonotone = 0, wrongSeed = 0;
    double worstM1 = 0;
    const vtkIdType* offsets = out->GetLines()->GetOffsetsArray64()->GetPointer(0);
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      reached += reasons->GetValue(c) == 1;
      wrongSeed += seedIds->GetValue(c) != c; // M0 vertices are points 0..nM0-1, in order
      const vtkIdType first = offsets[c], last = offsets[c + 1] - 1;
      for (vtkIdType k = first + 1; k <= last; ++k)
      {
        nonMonotone += !(field->GetValue(k) > field->GetValue(k - 1));
      }
      double seed[3], end[3];
      out->GetPoint(first, seed);
      out->GetPoint(last, end);
      maxAngle[integ] = std::max(maxAngle[integ], radialAngleDegrees(seed, end));
      // Distance to the faceted M1: the nearest inner triangle (brute force is fine here).
      double best = 1e300;
      for (std::size_t t = 0; t < s.innerTriangles.size(); ++t)
      {
        const double* m = &centroids[3 * t];
        const double d2 = (end[0] - m[0]) * (end[0] - m[0]) + (end[1] - m[1]) * (end[1] - m[1]) +
          (end[2] - m[2]) * (end[2] - m[2]);
        if (d2 < 0.1 * 0.1) // inner edges are about 0.04 long
        {
          const auto& tri = s.innerTriangles[t];
          best = std::min(best,
            pointTriangleDistance(end, &s.points[3 * tri[0]], &s.points[3 * tri[1]], &s.points[3 * tri[2]]));
        }
      }
      worstM1 = std::max(worstM1, best);
    }
    std::cout << tag << reached << "/" << out->GetNumberOfCells() << " reached M1, " << out->GetNumberOfPoints()
              << " points, max angle " << maxAngle[integ] << " deg, max distance to M1 " << worstM1
              << ", non-increasing f steps " << nonMonotone << "\n";
    ok &= checkNear(tag + "curves reaching M1", reached, nM0, 0);
    ok &= checkNear(tag + "SeedId mismatches", wrongSeed, 0, 0);
    ok &= checkRange(tag + "end point distance to M1 / diagonal", worstM1 / diag, 0, 1e-9);
    ok &= checkNear(tag + "steps where f does not increase", nonMonotone, 0, 0);
  }
  ok &= checkRange("max angle Euler (deg)", maxAngle[1], 0, 0.5);
  ok &= checkRange("max angle RK4 (deg)", maxAngle[2], 0, 0.5);
  ok &= check("RK4 angle < constant-per-tet angle", maxAngle[2] < maxAngle[0]);
  return ok;
}

// The same shell through ShellHarmonicField (the FE solution instead of the analytic f).
bool checkHarmonicFilterField(const SphereShell& s, vtkIdType nM0)
{
  bool ok = true;
  {
    auto bare = sphereShellGrid(s, false);
    vtkNew<vtkIntArray> b;
    b->SetName("ShellBoundary");
    b->SetNumberOfTuples(s.numberOfPoints());
    for (vtkIdType i = 0; i < s.numberOfPoints(); ++i)
    {
      b->SetValue(i, s.boundary[i]);
    }
    bare->GetPointData()->AddArray(b);
    vtkNew<vtkShellHarmonicField> harmonic;
    harmonic->SetInputData(bare);
    vtkNew<vtkShellStreamTracer> tracer;
    tracer->SetInputConnection(harmonic->GetOutputPort());
    tracer->SetStepLength(0.5);
    tracer->Update();
    vtkPolyData* out = tracer->GetOutput();
    auto* reasons = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("ReasonForTermination"));
    int reached = 0;
    double worst = 0;
    if (reasons)
    {
      const auto* offsets = out->GetLines()->GetOffsetsArray64();
      for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
      {
        reached += reasons->GetValue(c) == 1;
        double seed[3], end[3];
        out->GetPoint(offsets->GetValue(c), seed);
        out->GetPoint(offsets->GetValue(c + 1) - 1, end);
        worst = std::max(worst, radialAngleDegrees(seed, end));
      }
    }
    std::cout << "ShellHarmonicField + RK4: " << reached << "/" << out->GetNumberOfCells() << " reached M1, max angle "
              << worst << " deg\n";
    ok &= checkNear("harmonic filter field: curves reaching M1", reached, nM0, 0);
    ok &= checkRange("harmonic filter field: max angle RK4 (deg)", worst, 0, 0.5);
  }
  return ok;
}

// Thread-count independence, with a seed input that mixes good and outside seeds.
bool checkSeedInputAndThreads(const SphereShell& s, vtkUnstructuredGrid* grid)
{
  bool ok = true;
  vtkNew<vtkPolyData> seeds;
  {
    vtkNew<vtkPoints> sp;
    for (int k = 0; k < 400; ++k)
    {
      const auto& t = s.outerTriangles[(static_cast<std::size_t>(k) * 7919) % s.outerTriangles.size()];
      double x[3];
      for (int c = 0; c < 3; ++c)
      {
        x[c] = (s.points[3 * t[0] + c] + s.points[3 * t[1] + c] + s.points[3 * t[2] + c]) / 3.0;
      }
      sp->InsertNextPoint(x);
      if (k % 100 == 0)
      {
        sp->InsertNextPoint(0.01 * k / 100.0, 0.0, 0.0); // in the hole
        sp->InsertNextPoint(2.0, 0.1 * k / 100.0, 0.0);  // outside M0
      }
      else if (k % 50 == 0)
      {
        sp->InsertNextPoint(0.0, 0.0, 0.75); // well inside the shell
      }
    }
    seeds->SetPoints(sp);
  }
  // Debian's ParaView defaults to the Sequential back-end: use std::thread for this check.
  const std::string previousBackend = vtkSMPTools::GetBackend();
  vtkSMPTools::SetBackend("STDThread");
  vtkSmartPointer<vtkPolyData> outs[2];
  for (int threads = 1; threads <= 2; ++threads)
  {
    vtkSMPTools::Initialize(threads);
    std::cout << "SMP back-end " << vtkSMPTools::GetBackend() << ", " << vtkSMPTools::GetEstimatedNumberOfThreads()
              << " threads\n";
    vtkNew<vtkShellStreamTracer> tracer;
    tracer->SetInputData(grid);
    tracer->SetInputData(1, seeds);
    tracer->Update();
    outs[threads - 1] = vtkSmartPointer<vtkPolyData>::New();
    outs[threads - 1]->DeepCopy(tracer->GetOutput());
  }
  vtkSMPTools::Initialize(0);
  vtkSMPTools::SetBackend(previousBackend.c_str());
  ok &= check("identical output with 1 and 2 threads", sameOutput(outs[0], outs[1]));
  {
    vtkPolyData* out = outs[1];
    auto* reasons = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("ReasonForTermination"));
    int reason1 = 0, reason3 = 0, other = 0, badOutside = 0;
    const vtkIdType* offsets = out->GetLines()->GetOffsetsArray64()->GetPointer(0);
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      double x[3];
      seeds->GetPoint(c, x);
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      const bool outside = r < 0.45 || r > 1.01;
      const int reason = reasons->GetValue(c);
      reason1 += reason == 1;
      reason3 += reason == 3;
      other += reason != 1 && reason != 3;
      if (outside != (reason == 3) || (outside && offsets[c + 1] - offsets[c] != 1))
      {
        ++badOutside;
      }
    }
    std::cout << "seed input: " << out->GetNumberOfCells() << " curves, " << reason1 << " reason 1, " << reason3
              << " reason 3, " << other << " other\n";
    ok &= checkNear("seeds: curves", out->GetNumberOfCells(), seeds->GetNumberOfPoints(), 0);
    ok &= checkNear("seeds outside: reason 3 (8 seeds)", reason3, 8, 0);
    ok &= checkNear("seeds: other reasons", other, 0, 0);
    ok &= checkNear("seeds: reason 3 exactly on the outside seeds, one point each", badOutside, 0, 0);
  }
  return ok;
}

// The XML defaults equal the C++ in-class defaults.
bool checkXmlDefaults()
{
  bool ok = true;
  {
    std::string source = HEXSHELL_DATA_DIR; // <source>/Data
    source = source.substr(0, source.rfind('/'));
    std::ifstream xml(source + "/Plugin/XML/ShellStreamlines.xml");
    ok &= check("XML file readable", xml.good());
    std::stringstream text;
    text << xml.rdbuf();
    const std::string x = text.str();
    auto xmlDefault = [&](const std::string& name) {
      const std::size_t at = x.find("name=\"" + name + "\"");
      const std::size_t d = x.find("default_values=\"", at);
      return at == std::string::npos || d == std::string::npos ? std::nan("") : std::atof(x.c_str() + d + 16);
    };
    vtkNew<vtkShellStreamTracer> fresh;
    ok &= checkNear("XML default Integrator", xmlDefault("Integrator"), fresh->GetIntegrator(), 0);
    ok &= checkNear("XML default StepLength", xmlDefault("StepLength"), fresh->GetStepLength(), 0);
    ok &= checkNear("XML default MaximumNumberOfSteps", xmlDefault("MaximumNumberOfSteps"),
      fresh->GetMaximumNumberOfSteps(), 0);
  }
  return ok;
}

// Bad input: no field arrays; cells that are not tets.
bool checkBadInput(const SphereShell& s)
{
  bool ok = true;
  {
    vtkNew<ErrorCatcher> catcher;
    vtkNew<vtkShellStreamTracer> tracer;
    tracer->AddObserver(vtkCommand::ErrorEvent, catcher);
    tracer->SetInputData(sphereShellGrid(s, false));
    tracer->Update();
    ok &= check("no arrays: error naming HarmonicField (" + catcher->message + ")",
      catcher->errors > 0 && catcher->message.find("HarmonicField") != std::string::npos);
    ok &= checkNear("no arrays: empty output", tracer->GetOutput()->GetNumberOfPoints(), 0, 0);

    auto mixed = sphereShellGrid(s);
    vtkIdType tri[3] = { 0, 1, 2 };
    mixed->InsertNextCell(VTK_TRIANGLE, 3, tri);
    vtkNew<ErrorCatcher> catcher2;
    vtkNew<vtkShellStreamTracer> tracer2;
    tracer2->AddObserver(vtkCommand::ErrorEvent, catcher2);
    tracer2->SetInputData(mixed);
    tracer2->Update();
    ok &= check("non-tet cell: error (" + catcher2->message + ")",
      catcher2->errors > 0 && catcher2->message.find("tetrahedra") != std::string::npos);
    ok &= checkNear("non-tet cell: empty output", tracer2->GetOutput()->GetNumberOfPoints(), 0, 0);
  }
  return ok;
}
}

int TestShellStreamTracer(int, char*[])
{
  SphereShell s;
  std::string why;
  if (!makeSphereShell(4, 4, 5e-5, s, 1.5, &why))
  {
    std::cerr << "FAIL: sphere shell: " << why << "\n";
    return EXIT_FAILURE;
  }
  auto grid = sphereShellGrid(s);
  const vtkIdType nM0 = static_cast<vtkIdType>(s.outerTriangles.size() / 2 + 2);
  bool ok = checkIntegrators(s, grid, nM0);
  ok &= checkHarmonicFilterField(s, nM0);
  ok &= checkSeedInputAndThreads(s, grid);
  ok &= checkXmlDefaults();
  ok &= checkBadInput(s);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
