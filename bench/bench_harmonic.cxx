// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// bench_harmonic: the harmonic-field solve (Core/HarmonicSolver, as vtkShellHarmonicField runs
// it) on TetGen shells of about 1M tets, every solver on the same matrix in the same run:
//   ConjugateGradientGaussSeidel (CG + symmetric Gauss-Seidel, serial sweeps; the rest of
//   the assembly threaded) -- the default; ConjugateGradient (Jacobi, threaded with
//   vtkSMPTools), with the hop-count warm start, and serial; Eigen's CG + IncompleteCholesky;
//   CHOLMOD; and the peer, Eigen's SimplicialLDLT.
// Cases: "thick", the paper's Fig. 5 shell between spheres of radii 1 and 0.5; "thin", radii 1
// and 0.95 (a shell like the method's targets: thickness small against the size). Both have the
// analytic field f(r) = (1/r - 1)/(1/r1 - 1), so the table also gives the largest vertex error.
//
// usage: bench_harmonic [--case thick|thin|both] [--tets N] [--no-ldlt] [--ldlt-max-unknowns K]
//                       [--quick] [--repeat R]   (--quick: the default solver only;
//                       --repeat: R interleaved rounds, each row its fastest round)
// The direct solvers (SimplicialLDLT, CHOLMOD) fill in heavily on 3D meshes (SimplicialLDLT
// takes over a minute on the thick shell of 300k tets), so they run only where the unknowns
// are at most K (default 150000: the 1M-tet thin shell, not the 1M-tet thick one; run
// --case thick --tets 200000 for the peers there); --no-ldlt skips them.
// Wall-clock times: on a shared machine print the load average (at the top) beside them.
#include "../Testing/Cxx/HexShellHarmonicTestMeshes.h"
#include "harmonic/HarmonicSolver.h"

#include "vtkSMPTools.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell_test;

namespace
{
struct Row
{
  std::string solver;
  hexshell::HarmonicResult r;
  double maxError = 0.0;
};

void smpFor(std::int64_t n, const hexshell::RangeBody& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&body](vtkIdType b, vtkIdType e) { body(static_cast<std::int64_t>(b), e); });
}

void runCase(const char* name, double innerRadius, int outerLevel, int innerLevel,
  std::int64_t targetTets, bool ldlt, std::int64_t ldltMax, bool quick, int repeat)
{
  const double pi = 3.14159265358979323846;
  const double volume = 4.0 / 3.0 * pi * (1.0 - innerRadius * innerRadius * innerRadius);
  // TetGen's -q1.4 tets average about 0.6 of the -a limit (measured).
  const double maxVolume = volume / (0.6 * static_cast<double>(targetTets));
  TetMesh mesh;
  std::string why;
  auto t0 = std::chrono::steady_clock::now();
  if (!sphereShell(outerLevel, innerLevel, innerRadius, maxVolume, 1.4, mesh, why))
  {
    std::cout << name << ": TetGen failed: " << why << "\n";
    return;
  }
  const double tetgenSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\n== %s shell: radii 1 and %g, %lld points, %lld tets (TetGen %.1f s) ==\n", name,
    innerRadius, static_cast<long long>(mesh.numberOfPoints()),
    static_cast<long long>(mesh.numberOfTets()), tetgenSeconds);

  struct Config
  {
    const char* label;
    hexshell::HarmonicSolverType type;
    bool threaded, warm;
  };
  std::vector<Config> configs = {
    { "CG symmetric Gauss-Seidel (default)", hexshell::HarmonicSolverType::ConjugateGradientGaussSeidel, true, false },
    { "CG Jacobi, vtkSMPTools", hexshell::HarmonicSolverType::ConjugateGradient, true, false },
    { "CG Jacobi, vtkSMPTools, warm start", hexshell::HarmonicSolverType::ConjugateGradient, true, true },
    { "CG Jacobi, serial", hexshell::HarmonicSolverType::ConjugateGradient, false, false },
    { "Eigen CG + IncompleteCholesky", hexshell::HarmonicSolverType::ConjugateGradientIncompleteCholesky, true, false },
    { "hypre PCG + BoomerAMG, serial (1st: MPI start)", hexshell::HarmonicSolverType::BoomerAMG, false, false },
    { "hypre PCG + BoomerAMG, serial", hexshell::HarmonicSolverType::BoomerAMG, false, false },
    { "CHOLMOD supernodal LLT", hexshell::HarmonicSolverType::Cholmod, true, false },
    { "Eigen SimplicialLDLT (peer)", hexshell::HarmonicSolverType::SimplicialLDLT, true, false },
  };
  if (quick)
  {
    configs.resize(1);
  }
  // Each round runs every solver once, so that the rounds interleave; a row keeps its fastest
  // round (assembly + solve): on a shared machine the minimum is the least disturbed figure.
  std::vector<Row> rows;
  std::vector<int> rowOfConfig(configs.size(), -1);
  for (int round = 0; round < repeat; ++round)
  for (std::size_t ci = 0; ci < configs.size(); ++ci)
  {
    const Config& c = configs[ci];
    if (!hexshell::harmonicSolverAvailable(c.type))
    {
      std::printf("  (%s: not in this build)\n", c.label);
      continue;
    }
    const bool direct = c.type == hexshell::HarmonicSolverType::SimplicialLDLT ||
      c.type == hexshell::HarmonicSolverType::Cholmod;
    if (direct && !rows.empty() &&
      (!ldlt || rows.front().r.numberOfUnknowns > ldltMax))
    {
      std::printf("  (%s skipped: %lld unknowns > --ldlt-max-unknowns %lld or --no-ldlt)\n",
        c.label, static_cast<long long>(rows.front().r.numberOfUnknowns),
        static_cast<long long>(ldlt ? ldltMax : 0));
      continue;
    }
    hexshell::HarmonicParams p;
    p.solver = c.type;
    p.warmStart = c.warm;
    p.tolerance = 1e-8;
    if (c.threaded)
    {
      p.parallelFor = smpFor;
    }
    std::fflush(stdout);
    Row row;
    row.solver = c.label;
    row.r = hexshell::solveHarmonicField(mesh.points.data(), mesh.numberOfPoints(),
      mesh.tets.data(), mesh.numberOfTets(), mesh.boundary.data(), p);
    if (!row.r.ok())
    {
      std::printf("  (%s failed: %s)\n", c.label, row.r.message.c_str());
    }
    for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
    {
      const double* x = &mesh.points[3 * i];
      const double rad = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      row.maxError =
        std::max(row.maxError, std::fabs(row.r.field[i] - sphereShellField(rad, innerRadius)));
    }
    std::printf("  done: %-40s solve %.3f s\n", c.label, row.r.solveSeconds);
    std::fflush(stdout);
    if (rowOfConfig[ci] < 0)
    {
      rowOfConfig[ci] = static_cast<int>(rows.size());
      rows.push_back(row);
    }
    else
    {
      Row& best = rows[rowOfConfig[ci]];
      if (row.r.assemblySeconds + row.r.solveSeconds < best.r.assemblySeconds + best.r.solveSeconds)
      {
        best = row;
      }
    }
  }
  if (rows.empty())
  {
    return;
  }
  std::printf("  unknowns %lld, nonzeros %lld, threads %d (vtkSMPTools backend %s)\n",
    static_cast<long long>(rows.front().r.numberOfUnknowns),
    static_cast<long long>(rows.front().r.numberOfNonZeros),
    vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend());
  std::printf("  %-46s %9s %9s %7s %10s %10s %8s %6s\n", "solver", "assembly", "solve", "iters",
    "residual", "max|f-fa|", "outside", "extr");
  for (const auto& row : rows)
  {
    std::printf("  %-46s %8.3fs %8.3fs %7d %10.2e %10.2e %8lld %6lld\n", row.solver.c_str(),
      row.r.assemblySeconds, row.r.solveSeconds, row.r.iterations, row.r.residual, row.maxError,
      static_cast<long long>(row.r.verticesOutsideRange),
      static_cast<long long>(row.r.interiorExtrema));
  }
  const Row& ours = rows.front();
  for (const auto& row : rows)
  {
    if (row.solver.find("peer") != std::string::npos && ours.r.solveSeconds > 0)
    {
      std::printf("  default solver vs SimplicialLDLT: %.1fx faster solve (%.3f s vs %.3f s)\n",
        row.r.solveSeconds / ours.r.solveSeconds, ours.r.solveSeconds, row.r.solveSeconds);
    }
  }
  std::printf("  gradients + checks (default): %.3f s\n", ours.r.gradientSeconds);
}
}

