// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The automatic labeling (Core computeLabeling: deformation, ICM, repairs, then the local
// search of searchLabeling) on organic models of genus 0, 1 and 4 whose repairs alone leave
// issues (corners of four charts, boundary loops of two or three corners, chords): the labeling
// must pass every check of analyzeCharts (no issue at all), with an even number of corners of
// exactly three charts each, and chart counts that follow the shape (not one cube). Measured: bob 19 charts / 36 corners, kitten 15 / 28, fertility 36 / 80, bunny
// 25 / 46, blub 22 / 40. Also: searchLabeling on an already valid labeling makes no move.
// facingSideIssues: fertility's labeling has a +Y band between two parts of one +Z chart (and
// of one -Z chart) that face each other on one plane (measured 4 issues: the band and the two
// charts, with the edges of one chart pair on one line counted too); repairFacingSides lowers
// them (measured 4 -> 2, at least one asserted) and keeps the labeling valid; the other models
// have none.
// Skipped (125) when the shared models are absent.
#include "HexShellData.h"
#include "HexShellTestUtilities.h"
#include "polycube/Polycube.h"
#include "polycube/PolycubeLabelSearch.h"
#include "polycube/PolycubeLabeling.h"
#include "polycube/PolycubeMesh.h"

#include "vtkPolyData.h"
#include "vtkTimerLog.h"

#include <iostream>
#include <string>

using namespace hexshell_test;

int TestPolycubeLabelSearch(int, char*[])
{
  bool ok = true;
  bool any = false;
  struct Model
  {
    const char* file;
    int chartsLo, chartsHi;
    int facingLo, facingHi; ///< facing-side issues of the labeling
  };
  const Model models[] = { { "bob_tri.obj", 12, 30, 0, 0 }, { "kitten.nf20k.off", 10, 30, 0, 0 },
    { "fertility.off", 24, 60, 2, 8 }, { "bunny.obj", 12, 40, 0, 0 },
    { "blub_triangulated.obj", 12, 40, 0, 0 } };
  for (const Model& m : models)
  {
    const std::string path = modelPath(m.file);
    if (path.empty())
    {
      continue;
    }
    any = true;
    auto pd = readSurface(path);
    std::vector<double> xyz;
    std::vector<hexshell::Triangle> tris;
    std::string why;
    if (!pd || !hexshell::polyDataToTriangles(pd, xyz, tris, why))
    {
      std::cout << "FAIL: " << m.file << " could not be read: " << why << "\n";
      ok = false;
      continue;
    }
    hexshell::PolycubeMesh mesh;
    ok &= check(std::string(m.file) + ": mesh built", mesh.build(xyz, tris).ok());
    const hexshell::PolycubeParams params;
    std::vector<double> deformed;
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    std::vector<int> labels = hexshell::computeLabeling(mesh, params, deformed);
    timer->StopTimer();
    const hexshell::ChartStructure cs = hexshell::analyzeCharts(mesh, labels);
    std::cout << m.file << ": " << cs.numberOfCharts() << " charts, " << cs.corners.size()
              << " corners, " << cs.issues.size() << " issues, " << timer->GetElapsedTime()
              << " s\n";
    for (std::size_t k = 0; k < cs.issues.size() && k < 5; ++k)
    {
      std::cout << "  issue: chart " << cs.issues[k].chart << ": " << cs.issues[k].reason << "\n";
    }
    ok &= checkNear(std::string(m.file) + ": labeling issues", static_cast<double>(cs.issues.size()), 0, 0);
    ok &= checkRange(std::string(m.file) + ": charts", cs.numberOfCharts(), m.chartsLo, m.chartsHi);
    ok &= checkNear(std::string(m.file) + ": corners even", static_cast<double>(cs.corners.size() % 2), 0, 0);
    int notThree = 0;
    for (std::int64_t v : cs.corners)
    {
      notThree += cs.chartsOfVertex[v].size() != 3;
    }
    ok &= checkNear(std::string(m.file) + ": corners of other than three charts", notThree, 0, 0);
    // No bound on the time here (speed is bench_polycube's): a runaway search is bounded by
    // the search's own work budget, which TestCorePolycubeWork checks.
    // A valid labeling is left alone.
    std::vector<int> again = labels;
    const int moves = hexshell::searchLabeling(mesh, deformed, 1.0, again, 50);
    ok &= checkNear(std::string(m.file) + ": moves on a valid labeling", moves, 0, 0);
    ok &= check(std::string(m.file) + ": valid labeling unchanged", again == labels);
    // Sides facing each other on one plane (zero-width charts).
    const std::size_t facing = hexshell::facingSideIssues(mesh, cs, deformed).size();
    std::cout << m.file << ": " << facing << " facing-side issues\n";
    ok &= checkRange(std::string(m.file) + ": facing-side issues", static_cast<double>(facing),
      m.facingLo, m.facingHi);
    if (facing > 0)
    {
      std::vector<int> repaired = labels;
      const std::size_t after = hexshell::repairFacingSides(mesh, deformed,
        hexshell::labelingBoundaryWeight(mesh, params), repaired);
      const hexshell::ChartStructure rs = hexshell::analyzeCharts(mesh, repaired);
      ok &= checkNear(std::string(m.file) + ": facing count returned",
        static_cast<double>(after),
        static_cast<double>(hexshell::facingSideIssues(mesh, rs, deformed).size()), 0);
      std::cout << m.file << ": " << after << " facing-side issues after the search\n";
      // The edges of one chart pair on one line (one convex, one concave) count whether or not
      // they overlap: on fertility the repaired labeling keeps two such pairs (+Z chart and +Y
      // band; measured: the overlap rule alone reports none on it).
      int oneLine = 0;
      for (const hexshell::ChartIssue& is : hexshell::facingSideIssues(mesh, rs, deformed))
      {
        std::cout << "  facing: chart " << is.chart << ": " << is.reason << "\n";
        oneLine += is.related.size() == 2 && is.related[0] == is.related[1];
      }
      ok &= checkRange(std::string(m.file) + ": one-line facing pairs after the search",
        oneLine, after > 0 ? 1 : 0, static_cast<double>(after));
      ok &= checkNear(std::string(m.file) + ": issues after the facing search",
        static_cast<double>(rs.issues.size()), 0, 0);
      ok &= checkRange(std::string(m.file) + ": facing-side issues after the search",
        static_cast<double>(after), 0, static_cast<double>(facing) - 1);
    }
  }
  if (!any)
  {
    return 125;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
