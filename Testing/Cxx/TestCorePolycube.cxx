// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/Polycube without VTK: the chart structure of a cube's exact labeling (6 charts, 8
// corners, valid; singleTriangleCornerIssues: 12 of the 24 corner-face pairs have a single
// triangle), the issues of broken labelings (one label everywhere, a corner of four charts,
// opposite labels side by side), and the whole map on a UV sphere and a round torus built
// here: every triangle on a lattice plane of its axis, none flipped, valid. The bijectivity
// check: a doubly covered square (a fan around a vertex that turns twice) overlaps itself, two
// cubes placed across each other on P0 overlap on their common planes, the exact cube does not.
#include "HexShellTestUtilities.h"
#include "polycube/Polycube.h"
#include "polycube/PolycubeBijection.h"
#include "polycube/PolycubeLabelSearch.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeSphere.h"
#include "PolycubeTestMeshes.h"

#include <cmath>
#include <iostream>

using namespace hexshell;
using hexshell_test::check;
using hexshell_test::checkNear;
using hexshell_test::checkRange;
using hexshell_test::makeCube;
using hexshell_test::makeTorus;

namespace
{
void makeUVSphere(int nth, int nph, std::vector<double>& xyz, std::vector<Triangle>& tris)
{
  const double pi = 3.14159265358979323846;
  xyz = { 0, 0, 1 };
  for (int i = 1; i < nph; ++i)
  {
    for (int j = 0; j < nth; ++j)
    {
      const double ph = pi * i / nph, th = 2 * pi * j / nth;
      xyz.insert(xyz.end(), { std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph) });
    }
  }
  xyz.insert(xyz.end(), { 0, 0, -1 });
  const std::int64_t south = static_cast<std::int64_t>(xyz.size() / 3 - 1);
  auto ring = [&](int i, int j) { return static_cast<std::int64_t>(1 + (i - 1) * nth + (j % nth)); };
  for (int j = 0; j < nth; ++j)
  {
    tris.push_back({ 0, ring(1, j), ring(1, j + 1) });
    tris.push_back({ south, ring(nph - 1, j + 1), ring(nph - 1, j) });
  }
  for (int i = 1; i + 1 < nph; ++i)
  {
    for (int j = 0; j < nth; ++j)
    {
      tris.push_back({ ring(i, j), ring(i + 1, j), ring(i + 1, j + 1) });
      tris.push_back({ ring(i, j), ring(i + 1, j + 1), ring(i, j + 1) });
    }
  }
}

bool checkMap(const std::string& what, const PolycubeResult& r, const std::vector<Triangle>& tris)
{
  bool ok = check(what + ": ok (" + r.message + ")", r.ok());
  ok &= check(what + ": valid\n" + r.summary(), r.valid);
  long long bad = 0;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const int l = r.labels[t], a = labelAxis(l), p = (a + 1) % 3, q = (a + 2) % 3;
    const double* x0 = &r.coordinates[3 * tris[t][0]];
    const double* x1 = &r.coordinates[3 * tris[t][1]];
    const double* x2 = &r.coordinates[3 * tris[t][2]];
    const double m = x0[a] / r.latticeSpacing;
    const double area = labelSign(l) * ((x1[p] - x0[p]) * (x2[q] - x0[q]) - (x1[q] - x0[q]) * (x2[p] - x0[p]));
    if (x1[a] != x0[a] || x2[a] != x0[a] || std::abs(m - std::round(m)) > 1e-9 || !(area > 0))
    {
      ++bad;
    }
  }
  ok &= checkNear(what + ": triangles off-plane, off-lattice or flipped", static_cast<double>(bad), 0, 0);
  return ok;
}

