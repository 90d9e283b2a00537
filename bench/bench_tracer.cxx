// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Tracing benchmark on the paper's Fig. 5 case at about 1M tets: the shell between concentric
// spheres of radii 1 (M0) and 0.5 (M1), f(r) = (1/r - 1)/(1/0.5 - 1) at the vertices, P1
// gradients per tet, volume-weighted vertex gradients. 20,000 seeds on M0 (points inside M0
// triangles) are traced with hexshell::ShellTracer (vtkSMPTools over the seeds) and, as the
// peer in the same run, with vtkStreamTracer (RK4, the vertex gradient as a point-data
// vector, the same seeds and step in cell-length units). For each: wall time, curves that
// reach M1, angle between a curve's end point and its seed's radial direction, distance of
// the end point to the sphere r = 0.5.
//   bench_tracer [seeds=20000] [outerLevel=6] [innerLevel=5] [maxTetVolume=8e-6]   (about 943k tets)
#include "../Testing/Cxx/HexShellSphereShellGrid.h"
#include "tracing/ShellTracer.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamTracer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdlib.h>
#include <time.h>
#include <vector>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Processor time of the whole process (all threads): what the work costs, whatever the load.
double cpuNow()
{
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Row
{
  std::string method;
  double seconds = 0, cpuSeconds = 0;
  std::size_t curves = 0, reached = 0, points = 0;
  double maxAngle = 0, meanAngle = 0, maxRadiusError = 0;
};

void printRow(const Row& r)
{
  std::printf("| %-38s | %9.3f | %8.3f | %6zu | %7zu | %9zu | %9.4f | %10.5f | %10.2e |\n", r.method.c_str(), r.seconds, r.cpuSeconds,
    r.curves, r.reached, r.points, r.maxAngle, r.meanAngle, r.maxRadiusError);
}

// Angles and radius errors of curves given by (seed, end) pairs.
void measure(Row& row, const std::vector<double>& seeds, const std::vector<double>& ends, const std::vector<char>& reached)
{
  double sum = 0;
  for (std::size_t i = 0; i < reached.size(); ++i)
  {
    if (!reached[i])
    {
      continue;
    }
    ++row.reached;
    const double a = radialAngleDegrees(&seeds[3 * i], &ends[3 * i]);
    row.maxAngle = std::max(row.maxAngle, a);
    sum += a;
    const double* e = &ends[3 * i];
    row.maxRadiusError = std::max(row.maxRadiusError, std::abs(std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) - 0.5));
  }
  row.meanAngle = row.reached ? sum / row.reached : 0;
}

void printHeader()
{
  std::printf("| %-38s | %9s | %8s | %6s | %7s | %9s | %9s | %10s | %10s |\n", "method", "wall (s)", "cpu (s)", "curves",
    "reach M1", "points", "max angle", "mean angle", "max |r|-0.5");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|%s|%s|\n", std::string(40, '-').c_str(), std::string(11, '-').c_str(),
    std::string(10, '-').c_str(), std::string(8, '-').c_str(), std::string(9, '-').c_str(),
    std::string(11, '-').c_str(), std::string(11, '-').c_str(), std::string(12, '-').c_str(),
    std::string(12, '-').c_str());
}

// Seeds: random points inside M0 triangles (fixed seed), with their triangle as hint.
struct Seeds
{
  std::vector<double> points;
  std::vector<StartHint> hints;
  int count() const { return static_cast<int>(hints.size()); }
};

Seeds m0Seeds(const SphereShell& s, int nSeeds)
{
  Seeds seeds;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  seeds.points.resize(3 * nSeeds);
  seeds.hints.resize(nSeeds);
  for (int i = 0; i < nSeeds; ++i)
  {
    const auto& tri = s.outerTriangles[rng() % s.outerTriangles.size()];
    double a = u(rng), b = u(rng);
    if (a + b > 1)
    {
      a = 1 - a;
      b = 1 - b;
    }
    for (int c = 0; c < 3; ++c)
    {
      seeds.points[3 * i + c] =
        (1 - a - b) * s.points[3 * tri[0] + c] + a * s.points[3 * tri[1] + c] + b * s.points[3 * tri[2] + c];
    }
    seeds.hints[i] = StartHint::triangle(tri[0], tri[1], tri[2]);
  }
  return seeds;
}

