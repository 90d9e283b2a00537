// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The shelled parametric domain P = P0 x [0, 1] of the paper's volumetric map (Han, Xia and He
 * 2011, section 3.3), embedded in space, and the map of a point's (DomainCoordinates, level) to
 * its place in P.
 *
 * A point of the shell M has a domain position p0 on P0 (the polycube, unit sphere or capped
 * cylinder of the quad-carrying boundary: `DomainCoordinates`, the foot of its integral curve)
 * and a level f in [0, 1] (`HarmonicField`: 0 on M0, 1 on M1). Its place in P is
 *
 *     X = p0 + s h f n(p0)
 *
 * with h > 0 the thickness of P (domain units), s = +1 when the level runs along P0's outward
 * normal and -1 when it runs inward (chosen so that the map keeps M's orientation, see
 * orientationSign), and n(p0) P0's outward normal, taken so that the level-1 surface P1 is P0
 * offset face by face (again a polycube, a sphere or a capped cylinder):
 * - sphere: n = p0 / |p0| (P1: the sphere of radius 1 + s h);
 * - capped cylinder (radius 1 along z, caps at z = +-H/2): (x, y, 0) / r on the side, (0, 0, +-1)
 *   on a cap, their sum on a rim (P1: radius 1 + s h, caps at +-(H/2 + s h));
 * - polycube: the sum of the distinct axis normals of the faces of P0 that contain p0 (one on a
 *   face, two on an edge, three or more at a corner), so that each face of P0 moves by s h along
 *   its axis. P0's faces are given (the reference mesh's faces on level 0, in domain
 *   coordinates); a point off P0 takes the normals of the nearest faces.
 * M0 (level 0) lands on P0 itself, M1 on P1, whichever boundary carries the quads. P is a
 * bijective image of P0 x [0, 1] while h is under half of P0's thinnest part (for s = -1) or of
 * its narrowest gap (s = +1).
 */
#ifndef hexshell_DomainShell_h
#define hexshell_DomainShell_h

#include "common/Result.h"

#include <cstdint>
#include <vector>

namespace hexshell
{
/// The parametric domain (the values of HexShellMesh's `Domain`).
enum class DomainShape : int
{
  Polycube = 0,
  Sphere = 1,
  Cylinder = 2
};

/// Faces of a polygonal surface over a point array: face i has the points
/// nodes[offsets[i] .. offsets[i + 1]).
struct FaceList
{
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> nodes;
  std::int64_t size() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
};

/// Cells of a volume mesh over a point array: 4 nodes (a tetrahedron) or 8 (a hexahedron, in
/// VTK's order: nodes 0-3 one face, 4-7 the opposite one, i + 4 above i).
using CellList = FaceList;

class DomainShell
{
public:
  /**
   * Sets the shell up. domain: 3 doubles per point, the DomainCoordinates of the reference mesh
   * (they fix the domain's extent: the cylinder's H, the tolerances); p0Faces (polycube only):
   * P0's faces over those points. thickness: h > 0 in domain units; direction: +1 or -1.
   * Fails on an empty domain, a non-finite coordinate, h <= 0, or a polycube without faces.
   */
  Result setUp(DomainShape shape, const std::vector<double>& domain, const FaceList& p0Faces,
    double thickness, int direction);

  /// n(p0): P0's outward normal in the sense above (unit on a face, a sum of units elsewhere).
  void normal(const double p0[3], double n[3]) const;
  /// X = p0 + s h f n(p0).
  void place(const double p0[3], double f, double X[3]) const;
  /// Moves p (an interpolation of points of P0, e.g. on a chord) to P0: onto the unit sphere
  /// along its ray; onto the capped cylinder's nearer part (side or cap); a polycube's point
  /// is left as it is (linear within a face stays on it).
  void project(double p[3]) const;
  /// The inverse of place() at X: given p0 and f near it (e.g. interpolated), replaces them by
  /// the p0 on P0 and f with place(p0, f) = X where P0's normal is one direction around p0 (the
  /// sphere; a cylinder's side or cap; a polycube's face). Over a polycube's edges and corners,
  /// where the faces' offsets leave wedges that place() does not reach, and on the cylinder's
  /// rims, they are left as they are; false then.
  bool invert(const double X[3], double p0[3], double& f) const;

  DomainShape shape() const { return this->shape_; }
  double thickness() const { return this->thickness_; }
  int direction() const { return this->direction_; }
  /// The diagonal of the bounding box of the domain coordinates given to setUp.
  double diagonal() const { return this->diagonal_; }
  /// The cylinder's half height H / 2 (the largest |z| of the domain coordinates).
  double halfHeight() const { return this->halfHeight_; }

private:
  struct AxisFace
  {
    int axis;       // 0, 1, 2
    double sign;    // +1 or -1: the outward normal's direction along the axis
    double plane;   // the face's coordinate along the axis
    double lo[3], hi[3]; // its bounding box
  };
  void polycubeNormal(const double p0[3], double n[3]) const;
  double faceDistance(const AxisFace& face, const double p[3]) const;
  void binOf(const double p[3], int b[3]) const;

  DomainShape shape_ = DomainShape::Polycube;
  double thickness_ = 0.0;
  int direction_ = 1;
  double diagonal_ = 0.0;
  double halfHeight_ = 0.0;
  double tolerance_ = 0.0;
  // Polycube faces in a uniform grid of bins (CSR: binStart_[b] .. binStart_[b + 1]).
  std::vector<AxisFace> faces_;
  double lo_[3] = { 0, 0, 0 }, binSize_[3] = { 1, 1, 1 };
  int bins_[3] = { 1, 1, 1 };
  std::vector<std::int64_t> binStart_, binFaces_;
};

/**
 * The direction s (+1 or -1) under which P's image of a volume mesh keeps the mesh's
 * orientation: points holds the mesh's coordinates in M, image its places in P computed with
 * s = +1; each cell votes by the sign of its volume (a tet's, or a hex's Jacobian at its centre)
 * in M against that in P. Returns +1 when the votes agree or there are none.
 */
int orientationSign(const std::vector<double>& points, const std::vector<double>& image,
  const CellList& cells);

/// Cells (4 or 8 nodes) whose volume in points has the opposite sign to that in image, or is
/// zero there: the inverted cells of P's image of the mesh.
std::int64_t countInvertedCells(
  const std::vector<double>& points, const std::vector<double>& image, const CellList& cells);

/**
 * P0's faces from a volume mesh: the faces of its cells (a tet's 4 triangles, a hex's 6 quads)
 * whose points all have level <= tolerance (on M0), and where there are none, those whose
 * points all have level >= 1 - tolerance (on M1). Both lie on P0 in domain coordinates.
 */
FaceList levelFaces(
  const CellList& cells, const std::vector<double>& level, double tolerance = 1e-9);

/// The signed volume measure of one cell (6 x a tet's volume; a hex's Jacobian determinant at
/// its centre), nodes taken from xyz (3 doubles per point).
double cellVolumeSign(const std::int64_t* nodes, int count, const std::vector<double>& xyz);
}

#endif