// planeOverlaps, bijectionIssues and checkBijection on maps that are flip-free and planar but
// not injective, and on one that is.
bool testBijection()
{
  bool ok = true;
  // A fan of eight triangles around vertex 0 whose rim turns twice around it: each triangle is
  // counter-clockwise, yet each point of the square is covered twice (one chart, +Z).
  const double pi = 3.14159265358979323846;
  std::vector<double> fan = { 0, 0, 0 };
  std::vector<Triangle> fanTris;
  for (int k = 0; k < 8; ++k)
  {
    fan.insert(fan.end(), { std::cos(k * pi / 2), std::sin(k * pi / 2), 0 });
    fanTris.push_back({ 0, 1 + k, 1 + (k + 1) % 8 });
  }
  const std::vector<int> fanLabels(8, 4);
  const auto fanPairs = planeOverlaps(fan, fanTris, fanLabels, 1e-9);
  // Triangle k and k + 4 cover the same quarter: 4 pairs.
  ok &= checkNear("doubly covered square: overlapping pairs", static_cast<double>(fanPairs.size()), 4, 0);
  ChartStructure fanCs;
  fanCs.chartOfTriangle.assign(8, 0);
  fanCs.chartLabel = { 4 };
  const std::vector<ChartIssue> fanIssues = bijectionIssues(fanTris, fanCs, fanLabels, fan, 1.0);
  ok &= checkNear("doubly covered square: issues", static_cast<double>(fanIssues.size()), 1, 0);
  ok &= check("doubly covered square: the chart overlaps itself",
    !fanIssues.empty() && fanIssues[0].reason.find("overlaps itself") != std::string::npos);

  // Two cubes [0,2]^3 (M0: apart); on P0 the second is moved by (1, 1, 0), so their +Z faces
  // (z = 2) and -Z faces (z = 0) overlap on [1,2]^2, while every triangle stays on its plane.
  std::vector<double> xyz, second;
  std::vector<Triangle> tris, secondTris;
  std::vector<int> labels, secondLabels;
  makeCube(2, xyz, tris, labels);
  makeCube(2, second, secondTris, secondLabels);
  const std::int64_t np = static_cast<std::int64_t>(xyz.size() / 3);
  std::vector<double> pc = xyz;
  for (std::size_t v = 0; v < second.size() / 3; ++v)
  {
    xyz.insert(xyz.end(), { second[3 * v] + 10, second[3 * v + 1], second[3 * v + 2] });
    pc.insert(pc.end(), { second[3 * v] + 1, second[3 * v + 1] + 1, second[3 * v + 2] });
  }
  for (std::size_t t = 0; t < secondTris.size(); ++t)
  {
    tris.push_back({ secondTris[t][0] + np, secondTris[t][1] + np, secondTris[t][2] + np });
    labels.push_back(secondLabels[t]);
  }
  PolycubeMesh mesh;
  ok &= check("two cubes: mesh builds", mesh.build(xyz, tris).ok());
  PolycubeResult res;
  res.labels = labels;
  res.charts = analyzeCharts(mesh, labels);
  res.coordinates = xyz; // the exact map of each cube, apart
  res.latticeSpacing = 1.0;
  res.valid = true;
  checkBijection(tris, res);
  ok &= check("two cubes apart on P0: valid", res.valid && res.issues.empty());
  res.coordinates = pc;
  checkBijection(tris, res);
  ok &= check("two cubes across each other on P0: not valid", !res.valid);
  ok &= checkNear("two cubes across each other: issues (+Z and -Z pairs of charts)",
    static_cast<double>(res.issues.size()), 2, 0);
  ok &= check("two cubes: the issue names the other chart",
    !res.issues.empty() && res.issues[0].related.size() == 1 &&
      res.issues[0].reason.find("overlaps chart") != std::string::npos);
  // Off the lattice: the same two cubes apart with a lattice spacing that no plane is a
  // multiple of (0.3: the planes 0 and 2 ... 0 is, 2 is not).
  res.coordinates = xyz;
  res.valid = true;
  res.issues.clear();
  res.latticeSpacing = 0.3;
  checkBijection(tris, res);
  ok &= check("planes off the lattice: not valid", !res.valid);
  return ok;
}

/// The centroid of triangle t.
void centroid(const std::vector<double>& xyz, const Triangle& t, double c[3])
{
  for (int d = 0; d < 3; ++d)
  {
    c[d] = 0;
  }
  for (int k = 0; k < 3; ++k)
  {
    for (int d = 0; d < 3; ++d)
    {
      c[d] += xyz[3 * t[k] + d] / 3;
    }
  }
}

