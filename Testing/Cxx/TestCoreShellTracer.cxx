// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell::ShellTracer on the paper's Fig. 5 case: the shell between concentric spheres of
// radii 1 (M0) and 0.5 (M1), f(r) = (1/r - 1)/(1/0.5 - 1), where every integral curve is a
// radial line. Checks: every curve from M0 reaches M1 (reason 1) and ends on the M1 triangle
// it crosses (distance <= 1e-9 of the bounding-box diagonal); the largest angle between a
// curve's end point and its seed's radial direction is under 0.5 degree with Integrator 1 and
// 2, and smaller with 2 than with 0; levelPoints gives f = level to 1e-6 in increasing order;
// seeds outside the mesh end with reason 3. A slab whose vertex gradient at one M0 vertex
// points out of the shell (as at a crease of M0): curves from that vertex and from points
// next to it still reach M1 (no reason 2), with every integrator.
#include "HexShellSphereShell.h"
#include "HexShellTestUtilities.h"
#include "KuhnSlab.h"
#include "tracing/ShellTracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
// The parameters these checks' bounds were set with: step 0.5 (TraceParams' default is 0.2).
TraceParams halfStep(int integrator = static_cast<int>(TracerIntegrator::RK4))
{
  TraceParams prm;
  prm.integrator = static_cast<TracerIntegrator>(integrator);
  prm.stepLength = 0.5;
  return prm;
}

// P1 value of f at p (located from the hint tet).
double p1Field(const ShellTracer& tr, const SphereShell& s, const double p[3], std::int64_t hintTet, bool& inside)
{
  const TetLocation loc = tr.locate(p, StartHint::tet(hintTet));
  inside = loc.inside;
  double f = 0;
  for (int i = 0; i < 4; ++i)
  {
    f += loc.bary[i] * s.field[s.tets[4 * loc.tet + i]];
  }
  return f;
}

// Curves from an M0 vertex whose vertex gradient points out of the slab, and from points of
// M0 next to it, for the three integrators: all must reach M1.
bool creaseSeeds()
{
  bool ok = true;
  const int n = 4;
  std::vector<double> pts;
  std::vector<std::int64_t> tets;
  std::vector<int> boundary;
  kuhnSlab(n, pts, tets, boundary);
  const std::int64_t np = static_cast<std::int64_t>(boundary.size());
  std::vector<double> f(np), g(3 * np);
  for (std::int64_t i = 0; i < np; ++i)
  {
    f[i] = pts[3 * i];
    g[3 * i] = 1.0;
    g[3 * i + 1] = g[3 * i + 2] = 0.0;
  }
  const std::int64_t v = (2 * (n + 1) + 2) * (n + 1); // (0, 0.5, 0.5)
  g[3 * v] = -1.0; // points out of the shell through M0
  g[3 * v + 1] = 0.3;
  ShellTracer tr;
  TracerMesh m{ pts.data(), np, tets.data(), static_cast<std::int64_t>(tets.size() / 4), f.data(), g.data(), nullptr,
    boundary.data() };
  if (!check("crease slab build", tr.build(m).ok()))
  {
    return false;
  }
  std::int64_t incident = -1;
  for (std::int64_t t = 0; t < m.numberOfTets && incident < 0; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      incident = tets[4 * t + i] == v ? t : incident;
    }
  }
  const std::int64_t w = v + (n + 1); // (0, 0.75, 0.5), the next M0 vertex
  for (int integrator = 0; integrator < 3; ++integrator)
  {
    const TraceParams prm = halfStep(integrator);
    const std::string tag = "crease seed, integrator " + std::to_string(integrator) + ": ";
    const TracedCurve a = tr.trace(&pts[3 * v], StartHint::vertex(v), prm);
    const TracedCurve b = tr.trace(&pts[3 * v], StartHint::tet(incident), prm);
    // a point of M0 at 90% of the way to v, given by a triangle hint
    double q[3];
    for (int c = 0; c < 3; ++c)
    {
      q[c] = 0.9 * pts[3 * v + c] + 0.1 * pts[3 * w + c];
    }
    const TracedCurve c = tr.trace(q, StartHint::vertex(v), prm);
    for (const TracedCurve* curve : { &a, &b, &c })
    {
      const double fEnd = curve->field.empty() ? -1 : curve->field.back();
      ok &= check(tag + "reaches M1 (reason " + std::to_string(static_cast<int>(curve->reason)) + ")",
        curve->reason == Termination::ReachedM1);
      ok &= checkRange(tag + "f at the end", fEnd, 1 - 1e-12, 1 + 1e-12);
      double fMin = 1;
      for (std::size_t k = 1; k < curve->field.size(); ++k)
      {
        fMin = std::min(fMin, curve->field[k]);
      }
      ok &= checkRange(tag + "f after the start", fMin, 0, 1);
    }
  }
  return ok;
}

