// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/PolycubeDistortion without VTK. (1) Analytic: a cube [0,6]^3 with a grid per face, P0 =
// M0 perturbed inside the charts (in their planes) and along the polycube edges; the minimum
// of the energy is the identity, so reduceDistortion must bring every vertex back (1e-6),
// the energy to 1 (1e-9), never touch a corner or a plane coordinate, and leave P0 valid.
// (2) A flipped start is refused and left unchanged. (3a) The whole map (computePolycube, the
// exact cube labeling) of a cube blown halfway to a sphere, nearly isometric already: step 4e
// would raise the area distortion, so it must be refused and the map stay exactly as without
// it. (3b) A sphere mapped onto the perturbed cube: step 4e is kept (no distortion measure
// rises) and lowers the energy by more than 2% (measured 1.101 -> 1.006), P0 valid.
#include "HexShellTestUtilities.h"
#include "polycube/Polycube.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeDistortion.h"
#include "PolycubeTestMeshes.h"

#include <cmath>
#include <iostream>

using namespace hexshell;
using hexshell_test::check;
using hexshell_test::checkNear;
using hexshell_test::checkRange;
using hexshell_test::makeCube;

namespace
{
/// Number of coordinates of a vertex on the cube's boundary planes (0 or n): 1 inside a face,
/// 2 on an edge, 3 at a corner.
int onPlanes(const double* p, int n)
{
  int k = 0;
  for (int d = 0; d < 3; ++d)
  {
    k += p[d] == 0.0 || p[d] == double(n);
  }
  return k;
}
}