/// The 4 x 4 cube with its exact labeling: its charts, its map onto itself, the corners with a
/// single triangle of a chart.
bool testCube(const std::vector<double>& xyz, const std::vector<Triangle>& tris, const std::vector<int>& labels,
  const PolycubeMesh& mesh)
{
  bool ok = true;
  ChartStructure cs = analyzeCharts(mesh, labels);
  ok &= checkNear("cube: charts", cs.numberOfCharts(), 6, 0);
  ok &= checkNear("cube: corners", static_cast<double>(cs.corners.size()), 8, 0);
  ok &= checkNear("cube: issues", static_cast<double>(cs.issues.size()), 0, 0);

  // The exact labeling used as given: the cube maps onto itself up to the lattice (u = 1).
  PolycubeParams params;
  params.latticeSpacing = 1.0;
  PolycubeResult rc = computePolycube(xyz, tris, params, &labels);
  ok &= checkMap("cube, given labels", rc, tris);
  double maxMove = 0;
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    maxMove = std::max(maxMove, std::abs(rc.coordinates[i] - xyz[i]));
  }
  ok &= checkRange("cube maps onto itself", maxMove, 0, 1e-9);
  ok &= checkRange("cube: angle distortion", rc.angleDistortionMax, 1, 1 + 1e-9);

  // Single triangles at given corners (singleTriangleCornerIssues): each face's grid is split
  // along the (s, t) -> (s + 1, t + 1) diagonals, so two of its four corners have one triangle
  // of it and two have two: 12 of the 24 (corner, incident label) pairs; none for a label not
  // at the vertex or a vertex that is not a corner.
  {
    std::vector<std::pair<std::int64_t, int>> incident, absent, notCorner;
    for (const std::int64_t v : cs.corners)
    {
      for (int l = 0; l < 6; ++l)
      {
        const double c = xyz[3 * v + l / 2];
        const bool at = (l % 2 == 0) ? c == 4.0 : c == 0.0;
        (at ? incident : absent).emplace_back(v, l);
      }
    }
    for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
    {
      if (cs.chartsOfVertex[v].size() == 2)
      {
        notCorner.emplace_back(v, cs.chartLabel[cs.chartsOfVertex[v][0]]);
      }
    }
    const auto single = singleTriangleCornerIssues(mesh, cs, incident);
    ok &= checkNear("cube: single triangles at corners", static_cast<double>(single.size()), 12, 0);
    int wrong = 0;
    for (const ChartIssue& is : single)
    {
      int inChart = 0;
      for (const std::int64_t t : mesh.fans[is.vertex])
      {
        inChart += cs.chartOfTriangle[t] == is.chart;
      }
      wrong += inChart != 1 || cs.chartLabel[is.chart] != is.label ||
        is.kind != ChartIssue::Kind::Embedding;
    }
    ok &= checkNear("cube: single-triangle issues name their chart and vertex", wrong, 0, 0);
    ok &= checkNear("cube: labels absent at the corners",
      static_cast<double>(singleTriangleCornerIssues(mesh, cs, absent).size()), 0, 0);
    ok &= checkNear("cube: vertices that are not corners",
      static_cast<double>(singleTriangleCornerIssues(mesh, cs, notCorner).size()), 0, 0);
  }

  return ok;
}