// ShellTracer::trace from every seed (vtkSMPTools over the seeds).
Row traceRow(const ShellTracer& tracer, const Seeds& seeds, const char* name, const TraceParams& prm)
{
  const int nSeeds = seeds.count();
  std::vector<TracedCurve> curves(nSeeds);
  const double t = now(), tc = cpuNow();
  vtkSMPTools::For(0, nSeeds, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      curves[i] = tracer.trace(&seeds.points[3 * i], seeds.hints[i], prm);
    }
  });
  Row row;
  row.method = name;
  row.seconds = now() - t;
  row.cpuSeconds = cpuNow() - tc;
  row.curves = curves.size();
  std::vector<double> ends(3 * nSeeds);
  std::vector<char> reached(nSeeds);
  for (int i = 0; i < nSeeds; ++i)
  {
    row.points += curves[i].field.size();
    reached[i] = curves[i].reason == Termination::ReachedM1;
    std::copy(curves[i].points.end() - 3, curves[i].points.end(), &ends[3 * i]);
  }
  measure(row, seeds.points, ends, reached);
  return row;
}

// levelPoints, as the hex sweep calls it (L = 3: levels 0, 1/3, 2/3, 1).
Row levelPointsRow(const ShellTracer& tracer, const Seeds& seeds)
{
  const int nSeeds = seeds.count();
  const double levels[4] = { 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0 };
  std::vector<double> out(12 * static_cast<std::size_t>(nSeeds));
  std::vector<LevelStatus> st(4 * static_cast<std::size_t>(nSeeds));
  std::vector<Termination> reason(nSeeds);
  TraceParams prm;
  prm.stepLength = 0.5;
  const double t = now(), tc = cpuNow();
  vtkSMPTools::For(0, nSeeds, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      reason[i] = tracer.levelPoints(&seeds.points[3 * i], seeds.hints[i], levels, 4, &out[12 * i], &st[4 * i], prm);
    }
  });
  Row row;
  row.method = "ShellTracer::levelPoints RK4 0.5, L=3";
  row.seconds = now() - t;
  row.cpuSeconds = cpuNow() - tc;
  row.curves = nSeeds;
  row.points = 4 * nSeeds;
  std::vector<double> ends(3 * nSeeds);
  std::vector<char> reached(nSeeds);
  for (int i = 0; i < nSeeds; ++i)
  {
    reached[i] = reason[i] == Termination::ReachedM1 && st[4 * i + 3] == LevelStatus::Ok;
    std::copy(&out[12 * i + 9], &out[12 * i + 12], &ends[3 * i]);
  }
  measure(row, seeds.points, ends, reached);
  return row;
}

// The peer: vtkStreamTracer (RK4, step 0.5 in cell lengths) on the same field (the vertex
// gradient as point-data vectors) and seeds.
Row peerRow(const SphereShell& s, const Seeds& seeds)
{
  const int nSeeds = seeds.count();
  auto ug = sphereShellGrid(s);
  ug->GetPointData()->SetActiveVectors("HarmonicGradient");
  vtkNew<vtkPolyData> seedPd;
  vtkNew<vtkPoints> sp;
  sp->SetDataTypeToDouble();
  sp->SetNumberOfPoints(nSeeds);
  for (int i = 0; i < nSeeds; ++i)
  {
    sp->SetPoint(i, &seeds.points[3 * i]);
  }
  seedPd->SetPoints(sp);
  vtkNew<vtkStreamTracer> st;
  st->SetInputData(ug);
  st->SetSourceData(seedPd);
  st->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "HarmonicGradient");
  st->SetIntegratorTypeToRungeKutta4();
  st->SetIntegrationDirectionToForward();
  st->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
  st->SetInitialIntegrationStep(0.5);
  st->SetMaximumPropagation(10.0);
  st->SetMaximumNumberOfSteps(2000);
  st->SetTerminalSpeed(1e-12);
  st->SetComputeVorticity(false);
  const double t = now(), tc = cpuNow();
  st->Update();
  Row row;
  row.method = "vtkStreamTracer RK4, step 0.5 cell";
  row.seconds = now() - t;
  row.cpuSeconds = cpuNow() - tc;
  vtkPolyData* out = st->GetOutput();
  row.curves = out->GetNumberOfCells();
  row.points = out->GetNumberOfPoints();
  // Map each streamline back to its seed by its first point.
  vtkDataArray* seedIds = out->GetCellData()->GetArray("SeedIds");
  vtkDataArray* reasons = out->GetCellData()->GetArray("ReasonForTermination");
  std::vector<double> ends(3 * nSeeds, 0.0);
  std::vector<char> reached(nSeeds, 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    const vtkIdType seed = seedIds ? static_cast<vtkIdType>(seedIds->GetComponent(c, 0)) : c;
    if (ids->GetNumberOfIds() < 2 || seed < 0 || seed >= nSeeds)
    {
      continue;
    }
    double e[3];
    out->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), e);
    std::copy(e, e + 3, &ends[3 * seed]);
    // vtkStreamTracer stops at its last point inside the mesh (a step or less before the
    // boundary): count it as reaching M1 when it left the domain on M1's side.
    const bool outOfDomain = !reasons || reasons->GetComponent(c, 0) == vtkStreamTracer::OUT_OF_DOMAIN;
    reached[seed] = outOfDomain && std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) < 0.75;
  }
  measure(row, seeds.points, ends, reached);
  return row;
}
}

