// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/ShellOffset (step 1 without VTK) on a round torus M0 (R = 2, r = 0.5: the tube is 1
// wide, the hole 3 across), with a marching-tetrahedra contour of the test's own:
// - outward d = 0.1: M1 has M0's topology, lies |d| from M0 (relative deviation < 0.1%);
// - inward d = -0.6, wider than the tube's radius: refused with AdaptiveThickness off (the
//   offset is empty; the safe thickness found is below the radius 0.5); with it on, the
//   thickness is lowered, never under MinimumThicknessRatio |d|, and M1 keeps the topology;
// - outward d = 1.6 closes the hole (parts closer than 2|d|): refused with "merges or fills a
//   handle" and a safe thickness under 1.5;
// - a given M1: a wider torus is accepted, a sphere (other genus) and a self-crossing M0 are
//   refused with messages that say so;
// - removeSmallPieces keeps the largest pieces and those wider than the extent;
// - mendCrossings unfolds an M1 whose dragged vertex makes it cross itself.
#include "CoreOffsetTestTools.h"
#include "HexShellTestUtilities.h"
#include "PolycubeTestMeshes.h"
#include "offset/ShellOffset.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
TriangleSurface torus(double R, double r)
{
  TriangleSurface s;
  makeTorus(R, r, 64, 24, s.xyz, s.tris);
  return s;
}

/// A run on M0 = `m0` ready for the offset phases (prepareM0 done).
bool start(OffsetRun& run, const TriangleSurface& m0, std::string& error)
{
  run.m0 = m0;
  run.rep0 = analyzeSurface(run.m0.xyz, run.m0.tris);
  run.contour = marchingTetrahedra;
  run.percent = false;
  return prepareM0(run, error);
}

OffsetSettings settings(double d, bool adaptive)
{
  OffsetSettings s;
  s.thickness = d;
  s.percent = false;
  s.adaptive = adaptive;
  return s;
}

bool expect(bool condition, const std::string& what)
{
  return check(what, condition);
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

/// The signed thickness that a refusal suggests after "The largest safe thickness found is about ".
double suggested(const std::string& error)
{
  const std::string key = "The largest safe thickness found is about ";
  const std::size_t at = error.find(key);
  return at == std::string::npos ? 0.0 : std::atof(error.c_str() + at + key.size());
}
}