/// Labelings of the cube that are no polycube: one label, opposite labels side by side, a
/// mirrored face, mirrored twins.
bool testBadLabelings(const std::vector<double>& xyz, const std::vector<Triangle>& tris, const std::vector<int>& labels,
  const PolycubeMesh& mesh)
{
  bool ok = true;
  PolycubeParams params;
  params.latticeSpacing = 1.0;
  // One label everywhere: reported.
  std::vector<int> one(tris.size(), 0);
  ok &= check("one label: reported", !analyzeCharts(mesh, one).issues.empty());
  PolycubeResult r1 = computePolycube(xyz, tris, params, &one);
  ok &= check("one label: not valid", r1.ok() && !r1.valid);
  // Opposite labels side by side: the +Y face relabelled -X touches +X.
  std::vector<int> opp = labels;
  for (auto& l : opp)
  {
    l = l == 2 ? 1 : l;
  }
  ok &= check("opposite labels: reported", !analyzeCharts(mesh, opp).issues.empty());
  // The +X face relabelled -X: a valid chart structure, but no polycube (its triangles flip).
  std::vector<int> mirrored = labels;
  for (auto& l : mirrored)
  {
    l = l == 0 ? 1 : l;
  }
  PolycubeResult rm = computePolycube(xyz, tris, params, &mirrored);
  ok &= check("mirrored face: not valid", rm.ok() && !rm.valid && rm.flippedTriangles > 0);
  // Mirrored twins: the +Z face relabelled -Z lies, like the -Z face, between the four side
  // faces, but meets them in the opposite cyclic order (one of the two must come out
  // mirrored); reported once, on one of the two, naming the other.
  std::vector<int> twins = labels;
  for (auto& l : twins)
  {
    l = l == 4 ? 5 : l;
  }
  const ChartStructure cst = analyzeCharts(mesh, twins);
  int twinIssues = 0;
  for (const auto& is : cst.issues)
  {
    if (is.kind == ChartIssue::Kind::Chart && is.related.size() == 1 &&
      is.reason.find("opposite orders") != std::string::npos)
    {
      ++twinIssues;
      ok &= check("mirrored twins: both -Z",
        cst.chartLabel[is.chart] == 5 && cst.chartLabel[is.related[0]] == 5);
    }
  }
  ok &= checkNear("mirrored twins: reported once", twinIssues, 1, 0);
  ok &= checkNear("mirrored twins: the only issue", static_cast<double>(cst.issues.size()), 1, 0);
  return ok;
}

/// Charts that meet wrongly: four charts at one corner, an edge whose ends lie on one plane.
bool testDegenerateCharts(const std::vector<double>& xyz, const std::vector<Triangle>& tris, const std::vector<int>& labels,
  const PolycubeMesh& mesh)
{
  bool ok = true;
  // A corner of four charts: two opposite quarters of the +Z face relabelled +Y meet the
  // other two quarters at the face centre.
  std::vector<int> four = labels;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (labels[t] != 4)
    {
      continue;
    }
    double c[3];
    centroid(xyz, tris[t], c);
    if ((c[0] < 2) != (c[1] < 2))
    {
      four[t] = 2; // +Y on two opposite quarters of +Z: four runs meet at the face centre
    }
  }
  const ChartStructure cs4 = analyzeCharts(mesh, four);
  bool foundCentre = false;
  for (const auto& is : cs4.issues)
  {
    foundCentre |= is.vertex >= 0 && xyz[3 * is.vertex] == 2 && xyz[3 * is.vertex + 1] == 2;
  }
  ok &= check("corner of four charts: reported at the face centre", foundCentre);
  // A polycube edge whose two ends lie on one plane: an island in the +Z face, its left half
  // +X and its right half +Y. Their edge (along Z, at x = 2 from y = 1 to 3) starts and ends
  // on the +Z chart, so it would have zero length on P0.
  std::vector<int> island = labels;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    double c[3];
    centroid(xyz, tris[t], c);
    if (labels[t] == 4 && c[0] > 1 && c[0] < 3 && c[1] > 1 && c[1] < 3)
    {
      island[t] = c[0] < 2 ? 0 : 2;
    }
  }
  // The island's two edges with the +Z chart are degenerate as well (each starts and ends on
  // the other half's plane): three issues, one per edge.
  const ChartStructure csi = analyzeCharts(mesh, island);
  int zeroLength = 0, islandEdge = 0;
  for (const auto& is : csi.issues)
  {
    if (is.kind != ChartIssue::Kind::Edge)
    {
      continue;
    }
    ++zeroLength;
    const double* p = &xyz[3 * is.vertex];
    const double* q = &xyz[3 * is.otherVertex];
    ok &= check("zero-length edge: ends at the island's corners",
      p[0] == 2 && q[0] == 2 && p[2] == 4 && q[2] == 4 && std::abs(p[1] - q[1]) == 2);
    islandEdge += is.related.size() == 2 && csi.chartLabel[is.related[1]] == 4 &&
      labelAxis(is.label) != 2 && labelAxis(csi.chartLabel[is.related[0]]) != 2;
  }
  ok &= checkNear("zero-length edges: reported once each", zeroLength, 3, 0);
  ok &= checkNear("zero-length edge between +X and +Y: on the +Z chart's plane", islandEdge, 1, 0);

  return ok;
}

