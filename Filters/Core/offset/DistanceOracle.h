// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The exact signed distance to a closed triangle surface M0 and the narrow-band grid that the
 * offset shell contours, in plain C++ (no VTK).
 *
 * - TriangleBins: triangles binned in a uniform grid by their bounding boxes, for box queries
 *   from many threads at once.
 * - DistanceOracle: the closest triangle from a search of the bins in growing boxes around the
 *   point, the sign from the angle-weighted pseudo-normals (OffsetGeometry.h); and the Newton
 *   projection of a point onto the level set s = t, where t is a constant d or a thickness
 *   field over M0 evaluated at the closest point (ThicknessField).
 * - sampleNarrowBand: the signed distance on a regular grid, exact within |d| + 2h of M0, and
 *   +-(|d| + 2h) with the sign of each connected region farther away; with a ThicknessField
 *   the value is s - t(c) + d, so that the contour at d is the variable offset s = t(c).
 * All const methods are thread-safe once built.
 */
#ifndef hexshell_DistanceOracle_h
#define hexshell_DistanceOracle_h

#include "common/Parallel.h"
#include "common/Result.h"
#include "common/SurfaceCheck.h"
#include "offset/OffsetGeometry.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hexshell
{
struct TriangleSurface
{
  std::vector<double> xyz;    ///< 3 per point
  std::vector<Triangle> tris; ///< indices into xyz / 3
};

/// Triangles binned by their bounding boxes in cubic bins of edge `size`.
struct TriangleBins
{
  double origin[3] = { 0, 0, 0 };
  double size = 1.0;
  std::int64_t dims[3] = { 1, 1, 1 };
  std::vector<std::int64_t> offsets, ids;

  void build(const TriangleSurface& s);
  /// Triangles whose bins overlap the box (xmin, xmax, ymin, ...), sorted and unique.
  void query(const double bb[6], std::vector<std::int64_t>& out) const;
  void range(const double bb[6], std::int64_t r[6]) const;
  static void box(const TriangleSurface& s, const Triangle& t, double bb[6]);
};

/// A signed thickness per point of M0, linear on each triangle (the side is its sign).
struct ThicknessField
{
  const TriangleSurface* surface = nullptr;
  std::vector<double> values; ///< one per point of `surface`
  /// The value at point c of triangle `tri` (barycentric interpolation).
  double at(std::int64_t tri, const double c[3]) const;
};

class DistanceOracle
{
public:
  /// Bins and pseudo-normals of s (kept by reference: s must outlive the oracle).
  Result build(const TriangleSurface& s);

  /// Closest triangle to p within `radius` (-1 if none); `dist2` its squared distance.
  std::int64_t closestWithin(const double p[3], double radius, double& dist2) const;

  /// Signed distance of p; `closest` receives the closest point, `tri` its triangle.
  /// `radius`: a distance within which M0 is likely to be (0: searchRadius); the search
  /// doubles it until it finds a triangle. The largest double when the surface is empty.
  double signedDistance(const double p[3], double closest[3], std::int64_t* tri = nullptr,
    double radius = 0.0) const;

  /// Move p onto the level set s = t by Newton steps along the exact gradient,
  /// p <- c + t grad s, with t = d or field->at(closest point); returns the final |s - t|.
  double project(double p[3], double d, double firstRadius, const ThicknessField* field = nullptr) const;

  const TriangleSurface* surface = nullptr;
  double searchRadius = 1.0; ///< first radius tried by signedDistance() without a hint
  double diagonal = 0.0;     ///< of the surface's bounding box
  TriangleBins bins;
  PseudoNormals normals;
};

/// A regular grid: point (i, j, k) at origin + h (i, j, k).
struct OffsetGrid
{
  double origin[3] = { 0, 0, 0 };
  double h = 1.0;
  std::int64_t dims[3] = { 1, 1, 1 };
  double voxels() const { return double(dims[0]) * double(dims[1]) * double(dims[2]); }
};

/// The grid of spacing h around M0's bounding box, padded by d (if d > 0) + 3h.
OffsetGrid makeOffsetGrid(const TriangleSurface& m0, double d, double h);

/**
 * The narrow-band signed distance of the level set at d on grid g (x fastest). Values within
 * w = |d| + 2h of M0 (w = max(|d|, max |field|) + 2h with a field) are exact; a value equal to
 * the iso-value is nudged off it by 1e-6 h (so the contour never passes through a grid point).
 */
std::vector<double> sampleNarrowBand(const DistanceOracle& oracle, const TriangleSurface& m0, double d,
  const OffsetGrid& g, const ThicknessField* field, const ParallelFor& pf);
}

#endif
