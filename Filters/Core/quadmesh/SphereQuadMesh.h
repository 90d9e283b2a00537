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

/**
 * Point location through a sphere map: the triangle whose spherical image holds a direction,
 * and the point of the surface there (the same barycentric weights on the surface triangle:
 * those of the ray through the direction on the chord triangle). The triangles are binned on
 * a grid over [-1, 1]^3; a direction that no binned candidate holds is searched among all, and
 * one that none holds (a rounding gap between tiny images) goes to the nearest triangle whose
 * smallest weight is >= -1e-4, its weights clamped into it.
 * The arrays are referenced, not copied: they must outlive the locator.
 */
class SphereMapLocator
{
public:
  SphereMapLocator(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
    const std::vector<double>& sphere);
  /// The triangle that holds unit direction p and p's weights there; -1 where none does.
  std::int64_t locate(const double p[3], double w[3]) const;
  /// The surface point of triangle t at weights w.
  void surfacePoint(std::int64_t t, const double w[3], double x[3]) const;
  /// The sphere-map image of the surface point of triangle t at weights w (normalised).
  void spherePoint(std::int64_t t, const double w[3], double s[3]) const;
  /// The weights of surface point x (on or near triangle t) in t, clamped to the triangle.
  void weights(std::int64_t t, const double x[3], double w[3]) const;

private:
  const std::vector<double>& xyz_;
  const std::vector<Triangle>& tris_;
  const std::vector<double>& sphere_;
  int g_ = 1;
  std::vector<std::vector<std::int64_t>> bins_;
  std::vector<std::int64_t> all_;
  int cell(double x) const;
  std::size_t index(int i, int j, int k) const;
  std::int64_t best(const double p[3], const std::vector<std::int64_t>& candidates, double w[3],
    double tolerance) const;
};

/**
 * Moves the vertices of a quad mesh on a surface (`xyz` the quad vertices, `triangle` the
 * surface triangle of each) by quadmesh/QuadSmoothing.h's smoothing and untangling, all quads
 * one chart, then updates `triangle` and `domainOnSphere` (each vertex's sphere-map image,
 * SphereMapLocator::spherePoint). The irregular vertices move as the others do. Returns the
 * smallest Verdict scaled Jacobian of the quads after smoothing.
 */
double smoothQuadsOnSurface(const std::vector<double>& surfaceXyz,
  const std::vector<Triangle>& tris, const SphereMapLocator& locator,
  const std::vector<std::int64_t>& quads, int iterations, std::vector<double>& xyz,
  std::vector<std::int64_t>& triangle, std::vector<double>& domainOnSphere);
}

#endif
