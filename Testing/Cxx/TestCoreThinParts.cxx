// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core: the early refusal of the adaptive offset (findThinPlaces; buildOffset before its rounds)
// on unions of boxes whose widths are known exactly. MinimumThicknessRatio 0.5 at |d| = 0.1, so
// the floor is 0.05 and a part must be at least 0.1 wide for an offset of the floor to fit.
// - A dumbbell: two cubes of 0.5 joined by a slab 2 long, 0.5 wide, w thick, inward d = -0.1
//   (the uniform offset loses the slab: two components). w = 0.09: the slab is lost (its middle
//   1.0 from the cubes, its thickness measured as 0.09), and buildOffset refuses at once naming
//   a point of the slab's middle and 0.09. w = 0.11, just thick enough: nothing lost, no bridge.
//   w = 0.16: the adaptive rounds give M1 with M0's topology, the thickness at or above the floor.
// - A C: a square ring 1.5 across (hole 0.5) cut across one side by a gap g, outward d = 0.1 (the
//   uniform offset closes the gap: genus 1). g = 0.04: the two sides of the gap, in separate thin
//   regions, are a bridge 0.04 wide, and buildOffset refuses naming the gap and 0.04. g = 0.12:
//   no bridge.
#include "CoreOffsetTestTools.h"
#include "HexShellTestUtilities.h"
#include "offset/LocalThickness.h"
#include "offset/ShellOffset.h"

#include <cmath>
#include <cstdlib>
#include <string>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
constexpr double kD = 0.1, kRatio = 0.5, kFloor = kRatio * kD;

TriangleSurface dumbbell(double w)
{
  const std::vector<double> xs = gridLines(0, 3, 0.05), ys = gridLines(0, 0.5, 0.05);
  const std::vector<double> zs = { 0, 0.1, 0.25 - 0.5 * w, 0.25 + 0.5 * w, 0.4, 0.5 };
  return boxUnion(xs, ys, zs, [&](int i, int, int k) {
    const double cx = 0.5 * (xs[i] + xs[i + 1]);
    return cx < 0.5 || cx > 2.5 || k == 2;
  });
}

TriangleSurface cShape(double g)
{
  const double y0 = 0.75 - 0.5 * g, y1 = 0.75 + 0.5 * g;
  const std::vector<double> xs = gridLines(0, 1.5, 0.05), ys = gridLines(0, 1.5, 0.05, { y0, y1 });
  const std::vector<double> zs = gridLines(0, 0.5, 0.1);
  return boxUnion(xs, ys, zs, [&](int i, int j, int) {
    const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
    const bool hole = cx > 0.5 && cx < 1.0 && cy > 0.5 && cy < 1.0;
    const bool gap = cx > 1.0 && cy > y0 && cy < y1;
    return !hole && !gap;
  });
}

bool start(OffsetRun& run, const TriangleSurface& m0, std::string& error)
{
  run.m0 = m0;
  run.rep0 = analyzeSurface(run.m0.xyz, run.m0.tris);
  run.contour = marchingTetrahedra;
  run.percent = false;
  return check("the test solid is one closed surface: " + run.rep0.describeProblems(),
           run.rep0.isValidClosedSurface() && run.rep0.components == 1 && run.rep0.genus == 0) &&
    prepareM0(run, error);
}

ThinPlaces thinPlaces(const OffsetRun& run, int side)
{
  return findThinPlaces(
    run.oracle0, std::vector<double>(run.m0.xyz.size() / 3, kFloor), side, 2 * kD, 1.0, ParallelFor());
}

/// buildOffset at d with MinimumThicknessRatio 0.5; false with the error.
bool offset(OffsetRun& run, double d, std::string& error)
{
  OffsetSettings s;
  s.thickness = d;
  s.percent = false;
  s.minimumThicknessRatio = kRatio;
  std::string warning;
  return chooseSpacing(run, s, error, warning) && buildOffset(run, s, error);
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

/// The first coordinates "(x, y, z)" after `key` in the message.
std::array<double, 3> placeAfter(const std::string& text, const std::string& key)
{
  std::array<double, 3> p{ { 1e300, 1e300, 1e300 } };
  const std::size_t at = text.find(key);
  if (at != std::string::npos)
  {
    const char* c = text.c_str() + at + key.size();
    char* end = nullptr;
    for (double& x : p)
    {
      x = std::strtod(c, &end);
      c = end + 1;
    }
  }
  return p;
}
}

