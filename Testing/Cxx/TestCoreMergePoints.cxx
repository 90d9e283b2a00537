// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Core/MergePoints: two triangles of a soup (each corner its own point, one unused point
// between them) become 4 points in first-use order with the shared edge's ends merged; the
// source of each point is its first input point. Without anything to merge, the points and
// their ids stay as they are.
#include "offset/MergePoints.h"
#include "HexShellTestUtilities.h"

#include <string>

using namespace hexshell;
using namespace hexshell_test;

int TestCoreMergePoints(int, char*[])
{
  bool ok = true;
  std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 9, 9, 9, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
  std::vector<Triangle> tris = { { 0, 1, 2 }, { 4, 5, 6 } };
  std::vector<double> out;
  std::vector<std::int64_t> source;
  mergeEqualPoints(xyz, tris, out, &source);
  ok &= checkNear("soup: points", double(out.size() / 3), 4, 0);
  ok &= check("soup: triangles renumbered", tris[0] == Triangle{ { 0, 1, 2 } } && tris[1] == Triangle{ { 1, 3, 2 } });
  ok &= check("soup: sources", source == std::vector<std::int64_t>{ 0, 1, 2, 5 });
  ok &= checkNear("soup: last point x", out[9], 1, 0);
  ok &= checkNear("soup: last point y", out[10], 1, 0);

  std::vector<double> clean = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const std::vector<double> copy = clean;
  std::vector<Triangle> tet = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  std::vector<double> out2;
  std::vector<std::int64_t> source2;
  mergeEqualPoints(clean, tet, out2, &source2);
  ok &= check("clean: points kept with their ids", out2 == copy);
  ok &= check("clean: sources are the ids", source2 == std::vector<std::int64_t>{ 0, 1, 2, 3 });
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
