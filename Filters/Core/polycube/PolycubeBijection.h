// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Whether a polycube map h: M0 -> P0 is a bijection, beyond what each triangle shows alone.
 *
 * A map whose triangles all lie on their chart's plane with positive area seen along their
 * label's outward axis is locally injective, but not necessarily injective: a chart can cover
 * part of its plane twice (it overlaps itself), and two charts on one plane can cover the same
 * part of it (P0 touches itself). planeOverlaps finds the pairs of triangles of P0 on one plane
 * whose interiors overlap; it is the one test of this that the polycube step (bijectionIssues)
 * and the quad mesher (polycubeQuadMesh) both run.
 */
#ifndef hexshell_PolycubeBijection_h
#define hexshell_PolycubeBijection_h

#include "common/SurfaceCheck.h" // for Triangle

#include <array>
#include <cstdint>
#include <vector>

namespace hexshell
{
// Polycube.h; declared here only, so that the quad mesher can include this header alone.
struct ChartIssue;
struct ChartStructure;
struct PolycubeResult;

/// Pairs (s, t), s < t, of triangles of P0 (`pc`, 3 doubles per point; `labels` 0..5 per
/// triangle) that lie on one plane (the same label axis, plane coordinates within
/// `planeTolerance`, model units, the coordinate of a triangle being that of its first vertex)
/// and whose interiors overlap: some point has all three barycentric coordinates above 1e-6 in
/// both (triangles that only touch along an edge or at a vertex do not overlap; degenerate
/// triangles are skipped). Sorted; at most `limit` pairs (0 = all). Deterministic: the result
/// depends only on the arrays, not on thread scheduling or addresses.
std::vector<std::array<std::int64_t, 2>> planeOverlaps(const std::vector<double>& pc,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double planeTolerance,
  std::size_t limit = 0);

/// The bijectivity conditions of a map that checkPolycube finds flip-free and planar: no chart
/// overlaps itself in its plane and no two charts overlap on one plane (planeOverlaps, plane
/// tolerance 1e-6 `latticeSpacing`), and, where `latticeSpacing` > 0, every chart plane is a
/// multiple of it (to 1e-6 of it). One issue (Kind::Embedding) per chart that overlaps itself,
/// per pair of charts that overlap (`related` = the other chart) and per chart off the lattice;
/// `vertex` is a vertex of an overlapping triangle. Empty for a bijection.
std::vector<ChartIssue> bijectionIssues(const std::vector<Triangle>& tris,
  const ChartStructure& cs, const std::vector<int>& labels, const std::vector<double>& coords,
  double latticeSpacing);

/// Runs bijectionIssues on a valid result (M0's triangles `tris`) and, where it finds any,
/// appends them to `res.issues` and sets `res.valid` to false. Does nothing on a failed or
/// invalid result.
void checkBijection(const std::vector<Triangle>& tris, PolycubeResult& res);
}

#endif
