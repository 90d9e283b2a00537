// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/PolycubeDistortion without VTK. (1) Analytic: a cube [0,6]^3 with a grid per face, P0 =
// M0 perturbed inside the charts (in their planes) and along the polycube edges; the minimum
// of the energy is the identity, so reduceDistortion must bring every vertex back (1e-6),
// the energy to 1 (1e-9), never touch a corner or a plane coordinate, and leave P0 valid.
// (2) A flipped start is refused and left unchanged. (3a) The whole map (computePolycube, the
// exact cube labeling) of a cube blown halfway to a sphere, nearly isometric already: the
// distortion reduction would raise the area distortion, so it must be refused and the map
// stay exactly as without it. (3b) A sphere mapped onto the perturbed cube: the reduction is
// kept (no distortion measure rises) and lowers the energy by more than 2%, P0 valid.
#include "HexShellTestUtilities.h"
#include "PolycubeTestMeshes.h"
#include "polycube/Polycube.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeDistortion.h"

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

/// The grid cube [0, n]^3 with its exact labeling, and P0 = the cube with its free
/// coordinates (those not on a boundary plane) perturbed by up to 0.2 in a fixed
/// pseudo-random pattern.
struct CubeCase
{
  const int n = 6;
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  std::vector<int> labels;
  PolycubeMesh mesh;
  ChartStructure cs;
  std::vector<double> p0;
};

bool makeCase(CubeCase& k)
{
  bool ok = true;
  makeCube(k.n, k.xyz, k.tris, k.labels);
  ok &= check("cube mesh builds", k.mesh.build(k.xyz, k.tris).ok());
  k.cs = analyzeCharts(k.mesh, k.labels);
  ok &= check("cube labeling valid (6 charts, 8 corners)",
    k.cs.issues.empty() && k.cs.numberOfCharts() == 6 && k.cs.corners.size() == 8);
  k.p0 = k.xyz;
  for (std::int64_t v = 0; v < k.mesh.numberOfPoints; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      const double c = k.xyz[3 * v + d];
      if (c != 0.0 && c != double(k.n))
      {
        k.p0[3 * v + d] += 0.2 * std::sin(12.9898 * double(v) + 78.233 * double(d + 1));
      }
    }
  }
  std::int64_t off = 0, flipped = 0;
  checkPolycube(k.mesh, k.labels, k.p0, off, flipped);
  ok &= check("perturbed cube is a valid P0", off == 0 && flipped == 0);
  return ok;
}

/// (1) The perturbed cube brought back to the identity.
bool perturbedCube(const CubeCase& k)
{
  bool ok = true;
  const int n = k.n;
  const std::vector<double>& xyz = k.xyz;
  std::vector<double> x = k.p0;
  const DistortionReductionResult r = reduceDistortion(k.mesh, k.cs, k.labels, x, 100, 0.02, 1e-14);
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
  for (std::int64_t v = 0; v < k.mesh.numberOfPoints; ++v)
  {
    const int on = onPlanes(&xyz[3 * v], n);
    for (int d = 0; d < 3; ++d)
    {
      maxError = std::max(maxError, std::abs(x[3 * v + d] - xyz[3 * v + d]));
      const double c = xyz[3 * v + d];
      if ((c == 0.0 || c == double(n) || on == 3) && x[3 * v + d] != k.p0[3 * v + d])
      {
        heldKept = false; // a plane coordinate, or any coordinate of a corner, moved
      }
    }
  }
  ok &= checkRange("max distance to the identity", maxError, 0.0, 1e-6);
  ok &= check("plane coordinates and corners untouched (bit-identical)", heldKept);
  std::int64_t off = 0, flipped = 0;
  checkPolycube(k.mesh, k.labels, x, off, flipped);
  ok &= check("P0 still valid", off == 0 && flipped == 0);
  return ok;
}

