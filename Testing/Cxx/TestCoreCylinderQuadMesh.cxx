// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The cylinder domain (quadmesh/CylinderQuadMesh.h) without VTK, on an ellipsoid 3 x 1 x 1
// off the origin (long axis x; central projection) and on a bent capsule (curvature flow):
// - all quads, closed, manifold, consistently oriented, Euler characteristic 2;
// - valences: exactly 8 irregular vertices, each of valence 3, and they are the corners of the
//   caps' central squares (the result's `irregular`), within 0.65 sqrt 2 of the cap radius of
//   the pole in the domain (the cap's central square; squareFraction 0.5); every side vertex
//   valence 4; m columns a multiple of 4, 4 + 4 + ... counts consistent: quads = m rows +
//   2 (s^2 + rings m), s = m / 4;
// - the poles at the ends of the long axis (the ellipsoid's x extremes, 1e-9), the axis along
//   x (1e-9 in angle cosine);
// - every vertex on the surface (the plane of its triangle, 1e-9 of the size);
// - DomainCoordinates on the capped cylinder: side radius 1, caps at z = +-H/2 inside the unit
//   disk (1e-9); the worst quad's Verdict scaled Jacobian >= 0.3 after the smoothing;
// - given poles (the ellipsoid's y extremes) are taken, and coincident poles are an error.
#include "HexShellSphereShell.h"
#include "HexShellTestUtilities.h"
#include "quadmesh/CylinderQuadMesh.h"
#include "quadmesh/PolycubeQuadMesh.h"
#include "quadmesh/SphereQuadMesh.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>

using namespace hexshell_test;

