// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The geometry behind the offset shell, in plain C++ (no VTK): the closest point of a triangle
 * to a point with the feature (face, edge or vertex) it lies on, and the sign of the distance
 * to a closed, consistently oriented triangle surface by angle-weighted pseudo-normals
 * (Baerentzen & Aanaes, "Signed distance computation using the angle weighted pseudonormal",
 * IEEE TVCG 11(3), 2005): if c is the closest point of the surface to p and N the
 * pseudo-normal of the feature that holds c (the face normal; the sum of the two face normals
 * at an edge; the angle-weighted sum of the face normals around a vertex), then
 * sign(dot(p - c, N)) is the sign of the distance (> 0 outside for an outward surface).
 *
 * The closest triangle itself comes from a spatial locator on the VTK side; this file only
 * needs its index.
 */
#ifndef hexshell_OffsetGeometry_h
#define hexshell_OffsetGeometry_h

#include "common/Result.h"
#include "common/SurfaceCheck.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hexshell
{
/// Where on a triangle (a, b, c) a closest point lies.
enum class TriangleFeature
{
  Face = 0,
  Vertex0, ///< corner a
  Vertex1, ///< corner b
  Vertex2, ///< corner c
  Edge01,  ///< edge a-b (open segment)
  Edge12,  ///< edge b-c
  Edge20   ///< edge c-a
};

struct TriangleClosestPoint
{
  std::array<double, 3> point{ { 0, 0, 0 } };
  double distance2 = 0.0;                    ///< squared distance from the query point
  TriangleFeature feature = TriangleFeature::Face;
};

/// Closest point of the triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
/// A degenerate triangle is handled as its longest edge.
TriangleClosestPoint closestPointOnTriangle(const double p[3], const double a[3], const double b[3],
  const double c[3]);

/**
 * Angle-weighted pseudo-normals of a closed, edge-manifold, consistently oriented triangle
 * surface, and the signed distance that they give. Build once, then const and thread-safe.
 */
class PseudoNormals
{
public:
  /// Compute the normals. Fails (InvalidInput) when an edge does not have exactly two
  /// triangles that run it in opposite directions.
  Result build(const std::vector<double>& xyz, const std::vector<Triangle>& tris);

  /// Signed distance of p to the surface, given the index of a triangle that holds the
  /// closest point (from a locator): |p - c| with the sign of dot(p - c, N). `closest`, if not
  /// null, receives c. Exactly 0 when p lies on the surface.
  double signedDistance(const double p[3], std::int64_t tri, double closest[3] = nullptr) const;

  /// The pseudo-normal (not unit) of the feature of triangle `tri`.
  std::array<double, 3> normal(std::int64_t tri, TriangleFeature feature) const;

  const std::array<double, 3>& faceNormal(std::int64_t tri) const { return faceNormal_[tri]; }
  const std::array<double, 3>& vertexNormal(std::int64_t v) const { return vertexNormal_[v]; }

private:
  const std::vector<double>* xyz_ = nullptr;
  const std::vector<Triangle>* tris_ = nullptr;
  std::vector<std::array<double, 3>> faceNormal_;   ///< unit, per triangle
  std::vector<std::array<double, 3>> vertexNormal_; ///< angle-weighted, per point
  std::vector<std::array<double, 3>> edgeNormal_;   ///< per triangle corner k: edge k -> k+1
};

/// Signed volume of a triangle surface (> 0 when it faces outward).
double signedVolume(const std::vector<double>& xyz, const std::vector<Triangle>& tris);
}

#endif
