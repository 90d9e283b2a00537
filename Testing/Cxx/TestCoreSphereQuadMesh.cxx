// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The sphere domain (quadmesh/SphereQuadMesh.h) without VTK:
// - an icosphere off the origin: the central projection, its directions exactly (1e-12);
//   the cube-sphere of n quads per cube edge: 6 n^2 quads, 6 n^2 + 2 vertices, every vertex on
//   the surface's chord triangles (1e-12 of the radius), n from the target edge length;
// - a bent capsule (not star-shaped about its centroid): the curvature-flow map, without a
//   folded triangle, and its cube-sphere quads located on the surface (each vertex on its
//   triangle within 1e-9 of the size).
#include "HexShellSphereShell.h"
#include "HexShellTestUtilities.h"
#include "quadmesh/SphereQuadMesh.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

using namespace hexshell_test;

namespace
{
std::vector<hexshell::Triangle> toTriangles(const std::vector<std::array<std::int64_t, 3>>& t)
{
  return std::vector<hexshell::Triangle>(t.begin(), t.end());
}

bool icosphereOffOrigin()
{
  std::vector<double> xyz;
  std::vector<std::array<std::int64_t, 3>> t;
  icosphere(3, 2.0, xyz, t);
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    xyz[i] += 5.0;
  }
  const auto tris = toTriangles(t);
  const hexshell::SphereMapResult map = hexshell::mapToSphere(xyz, tris);
  bool ok = check("icosphere: sphere map " + map.message, map.ok());
  ok &= check("icosphere: central projection",
    map.method == hexshell::SphereMapMethod::CentralProjection);
  double worst = 0;
  for (std::size_t v = 0; v < xyz.size(); v += 3)
  {
    const double d[3] = { (xyz[v] - 5.0) / 2.0, xyz[v + 1] / 2.0, xyz[v + 2] / 2.0 };
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::fabs(map.sphere[v + k] - d[k]));
    }
  }
  ok &= checkRange("icosphere: sphere points = directions", worst, 0, 1e-12);
  hexshell::SphereQuadParams params;
  params.targetEdgeLength = 0.5; // n = ceil(pi/2 R / h), R about 2
  const hexshell::SphereQuadResult q = hexshell::sphereQuadMesh(xyz, tris, map.sphere, params);
  ok &= check("icosphere: quad mesh " + q.message, q.ok());
  const double n = q.resolution;
  ok &= checkRange("icosphere: resolution", n, 6, 7);
  ok &= checkNear("icosphere: quads", static_cast<double>(q.quads.size() / 4), 6 * n * n, 0);
  ok &= checkNear("icosphere: vertices", static_cast<double>(q.xyz.size() / 3), 6 * n * n + 2, 0);
  ok &= checkRange("icosphere: vertices on the surface", offSurface(xyz, tris, q.xyz, q.triangle), 0, 1e-12);
  return ok;
}

bool bentCapsule()
{
  // An ellipsoid 3 x 0.5 x 0.5 bent around the z axis through 240 degrees: its area centroid
  // lies outside it, so the central projection folds and the flow must be taken.
  std::vector<double> xyz;
  std::vector<std::array<std::int64_t, 3>> t;
  makeBentCapsule(3, xyz, t);
  const auto tris = toTriangles(t);
  const hexshell::SphereMapResult map = hexshell::mapToSphere(xyz, tris);
  bool ok = check("bent capsule: sphere map " + map.message, map.ok());
  ok &= check(
    "bent capsule: curvature flow", map.method == hexshell::SphereMapMethod::CurvatureFlow);
  const hexshell::SphereQuadResult q = hexshell::sphereQuadMesh(xyz, tris, map.sphere, {});
  ok &= check("bent capsule: quad mesh " + q.message, q.ok());
  ok &= checkRange("bent capsule: vertices on the surface", offSurface(xyz, tris, q.xyz, q.triangle), 0, 1e-9);
  std::cout << "bent capsule: " << q.quads.size() / 4 << " quads, n = " << q.resolution << "\n";
  return ok;
}
}

int TestCoreSphereQuadMesh(int, char*[])
{
  bool ok = icosphereOffOrigin();
  ok &= bentCapsule();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