/// The automatic labeling of a UV sphere and a round torus.
bool testAutomatic()
{
  bool ok = true;
  std::vector<double> sx;
  std::vector<Triangle> st;
  makeUVSphere(40, 24, sx, st);
  PolycubeParams p2;
  PolycubeResult rs = computePolycube(sx, st, p2);
  ok &= checkMap("UV sphere", rs, st);
  ok &= checkNear("UV sphere: charts", rs.charts.numberOfCharts(), 6, 0);
  ok &= checkNear("UV sphere: corners", static_cast<double>(rs.charts.corners.size()), 8, 0);
  std::vector<double> tx;
  std::vector<Triangle> tt;
  makeTorus(1.0, 0.4, 48, 24, tx, tt);
  PolycubeResult rt = computePolycube(tx, tt, p2);
  ok &= checkMap("round torus", rt, tt);
  ok &= checkRange("round torus: charts", rt.charts.numberOfCharts(), 10, 14);
  ok &= checkRange("round torus: corners", static_cast<double>(rt.charts.corners.size()), 16, 24);
  return ok;
}

/// The single-cube labeling of a genus-0 surface: a dumbbell (two lobes and a thin waist),
/// turned 30 degrees about z so no lobe faces an axis. The flow (40 steps) must make it round
/// (radii within 10%; measured 7.5%), and the labeling must be a cube: 6 charts, 8 corners, no issue, and a valid
/// embedding.
bool testDumbbell()
{
  bool ok = true;
  std::vector<double> dx;
  std::vector<Triangle> dt;
  makeUVSphere(48, 32, dx, dt);
  const double c = std::cos(0.5236), sn = std::sin(0.5236);
  for (std::size_t v = 0; v < dx.size() / 3; ++v)
  {
    const double x = dx[3 * v], y = dx[3 * v + 1], z = dx[3 * v + 2];
    const double k = 0.6 + 0.4 * x * x;
    const double X = 2.0 * x, Y = k * y, Z = k * z;
    dx[3 * v] = c * X - sn * Y;
    dx[3 * v + 1] = sn * X + c * Y;
    dx[3 * v + 2] = Z;
  }
  PolycubeMesh dm;
  ok &= check("dumbbell mesh builds", dm.build(dx, dt).ok());
  std::vector<double> sphere;
  double roundness = 1;
  const std::vector<int> cl = computeCubeLabeling(dm, sphere, &roundness);
  ok &= checkRange("dumbbell: spread of the flowed sphere's radii", roundness, 0, 0.1);
  const ChartStructure ccs = analyzeCharts(dm, cl);
  ok &= checkNear("dumbbell cube labeling: charts", ccs.numberOfCharts(), 6, 0);
  ok &= checkNear("dumbbell cube labeling: corners", static_cast<double>(ccs.corners.size()), 8, 0);
  ok &= checkNear("dumbbell cube labeling: issues", static_cast<double>(ccs.issues.size()), 0, 0);
  PolycubeParams pc;
  ok &= checkMap("dumbbell, cube labeling", computeEmbedding(dm, cl, sphere, pc), dt);
  return ok;
}
}

int TestCorePolycube(int, char*[])
{
  bool ok = testBijection();
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  std::vector<int> labels;
  makeCube(4, xyz, tris, labels);
  PolycubeMesh mesh;
  ok &= check("cube mesh builds", mesh.build(xyz, tris).ok());
  ok &= testCube(xyz, tris, labels, mesh);
  ok &= testBadLabelings(xyz, tris, labels, mesh);
  ok &= testDegenerateCharts(xyz, tris, labels, mesh);
  ok &= testAutomatic();
  ok &= testDumbbell();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
