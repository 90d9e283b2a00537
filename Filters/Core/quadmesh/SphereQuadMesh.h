// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The sphere domain of a genus-0 surface: a bijective map onto the unit sphere and the quad
 * mesh that a cube-sphere lays on the surface through it (the sphere domain of Han, Xia and He
 * 2011, section 4, with a cube-sphere in place of their truncated icosahedron: both give an
 * all-quad sphere whose irregular vertices are few and fixed, here the cube's 8 corners of
 * valence 3).
 */
#ifndef hexshell_SphereQuadMesh_h
#define hexshell_SphereQuadMesh_h

#include "common/Result.h"
#include "common/SurfaceCheck.h" // for Triangle

#include <cstdint>
#include <vector>

namespace hexshell
{
/// How the sphere map was made.
enum class SphereMapMethod
{
  CentralProjection = 0, ///< the surface is star-shaped about its area centroid
  CurvatureFlow = 1      ///< conformalized mean-curvature flow, then folds relaxed
};

struct SphereMapResult : Result
{
  std::vector<double> sphere; ///< 3 per vertex: its point on the unit sphere
  SphereMapMethod method = SphereMapMethod::CentralProjection;
  double centre[3] = { 0, 0, 0 }; ///< the centre of the central projection (area centroid)
};

/**
 * A bijective map of a closed, outward-oriented genus-0 triangle surface onto the unit sphere,
 * checked: every triangle of the image keeps its orientation (det(a, b, c) > 0), which for a
 * closed surface of degree one makes the map a bijection. Where the surface is star-shaped
 * about its area centroid (every triangle seen from there with positive orientation), the map
 * is the central projection from it, so that a sphere maps onto itself by its directions.
 * Elsewhere the surface is flowed to a sphere (PolycubeSphere.h), projected onto it, and the
 * vertices of folded triangles are relaxed toward their neighbours' mean direction; where
 * folds remain, InvalidInput naming how many.
 */
SphereMapResult mapToSphere(const std::vector<double>& xyz, const std::vector<Triangle>& tris);

struct SphereQuadParams
{
  /// Quad edge length on the surface, model units; 0 = the surface's mean edge length.
  double targetEdgeLength = 0.0;
  /// Bounds of the quads per cube edge.
  int minimumResolution = 2, maximumResolution = 512;
};

struct SphereQuadResult : Result
{
  std::vector<double> xyz;         ///< 3 per quad vertex: its point on the surface
  std::vector<double> sphere;      ///< 3 per quad vertex: its point on the unit sphere
  std::vector<std::int64_t> quads; ///< 4 vertex ids per quad, counter-clockwise seen from out
  std::vector<std::int64_t> triangle; ///< per quad vertex: the surface triangle holding it
  int resolution = 0;                 ///< n: quads per cube edge (6 n^2 quads)
};

/**
 * The cube-sphere quad mesh of a surface through its sphere map: the n x n grid of each face
 * of the cube [-1, 1]^3, pushed onto the sphere by the equal-angle map (a -> tan(a pi / 4)
 * per coordinate, then normalised, so that the grid lines are great circles and the quads
 * nearly equal), each vertex located in the map's spherical triangles and carried back to the
 * surface by its barycentric coordinates there. n = ceil(pi/2 R / h) with R = sqrt(area / 4
 * pi) and h the target edge length, within [minimumResolution, maximumResolution]. Fails
 * (InvalidInput) where a vertex lies in no triangle (the map is not onto the sphere).
 */
SphereQuadResult sphereQuadMesh(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<double>& sphere, const SphereQuadParams& params);
}

#endif
