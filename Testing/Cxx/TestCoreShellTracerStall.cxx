// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell::ShellTracer where the interpolated vertex gradients lose the way but the P1 field
// does not. The slab [0,1]^3 (M0 at x = 0, M1 at x = 1, f = x, so the per-tet gradient is
// (1, 0, 0) everywhere), with the vertex gradients inside a ball of radius 0.35 around an
// interior vertex c = (2/3, 1/2, 1/2) replaced by
//  - a sink, g(v) = c - v: the interpolated field then vanishes at c and draws the curves to it
//    (as vertex averages of per-tet gradients do where the tets across a thin part of a shell
//    are slivers with wildly different gradients);
//  - a vortex about the line through c along x, g(v) = (0, -(z - 1/2), y - 1/2): curves circle
//    there and f stops rising.
// For each of them and each integrator, curves from every M0 vertex and from the centre of
// every M0 triangle: every curve reaches M1 (reason 1) within the step limit, ends at x = 1 to
// 1e-9 with f = 1 to 1e-12, and levelPoints gives, for the levels 0, 1/3, 2/3 and 1, points with
// x = level to 1e-9 (f = x here), all Ok. Some curves must pass within 0.1 of c (the case is
// exercised). Curves that never come within 0.5 of c are the same, bit for bit, as on the slab
// with the true gradients everywhere (nothing changes where nothing stalls).
#include "HexShellTestUtilities.h"
#include "KuhnSlab.h"
#include "tracing/ShellTracer.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
struct Seed
{
  double x[3];
  StartHint hint;
};

double distance(const double* a, const double* b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The curves of one broken field against the true one's; false on any failed check.
bool checkCase(const std::string& name, const ShellTracer& broken, const ShellTracer& sound,
  const std::vector<Seed>& seeds, const double c[3])
{
  bool ok = true;
  const std::vector<double> levels = { 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0 };
  for (int integrator = 0; integrator < 3; ++integrator)
  {
    TraceParams prm;
    prm.integrator = static_cast<TracerIntegrator>(integrator);
    const std::string tag = name + ", integrator " + std::to_string(integrator) + ": ";
    int failed = 0, near = 0, untouched = 0, changed = 0, levelFailed = 0;
    double worstEnd = 0, worstField = 0, worstLevel = 0;
    int maxSteps = 0;
    for (const Seed& s : seeds)
    {
      const TracedCurve cv = broken.trace(s.x, s.hint, prm);
      double closest = 1e30;
      for (std::size_t k = 0; k < cv.field.size(); ++k)
      {
        closest = std::min(closest, distance(&cv.points[3 * k], c));
      }
      near += closest < 0.1;
      if (cv.reason != Termination::ReachedM1 || cv.field.empty())
      {
        if (failed++ == 0)
        {
          std::cerr << tag << "seed (" << s.x[0] << ", " << s.x[1] << ", " << s.x[2] << ") ended with reason "
                    << static_cast<int>(cv.reason) << " after " << cv.numberOfSteps << " steps\n";
        }
        continue;
      }
      maxSteps = std::max(maxSteps, cv.numberOfSteps);
      worstEnd = std::max(worstEnd, std::abs(cv.points[cv.points.size() - 3] - 1.0));
      worstField = std::max(worstField, std::abs(cv.field.back() - 1.0));
      const LevelPointsResult lp = broken.levelPoints(s.x, s.hint, levels, prm);
      for (std::size_t k = 0; k < levels.size(); ++k)
      {
        if (!lp.ok() || lp.levelStatus[k] != LevelStatus::Ok)
        {
          ++levelFailed;
          continue;
        }
        worstLevel = std::max(worstLevel, std::abs(lp.points[3 * k] - levels[k]));
      }
      if (closest > 0.5)
      {
        const TracedCurve ref = sound.trace(s.x, s.hint, prm);
        ++untouched;
        changed += ref.points != cv.points || ref.field != cv.field || ref.reason != cv.reason;
      }
    }
    ok &= checkNear(tag + "curves that did not reach M1", failed, 0, 0);
    ok &= checkRange(tag + "curves through the broken ball (within 0.1 of c)", near, 1, 1e9);
    ok &= checkRange(tag + "end points' |x - 1|", worstEnd, 0, 1e-9);
    ok &= checkRange(tag + "end points' |f - 1|", worstField, 0, 1e-12);
    ok &= checkNear(tag + "level points not Ok", levelFailed, 0, 0);
    ok &= checkRange(tag + "level points' |x - level|", worstLevel, 0, 1e-9);
    ok &= checkRange(tag + "steps of the longest curve", maxSteps, 1, TraceParams().maximumNumberOfSteps - 1);
    ok &= checkRange(tag + "curves far from the ball compared", untouched, 10, 1e9);
    ok &= checkNear(tag + "of them, curves that differ from the true field's", changed, 0, 0);
  }
  return ok;
}
}

