// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The input of a TetGen 1.5 call (a piecewise linear complex) from plain triangle surfaces:
 * the points, and one facet of one triangle per input triangle. The mesher (ShellTetMesh) and
 * every test or benchmark that calls TetGen itself fill TetGen's input here, so that they give
 * TetGen the same complex for the same triangles.
 */
#ifndef hexshell_TetGenInput_h
#define hexshell_TetGenInput_h

#include "common/SurfaceCheck.h"

#include <vector>

class tetgenio;

namespace hexshell
{
/**
 * Fill `in` (an empty tetgenio) with the points `xyz` (3 per point, numbered from 0, so
 * firstnumber = 0) and one facet per triangle of `tris` (point ids into `xyz`, in the order
 * given). With `labels` (one per triangle), the facet markers are label + 1, so that a marker
 * of 0 on TetGen's output faces means "no input facet"; without, no markers are set. The
 * arrays are allocated with new[], as tetgenio's destructor expects. Holes, regions and the
 * switches are the caller's.
 */
void fillTetGenInput(tetgenio& in, const std::vector<double>& xyz,
  const std::vector<Triangle>& tris, const std::vector<int>* labels = nullptr);
}

#endif