namespace
{
// The checks that hold on any surface.
bool checkMesh(const std::string& what, const std::vector<double>& xyz,
  const std::vector<hexshell::Triangle>& tris, const hexshell::CylinderQuadResult& q)
{
  bool ok = check(what + ": quad mesh " + q.message, q.ok());
  if (!ok)
  {
    return false;
  }
  const std::size_t nv = q.xyz.size() / 3, nq = q.quads.size() / 4;
  std::vector<hexshell::Quad> quads(nq);
  std::vector<int> valence(nv, 0);
  std::set<std::pair<std::int64_t, std::int64_t>> edges;
  for (std::size_t i = 0; i < nq; ++i)
  {
    quads[i] = { q.quads[4 * i], q.quads[4 * i + 1], q.quads[4 * i + 2], q.quads[4 * i + 3] };
    for (int k = 0; k < 4; ++k)
    {
      const std::int64_t a = quads[i][k], b = quads[i][(k + 1) % 4];
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  for (const auto& e : edges)
  {
    ++valence[e.first];
    ++valence[e.second];
  }
  const hexshell::SurfaceReport rep = hexshell::analyzeQuadSurface(q.xyz, quads);
  ok &= checkNear(what + ": boundary edges", rep.boundaryEdges, 0, 0);
  ok &= checkNear(what + ": non-manifold edges", rep.nonManifoldEdges, 0, 0);
  ok &= checkNear(what + ": orientation conflicts", rep.orientationConflicts, 0, 0);
  ok &= checkNear(what + ": Euler characteristic", rep.eulerCharacteristic, 2, 0);
  ok &= checkNear(what + ": components", rep.components, 1, 0);
  ok &= check(what + ": outward (signed volume > 0)", rep.signedVolume > 0);
  std::set<std::int64_t> irregular;
  int valence3 = 0;
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (valence[v] != 4)
    {
      irregular.insert(static_cast<std::int64_t>(v));
      valence3 += valence[v] == 3;
    }
  }
  ok &= checkNear(what + ": irregular vertices", static_cast<double>(irregular.size()), 8, 0);
  ok &= checkNear(what + ": of valence 3", valence3, 8, 0);
  ok &= check(what + ": irregular = the central squares' corners",
    irregular == std::set<std::int64_t>(q.irregular.begin(), q.irregular.end()));
  const int m = q.columns, s = m / 4;
  ok &= checkNear(what + ": columns a multiple of 4", m % 4, 0, 0);
  ok &= checkNear(what + ": quads", static_cast<double>(nq),
    static_cast<double>(m * q.rows + 2 * s * s + m * (q.rings[0] + q.rings[1])), 0);
  double worstCyl = 0, worstSquare = 0;
  for (std::size_t v = 0; v < nv; ++v)
  {
    const double* d = &q.cylinder[3 * v];
    const double rho = std::hypot(d[0], d[1]);
    const bool cap = std::fabs(std::fabs(d[2]) - 0.5 * q.height) < 1e-12;
    worstCyl = std::max(worstCyl, cap ? std::max(0.0, rho - 1) : std::fabs(rho - 1));
    worstCyl = std::max(worstCyl, std::max(0.0, std::fabs(d[2]) - 0.5 * q.height));
  }
  for (std::int64_t v : q.irregular)
  {
    const double* d = &q.cylinder[3 * v];
    worstSquare = std::max(worstSquare, std::hypot(d[0], d[1]));
    ok &= checkNear(what + ": irregular vertex on a cap", std::fabs(d[2]), 0.5 * q.height, 1e-12);
  }
  ok &= checkRange(what + ": domain coordinates on the capped cylinder", worstCyl, 0, 1e-9);
  ok &= checkRange(what + ": irregular vertices near the pole (domain radius)", worstSquare, 0,
    0.65 * std::sqrt(2.0));
  ok &= checkRange(what + ": vertices on the surface", offSurface(xyz, tris, q.xyz, q.triangle), 0, 1e-9);
  ok &= checkRange(what + ": worst quad scaled Jacobian", q.worstQuadScaledJacobian, 0.3, 1);
  std::cout << what << ": " << nq << " quads, m = " << m << ", rows " << q.rows << ", rings "
            << q.rings[0] << " / " << q.rings[1] << ", H = " << q.height << ", worst quad SJ "
            << q.worstQuadScaledJacobian << "\n";
  return ok;
}

bool ellipsoid()
{
  std::vector<double> xyz;
  std::vector<std::array<std::int64_t, 3>> t;
  icosphere(4, 1.0, xyz, t);
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    xyz[i] = 3.0 * xyz[i] + 2.0;
    xyz[i + 2] -= 1.0;
  }
  const std::vector<hexshell::Triangle> tris(t.begin(), t.end());
  const hexshell::SphereMapResult map = hexshell::mapToSphere(xyz, tris);
  bool ok = check("ellipsoid: sphere map " + map.message, map.ok());
  hexshell::CylinderQuadParams params;
  params.targetEdgeLength = 0.25;
  const hexshell::CylinderQuadResult q = hexshell::cylinderQuadMesh(xyz, tris, map.sphere, params);
  ok &= checkMesh("ellipsoid", xyz, tris, q);
  if (!q.ok())
  {
    return false;
  }
  ok &= checkRange("ellipsoid: axis along x", std::fabs(q.axis[0]), 1 - 1e-9, 1);
  const double* n = &xyz[3 * q.poleVertex[0]];
  const double* s = &xyz[3 * q.poleVertex[1]];
  ok &= checkNear("ellipsoid: a pole at x = 5 or -1", std::fabs(n[0] - 2.0), 3.0, 1e-9);
  ok &= checkNear("ellipsoid: the other at the other end", n[0] + s[0], 4.0, 1e-9);
  // A side circumference of about 2 pi at the middle: m about 2 pi / 0.25 = 25.
  ok &= checkRange("ellipsoid: columns", q.columns, 20, 28);

  // Given poles: the y extremes.
  params.givenPoles = true;
  const double poles[6] = { 2, 1, -1, 2, -1, -1 };
  std::copy(poles, poles + 6, params.poles);
  const hexshell::CylinderQuadResult g = hexshell::cylinderQuadMesh(xyz, tris, map.sphere, params);
  ok &= checkMesh("ellipsoid, given poles", xyz, tris, g);
  if (g.ok())
  {
    ok &= checkNear("ellipsoid, given poles: north pole y", xyz[3 * g.poleVertex[0] + 1], 1, 1e-9);
    ok &= checkNear("ellipsoid, given poles: south pole y", xyz[3 * g.poleVertex[1] + 1], -1, 1e-9);
  }
  // Coincident poles.
  std::copy(poles, poles + 3, params.poles + 3);
  const hexshell::CylinderQuadResult bad = hexshell::cylinderQuadMesh(xyz, tris, map.sphere, params);
  ok &= check("ellipsoid, coincident poles: refused (" + bad.message + ")",
    !bad.ok() && bad.message.find("coincide") != std::string::npos);
  return ok;
}

bool bentCapsule()
{
  std::vector<double> xyz;
  std::vector<std::array<std::int64_t, 3>> t;
  makeBentCapsule(4, xyz, t);
  const std::vector<hexshell::Triangle> tris(t.begin(), t.end());
  const hexshell::SphereMapResult map = hexshell::mapToSphere(xyz, tris);
  bool ok = check("bent capsule: sphere map " + map.message, map.ok());
  hexshell::CylinderQuadParams params;
  params.targetEdgeLength = 0.15;
  const hexshell::CylinderQuadResult q = hexshell::cylinderQuadMesh(xyz, tris, map.sphere, params);
  ok &= checkMesh("bent capsule", xyz, tris, q);
  return ok;
}
}

int TestCoreCylinderQuadMesh(int, char*[])
{
  bool ok = ellipsoid();
  ok &= bentCapsule();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