// 500 seeds on M0: vertices spread over the sphere, every other one given as a point inside an
// M0 triangle (triangle hint) instead of a vertex; every curve reaches M1 on its triangle.
bool checkSphereCurves(const SphereShell& s, const ShellTracer& tr, double diag)
{
  bool ok = true;
  const std::int64_t nOuter = static_cast<std::int64_t>(s.outerTriangles.size() / 2 + 2);
  const int nSeeds = 500;
  double maxAngle[3] = { 0, 0, 0 };
  for (int integ = 0; integ < 3; ++integ)
  {
    const TraceParams prm = halfStep(integ);
    int reached = 0;
    double worstOnFace = 0, worstRadius = 0;
    for (int k = 0; k < nSeeds; ++k)
    {
      double seed[3];
      StartHint hint;
      if (k % 2 == 0)
      {
        const std::int64_t v = (static_cast<std::int64_t>(k) * 7919) % nOuter;
        std::copy(&s.points[3 * v], &s.points[3 * v] + 3, seed);
        hint = StartHint::vertex(v);
      }
      else
      {
        const auto& tri = s.outerTriangles[(static_cast<std::size_t>(k) * 104729) % s.outerTriangles.size()];
        const double w[3] = { 0.2, 0.3, 0.5 };
        for (int c = 0; c < 3; ++c)
        {
          seed[c] = w[0] * s.points[3 * tri[0] + c] + w[1] * s.points[3 * tri[1] + c] + w[2] * s.points[3 * tri[2] + c];
        }
        hint = StartHint::triangle(tri[0], tri[1], tri[2]);
      }
      const TracedCurve c = tr.trace(seed, hint, prm);
      if (!c.ok() || c.reason != Termination::ReachedM1 || c.endFace < 0)
      {
        if (reached == k)
        {
          std::cerr << "FAIL: integrator " << integ << " seed " << k << " reason " << int(c.reason) << " "
                    << c.message << "\n";
        }
        continue;
      }
      ++reached;
      const double* end = &c.points[c.points.size() - 3];
      maxAngle[integ] = std::max(maxAngle[integ], radialAngleDegrees(seed, end));
      std::int64_t ids[3];
      tr.faceVertices(c.endTet, c.endFace, ids);
      const double d = pointTriangleDistance(end, &s.points[3 * ids[0]], &s.points[3 * ids[1]], &s.points[3 * ids[2]]);
      worstOnFace = std::max(worstOnFace, d);
      worstRadius = std::max(worstRadius,
        std::abs(std::sqrt(end[0] * end[0] + end[1] * end[1] + end[2] * end[2]) - 0.5));
      if (std::abs(c.field.back() - 1.0) > 1e-12)
      {
        worstOnFace = std::max(worstOnFace, 1.0); // f at the end must be 1 (on M1)
      }
    }
    std::cout << "integrator " << integ << ": reached M1 " << reached << "/" << nSeeds << ", max angle "
              << maxAngle[integ] << " deg, max distance of the end point to its M1 triangle " << worstOnFace
              << ", max ||end| - 0.5| " << worstRadius << "\n";
    ok &= checkNear("integrator " + std::to_string(integ) + ": curves reaching M1", reached, nSeeds, 0);
    ok &= checkRange("integrator " + std::to_string(integ) + ": end point distance to its M1 triangle / diagonal",
      worstOnFace / diag, 0, 1e-9);
    // The faceted M1 lies within the sagitta of its triangles of the sphere r = 0.5.
    ok &= checkRange("integrator " + std::to_string(integ) + ": ||end| - 0.5|", worstRadius, 0, 2e-3);
  }
  ok &= checkRange("max angle, Euler (deg)", maxAngle[1], 0, 0.5);
  ok &= checkRange("max angle, RK4 (deg)", maxAngle[2], 0, 0.5);
  ok &= check("RK4 max angle < constant-per-tet max angle", maxAngle[2] < maxAngle[0]);
  return ok;
}

