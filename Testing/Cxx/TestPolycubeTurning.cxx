// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Charts that turn wrongly under the voted plane orders (Core votedTurningIssues) and their
// relabeling (repairTurning), on the automatic labelings (computeLabeling, default settings) of
// the shared models:
// - blub: its belly (-Y) and both sides (+X, -X) wind once more around each pectoral fin, whose
//   bottom and outer side belong to them (measured: 3 loops, turning 12, 8, 8 instead of 4,
//   total error 16; each wrong loop meets a chart twice); repairTurning removes both fins
//   (error 16 -> 0, 667 triangles relabelled, 22 -> 14 charts), the labeling stays valid
//   without facing sides; embedWithTurningRepair from the given labeling's embedding (848
//   flips) gives a valid P0 whose sides the level bands split (13 charts, angle / area
//   distortion mean 2.38 / 5.64 before step 4e);
// - bunny, bob, kitten (valid maps): no such chart, and repairTurning changes nothing.
// Skipped (125) when the shared models are absent.
#include "HexShellSurfaceTools.h"
#include "HexShellTestUtilities.h"
#include "Polycube.h"

#include "vtkPolyData.h"

#include <algorithm>
#include <iostream>
#include <string>

using namespace hexshell_test;

int TestPolycubeTurning(int, char*[])
{
  bool ok = true;
  bool any = false;
  const char* models[] = { "blub_triangulated.obj", "bunny.obj", "bob_tri.obj",
    "kitten.nf20k.off" };
  for (const char* file : models)
  {
    const std::string path = modelPath(file);
    if (path.empty())
    {
      continue;
    }
    any = true;
    const std::string name = file;
    auto pd = readSurface(path);
    std::vector<double> xyz;
    std::vector<hexshell::Triangle> tris;
    std::string why;
    if (!pd || !hexshell::polyDataToTriangles(pd, xyz, tris, why))
    {
      std::cout << "FAIL: " << file << " could not be read: " << why << "\n";
      ok = false;
      continue;
    }
    hexshell::PolycubeMesh mesh;
    ok &= check(name + ": mesh built", mesh.build(xyz, tris).ok());
    const hexshell::PolycubeParams params;
    std::vector<double> deformed;
    const std::vector<int> labels = hexshell::computeLabeling(mesh, params, deformed);
    const hexshell::ChartStructure cs = hexshell::analyzeCharts(mesh, labels);
    ok &= checkNear(name + ": labeling issues", static_cast<double>(cs.issues.size()), 0, 0);
    int error = -1;
    const std::vector<hexshell::ChartIssue> turning =
      hexshell::votedTurningIssues(mesh, cs, deformed, true, &error);
    std::cout << name << ": " << turning.size() << " loops turn wrongly, error " << error << "\n";
    for (const hexshell::ChartIssue& is : turning)
    {
      std::cout << "  chart " << is.chart << ": " << is.reason << "\n";
    }
    const double ell = hexshell::labelingBoundaryWeight(mesh, params);
    std::vector<int> repaired = labels;
    const int left = hexshell::repairTurning(mesh, deformed, ell, repaired);
    if (name != "blub_triangulated.obj")
    {
      ok &= checkNear(name + ": turning error", error, 0, 0);
      ok &= checkNear(name + ": wrong loops", static_cast<double>(turning.size()), 0, 0);
      ok &= checkNear(name + ": repairTurning's error", left, 0, 0);
      ok &= check(name + ": repairTurning leaves the labeling", repaired == labels);
      continue;
    }
    ok &= checkNear(name + ": wrong loops", static_cast<double>(turning.size()), 3, 1);
    ok &= checkRange(name + ": turning error", error, 8, 24);
    bool revisits = false;
    for (const hexshell::ChartIssue& is : turning)
    {
      ok &= check(name + ": an issue names its chart", is.chart >= 0 && is.vertex >= 0);
      std::vector<int> seq = is.related;
      std::sort(seq.begin(), seq.end());
      revisits = revisits || std::adjacent_find(seq.begin(), seq.end()) != seq.end();
    }
    ok &= check(name + ": a wrong loop meets a chart twice (a fin)", revisits);
    const hexshell::ChartStructure rc = hexshell::analyzeCharts(mesh, repaired);
    int after = -1;
    const std::vector<hexshell::ChartIssue> still =
      hexshell::votedTurningIssues(mesh, rc, deformed, false, &after);
    std::size_t changed = 0;
    for (std::size_t t = 0; t < labels.size(); ++t)
    {
      changed += labels[t] != repaired[t];
    }
    std::cout << name << ": repairTurning: error " << left << ", " << changed
              << " triangles relabelled, " << rc.numberOfCharts() << " charts\n";
    ok &= checkNear(name + ": repairTurning's error", left, 0, 0);
    ok &= checkNear(name + ": turning error after the repair", after, 0, 0);
    ok &=
      checkNear(name + ": wrong loops after the repair", static_cast<double>(still.size()), 0, 0);
    ok &= checkNear(
      name + ": labeling issues after the repair", static_cast<double>(rc.issues.size()), 0, 0);
    ok &= checkNear(name + ": facing sides after the repair",
      static_cast<double>(hexshell::facingSideIssues(mesh, rc, deformed).size()), 0, 0);
    ok &= checkRange(
      name + ": charts after the repair", rc.numberOfCharts(), 10, cs.numberOfCharts() - 1);
    ok &= checkRange(name + ": triangles relabelled", static_cast<double>(changed), 100, 2000);
    // The last resort of the relabel-and-embed, from the given labeling's embedding: the
    // repair, its relabel-and-embed, then the level bands on the valid map.
    hexshell::PolycubeResult res = hexshell::computeEmbedding(mesh, labels, deformed, params);
    const std::int64_t flipsBefore = res.flippedTriangles;
    hexshell::embedWithTurningRepair(mesh, labels, deformed, params, 20, nullptr, res);
    std::cout << name << ": " << flipsBefore << " flipped before; after: " << res.flippedTriangles
              << " flipped, valid " << res.valid << ", " << res.charts.numberOfCharts()
              << " charts, angle mean " << res.angleDistortionMean << ", area mean "
              << res.areaDistortionMean << "\n";
    ok &= checkRange(
      name + ": flips of the given labeling", static_cast<double>(flipsBefore), 100, 1e5);
    ok &= check(name + ": P0 valid", res.ok() && res.valid);
    ok &= checkNear(name + ": flipped triangles", static_cast<double>(res.flippedTriangles), 0, 0);
    ok &=
      checkNear(name + ": off-plane triangles", static_cast<double>(res.offPlaneTriangles), 0, 0);
    // The level bands split the sides (measured 13 charts, angle mean 2.38, area mean 5.64
    // before step 4e; without them 14 charts, 505 and 1039: P0 one lattice step wide in x).
    ok &= checkRange(name + ": charts", res.charts.numberOfCharts(), 10, 20);
    ok &= checkRange(name + ": angle distortion mean", res.angleDistortionMean, 1, 4);
    ok &= checkRange(name + ": area distortion mean", res.areaDistortionMean, 1, 10);
  }
  if (!any)
  {
    return 125;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
