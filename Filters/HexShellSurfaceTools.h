// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * VTK-side helpers shared by the HexShell filters: conversion of a triangle vtkPolyData to the
 * plain containers of Core, and the check of an input surface with an error message that names
 * the problem and the remedy. Internal to the module (not installed, not wrapped).
 */
#ifndef HexShellSurfaceTools_h
#define HexShellSurfaceTools_h

#include "SurfaceCheck.h"

#include <string>
#include <vector>

class vtkPolyData;
class vtkDataSet;

namespace hexshell
{
/// Copy the points (as doubles) and the triangles of `pd`. Returns false, with `why` set, if
/// `pd` has cells other than triangles (vertices, lines, strips, polygons of other sizes).
bool polyDataToTriangles(vtkPolyData* pd, std::vector<double>& xyz, std::vector<Triangle>& tris,
  std::string& why);

/// Check that `pd` is a valid M0: non-empty, triangles only, finite, closed, manifold,
/// consistently oriented. On failure returns false and a message naming the problem(s) and a
/// remedy, prefixed by `what` ("The input surface").
bool checkClosedSurface(vtkPolyData* pd, const std::string& what, SurfaceReport& report, std::string& why);

/// The same check, also handing back the converted points and triangles (filled whenever the
/// surface is made of triangles), so that callers need not convert the surface a second time.
bool checkClosedSurface(vtkPolyData* pd, const std::string& what, SurfaceReport& report,
  std::string& why, std::vector<double>& xyz, std::vector<Triangle>& tris);

/// Mean edge length of the cells of a dataset (over every cell edge; 0 for an empty set).
double meanEdgeLength(vtkDataSet* ds);
}

#endif