int TestCoreShellTracerStall(int, char*[])
{
  const int n = 6;
  std::vector<double> pts;
  std::vector<std::int64_t> tets;
  std::vector<int> boundary;
  kuhnSlab(n, pts, tets, boundary);
  const std::int64_t np = static_cast<std::int64_t>(boundary.size());
  const std::int64_t nt = static_cast<std::int64_t>(tets.size() / 4);
  std::vector<double> f(np), trueGradient(3 * np);
  for (std::int64_t i = 0; i < np; ++i)
  {
    f[i] = pts[3 * i];
    trueGradient[3 * i] = 1.0;
    trueGradient[3 * i + 1] = trueGradient[3 * i + 2] = 0.0;
  }
  const double c[3] = { 4.0 / n, 3.0 / n, 3.0 / n };
  const double radius = 0.35;
  std::vector<double> sink = trueGradient, vortex = trueGradient;
  int broken = 0;
  for (std::int64_t i = 0; i < np; ++i)
  {
    const double* x = &pts[3 * i];
    if (distance(x, c) < radius)
    {
      ++broken;
      for (int k = 0; k < 3; ++k)
      {
        sink[3 * i + k] = c[k] - x[k];
      }
      vortex[3 * i] = 0.0;
      vortex[3 * i + 1] = -(x[2] - c[2]);
      vortex[3 * i + 2] = x[1] - c[1];
    }
  }
  bool ok = checkRange("vertices with a broken gradient", broken, 20, 200);

  auto build = [&](ShellTracer& tr, const std::vector<double>& g, const std::string& what)
  {
    const TracerMesh m{ pts.data(), np, tets.data(), nt, f.data(), g.data(), nullptr, boundary.data() };
    const Result r = tr.build(m);
    return check(what + " build: " + r.message, r.ok());
  };
  ShellTracer sound, withSink, withVortex;
  ok &= build(sound, trueGradient, "slab");
  ok &= build(withSink, sink, "sink");
  ok &= build(withVortex, vortex, "vortex");
  if (!ok)
  {
    return EXIT_FAILURE;
  }

  // Seeds: every M0 vertex, and the centre of every M0 triangle.
  std::vector<Seed> seeds;
  for (std::int64_t i = 0; i < np; ++i)
  {
    if (boundary[i] == 0)
    {
      seeds.push_back({ { pts[3 * i], pts[3 * i + 1], pts[3 * i + 2] }, StartHint::vertex(i) });
    }
  }
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (sound.faceKind(t, i) == static_cast<int>(Termination::ReachedM0))
      {
        std::int64_t v[3];
        sound.faceVertices(t, i, v);
        Seed s{ { 0, 0, 0 }, StartHint::triangle(v[0], v[1], v[2]) };
        for (int k = 0; k < 3; ++k)
        {
          s.x[k] = (pts[3 * v[0] + k] + pts[3 * v[1] + k] + pts[3 * v[2] + k]) / 3.0;
        }
        seeds.push_back(s);
      }
    }
  }
  ok &= checkNear("seeds", static_cast<double>(seeds.size()), (n + 1) * (n + 1) + 2 * n * n, 0);
  ok &= checkCase("sink", withSink, sound, seeds, c);
  ok &= checkCase("vortex", withVortex, sound, seeds, c);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