// levelPoints: f (P1) at each returned point equals its level; points in curve order.
bool checkLevelPoints(const SphereShell& s, const ShellTracer& tr)
{
  bool ok = true;
  const std::int64_t nOuter = static_cast<std::int64_t>(s.outerTriangles.size() / 2 + 2);
  {
    const std::vector<double> levels = { 0.0, 0.1, 0.25, 1.0 / 3.0, 0.5, 2.0 / 3.0, 0.9, 1.0 };
    double worstF = 0, worstR = 0;
    int bad = 0;
    for (int integ = 0; integ < 3; ++integ)
    {
      const TraceParams prm = halfStep(integ);
      for (int k = 0; k < 100; ++k)
      {
        const std::int64_t v = (static_cast<std::int64_t>(k) * 31337) % nOuter;
        const double* seed = &s.points[3 * v];
        const LevelPointsResult r = tr.levelPoints(seed, StartHint::vertex(v), levels, prm);
        if (!r.ok() || r.reason != Termination::ReachedM1)
        {
          ++bad;
          continue;
        }
        double prevF = -1, prevR = 2;
        for (std::size_t i = 0; i < levels.size(); ++i)
        {
          const double* p = &r.points[3 * i];
          bool inside = false;
          const double f = p1Field(tr, s, p, tr.locate(seed, StartHint::vertex(v)).tet, inside);
          const double rad = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
          if (r.levelStatus[i] != LevelStatus::Ok || !inside || !(f > prevF) || !(rad < prevR))
          {
            if (bad++ < 5)
            {
              std::cerr << "level " << levels[i] << " status " << int(r.levelStatus[i]) << " inside " << inside
                        << " f " << f << " prevF " << prevF << " r " << rad << " prevR " << prevR << "\n";
            }
          }
          worstF = std::max(worstF, std::abs(f - levels[i]));
          // The analytic radius of the level (the P1 field differs from f(r) by O(h^2)).
          worstR = std::max(worstR, std::abs(rad - 1.0 / (1.0 + levels[i])));
          prevF = f;
          prevR = rad;
        }
        if (r.points[0] != seed[0] || r.points[1] != seed[1] || r.points[2] != seed[2])
        {
          ++bad; // level 0 is the seed itself
        }
      }
    }
    std::cout << "levelPoints: max |f - level| " << worstF << ", max |r - r(level)| " << worstR << ", bad " << bad
              << "\n";
    ok &= checkNear("levelPoints failures", bad, 0, 0);
    ok &= checkRange("levelPoints |f - level|", worstF, 0, 1e-6);
    ok &= checkRange("levelPoints |r - r_exact(level)|", worstR, 0, 5e-3);
  }
  return ok;
}

// Seeds at M0 vertices given by an arbitrary incident tet (as a locator would give them).
bool checkTetHints(const SphereShell& s, const ShellTracer& tr)
{
  bool ok = true;
  {
    std::vector<std::int64_t> anyTet(s.numberOfPoints(), -1);
    for (std::int64_t t = s.numberOfTets() - 1; t >= 0; --t)
    {
      for (int i = 0; i < 4; ++i)
      {
        anyTet[s.tets[4 * t + i]] = t;
      }
    }
    int reached = 0;
    for (std::int64_t v = 0; v < 200; ++v)
    {
      reached += tr.trace(&s.points[3 * v], StartHint::tet(anyTet[v]), halfStep()).reason == Termination::ReachedM1;
    }
    ok &= checkNear("vertex seeds with tet hints reaching M1", reached, 200, 0);
  }
  return ok;
}

