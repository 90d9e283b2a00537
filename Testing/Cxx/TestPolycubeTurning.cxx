// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Charts that turn wrongly under the voted plane orders (Core votedTurningIssues) and their
// relabeling (repairTurning), on the automatic labelings (computeLabeling, default settings) of
// the shared models:
// - blub: its belly (-Y) and both sides (+X, -X) wind once more around each pectoral fin, whose
//   bottom and outer side belong to them (measured: 3 loops, turning 12, 8, 8 instead of 4,
//   total error 16; each wrong loop meets a chart twice); repairTurning removes both fins
//   (error 16 -> 0, 667 triangles relabelled, 22 -> 14 charts), the labeling stays valid
//   without facing sides, and the relabel-and-embed of the result gives a valid P0 (0 flips;
//   the labeling before it embeds with 811);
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
    const hexshell::PolycubeResult res =
      hexshell::embedWithRelabeling(mesh, repaired, deformed, params);
    std::cout << name << ": embedded: " << res.flippedTriangles << " flipped, valid " << res.valid
              << "\n";
    ok &= check(name + ": P0 valid", res.ok() && res.valid);
    ok &= checkNear(name + ": flipped triangles", static_cast<double>(res.flippedTriangles), 0, 0);
    ok &=
      checkNear(name + ": off-plane triangles", static_cast<double>(res.offPlaneTriangles), 0, 0);
  }
  if (!any)
  {
    return 125;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
