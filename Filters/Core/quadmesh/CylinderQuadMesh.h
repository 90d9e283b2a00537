// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The cylinder domain of a genus-0 surface (Han, Xia and He 2011, Fig. 7): a bijective map onto
 * a capped cylinder along the surface's long axis, and the quad mesh that the cylinder's grid
 * lays on the surface through it.
 *
 * The map goes through the sphere map (quadmesh/SphereQuadMesh.h): the two poles (the vertices
 * at the ends of the principal axis of the vertices, or the vertices nearest two given points)
 * are sent to the north and south poles of the unit sphere by a Moebius transformation (a
 * rotation, then a translation of the stereographic plane: a conformal bijection of the sphere
 * that keeps its orientation), and the sphere is cut into latitude bands: the two polar regions
 * become the caps (disks), the band between them the side. Latitudes are measured by the mean
 * arc length of the surface along 64 meridians from the north pole (sigma, model units), so
 * that rows are equally spaced on the surface, not on the sphere. A cap ends where the
 * circumference C of its latitude circles stops growing (dC/dsigma over +-h, h the target edge
 * length, first below a quarter of a flat disk's 2 pi: at the rim of a flat end, near the
 * equator of a round one), at least 2 h and at most 40% of the pole-to-pole length from its
 * pole.
 *
 * The quad mesh: m columns (a multiple of 4, about the mean side circumference over the target
 * edge length) by rows of about C/m on the side, a periodic grid in which every vertex has
 * valence 4; each cap an O-grid in the cap's azimuthal-equidistant disk coordinates: a central
 * square of (m/4) x (m/4) quads around the pole and rings of m quads from the square out to the
 * side's first row. It is closed and all quads. Euler's formula for a closed quad mesh of genus
 * 0 (the sum of 4 - valence over the vertices is 8) leaves no quad mesh whose only irregular
 * vertices are the two pole centres; here they are the four corners of each central square
 * (valence 3), eight in all, around the poles, and the side is entirely regular. The vertices
 * are carried to the surface through the map and then smoothed and untangled on it
 * (quadmesh/QuadSmoothing.h, one chart), which keeps the connectivity.
 *
 * Domain coordinates: the capped cylinder of radius 1 along z, height H = 2 pi (side length) /
 * (mean side circumference): a side point is (cos phi, sin phi, z) with z from H/2 (the north
 * cap) to -H/2, a cap point (x, y, +-H/2) with x^2 + y^2 <= 1 (the disk coordinates over the
 * cap's radius). Each vertex's coordinates are those of its place on the surface after the
 * smoothing (through the map), so DomainCoordinates and the surface points agree.
 */
#ifndef hexshell_CylinderQuadMesh_h
#define hexshell_CylinderQuadMesh_h

#include "common/Result.h"
#include "common/SurfaceCheck.h" // for Triangle

#include <cstdint>
#include <vector>

namespace hexshell
{
struct CylinderQuadParams
{
  /// Quad edge length h on the surface, model units; 0 = the surface's mean edge length, at
  /// most 2% of its bounding-box diagonal.
  double targetEdgeLength = 0.0;
  /// Bounds of the number of columns around the side (rounded to a multiple of 4).
  int minimumColumns = 8, maximumColumns = 1024;
  /// Half-width of each cap's central square over the cap's radius (disk coordinates), in
  /// [0.1, 0.65]: smaller puts the irregular vertices nearer the pole, with smaller quads there.
  double squareFraction = 0.5;
  /// Sweeps of the smoothing on the surface after the map (0: the mapped grid as it is).
  int smoothingIterations = 10;
  /// Poles given by the user (two points, model units; each taken as the nearest vertex);
  /// without them the ends of the vertices' principal axis.
  bool givenPoles = false;
  double poles[6] = { 0, 0, 0, 0, 0, 0 };
};

struct CylinderQuadResult : Result
{
  std::vector<double> xyz;            ///< 3 per quad vertex: its point on the surface
  std::vector<double> cylinder;       ///< 3 per quad vertex: its place on the capped cylinder
  std::vector<std::int64_t> quads;    ///< 4 vertex ids per quad, counter-clockwise seen from out
  std::vector<std::int64_t> triangle; ///< per quad vertex: the surface triangle holding it
  /// The irregular vertices: the corners of the two caps' central squares (4 each, valence 3).
  std::vector<std::int64_t> irregular;
  std::int64_t poleVertex[2] = { -1, -1 }; ///< the surface vertices taken as north, south pole
  double axis[3] = { 0, 0, 1 };            ///< from the south pole toward the north pole (unit)
  int columns = 0;                         ///< m: quads around the side
  int rows = 0;                            ///< quads along the side
  int rings[2] = { 0, 0 };                 ///< rings of m quads around each cap's square
  double height = 0;                       ///< H, the domain cylinder's height (radius 1)
  double capRadius[2] = { 0, 0 };          ///< sigma at each cap's edge, model units
  double length = 0;                       ///< pole-to-pole mean meridian length, model units
  double worstQuadScaledJacobian = 0;      ///< after the smoothing (Verdict's quad metric)
};

/**
 * The cylinder domain's quad mesh of a closed, outward-oriented genus-0 surface (`xyz`, `tris`)
 * through its bijective sphere map `sphere` (mapToSphere, 3 per vertex). Fails (InvalidInput)
 * where the poles coincide on the sphere, or a grid vertex lies in no triangle of the map.
 */
CylinderQuadResult cylinderQuadMesh(const std::vector<double>& xyz,
  const std::vector<Triangle>& tris, const std::vector<double>& sphere,
  const CylinderQuadParams& params);
}

#endif
