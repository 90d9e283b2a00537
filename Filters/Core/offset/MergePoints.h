// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Exactly equal points of a triangle soup merged, in plain C++ (no VTK): the surface that the
 * offset shell starts from, with each point once.
 */
#ifndef hexshell_MergePoints_h
#define hexshell_MergePoints_h

#include "common/SurfaceCheck.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
/**
 * Merge exactly equal points of (xyz, tris) (found by sorting the coordinates) and drop unused
 * ones. `out` receives the points in the order of their first use by `tris`; when nothing is
 * merged or dropped it receives `xyz` itself (swapped, the ids kept). `tris` is renumbered in
 * place. `source`, if given, receives the input point of each output point.
 */
void mergeEqualPoints(std::vector<double>& xyz, std::vector<Triangle>& tris, std::vector<double>& out,
  std::vector<std::int64_t>* source);
}

#endif