// Seeds outside the mesh: in the hole, beyond M0, without a hint; the step limit.
bool checkOutsideSeeds(const SphereShell& s, const ShellTracer& tr)
{
  bool ok = true;
  {
    const double hole[3] = { 0.01, 0.02, 0.0 };
    const double far[3] = { 3.0, 0.0, 0.0 };
    TracedCurve a = tr.trace(hole, StartHint::vertex(0));
    TracedCurve b = tr.trace(far, StartHint::tet(0));
    TracedCurve c = tr.trace(far, StartHint());
    ok &= check("seed in the hole: reason 3, one point",
      a.ok() && a.reason == Termination::LeftMesh && a.points.size() == 3);
    ok &= check("seed beyond M0: reason 3, one point",
      b.ok() && b.reason == Termination::LeftMesh && b.points.size() == 3);
    ok &= check("seed without hint: reason 3", c.ok() && c.reason == Termination::LeftMesh);
    const LevelPointsResult lr = tr.levelPoints(far, StartHint::tet(0), { 0.0, 1.0 });
    ok &= check("levelPoints outside: NotReached",
      lr.ok() && lr.reason == Termination::LeftMesh && lr.levelStatus[1] == LevelStatus::NotReached);
    // An interior seed halfway: level 0 is below its f.
    const double mid[3] = { 0.0, 0.0, -0.7 };
    const LevelPointsResult lm = tr.levelPoints(mid, StartHint::tet(tr.locate(mid, StartHint::vertex(0)).tet), { 0.0, 1.0 });
    ok &= check("interior seed: level 0 below start",
      lm.reason == Termination::ReachedM1 && lm.levelStatus[0] == LevelStatus::BelowStart &&
        lm.levelStatus[1] == LevelStatus::Ok);
    TraceParams few;
    few.maximumNumberOfSteps = 3;
    TracedCurve d = tr.trace(&s.points[0], StartHint::vertex(0), few);
    ok &= check("step limit: reason 4, 4 points", d.reason == Termination::StepLimit && d.points.size() == 12);
  }
  return ok;
}

// Bad input.
bool checkBadInput()
{
  bool ok = true;
  {
    ShellTracer bad;
    TracerMesh e;
    ok &= check("empty mesh rejected", bad.build(e).status == Status::InvalidInput);
    std::vector<std::int64_t> flat = { 0, 1, 2, 3 };
    std::vector<double> pts = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 }, f(4, 0.0), g(12, 0.0);
    TracerMesh d{ pts.data(), 4, flat.data(), 1, f.data(), g.data(), nullptr, nullptr };
    const Result r = bad.build(d);
    ok &= check("flat tet rejected: " + r.message, r.status == Status::InvalidInput);
  }
  return ok;
}
}

int TestCoreShellTracer(int, char*[])
{
  bool ok = true;
  SphereShell s;
  std::string why;
  const auto t0 = std::chrono::steady_clock::now();
  // Level-4 icospheres (edge 0.077 on M0, 0.039 on M1), tets of volume <= 5e-5: 133k tets.
  if (!makeSphereShell(4, 4, 5e-5, s, 1.5, &why))
  {
    std::cerr << "FAIL: sphere shell: " << why << "\n";
    return EXIT_FAILURE;
  }
  const double diag = 2.0 * std::sqrt(3.0);
  std::cout << "sphere shell: " << s.numberOfPoints() << " points, " << s.numberOfTets() << " tets ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";

  ShellTracer tr;
  TracerMesh m;
  m.points = s.points.data();
  m.numberOfPoints = s.numberOfPoints();
  m.tets = s.tets.data();
  m.numberOfTets = s.numberOfTets();
  m.field = s.field.data();
  m.vertexGradient = s.vertexGradient.data();
  m.cellGradient = s.cellGradient.data();
  m.boundary = s.boundary.data();
  Result br = tr.build(m);
  ok &= check("build: " + br.message, br.ok());
  if (!br.ok())
  {
    return EXIT_FAILURE;
  }
  ok &= checkNear("M0 boundary faces", double(tr.boundaryFaceCounts()[2]), double(s.outerTriangles.size()), 0);
  ok &= checkNear("M1 boundary faces", double(tr.boundaryFaceCounts()[1]), double(s.innerTriangles.size()), 0);
  ok &= checkNear("other boundary faces", double(tr.boundaryFaceCounts()[3]), 0, 0);
  ok &= checkSphereCurves(s, tr, diag);
  ok &= checkLevelPoints(s, tr);
  ok &= checkTetHints(s, tr);
  ok &= checkOutsideSeeds(s, tr);
  ok &= creaseSeeds();
  ok &= checkBadInput();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