int main(int argc, char* argv[])
{
  // ParaView's VTK defaults to the Sequential vtkSMPTools backend; the threaded solver needs a
  // real one (VTK_SMP_BACKEND_IN_USE=STDThread does the same for ParaView and pvpython).
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  if (FILE* la = std::fopen("/proc/loadavg", "r"))
  {
    char buf[128] = { 0 };
    if (std::fgets(buf, sizeof(buf), la))
    {
      std::printf("load average at start: %s", buf);
    }
    std::fclose(la);
  }
  std::string which = "both";
  std::int64_t tets = 1000000;
  bool ldlt = true;
  bool quick = false;
  int repeat = 1;
  std::int64_t ldltMax = 150000;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--case") && i + 1 < argc)
    {
      which = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--tets") && i + 1 < argc)
    {
      tets = std::atoll(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--no-ldlt"))
    {
      ldlt = false;
    }
    else if (!std::strcmp(argv[i], "--ldlt-max-unknowns") && i + 1 < argc)
    {
      ldltMax = std::atoll(argv[++i]);
    }
    else
    {
      std::cerr << "usage: bench_harmonic [--case thick|thin|both] [--tets N] [--no-ldlt] "
                   "[--ldlt-max-unknowns K] [--quick] [--repeat R]\n";
      return 2;
    }
  }
  // Surface resolution matched to the interior edge length of the requested tet count.
  const double scale = std::cbrt(static_cast<double>(tets) / 1e6);
  auto level = [](double edge, double radius) {
    // icosphere edge at level l is about 1.05 r / 2^l
    int l = static_cast<int>(std::lround(std::log2(1.05 * radius / edge)));
    return std::max(1, std::min(7, l));
  };
  if (which == "thick" || which == "both")
  {
    const double edge = 0.031 / scale;
    runCase("thick (Fig. 5)", 0.5, level(edge, 1.0), level(edge, 0.5), tets, ldlt, ldltMax, quick, repeat);
  }
  if (which == "thin" || which == "both")
  {
    const double edge = 0.017 / scale;
    runCase("thin", 0.95, level(edge, 1.0), level(edge, 0.95), tets, ldlt, ldltMax, quick, repeat);
  }
  return 0;
}