int main(int argc, char* argv[])
{
  const int nSeeds = argc > 1 ? std::atoi(argv[1]) : 20000;
  const int outerLevel = argc > 2 ? std::atoi(argv[2]) : 6;
  const int innerLevel = argc > 3 ? std::atoi(argv[3]) : 5;
  const double maxVolume = argc > 4 ? std::atof(argv[4]) : 8e-6;

  // Debian's ParaView builds VTK with the Sequential SMP back-end as default: ask for
  // std::thread unless the user chose one (VTK_SMP_BACKEND_IN_USE).
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  double load[3] = { 0, 0, 0 };
  getloadavg(load, 3);
  std::printf("load average before the run: %.2f (wall times below are shared with other processes)\n", load[0]);

  double t = now();
  SphereShell s;
  std::string why;
  if (!makeSphereShell(outerLevel, innerLevel, maxVolume, s, 1.5, &why))
  {
    std::fprintf(stderr, "sphere shell failed: %s\n", why.c_str());
    return 1;
  }
  const double meshTime = now() - t;
  std::printf("sphere shell: %lld points, %lld tets (TetGen %.1f s); %d threads (%s)\n",
    static_cast<long long>(s.numberOfPoints()), static_cast<long long>(s.numberOfTets()), meshTime,
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  const Seeds seeds = m0Seeds(s, nSeeds);

  ShellTracer tracer;
  TracerMesh m{ s.points.data(), s.numberOfPoints(), s.tets.data(), s.numberOfTets(), s.field.data(),
    s.vertexGradient.data(), s.cellGradient.data(), s.boundary.data() };
  t = now();
  const double tc = cpuNow();
  const Result br = tracer.build(m);
  const double buildTime = now() - t, buildCpu = cpuNow() - tc;
  if (!br.ok())
  {
    std::fprintf(stderr, "build failed: %s\n", br.message.c_str());
    return 1;
  }
  std::printf("ShellTracer::build (copy + adjacency, once per mesh, serial): %.3f s wall, %.3f s cpu\n\n", buildTime,
    buildCpu);
  printHeader();

  // Warm-up (page faults, caches): one untimed pass over the seeds.
  traceRow(tracer, seeds, "warm-up", TraceParams());

  struct Config
  {
    const char* name;
    TracerIntegrator integrator;
    double step;
  };
  const Config configs[] = { { "ShellTracer RK4, step 0.5", TracerIntegrator::RK4, 0.5 },
    { "ShellTracer RK4, step 0.2", TracerIntegrator::RK4, 0.2 },
    { "ShellTracer RK4, step 1.0", TracerIntegrator::RK4, 1.0 },
    { "ShellTracer Euler, step 0.5", TracerIntegrator::Euler, 0.5 },
    { "ShellTracer Euler, step 0.2", TracerIntegrator::Euler, 0.2 },
    { "ShellTracer constant per tet", TracerIntegrator::ConstantPerTet, 0.5 } };
  Row ourRK4;
  for (const Config& c : configs)
  {
    TraceParams prm;
    prm.integrator = c.integrator;
    prm.stepLength = c.step;
    const Row row = traceRow(tracer, seeds, c.name, prm);
    printRow(row);
    if (c.integrator == TracerIntegrator::RK4 && c.step == 0.5)
    {
      ourRK4 = row;
    }
  }
  printRow(levelPointsRow(tracer, seeds));
  const Row peer = peerRow(s, seeds);
  printRow(peer);
  std::printf("\nShellTracer RK4 (step 0.5) is %.1fx faster than vtkStreamTracer on the same seeds, field and step.\n",
    peer.seconds / ourRK4.seconds);
  std::printf("(in processor time: %.1fx)\n", peer.cpuSeconds / ourRK4.cpuSeconds);
  std::printf("Angle: between the end point and the seed's radial direction (degrees); the exact curves are radial.\n"
              "max |r|-0.5: distance of the end point to the sphere r = 0.5 (the faceted M1 lies inside it by up to "
              "the triangles' sagitta).\n");
  return 0;
}