int TestCoreThinParts(int, char*[])
{
  bool ok = true;
  // The slab thinner than twice the floor: lost, and refused before the adaptive rounds.
  {
    OffsetRun run;
    std::string error;
    ok &= check("dumbbell w = 0.09: prepareM0: " + error, start(run, dumbbell(0.09), error));
    const ThinPlaces tp = thinPlaces(run, -1);
    ok &= check("w = 0.09: a lost part", tp.lostVertex >= 0);
    if (tp.lostVertex >= 0)
    {
      ok &= checkRange("w = 0.09: the lost point lies in the slab's middle (x)", run.m0.xyz[3 * tp.lostVertex], 1.45, 1.55);
    }
    ok &= checkRange("w = 0.09: distance from where the offset fits (the slab's half length)", tp.lostDistance, 0.9, 1.05);
    ok &= checkNear("w = 0.09: the slab's thickness (median)", tp.lostWidth, 0.09, 1e-9);
    ok &= checkNear("w = 0.09: the slab's thickness (largest)", tp.lostWidthMaximum, 0.09, 1e-9);
    ok &= checkRange("w = 0.09: the slab's share of the area", tp.lostAreaFraction, 0.5, 0.8);
    ok &= checkNear("w = 0.09: no bridge", double(tp.bridges), 0, 0);
    ok &= check("w = 0.09, d = -0.1: refused", !offset(run, -kD, error));
    ok &= check("the refusal says the offset cannot follow the slab and how thin it is: " + error,
      contains(error, "follows the input surface") && contains(error, "the solid is thinner than twice that (0.1)") &&
        contains(error, "(0.09 thick, at most 0.09)") && contains(error, "Lower MinimumThicknessRatio (under 0.45"));
    const auto p = placeAfter(error, "near (");
    ok &= checkRange("the refusal's place: x in the slab's middle", p[0], 1.45, 1.55);
    ok &= checkRange("the refusal's place: z on the slab", p[2], 0.25 - 0.046, 0.25 + 0.046);
  }
  // Just thick enough for the floor: nothing lost, no bridge.
  {
    OffsetRun run;
    std::string error;
    ok &= check("dumbbell w = 0.11: prepareM0: " + error, start(run, dumbbell(0.11), error));
    const ThinPlaces tp = thinPlaces(run, -1);
    ok &= check("w = 0.11: no lost part", tp.lostVertex < 0);
    ok &= checkNear("w = 0.11: no bridge", double(tp.bridges), 0, 0);
  }
  // Thick enough for the rounds too: an adaptive M1.
  {
    OffsetRun run;
    std::string error;
    ok &= check("dumbbell w = 0.16: prepareM0: " + error, start(run, dumbbell(0.16), error));
    ok &= check("w = 0.16, d = -0.1: an adaptive offset: " + error, offset(run, -kD, error));
    const SurfaceReport rep1 = analyzeSurface(run.m1.xyz, run.m1.tris);
    ok &= check("w = 0.16: M1 is one closed genus-0 surface",
      rep1.isValidClosedSurface() && rep1.components == 1 && rep1.genus == 0);
    double lo = 1e300;
    for (const double t : run.field.values)
    {
      lo = std::min(lo, std::abs(t));
    }
    ok &= check("w = 0.16: the thickness was lowered", !run.field.values.empty());
    ok &= checkRange("w = 0.16: the smallest thickness is at the floor or above", lo, kFloor - 1e-12, 0.08);
  }
  // A gap narrower than the floor between two sides of a C: a bridge, refused at once.
  {
    OffsetRun run;
    std::string error;
    ok &= check("C g = 0.04: prepareM0: " + error, start(run, cShape(0.04), error));
    const ThinPlaces tp = thinPlaces(run, 1);
    ok &= check("g = 0.04: a bridge", tp.bridges >= 1 && tp.bridgeVertex >= 0);
    ok &= checkNear("g = 0.04: the bridge's width", tp.bridgeWidth, 0.04, 1e-9);
    if (tp.bridgeVertex >= 0)
    {
      const double* x = &run.m0.xyz[3 * tp.bridgeVertex];
      ok &= checkRange("g = 0.04: the bridge lies in the gap's side of the C (x)", x[0], 1.0 - 1e-9, 1.5 + 1e-9);
      ok &= checkNear("g = 0.04: the bridge lies on a side of the gap (y)", std::abs(x[1] - 0.75), 0.02, 1e-9);
      ok &= checkNear("g = 0.04: the other side faces it across the gap (y)",
        std::abs(tp.bridgeFacing[1] - x[1]), 0.04, 1e-9);
    }
    ok &= check("g = 0.04, d = 0.1: refused", !offset(run, kD, error));
    ok &= check("the refusal says the offset joins two parts and how close they are: " + error,
      contains(error, "keeps the input's topology") && contains(error, "two parts of the input are only 0.04 apart") &&
        contains(error, "joins the two parts"));
    const auto p = placeAfter(error, "near (");
    ok &= checkRange("the refusal's place: x in the gap's side", p[0], 1.0 - 1e-9, 1.5 + 1e-9);
    ok &= checkNear("the refusal's place: y on the gap", std::abs(p[1] - 0.75), 0.02, 1e-6);
  }
  // A gap wider than twice the floor: no bridge.
  {
    OffsetRun run;
    std::string error;
    ok &= check("C g = 0.12: prepareM0: " + error, start(run, cShape(0.12), error));
    const ThinPlaces tp = thinPlaces(run, 1);
    ok &= checkNear("g = 0.12: no bridge", double(tp.bridges), 0, 0);
    ok &= check("g = 0.12: no lost part", tp.lostVertex < 0);
  }
  return ok ? 0 : 1;
}
