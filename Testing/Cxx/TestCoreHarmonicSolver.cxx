// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core harmonic solver (HarmonicSolver.h) without a VTK pipeline:
// - a jittered slab with M0 at x = 0 and M1 at x = 1: the P1 solution is exactly f = x, so f
//   matches x and every tet's gradient is (1, 0, 0) to 1e-10, for every solver;
// - the paper's Fig. 5 shell (spheres of radii 1 and 0.5): the largest vertex error of f against
//   (1/r - 1)/(1/0.5 - 1) under 1%, f in [0, 1], the constraints exact, no interior extremum,
//   the residual under the tolerance, and all solvers agreeing;
// - a threaded run (std::thread through ParallelFor) gives the serial run's field bit for bit;
// - bad inputs fail with InvalidInput and a message naming the problem.
#include "harmonic/HarmonicSolver.h"
#include "HexShellHarmonicTestMeshes.h"
#include "HexShellTestUtilities.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <thread>
#include <vector>

using namespace hexshell_test;

namespace
{
hexshell::HarmonicResult solve(const TetMesh& mesh, hexshell::HarmonicParams p)
{
  return hexshell::solveHarmonicField(mesh.points.data(), mesh.numberOfPoints(), mesh.tets.data(),
    mesh.numberOfTets(), mesh.boundary.data(), p);
}

// Two std::threads over halves: enough to show that the block-ordered sums do not depend on
// the split.
void twoThreads(std::int64_t n, const hexshell::RangeBody& body)
{
  const std::int64_t h = n / 2;
  std::thread t([&] { body(0, h); });
  body(h, n);
  t.join();
}

const hexshell::HarmonicSolverType AllSolvers[] = {
  hexshell::HarmonicSolverType::ConjugateGradient,
  hexshell::HarmonicSolverType::ConjugateGradientGaussSeidel,
  hexshell::HarmonicSolverType::ConjugateGradientIncompleteCholesky,
  hexshell::HarmonicSolverType::SimplicialLDLT, hexshell::HarmonicSolverType::Cholmod
};

bool checkSlab()
{
  const TetMesh mesh = slab(8, 0.25);
  bool ok = true;
  for (auto type : AllSolvers)
  {
    if (!hexshell::harmonicSolverAvailable(type))
    {
      std::cout << "(solver " << hexshell::harmonicSolverName(type) << " not built: skipped)\n";
      continue;
    }
    hexshell::HarmonicParams p;
    p.solver = type;
    p.tolerance = 1e-14;
    const auto r = solve(mesh, p);
    const std::string name = "slab " + r.solverName;
    ok &= check(name + ": status Ok (" + r.message + ")", r.ok());
    if (!r.ok())
    {
      continue;
    }
    double fErr = 0.0, gErr = 0.0, pgErr = 0.0;
    for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
    {
      fErr = std::max(fErr, std::fabs(r.field[i] - mesh.points[3 * i]));
      pgErr = std::max(pgErr, std::fabs(r.pointGradient[3 * i] - 1.0));
      pgErr = std::max(pgErr, std::fabs(r.pointGradient[3 * i + 1]));
      pgErr = std::max(pgErr, std::fabs(r.pointGradient[3 * i + 2]));
    }
    for (std::int64_t t = 0; t < mesh.numberOfTets(); ++t)
    {
      gErr = std::max(gErr, std::fabs(r.cellGradient[3 * t] - 1.0));
      gErr = std::max(gErr, std::fabs(r.cellGradient[3 * t + 1]));
      gErr = std::max(gErr, std::fabs(r.cellGradient[3 * t + 2]));
    }
    ok &= checkRange(name + ": max |f - x|", fErr, 0.0, 1e-11);
    ok &= checkRange(name + ": max |tet gradient - (1,0,0)|", gErr, 0.0, 1e-10);
    ok &= checkRange(name + ": max |vertex gradient - (1,0,0)|", pgErr, 0.0, 1e-10);
    ok &= checkRange(name + ": residual", r.residual, 0.0, 1e-13);
    ok &= checkNear(name + ": interior extrema", static_cast<double>(r.interiorExtrema), 0, 0);
  }
  return ok;
}

// The Fig. 5 shell at a given TetGen density, solved with the given solvers: the vertex error
// against the analytic field under maxError and the invariants. Returns the mesh.
bool checkSphere(int outerLevel, int innerLevel, double maxVolume, double maxError,
  const std::vector<hexshell::HarmonicSolverType>& solvers, TetMesh& mesh)
{
  std::string why;
  if (!check("TetGen sphere shell (" + why + ")",
        sphereShell(outerLevel, innerLevel, 0.5, maxVolume, 1.4, mesh, why)))
  {
    return false;
  }
  std::cout << "sphere shell: " << mesh.numberOfPoints() << " points, " << mesh.numberOfTets()
            << " tets\n";
  bool ok = true;
  std::vector<double> reference;
  for (auto type : solvers)
  {
    if (!hexshell::harmonicSolverAvailable(type))
    {
      continue;
    }
    hexshell::HarmonicParams p;
    p.solver = type;
    const auto r = solve(mesh, p);
    const std::string name =
      "sphere (" + std::to_string(mesh.numberOfTets()) + " tets) " + r.solverName;
    ok &= check(name + ": status Ok (" + r.message + ")", r.ok());
    if (!r.ok())
    {
      continue;
    }
    double err = 0.0, constraint = 0.0;
    for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
    {
      const double* x = &mesh.points[3 * i];
      const double rad = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      err = std::max(err, std::fabs(r.field[i] - sphereShellField(rad, 0.5)));
      if (mesh.boundary[i] == 0 || mesh.boundary[i] == 1)
      {
        constraint = std::max(constraint, std::fabs(r.field[i] - mesh.boundary[i]));
      }
    }
    std::cout << name << ": max error " << err << ", residual " << r.residual << ", "
              << r.iterations << " iterations, range [" << r.minimumValue << ", "
              << r.maximumValue << "], solve " << r.solveSeconds << " s\n";
    ok &= checkRange(name + ": max vertex error vs analytic", err, 0.0, maxError);
    ok &= checkNear(name + ": constraints reproduced exactly", constraint, 0.0, 0.0);
    ok &= checkRange(name + ": min f", r.minimumValue, 0.0, 1.0);
    ok &= checkRange(name + ": max f", r.maximumValue, 0.0, 1.0);
    ok &= checkNear(name + ": vertices outside [0,1]",
      static_cast<double>(r.verticesOutsideRange), 0, 0);
    ok &= checkNear(name + ": interior extrema", static_cast<double>(r.interiorExtrema), 0, 0);
    ok &= checkRange(name + ": residual", r.residual, 0.0, 1e-8);
    if (reference.empty())
    {
      reference = r.field;
    }
    else
    {
      double d = 0.0;
      for (std::size_t i = 0; i < reference.size(); ++i)
      {
        d = std::max(d, std::fabs(reference[i] - r.field[i]));
      }
      ok &= checkRange(name + ": agrees with the first solver", d, 0.0, 1e-6);
    }
  }
  return ok;
}

bool checkSphere()
{
  // Coarse (about 19k tets): every solver, error bound 2.5%.
  TetMesh mesh;
  bool ok = checkSphere(3, 2, 3e-4, 0.025,
    { std::begin(AllSolvers), std::end(AllSolvers) }, mesh);
  // Finer (about 300k tets): error under 1%, the default solver and the threaded one.
  TetMesh fine;
  ok &= checkSphere(4, 3, 2e-5, 0.01,
    { hexshell::HarmonicSolverType::ConjugateGradientGaussSeidel,
      hexshell::HarmonicSolverType::ConjugateGradient },
    fine);

  // The symmetric Gauss-Seidel preconditioner takes well under half of Jacobi's iterations
  // (about 0.4 on the shells of bench_harmonic), at the cost of one product with A each.
  {
    hexshell::HarmonicParams jacobi, gaussSeidel;
    jacobi.solver = hexshell::HarmonicSolverType::ConjugateGradient;
    const auto j = solve(mesh, jacobi);
    const auto g = solve(mesh, gaussSeidel);
    std::cout << "iterations: Jacobi " << j.iterations << ", symmetric Gauss-Seidel "
              << g.iterations << "\n";
    ok &= check("the default solver is " + g.solverName,
      g.solverName == "ConjugateGradient(SymmetricGaussSeidel)");
    ok &= checkRange("Gauss-Seidel / Jacobi iterations", g.iterations / double(j.iterations), 0.2, 0.5);
  }

  // Threads change nothing: the same bits as the serial run (the threaded Jacobi CG).
  hexshell::HarmonicParams serial, threaded;
  serial.solver = threaded.solver = hexshell::HarmonicSolverType::ConjugateGradient;
  threaded.parallelFor = twoThreads;
  const auto a = solve(mesh, serial);
  const auto b = solve(mesh, threaded);
  ok &= check("threaded field == serial field (bitwise)", a.field == b.field);
  ok &= check("threaded gradients == serial gradients (bitwise)",
    a.cellGradient == b.cellGradient && a.pointGradient == b.pointGradient);
  ok &= checkNear("threaded iterations", b.iterations, a.iterations, 0);

  // The warm start must not change the answer, only the iteration count.
  hexshell::HarmonicParams warm = serial;
  warm.warmStart = true;
  const auto c = solve(mesh, warm);
  double d = 0.0;
  for (std::size_t i = 0; i < a.field.size(); ++i)
  {
    d = std::max(d, std::fabs(a.field[i] - c.field[i]));
  }
  std::cout << "CG iterations: from zero " << a.iterations << ", warm start " << c.iterations
            << "\n";
  ok &= checkRange("warm start agrees with the start from zero", d, 0.0, 1e-6);
  return ok;
}

bool expectInvalid(const std::string& what, const TetMesh& mesh, const std::string& words)
{
  const auto r = solve(mesh, hexshell::HarmonicParams());
  std::cout << what << ": " << r.message << "\n";
  return check(what + ": InvalidInput", r.status == hexshell::Status::InvalidInput) &&
    check(what + ": message mentions '" + words + "'", r.message.find(words) != std::string::npos);
}

bool checkBadInputs()
{
  bool ok = true;
  const TetMesh good = slab(2, 0.0);
  ok &= expectInvalid("empty mesh", TetMesh(), "empty");

  TetMesh noM1 = good;
  std::replace(noM1.boundary.begin(), noM1.boundary.end(), 1, -1);
  ok &= expectInvalid("no M1", noM1, "ShellBoundary 1 (M1");

  TetMesh noM0 = good;
  std::replace(noM0.boundary.begin(), noM0.boundary.end(), 0, -1);
  ok &= expectInvalid("no M0", noM0, "ShellBoundary 0 (M0");

  TetMesh nan = good;
  nan.points[3 * 13 + 1] = std::nan("");
  ok &= expectInvalid("NaN point", nan, "non-finite");

  TetMesh outOfRange = good;
  outOfRange.tets[5] = 1000;
  ok &= expectInvalid("id out of range", outOfRange, "outside");

  TetMesh flat = good;
  flat.tets[3] = flat.tets[2]; // a tet with a repeated vertex has no volume
  ok &= expectInvalid("degenerate tet", flat, "degenerate");

  // A second, separate tet that touches no boundary point.
  TetMesh island = good;
  const std::int64_t base = island.numberOfPoints();
  for (double p : { 5.0, 0.0, 0.0, 6.0, 0.0, 0.0, 5.0, 1.0, 0.0, 5.0, 0.0, 1.0 })
  {
    island.points.push_back(p);
  }
  for (int k = 0; k < 4; ++k)
  {
    island.boundary.push_back(-1);
    island.tets.push_back(base + k);
  }
  ok &= expectInvalid("island without boundary", island, "touch neither");
  return ok;
}

// The maximum-principle repair. The jittered slab of 6^3 Kuhn cubes (interior points moved by
// up to 0.3 of the spacing) stretched to [0, 4] x [0, 1] x [0, 1] has obtuse dihedral angles;
// with M0 on the face x = 0 and M1 on the face y = 1 (they meet at an edge, so f is far from
// linear) its exact P1 solution breaks the maximum principle (vertices above 1, interior
// extrema). With the repair (the default) no vertex is outside [0, 1], no interior extremum is
// left and some couplings were dropped (the test prints how many).
bool checkMaximumPrinciple()
{
  bool ok = true;
  TetMesh mesh = slab(6, 0.3);
  for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
  {
    double* x = &mesh.points[3 * i];
    mesh.boundary[i] = x[0] == 0.0 ? 0 : (x[1] == 1.0 ? 1 : -1);
    x[0] *= 4.0;
  }
  hexshell::HarmonicParams off, on;
  off.enforceMaximumPrinciple = false;
  const auto a = solve(mesh, off);
  const auto b = solve(mesh, on);
  double maxDiff = 0.0;
  for (std::int64_t i = 0; i < mesh.numberOfPoints(); ++i)
  {
    maxDiff = std::max(maxDiff, std::fabs(a.field[i] - b.field[i]));
  }
  std::cout << "stretched box (" << mesh.numberOfTets() << " tets): without the repair " << a.verticesOutsideRange
            << " vertices outside [0, 1] (range [" << a.minimumValue << ", " << a.maximumValue << "]), "
            << a.interiorExtrema << " interior extrema; with it " << b.verticesOutsideRange << " and "
            << b.interiorExtrema << " (range [" << b.minimumValue << ", " << b.maximumValue << "]), "
            << b.clippedEdges << " couplings dropped in " << b.repairRounds << " extra solves; max |change| "
            << maxDiff << "\n";
  ok &= check("solves", a.ok() && b.ok());
  ok &= checkRange("without the repair: vertices outside [0, 1] or extrema (the case needs some)",
    double(a.verticesOutsideRange + a.interiorExtrema), 1, 1e9);
  ok &= checkNear("with the repair: vertices outside [0, 1]", double(b.verticesOutsideRange), 0, 0);
  ok &= checkNear("with the repair: interior extrema", double(b.interiorExtrema), 0, 0);
  ok &= checkRange("with the repair: f range", b.minimumValue, -1e-9, 1 + 1e-9);
  ok &= checkRange("with the repair: f range", b.maximumValue, -1e-9, 1 + 1e-9);
  ok &= checkRange("couplings dropped", double(b.clippedEdges), 1, 1e9);
  ok &= checkRange("no change without violations (clippedEdges 0)", double(a.clippedEdges), 0, 0);
  return ok;
}
}