/// (2) A flipped start: an interior vertex of the +X face moved across its neighbours.
bool flippedStart(const CubeCase& k)
{
  bool ok = true;
  std::vector<double> bad = k.p0;
  std::int64_t v = -1;
  for (std::int64_t w = 0; w < k.mesh.numberOfPoints && v < 0; ++w)
  {
    if (k.xyz[3 * w] == double(k.n) && onPlanes(&k.xyz[3 * w], k.n) == 1)
    {
      v = w;
    }
  }
  bad[3 * v + 1] += 2.5;
  std::int64_t off = 0, flipped = 0;
  checkPolycube(k.mesh, k.labels, bad, off, flipped);
  ok &= check("flipped start has flips", flipped > 0);
  const std::vector<double> start = bad;
  const DistortionReductionResult rb = reduceDistortion(k.mesh, k.cs, k.labels, bad, 10);
  ok &= check("flipped start refused (InvalidInput)", rb.status == Status::InvalidInput);
  ok &= check("flipped start unchanged", bad == start);
  return ok;
}

/// (3) The cube blown toward its circumscribed sphere (fraction `blow`).
std::vector<double> blownCube(const CubeCase& k, double blow)
{
  std::vector<double> blown = k.xyz;
  const double c = 0.5 * k.n;
  for (std::int64_t v = 0; v < k.mesh.numberOfPoints; ++v)
  {
    double d[3], len = 0;
    for (int j = 0; j < 3; ++j)
    {
      d[j] = k.xyz[3 * v + j] - c;
      len += d[j] * d[j];
    }
    len = std::sqrt(len);
    for (int j = 0; j < 3; ++j)
    {
      blown[3 * v + j] = c + (1 - blow) * d[j] + blow * d[j] / len * c * std::sqrt(3.0);
    }
  }
  return blown;
}

/// (3a) The whole map of the cube blown halfway: nearly isometric already, where the mostly
/// conformal energy would trade area for angles, so the distortion reduction must be refused
/// and the map left exactly as without it.
bool blownHalfway(const CubeCase& k)
{
  bool ok = true;
  const std::vector<double> blown = blownCube(k, 0.5);
  PolycubeParams noReduction;
  noReduction.distortionIterations = 0;
  const PolycubeResult a = computePolycube(blown, k.tris, noReduction, &k.labels);
  const PolycubeResult b = computePolycube(blown, k.tris, PolycubeParams(), &k.labels);
  std::cout << "cube blown halfway: angle " << a.angleDistortionMean << " (max "
            << a.angleDistortionMax << "), area " << a.areaDistortionMean << " (max "
            << a.areaDistortionMax << "); reduction energy " << b.distortionEnergyBefore << " -> "
            << b.distortionEnergyAfter << ", kept steps " << b.distortionIterations << "\n";
  ok &= check("blown cube valid without and with the distortion reduction", a.valid && b.valid);
  ok &= check("distortion reduction refused on the nearly isometric map (map unchanged)",
    b.distortionIterations == 0 && b.coordinates == a.coordinates &&
      b.angleDistortionMean == a.angleDistortionMean && b.areaDistortionMax == a.areaDistortionMax);
  ok &= checkRange(
    "distortion reduction ran there (energy per area)", b.distortionEnergyBefore, 1.0, 1.1);
  return ok;
}

/// (3b) The sphere (cube blown fully) mapped onto the perturbed grid cube p0 of (1): the
/// distortion reduction is kept (no measure rises) and lowers the energy.
bool sphereOnCube(const CubeCase& k)
{
  bool ok = true;
  const std::vector<double> sphere = blownCube(k, 1.0);
  PolycubeMesh sm;
  ok &= check("sphere mesh builds", sm.build(sphere, k.tris).ok());
  PolycubeResult res;
  res.labels = k.labels;
  res.charts = analyzeCharts(sm, k.labels);
  res.coordinates = k.p0;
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
  std::int64_t off = 0, flipped = 0;
  checkPolycube(sm, k.labels, res.coordinates, off, flipped);
  ok &= check("sphere: P0 still valid", off == 0 && flipped == 0);
  return ok;
}
}

int TestPolycubeDistortion(int, char*[])
{
  CubeCase k;
  bool ok = makeCase(k);
  ok &= perturbedCube(k);
  ok &= flippedStart(k);
  ok &= blownHalfway(k);
  ok &= sphereOnCube(k);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
