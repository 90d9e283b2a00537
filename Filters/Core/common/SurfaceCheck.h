// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Topology and orientation checks of a triangle surface, in plain C++ (no VTK).
 *
 * analyzeSurface() counts what makes a surface unfit as M0: boundary edges (open), edges with
 * three or more triangles, pinched vertices (more than one fan of triangles), edges that two
 * triangles run in the same direction (inconsistent orientation), degenerate triangles
 * (repeated corner or zero area), non-finite coordinates; and, for a closed surface, the
 * components, Euler characteristic, genus and signed volume (> 0: outward normals).
 */
#ifndef hexshell_SurfaceCheck_h
#define hexshell_SurfaceCheck_h

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hexshell
{
using Triangle = std::array<std::int64_t, 3>;

struct SurfaceReport
{
  std::int64_t numberOfPoints = 0;    ///< points referenced by at least one triangle
  std::int64_t numberOfTriangles = 0;
  std::int64_t numberOfEdges = 0;
  std::int64_t unusedPoints = 0;      ///< points that no triangle references
  std::int64_t nonFinitePoints = 0;   ///< referenced points with a NaN or infinite coordinate
  std::int64_t badIndices = 0;        ///< triangle corners outside [0, numberOfPoints)
  std::int64_t degenerateTriangles = 0;
  std::int64_t boundaryEdges = 0;
  std::int64_t nonManifoldEdges = 0;
  std::int64_t nonManifoldVertices = 0;
  std::int64_t orientationConflicts = 0;
  int components = 0;
  int eulerCharacteristic = 0;        ///< V - E + F over the referenced points
  int genus = -1;                     ///< (2 - chi) / 2 when closed, manifold and connected; else -1
  double signedVolume = 0.0;          ///< > 0 when the normals point outward
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  double diagonal = 0.0;              ///< of the bounding box of the referenced points

  /// Closed, edge- and vertex-manifold, consistently oriented, finite, no degenerate triangle.
  bool isValidClosedSurface() const;
  /// One sentence per problem found, naming counts and a remedy; empty when valid.
  std::string describeProblems() const;
};

/// Analyse the triangles `tris` over the points `xyz` (3 doubles per point).
SurfaceReport analyzeSurface(const std::vector<double>& xyz, const std::vector<Triangle>& tris);
}

#endif