// A flat tet (four distinct coplanar corners) in an otherwise valid mesh is left out of the
// solve: the field is the mesh's without it (within 1e-12), FlatTets counts it, and its cell
// gradient is its corners' mean point gradient. A free point in flat tets only is an error.
bool checkFlatTets()
{
  bool ok = true;
  const TetMesh good = slab(2, 0.0);
  const int np = 3;
  auto id = [np](int i, int j, int k) { return static_cast<std::int64_t>((k * np + j) * np + i); };
  TetMesh flat = good;
  flat.tets.insert(flat.tets.end(), { id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0) });
  const auto a = solve(good, hexshell::HarmonicParams());
  const auto b = solve(flat, hexshell::HarmonicParams());
  ok &= check("a flat tet is tolerated: " + b.message, b.ok());
  ok &= checkNear("flat tets counted", static_cast<double>(b.flatTets), 1, 0);
  double d = 0.0;
  for (std::size_t i = 0; i < a.field.size() && b.ok(); ++i)
  {
    d = std::max(d, std::fabs(a.field[i] - b.field[i]));
  }
  ok &= checkRange("the field without the flat tet's contribution", d, 0.0, 1e-12);
  if (b.ok())
  {
    const std::int64_t t = static_cast<std::int64_t>(flat.tets.size() / 4) - 1;
    for (int c = 0; c < 3; ++c)
    {
      double mean = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        mean += 0.25 * b.pointGradient[3 * flat.tets[4 * t + k] + c];
      }
      ok &= checkNear("the flat tet's gradient, component " + std::to_string(c), b.cellGradient[3 * t + c], mean, 1e-12);
    }
  }
  TetMesh dangling = good;
  const std::int64_t p = dangling.numberOfPoints();
  dangling.points.insert(dangling.points.end(), { 0.25, 0.25, 0.0 });
  dangling.boundary.push_back(-1);
  dangling.tets.insert(dangling.tets.end(), { id(0, 0, 0), id(1, 0, 0), p, id(0, 1, 0) });
  ok &= expectInvalid("free point in a flat tet only", dangling, "lies in flat (zero-volume) tets only");
  return ok;
}

int TestCoreHarmonicSolver(int, char*[])
{
  bool ok = checkSlab();
  ok &= checkSphere();
  ok &= checkBadInputs();
  ok &= checkFlatTets();
  ok &= checkMaximumPrinciple();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
