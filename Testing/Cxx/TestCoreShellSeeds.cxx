// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/tetmesh/ShellSeeds on a shell between two round tori of the same axis circle (R = 2,
// tube radii 0.5 for M0, 128 x 48 vertices, and 0.8 for M1, 64 x 24: 0.3 thick everywhere,
// less M1's facets' sag), with brute-force queries of the test's own: the thickness estimate
// and the median column are 0.3 within 5% and 4%; M0's vertex normals are the
// torus' normals within 0.01; every seed lies inside the shell, two to a column when
// automatic (n = 3), five with h = 0.05 (n = 6), with more columns (closer together); and
// the tet quality of a regular tet (dihedral 70.53 degrees, circumradius / edge sqrt(6) / 4).
#include "HexShellTestUtilities.h"
#include "PolycubeTestMeshes.h"
#include "offset/OffsetGeometry.h"
#include "tetmesh/ShellSeeds.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
struct Shell
{
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  std::vector<int> labels;
};

/// Brute-force queries over the triangles of each surface.
ShellQueries bruteForce(const Shell& shell)
{
  ShellQueries q;
  q.closest = [&shell](int s, const double x[3], double out[3]) {
    double best = 1e300;
    for (std::size_t t = 0; t < shell.tris.size(); ++t)
    {
      if (shell.labels[t] != s)
      {
        continue;
      }
      const auto& tri = shell.tris[t];
      const TriangleClosestPoint c =
        closestPointOnTriangle(x, &shell.xyz[3 * tri[0]], &shell.xyz[3 * tri[1]], &shell.xyz[3 * tri[2]]);
      if (c.distance2 < best)
      {
        best = c.distance2;
        std::copy(c.point.begin(), c.point.end(), out);
      }
    }
    return std::sqrt(best);
  };
  q.firstHit = [&shell](int s, const double a[3], const double b[3], double hit[3]) {
    // Moeller-Trumbore on the segment a-b; the smallest parameter wins.
    double best = 2.0;
    const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    for (std::size_t t = 0; t < shell.tris.size(); ++t)
    {
      if (shell.labels[t] != s)
      {
        continue;
      }
      const double* p0 = &shell.xyz[3 * shell.tris[t][0]];
      const double* p1 = &shell.xyz[3 * shell.tris[t][1]];
      const double* p2 = &shell.xyz[3 * shell.tris[t][2]];
      const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
      const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
      const double pv[3] = { d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0] };
      const double det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
      if (std::abs(det) < 1e-300)
      {
        continue;
      }
      const double tv[3] = { a[0] - p0[0], a[1] - p0[1], a[2] - p0[2] };
      const double u = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) / det;
      const double qv[3] = { tv[1] * e1[2] - tv[2] * e1[1], tv[2] * e1[0] - tv[0] * e1[2], tv[0] * e1[1] - tv[1] * e1[0] };
      const double v = (d[0] * qv[0] + d[1] * qv[1] + d[2] * qv[2]) / det;
      const double w = (e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) / det;
      if (u >= 0 && v >= 0 && u + v <= 1 && w >= 0 && w <= 1 && w < best)
      {
        best = w;
      }
    }
    if (best > 1.0)
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      hit[c] = a[c] + best * d[c];
    }
    return true;
  };
  return q;
}

/// Distance of x from the tori's axis circle (radius 2 in the z = 0 plane).
double tubeDistance(const double* x)
{
  return std::hypot(std::hypot(x[0], x[1]) - 2.0, x[2]);
}

bool near(const std::string& what, double value, double expected, double tol)
{
  return checkNear(what, value, expected, tol);
}
}

int TestCoreShellSeeds(int, char*[])
{
  bool ok = true;
  Shell shell;
  makeTorus(2.0, 0.5, 128, 48, shell.xyz, shell.tris);
  shell.labels.assign(shell.tris.size(), 0);
  makeTorus(2.0, 0.8, 64, 24, shell.xyz, shell.tris);
  shell.labels.resize(shell.tris.size(), 1);
  const ShellQueries queries = bruteForce(shell);

  std::vector<std::int64_t> vertices[2] = { boundaryVertices(shell.tris, shell.labels, 0),
    boundaryVertices(shell.tris, shell.labels, 1) };
  ok &= check("M0 has 128 x 48 vertices, M1 64 x 24", vertices[0].size() == 6144 && vertices[1].size() == 1536);
  ok &= check("M1's vertices follow M0's", vertices[1].front() == 6144);

  ok &= near("thickness estimate", estimateShellThickness(shell.xyz, vertices, queries), 0.3, 0.015);

  const std::vector<double> normals = m0VertexNormals(shell.xyz, shell.tris, shell.labels, vertices[0]);
  double worst = 0;
  for (const std::int64_t v : vertices[0])
  {
    const double* x = &shell.xyz[3 * v];
    const double rho = std::hypot(x[0], x[1]);
    // The torus' outward normal: from the axis circle's nearest point to x, unit.
    const double c[3] = { 2.0 * x[0] / rho, 2.0 * x[1] / rho, 0.0 };
    const double r = tubeDistance(x);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(normals[3 * v + k] - (x[k] - c[k]) / r));
    }
  }
  ok &= check("M0's vertex normals are the torus' within 0.01 (worst " + std::to_string(worst) + ")", worst < 0.01);

  std::vector<std::size_t> columnCounts;
  for (const double h : { 0.0, 0.05 })
  {
    double median = 0;
    const std::vector<double> seeds = shellSeeds(shell.xyz, vertices[0], normals, queries, h, median);
    const std::string at = " (h = " + std::to_string(h) + ")";
    ok &= near("median column length" + at, median, 0.3, 0.012);
    const std::size_t perColumn = h > 0 ? 5 : 2;
    ok &= check("seeds come in whole columns" + at, !seeds.empty() && (seeds.size() / 3) % perColumn == 0);
    const std::size_t columns = seeds.size() / 3 / perColumn;
    ok &= check("at most one column a vertex, and some" + at, columns > 100 && columns <= vertices[0].size());
    double inner = 1e300, outer = 0;
    for (std::size_t i = 0; i < seeds.size() / 3; ++i)
    {
      inner = std::min(inner, tubeDistance(&seeds[3 * i]));
      outer = std::max(outer, tubeDistance(&seeds[3 * i]));
    }
    ok &= check("every seed lies inside the shell" + at + ": tube distances in [" + std::to_string(inner) + ", " +
        std::to_string(outer) + "]",
      inner > 0.52 && outer < 0.78);
    columnCounts.push_back(columns);
  }
  // Automatic, columns stand 0.35 x 0.3 = 0.105 apart; with h = 0.05, 0.05 apart: more of them.
  ok &= check("h = 0.05 gives more columns than automatic (" + std::to_string(columnCounts[1]) + " against " +
      std::to_string(columnCounts[0]) + ")",
    columnCounts[1] > columnCounts[0]);

  const double s = 1.0;
  const std::vector<double> tet = { 0, 0, 0, s, 0, 0, 0.5 * s, std::sqrt(3.0) / 2 * s, 0, 0.5 * s,
    std::sqrt(3.0) / 6 * s, std::sqrt(2.0 / 3.0) * s };
  double dihedral = 0, radiusEdge = 0;
  tetQuality(tet, { 0, 1, 2, 3 }, ParallelFor(), dihedral, radiusEdge);
  ok &= near("regular tet: smallest dihedral angle", dihedral, std::acos(1.0 / 3.0) * 180.0 / M_PI, 1e-9);
  ok &= near("regular tet: circumradius / shortest edge", radiusEdge, std::sqrt(6.0) / 4.0, 1e-12);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
