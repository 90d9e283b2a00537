// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPolycubeQuadMesher
 * @brief   regular quad mesh of a surface from its polycube map (the lattice on P0, mapped to M0)
 *
 * vtkPolycubeQuadMesher builds the all-quad mesh of a closed surface M0 that the hex sweep
 * extrudes: the squares of the lattice s Z^3 on the axis-aligned faces of the polycube P0,
 * their corners mapped back to M0 through the inverse of the polycube map h: M0 -> P0.
 * Every vertex is regular (four quads) except at the polycube's corners.
 *
 * Input (port 0): vtkPolyData of triangles, M0 as vtkPolycubeMap gives it (or
 * vtkHexShellShapeSource with GeneratePolycubeMap on), closed and manifold, with
 * - point data `PolycubeCoordinates` (3 doubles): the point's position on P0;
 * - cell data `ChartLabel` (int, 0..5 = +X, -X, +Y, -Y, +Z, -Z);
 * - field data `PolycubeLatticeSpacing` (double u > 0: chart planes, polycube edges and
 *   corners lie on u Z^3) and `PolycubeValid` (int, must be 1).
 *
 * Output: vtkPolyData of VTK_QUAD cells on M0, oriented like M0 (outward when M0 is), with
 * - point data `PolycubeCoordinates` (3 doubles): the vertex's lattice point on P0 (without
 *   smoothing the vertex is exactly h^-1 of it);
 * - point data `SurfaceCellId` (vtkIdType): the input triangle (cell id of M0) that holds the
 *   vertex, a start hint for point location or tracing from M0 (vtkShellHexSweep);
 * - cell data `ChartLabel` (int, 0..5 as above): the label of the chart the quad lies in;
 * - field data `LatticeSpacing` (double s = u / k, k = max(1, round(u / target))),
 *   `LatticeSubdivisions` (int k), `NumberOfCorners` (int: vertices where three or more
 *   charts meet), `IrregularVertices` (int: vertices of valence other than 4, all of them at
 *   corners).
 *
 * Algorithm (Core/PolycubeQuadMesh.h): charts are the edge-connected components of one
 * label; each chart's triangles are rasterised on the s-lattice in the chart's plane (2-D
 * point location with barycentric coordinates); a lattice point is identified by its chart
 * and lattice indices, and the copies on a chart boundary are glued along the P0 edges that
 * the two charts share (so two sheets of P0 through one lattice point are never merged); a
 * lattice square whose centre lies in a chart is a quad; each vertex is the same barycentric
 * combination of the M0 corners of its P0 triangle. The quad surface is checked (closed,
 * manifold, oriented, M0's Euler characteristic) before it is returned. The method is that
 * of Han, Xia and He 2011, section 4.
 *
 * Optional smoothing (SmoothingIterations > 0) then evens out the quads on M0, where h is
 * uneven (automatic maps of curved surfaces squeeze the quads along polycube edges): each
 * vertex moves to the centroid of its neighbours projected back onto M0 (closest point), a
 * vertex on a polycube edge only toward its two neighbours along that edge, a polycube corner
 * toward all its neighbours (unless FixCorners); where that move is rejected, the vertex tries
 * the minimiser of the untangler's corner energy (below; a barrier against folding once no
 * corner around the vertex folds; the vertex may leave a polycube edge). A move is kept only if it
 * raises the smallest quality of the quads around the vertex, or keeps it and raises their sum, and
 * does not lower the smallest Verdict scaled Jacobian around it. The quality of a quad is the
 * smaller of Verdict's quad scaled Jacobian (vtkMeshQuality's) and the scaled Jacobians of its
 * corners around M0's smooth normal there (the hex sweep leaves M0 close to that normal). So
 * smoothing never lowers the minimum and keeps every vertex on M0.
 *
 * Untangling (Untangle, default on) mends the quads that h^-1 folds, where the map squeezes
 * (area distortion in the thousands: lattice squares of P0 land on tiny or sheared regions of
 * M0). It runs after the smoothing only if a quad is folded or nearly so (Verdict's quad
 * scaled Jacobian < 0.1): every vertex within a few quad rings of a quad of quality below 0.1 (the
 * rings widened while the worst quad does not improve) minimises, in its tangent plane, the
 * untangling and shape energy of the quad corners around it, sum of (|a|^2 + |b|^2) / (2 h(sigma))
 * over the corners of edges a, b and signed area sigma = (a x b).N around M0's normal N at the
 * corner, h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2 with delta > 0 only while a corner
 * around the vertex is (nearly) folded (Escobar et al. 2003, simultaneous untangling and
 * smoothing), by Newton steps with a line search; the vertex is then projected onto M0 (closest
 * point near its triangle) and kept only if the energy dropped. Vertices move colour by colour; a
 * vertex on a polycube edge may leave the edge (the quads stay on M0, their ChartLabel and
 * PolycubeCoordinates are the lattice's), corners move unless FixCorners. It stops when every
 * quad's quality is >= 0.1 or nothing improves for 10 sweeps at 16 rings (at most 500 sweeps),
 * keeps the best state seen (fewest folds by Verdict's measure first, then the highest worst
 * quality; so never worse than before it) and is followed by SmoothingIterations more
 * smoothing sweeps. A mesh whose Verdict minimum is >= 0.1 is left to the smoothing alone, even
 * where a corner turns against M0's normal (fandisk's and bob's creases: untangling them there was
 * measured to lower fandisk's minimum scaled Jacobian from 0.675 to 0.514).
 * Vertices that moved are no longer exactly h^-1 of their lattice points
 * (PolycubeCoordinates keeps the lattice point, the vertex's logical position); every vertex
 * stays on M0 (closest points on M0's triangles).
 *
 * The point location (rasterisation of the charts' triangles), the smoothing and the
 * untangling are threaded with vtkSMPTools; they move the vertices colour by colour (no two
 * vertices of one colour share a quad), so the result does not depend on the number of
 * threads.
 *
 * Method TriangleSplit (no polycube map needed): the fallback for a closed surface that has
 * no valid polycube map (the skull). Triangles are first paired across their shared edges
 * into quads, greedily, best first, where the quad's worst corner scaled Jacobian is at least
 * 0.5 and the two triangles are at most 30 degrees apart; a pair is split into 2k x 2k quads
 * (the square's grid mapped affinely onto its two triangles), every other triangle into three
 * quads (its corner, the midpoints of its two edges there and its centroid), each into k x k
 * (k = max(1, round(0.5 e / TargetEdgeLength)), e the mean edge length of M0; k = 1 when
 * automatic). Then the quads are smoothed and untangled on M0 as above (no polycube edges or
 * corners: every vertex moves). The quads are valid for the sweep, but not all regular: a
 * vertex of M0 has as many quads as pairs and unpaired triangles around it, a centroid three.
 * The input needs no arrays; the output has `SurfaceCellId`, `ChartLabel` = -1,
 * `LatticeSpacing` (0.5 e / k, about the quads' edge length before smoothing),
 * `LatticeSubdivisions` (k), `PairedTriangles`, `NumberOfCorners` (0) and
 * `IrregularVertices`, and no `PolycubeCoordinates` (Core/PolycubeQuadMesh.h,
 * triangleSplitQuadMesh).
 *
 * @warning Refuses (error, empty output) an input without the arrays above, with
 * PolycubeValid != 1, with cells other than triangles, that is not closed and manifold, whose
 * charts are not planar or not on the lattice, or with a flipped triangle on P0; and fails if
 * the lattice quads would not form a closed manifold of M0's Euler characteristic (P0 touching
 * itself).
 *
 * @sa vtkPolycubeMap vtkShellHexSweep vtkHexShellShapeSource
 */
#ifndef vtkPolycubeQuadMesher_h
#define vtkPolycubeQuadMesher_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkPolycubeQuadMesher : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeQuadMesher* New();
  vtkTypeMacro(vtkPolycubeQuadMesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    POLYCUBE_LATTICE = 0, ///< the lattice of the input's polycube map (Han et al.)
    TRIANGLE_SPLIT = 1    ///< three quads per triangle of M0, no map needed (irregular)
  };

  ///@{
  /**
   * How the quads are made: POLYCUBE_LATTICE (0, the method: needs vtkPolycubeMap's output)
   * or TRIANGLE_SPLIT (1, any closed triangle surface; see the class documentation).
   * Default: POLYCUBE_LATTICE.
   */
  vtkSetClampMacro(Method, int, POLYCUBE_LATTICE, TRIANGLE_SPLIT);
  vtkGetMacro(Method, int);
  void SetMethodToPolycubeLattice() { this->SetMethod(POLYCUBE_LATTICE); }
  void SetMethodToTriangleSplit() { this->SetMethod(TRIANGLE_SPLIT); }
  ///@}

  ///@{
  /**
   * Wanted quad edge length on P0, in model units, >= 0 (TRIANGLE_SPLIT: on M0, see the class
   * documentation). The lattice spacing is u / k with
   * k = max(1, round(u / TargetEdgeLength)). 0 = automatic: the target is sqrt(area(P0) / N),
   * N the number of points of M0, so that the quad mesh has about as many vertices as M0.
   * Default: 0.
   */
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Sweeps of the fold-free smoothing of the quad vertices on M0, in [0, 100] (run again
   * after an untangling). 0 = none: every vertex is exactly h^-1 of its lattice point unless
   * the untangling moves it. Default: 10 (measured on vtkPolycubeMap's maps, corners free:
   * it raises the minimum quad scaled Jacobian of the torus from 0.11 to 0.82 and of eight.off
   * from 0.20 to 0.78, for about 0.1 s per thousand vertices on the loaded 2-core machine).
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 100);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Keep the polycube-corner vertices where h^-1 puts them during smoothing. Off, they move
   * like the others (under the same never-lower-the-minimum rule): where the map squeezes the
   * angles at a polycube corner (automatic maps of curved surfaces), the corner quads are the
   * worst ones and only moving the corner mends them (measured with 10 centroid-only sweeps,
   * before the energy step and the untangling, minimum quad
   * scaled Jacobian fixed / free: sphere at half the automatic spacing 0.15 / 0.71, torus
   * 0.36 / 0.63, eight.off 0.66 / 0.72). Default: off.
   */
  vtkSetMacro(FixCorners, bool);
  vtkGetMacro(FixCorners, bool);
  vtkBooleanMacro(FixCorners, bool);
  ///@}

  ///@{
  /**
   * Untangle quads that h^-1 folds (see the class documentation; it runs only if a quad's
   * scaled Jacobian is < 0.1 after the smoothing, else this changes nothing).
   * Off: the smoothing alone, whose moves never lower the minimum and so cannot always unfold
   * (measured on vtkPolycubeMap's maps before its distortion reduction, default settings,
   * minimum quad scaled Jacobian of h^-1 / smoothing alone / defaults: kitten -0.998 / 0.386 /
   * 0.386 (the smoothing's energy step unfolds it), rocker-arm -0.911 / -0.109 / 0.206; after
   * it, rocker-arm -0.907 / 0.025 / 0.350). Default: on.
   */
  vtkSetMacro(Untangle, bool);
  vtkGetMacro(Untangle, bool);
  vtkBooleanMacro(Untangle, bool);
  ///@}

protected:
  vtkPolycubeQuadMesher() = default;
  ~vtkPolycubeQuadMesher() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = POLYCUBE_LATTICE;
  double TargetEdgeLength = 0.0;
  int SmoothingIterations = 10;
  bool FixCorners = false;
  bool Untangle = true;

private:
  vtkPolycubeQuadMesher(const vtkPolycubeQuadMesher&) = delete;
  void operator=(const vtkPolycubeQuadMesher&) = delete;
};

#endif
