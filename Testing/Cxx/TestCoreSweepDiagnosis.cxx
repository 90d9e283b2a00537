// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// hexshell's sweep diagnosis (sweep/SweepDiagnosis.h) on a hand-made one-layer sweep of two
// unit quads, with known answers: a quad's centre and thickness, the far-quad count, the
// longest curve under an inverted hex, and which cause the warning names.
#include "HexShellTestUtilities.h"
#include "sweep/HexSweep.h"
#include "sweep/HexUntangle.h"
#include "sweep/SweepDiagnosis.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace hexshell;
using namespace hexshell_test;

namespace
{
// Two unit quads side by side on z = 0 (grid vertices i + 3 j), swept to the heights `top`
// (one per quad vertex): one layer, point v + 6 at level 1.
std::vector<double> slab(const double top[6])
{
  std::vector<double> x;
  for (int k = 0; k < 2; ++k)
  {
    for (int v = 0; v < 6; ++v)
    {
      x.push_back(v % 3);
      x.push_back(v / 3);
      x.push_back(k ? top[v] : 0.0);
    }
  }
  return x;
}

bool contains(const std::string& text, const std::string& part)
{
  const bool found = text.find(part) != std::string::npos;
  if (!found)
  {
    std::cout << "  (missing \"" << part << "\" in: " << text << ")\n";
  }
  return found;
}
}

int TestCoreSweepDiagnosis(int, char*[])
{
  bool ok = true;
  const std::vector<std::int64_t> quads = { 0, 1, 4, 3, 1, 2, 5, 4 };
  const std::vector<std::int64_t> hexes = layeredHexes(quads, 6, 1, false);

  // Centre and thickness of the unit quad swept by 2.
  const double b[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  const double t[4][3] = { { 0, 0, 2 }, { 1, 0, 2 }, { 1, 1, 2 }, { 0, 1, 2 } };
  const double* bottom[4] = { b[0], b[1], b[2], b[3] };
  const double* topPoints[4] = { t[0], t[1], t[2], t[3] };
  double centre[3], thickness = 0;
  quadCentreAndThickness(bottom, topPoints, centre, thickness);
  ok &= checkNear("centre x", centre[0], 0.5, 1e-15);
  ok &= checkNear("centre y", centre[1], 0.5, 1e-15);
  ok &= checkNear("centre z", centre[2], 0.0, 0);
  ok &= checkNear("thickness", thickness, 2.0, 1e-15);

  // Far quads: ratios above 0.5; the worst one.
  const FarQuads far = countFarQuads({ 0.1, 0.6, 2.0, 0.5 });
  ok &= checkNear("far quads", double(far.count), 2, 0);
  ok &= checkNear("worst far quad", double(far.worst), 2, 0);
  ok &= checkNear("worst ratio", far.worstRatio, 2.0, 0);
  const FarQuads none = countFarQuads({ 0, 0 });
  ok &= check("no far quad", none.count == 0 && none.worst == -1);

  SweptMeshView view;
  view.hexes = &hexes;
  view.quads = &quads;
  view.numberOfQuadVertices = 6;
  view.numberOfLayers = 1;

  // A crevice: quad 1's two outer curves run down to z = -3 (chord 3, the median chord is 1),
  // which inverts its hex; quad 0's hex stays a unit cube.
  const double crevice[6] = { 1, 1, -3, 1, 1, -3 };
  const std::vector<double> xc = slab(crevice);
  view.points = &xc;
  ok &= checkNear(
    "longest curve under inverted hexes", longestCurveUnderInvertedHexes(view), 3.0, 1e-15);
  const std::string creviceText = invertedHexesCause(view, FarQuads(), nullptr, 1);
  ok &= check("crevice named",
    contains(creviceText, "crevice of M0") && contains(creviceText, "up to 3 times") &&
      creviceText.find("untangling") == std::string::npos);

  // Far quads come first, whatever the curves.
  const std::string farText = invertedHexesCause(view, far, nullptr, 1);
  ok &= check("far quads named",
    contains(farText, "2 quads do not follow M0") &&
      contains(farText, "worst: quad 2, 2 or more thicknesses") &&
      farText.find("crevice") == std::string::npos);

  // Every curve of length 1, all hexes inverted (swept downward): a folded quad mesh, with the
  // untangling's counts.
  const double down[6] = { -1, -1, -1, -1, -1, -1 };
  const std::vector<double> xd = slab(down);
  view.points = &xd;
  ok &= checkNear("longest curve, uniform", longestCurveUnderInvertedHexes(view), 1.0, 1e-15);
  UntangleResult untangled;
  untangled.movedVertices = 5;
  untangled.invertedBefore = 4;
  const std::string foldText = invertedHexesCause(view, FarQuads(), &untangled, 2);
  ok &= check("fold named",
    contains(foldText, "the quad mesh folds") &&
      contains(foldText, "moved 5 vertices and left 2 of 4 inverted") &&
      foldText.find("crevice") == std::string::npos);

  // No inverted hex: nothing to measure.
  const double up[6] = { 1, 1, 1, 1, 1, 1 };
  const std::vector<double> xu = slab(up);
  view.points = &xu;
  ok &= checkNear("longest curve, no inverted hex", longestCurveUnderInvertedHexes(view), 0, 0);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
