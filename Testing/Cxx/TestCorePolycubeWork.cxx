// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/PolycubeWork without VTK: the budgets count exactly what is charged (nested budgets
// each, an isolating one keeps its charges from the outer ones), a charge over a budget throws
// naming the innermost budget spent; computePolycube on a round torus keeps its valid map
// within the default budget with the same work on every run, and with a budget of 2 units
// per triangle (of 50,000) stops with `valid` false,
// `budgetSpent` set, complete arrays, an issue that names the budget and no more work than
// the budget and one charge.
#include "HexShellTestUtilities.h"
#include "PolycubeTestMeshes.h"
#include "polycube/Polycube.h"
#include "polycube/PolycubeWork.h"

#include <cmath>
#include <iostream>

using namespace hexshell;
using hexshell_test::check;
using hexshell_test::checkNear;
using hexshell_test::checkRange;
using hexshell_test::makeTorus;

namespace
{
// Charges `units`; returns the budget named by the exception, or nullptr if none was thrown.
const WorkBudget* chargeCatching(double units)
{
  try
  {
    chargeWork(units);
  }
  catch (const WorkBudgetSpent& e)
  {
    return e.budget;
  }
  return nullptr;
}

bool testBudgets()
{
  bool ok = true;
  ok &= check("no budget: a charge never throws", chargeCatching(1e12) == nullptr);
  ok &= checkNear("no budget: nothing spent", workSpent(), 0, 0);
  WorkBudget outer(100);
  ok &= check("outer: 30 of 100", chargeCatching(30) == nullptr);
  {
    WorkBudget inner(50);
    ok &= check("inner: 40 of 50", chargeCatching(40) == nullptr);
    ok &= checkNear("inner: spent", inner.spent(), 40, 0);
    ok &= checkNear("outer counts the inner charges", outer.spent(), 70, 0);
    ok &= check("inner: 60 of 50 throws, naming the inner budget", chargeCatching(20) == &inner);
    ok &= check("inner: exceeded", inner.exceeded() && !outer.exceeded());
    ok &= check("inner: every later charge throws", chargeCatching(1) == &inner);
    ok &= checkNear("inner: no more counted once exceeded", inner.spent(), 60, 0);
    ok &= checkNear("outer: 70 + 20 + 1", outer.spent(), 91, 0);
  }
  {
    WorkBudget isolated(0.0, true);
    ok &= check("isolated, unlimited: no throw", chargeCatching(1e9) == nullptr);
    ok &= checkNear("isolated: its own count", isolated.spent(), 1e9, 0);
  }
  ok &= checkNear("outer: the isolated charge is not counted", outer.spent(), 91, 0);
  ok &= check("outer: 100 of 100", chargeCatching(9) == nullptr);
  ok &= check("outer: 101 of 100 throws", chargeCatching(1) == &outer);
  ok &= checkNear("workSpent: the innermost budget", workSpent(), 101, 0);
  return ok;
}
}

int TestCorePolycubeWork(int, char*[])
{
  bool ok = testBudgets();

  std::vector<double> xyz;
  std::vector<Triangle> tris;
  makeTorus(1.0, 0.4, 48, 24, xyz, tris);
  const double nt = static_cast<double>(tris.size());
  PolycubeParams params;
  const PolycubeResult a = computePolycube(xyz, tris, params);
  const PolycubeResult b = computePolycube(xyz, tris, params);
  std::cout << "round torus: " << a.work / nt << " work units per triangle of "
            << params.workPerTriangle << "\n";
  ok &= check("default budget: valid\n" + a.summary(), a.ok() && a.valid);
  ok &= check("default budget: not spent", !a.budgetSpent);
  ok &= checkNear("default budget: at least 50,000 triangles counted", a.workBudget,
    params.workPerTriangle * workMinimumTriangles, 0);
  ok &= checkRange("default budget: work within it", a.work, 60 * nt, a.workBudget);
  ok &= checkNear("the same work on a second run", b.work, a.work, 0);
  ok &= check("the same labels on a second run", a.labels == b.labels);
  ok &= check("the same P0 on a second run", a.coordinates == b.coordinates);

  PolycubeParams small = params;
  // 2 units per triangle of 50,000: 1e5 units, 43 per triangle of the torus, which the
  // labeling's deformation alone (6 solves of solveWork = 10 per triangle) exceeds.
  small.workPerTriangle = 2;
  const PolycubeResult s = computePolycube(xyz, tris, small);
  ok &= check("2 per triangle: a result", s.ok());
  ok &= check("2 per triangle: stopped, not valid", s.budgetSpent && !s.valid);
  const double budget = 2 * workMinimumTriangles;
  ok &= checkNear("2 per triangle: budget", s.workBudget, budget, 0);
  // The charge that crosses the budget is counted; the largest is an embedding's solves.
  ok &= checkRange("2 per triangle: work at most the budget and one charge", s.work, budget,
    budget + embeddingSolveWork * nt);
  ok &= checkNear("2 per triangle: a label per triangle", static_cast<double>(s.labels.size()), nt, 0);
  ok &= checkNear("2 per triangle: P0 positions", static_cast<double>(s.coordinates.size()),
    static_cast<double>(xyz.size()), 0);
  ok &= checkNear("2 per triangle: charts per triangle",
    static_cast<double>(s.charts.chartOfTriangle.size()), nt, 0);
  bool named = false;
  for (const ChartIssue& is : s.issues)
  {
    named = named || is.reason.find("work budget") != std::string::npos;
  }
  ok &= check("2 per triangle: an issue names the budget\n" + s.summary(), named);

  PolycubeParams unlimited = params;
  unlimited.workPerTriangle = 0;
  const PolycubeResult u = computePolycube(xyz, tris, unlimited);
  ok &= check("no limit: the default budget's map", u.valid && u.labels == a.labels &&
      u.coordinates == a.coordinates && !u.budgetSpent);
  ok &= checkNear("no limit: the same work", u.work, a.work, 0);
  ok &= checkNear("no limit: no budget", u.workBudget, 0, 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