int TestCoreShellOffset(int, char*[])
{
  bool ok = true;
  const TriangleSurface m0 = torus(2.0, 0.5);
  {
    OffsetRun run;
    std::string error, warning;
    const OffsetSettings s = settings(0.1, false);
    ok &= expect(start(run, m0, error), "prepareM0 on the torus: " + error);
    ok &= expect(chooseSpacing(run, s, error, warning), "chooseSpacing at d = 0.1: " + error);
    ok &= expect(std::abs(run.h - 0.05) < 1e-12, "grid spacing |d| / 2 = 0.05, got " + std::to_string(run.h));
    ok &= expect(buildOffset(run, s, error), "outward d = 0.1: " + error);
    const SurfaceReport rep1 = analyzeSurface(run.m1.xyz, run.m1.tris);
    ok &= expect(rep1.isValidClosedSurface() && rep1.components == 1 && rep1.genus == 1,
      "M1 at d = 0.1 is one closed genus-1 surface: " + rep1.describeProblems());
    ok &= expect(run.maxDev < 1e-3, "M1's largest relative deviation from |d| < 0.1%, got " + std::to_string(run.maxDev));
    ok &= expect(run.variable() == nullptr, "a uniform offset has no thickness field");
  }
  {
    OffsetRun run;
    std::string error, warning;
    const OffsetSettings s = settings(-0.6, false);
    ok &= expect(start(run, m0, error) && chooseSpacing(run, s, error, warning), "setup at d = -0.6: " + error);
    ok &= expect(!buildOffset(run, s, error), "inward d = -0.6 with AdaptiveThickness off is refused");
    const double safe = suggested(error);
    ok &= expect(contains(error, "too large for this model") && safe < 0 && safe > -0.5,
      "the refusal says the thickness is too large and suggests a safe one in (-0.5, 0): " + error);
  }
  {
    OffsetRun run;
    std::string error, warning;
    const OffsetSettings s = settings(-0.6, true);
    ok &= expect(start(run, m0, error) && chooseSpacing(run, s, error, warning), "setup at d = -0.6: " + error);
    ok &= expect(buildOffset(run, s, error), "inward d = -0.6 with AdaptiveThickness on: " + error);
    const SurfaceReport rep1 = analyzeSurface(run.m1.xyz, run.m1.tris);
    ok &= expect(rep1.components == 1 && rep1.genus == 1, "the adaptive M1 keeps the torus' topology");
    ok &= expect(run.variable() != nullptr, "the adaptive offset has a thickness field");
    double lo = 1e300, hi = 0;
    for (const double t : run.field.values)
    {
      lo = std::min(lo, std::abs(t));
      hi = std::max(hi, std::abs(t));
    }
    ok &= expect(lo >= 0.25 * 0.6 - 1e-12 && hi < 0.5,
      "the local thickness stays in [MinimumThicknessRatio |d|, tube radius): [" + std::to_string(lo) + ", " +
        std::to_string(hi) + "]");
  }
  {
    OffsetRun run;
    std::string error, warning;
    const OffsetSettings s = settings(1.6, false);
    ok &= expect(start(run, m0, error) && chooseSpacing(run, s, error, warning), "setup at d = 1.6: " + error);
    ok &= expect(!buildOffset(run, s, error), "outward d = 1.6 (the hole is 3 across) is refused");
    const double safe = suggested(error);
    ok &= expect(contains(error, "merges or fills a handle") && safe > 0 && safe < 1.5,
      "the refusal names the closed handle and a safe thickness in (0, 1.5): " + error);
  }
  {
    OffsetRun run;
    std::string error;
    ok &= expect(start(run, m0, error), "prepareM0: " + error);
    run.given = true;
    run.m1 = torus(2.0, 0.7);
    ok &= expect(acceptSecondSurface(run, analyzeSurface(run.m1.xyz, run.m1.tris), error),
      "a wider torus is accepted as M1: " + error);
  }
  {
    OffsetRun run;
    std::string error;
    ok &= expect(start(run, m0, error), "prepareM0: " + error);
    run.given = true;
    std::vector<int> labels;
    makeCube(2, run.m1.xyz, run.m1.tris, labels);
    ok &= expect(!acceptSecondSurface(run, analyzeSurface(run.m1.xyz, run.m1.tris), error) &&
        contains(error, "give a second surface of the same topology"),
      "a genus-0 second surface is refused: " + error);
  }
  {
    OffsetRun run;
    std::string error;
    TriangleSurface crossing = m0;
    makeTorus(2.3, 0.5, 64, 24, crossing.xyz, crossing.tris);
    ok &= expect(!start(run, crossing, error) && contains(error, "intersects itself"),
      "two crossing tori are refused as M0: " + error);
  }
  {
    // removeSmallPieces: the torus (3072 triangles) with two small tori (0.37 across, 96
    // triangles each) and a middle one (3.4 across, 768 triangles).
    TriangleSurface s = m0;
    makeTorus(0.1, 0.03, 8, 6, s.xyz, s.tris);
    makeTorus(1.0, 0.2, 32, 12, s.xyz, s.tris);
    makeTorus(0.1, 0.03, 8, 6, s.xyz, s.tris);
    const std::int64_t removed = removeSmallPieces(s, 1, 1.0);
    const SurfaceReport rep = analyzeSurface(s.xyz, s.tris);
    ok &= expect(removed == 2 && s.tris.size() == 3072 + 768 && s.xyz.size() == 3 * (1536 + 384) &&
        rep.components == 2 && rep.unusedPoints == 0,
      "the two pieces under 1.0 across go, the torus and the middle one stay: removed " + std::to_string(removed) +
        ", " + std::to_string(s.tris.size()) + " triangles, " + std::to_string(rep.components) + " components");
    ok &= expect(removeSmallPieces(s, 2, 10.0) == 0 && s.tris.size() == 3072 + 768,
      "nothing goes beyond the two largest pieces when two are kept");
    ok &= expect(removeSmallPieces(s, 1, 10.0) == 1 && s.tris.size() == 3072 &&
        analyzeSurface(s.xyz, s.tris).genus == 1,
      "with one kept and 10 across, only the largest torus stays");
  }
  {
    // mendCrossings: M1 a torus around M0 (r = 0.7 around r = 0.5) with one vertex of its outer
    // equator dragged two columns along the tube and 0.05 out: its fan folds through the
    // neighbouring triangles. The mended M1 is clear of itself and of M0 again.
    OffsetRun run;
    std::string error;
    ok &= expect(start(run, m0, error), "prepareM0: " + error);
    run.given = true;
    run.d = 0.2;
    run.m1 = torus(2.0, 0.7);
    const double pi = 3.14159265358979323846, u = 2 * pi * 2 / 64;
    run.m1.xyz[0] = 2.75 * std::cos(u);
    run.m1.xyz[1] = 2.75 * std::sin(u);
    ok &= expect(!acceptSecondSurface(run, analyzeSurface(run.m1.xyz, run.m1.tris), error) &&
        contains(error, "intersects the input surface in 0 triangle pairs and itself"),
      "the dragged vertex makes M1 cross itself: " + error);
    const std::size_t crossing = run.crossingTriangles.size();
    const int status = mendCrossings(run, error, 3);
    const double moved = std::hypot(run.m1.xyz[0] - 2.7, run.m1.xyz[1]);
    ok &= expect(status == 0 && run.crossingTriangles.empty(),
      "mendCrossings clears the " + std::to_string(crossing) + " crossing triangles: status " + std::to_string(status) +
        " " + error);
    ok &= expect(moved < 0.15,
      "the vertex dragged 0.54 from its place comes back within 0.15 of it: " + std::to_string(moved));
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