int TestPolycubeDistortion(int, char*[])
{
  bool ok = true;
  const int n = 6;
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  std::vector<int> labels;
  makeCube(n, xyz, tris, labels);
  PolycubeMesh mesh;
  ok &= check("cube mesh builds", mesh.build(xyz, tris).ok());
  const ChartStructure cs = analyzeCharts(mesh, labels);
  ok &= check("cube labeling valid (6 charts, 8 corners)",
    cs.issues.empty() && cs.numberOfCharts() == 6 && cs.corners.size() == 8);

  // (1) Perturb: free coordinates (those not on a boundary plane) by up to 0.2 in a fixed
  // pseudo-random pattern.
  std::vector<double> p0 = xyz;
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      const double c = xyz[3 * v + d];
      if (c != 0.0 && c != double(n))
      {
        p0[3 * v + d] += 0.2 * std::sin(12.9898 * double(v) + 78.233 * double(d + 1));
      }
    }
  }
  std::int64_t off = 0, flipped = 0;
  checkPolycube(mesh, labels, p0, off, flipped);
  ok &= check("perturbed cube is a valid P0", off == 0 && flipped == 0);
  std::vector<double> x = p0;
  const DistortionReductionResult r = reduceDistortion(mesh, cs, labels, x, 100, 0.02, 1e-14);
  ok &= check("reduceDistortion ok", r.ok());
  std::cout << "cube: " << r.iterations << " Newton steps, energy " << r.energyBefore << " -> "
            << r.energyAfter << ", " << r.freeCoordinates << " free coordinates\n";
  // Free: 2 per face-interior vertex (6 * 5^2), 1 per edge-interior vertex (12 * 5).
  ok &= checkNear("free coordinates", double(r.freeCoordinates), 2.0 * 150 + 60, 0.0);
  ok &= checkRange("energy before (perturbed)", r.energyBefore, 1.001, 2.0);
  ok &= checkNear("energy after (identity = 1)", r.energyAfter, 1.0, 1e-9);
  ok &= checkRange("Newton steps", r.iterations, 2, 30);
  double maxError = 0;
  bool heldKept = true;
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    const int k = onPlanes(&xyz[3 * v], n);
    for (int d = 0; d < 3; ++d)
    {
      maxError = std::max(maxError, std::abs(x[3 * v + d] - xyz[3 * v + d]));
      const double c = xyz[3 * v + d];
      if ((c == 0.0 || c == double(n) || k == 3) && x[3 * v + d] != p0[3 * v + d])
      {
        heldKept = false; // a plane coordinate, or any coordinate of a corner, moved
      }
    }
  }
  ok &= checkRange("max distance to the identity", maxError, 0.0, 1e-6);
  ok &= check("plane coordinates and corners untouched (bit-identical)", heldKept);
  checkPolycube(mesh, labels, x, off, flipped);
  ok &= check("P0 still valid", off == 0 && flipped == 0);

  // (2) A flipped start: an interior vertex of the +X face moved across its neighbours.
  {
    std::vector<double> bad = p0;
    std::int64_t v = -1;
    for (std::int64_t w = 0; w < mesh.numberOfPoints && v < 0; ++w)
    {
      if (xyz[3 * w] == double(n) && onPlanes(&xyz[3 * w], n) == 1)
      {
        v = w;
      }
    }
    bad[3 * v + 1] += 2.5;
    checkPolycube(mesh, labels, bad, off, flipped);
    ok &= check("flipped start has flips", flipped > 0);
    const std::vector<double> before = bad;
    const DistortionReductionResult rb = reduceDistortion(mesh, cs, labels, bad, 10);
    ok &= check("flipped start refused (InvalidInput)", rb.status == Status::InvalidInput);
    ok &= check("flipped start unchanged", bad == before);
  }

  // (3) A cube blown toward its circumscribed sphere (fraction `blow`), exact labeling.
  auto blownCube = [&](double blow)
  {
    std::vector<double> blown = xyz;
    const double c = 0.5 * n;
    for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
    {
      double d[3], len = 0;
      for (int k = 0; k < 3; ++k)
      {
        d[k] = xyz[3 * v + k] - c;
        len += d[k] * d[k];
      }
      len = std::sqrt(len);
      for (int k = 0; k < 3; ++k)
      {
        blown[3 * v + k] = c + (1 - blow) * d[k] + blow * d[k] / len * c * std::sqrt(3.0);
      }
    }
    return blown;
  };
  // (3a) The whole map of the cube blown halfway: nearly isometric already (area mean 1.0025),
  // where the mostly conformal energy would trade area for angles (area mean -> 1.007), so
  // step 4e must be refused and the map left exactly as without it.
  {
    const std::vector<double> blown = blownCube(0.5);
    PolycubeParams off4e;
    off4e.distortionIterations = 0;
    const PolycubeResult a = computePolycube(blown, tris, off4e, &labels);
    const PolycubeResult b = computePolycube(blown, tris, PolycubeParams(), &labels);
    std::cout << "cube blown halfway: angle " << a.angleDistortionMean << " (max "
              << a.angleDistortionMax << "), area " << a.areaDistortionMean << " (max "
              << a.areaDistortionMax << "); step 4e energy " << b.distortionEnergyBefore << " -> "
              << b.distortionEnergyAfter << ", kept steps " << b.distortionIterations << "\n";
    ok &= check("blown cube valid without and with step 4e", a.valid && b.valid);
    ok &= check("step 4e refused on the nearly isometric map (map unchanged)",
      b.distortionIterations == 0 && b.coordinates == a.coordinates &&
        b.angleDistortionMean == a.angleDistortionMean &&
        b.areaDistortionMax == a.areaDistortionMax);
    ok &= checkRange("step 4e ran there (energy per area)", b.distortionEnergyBefore, 1.0, 1.1);
  }
  // (3b) The sphere (cube blown fully) mapped onto the perturbed grid cube p0 of (1): the
  // distortion reduction is kept (no measure rises) and lowers the energy.
  {
    const std::vector<double> sphere = blownCube(1.0);
    PolycubeMesh sm;
    ok &= check("sphere mesh builds", sm.build(sphere, tris).ok());
    PolycubeResult res;
    res.labels = labels;
    res.charts = analyzeCharts(sm, labels);
    res.coordinates = p0;
    res.valid = true;
    reduceMapDistortion(sm, res, PolycubeParams());
    std::cout << "sphere on the perturbed cube: " << res.distortionIterations
              << " kept steps, energy " << res.distortionEnergyBefore << " -> "
              << res.distortionEnergyAfter << ", angle " << res.angleDistortionMean << " (max "
              << res.angleDistortionMax << "), area " << res.areaDistortionMean << " (max "
              << res.areaDistortionMax << ")\n";
    ok &= checkRange("sphere: kept Newton steps", res.distortionIterations, 1, 30);
    ok &= checkRange("sphere: energy lowered (ratio)",
      res.distortionEnergyAfter / res.distortionEnergyBefore, 0, 0.98);
    checkPolycube(sm, labels, res.coordinates, off, flipped);
    ok &= check("sphere: P0 still valid", off == 0 && flipped == 0);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
