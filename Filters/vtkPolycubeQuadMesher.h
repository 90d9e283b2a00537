// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPolycubeQuadMesher
 * @brief   regular quad mesh of a surface from its polycube map (step 6)
 *
 * vtkPolycubeQuadMesher builds the all-quad mesh of a closed surface M0 that the hex sweep
 * extrudes: the squares of the lattice s Z^3 on the axis-aligned faces of the polycube P0,
 * their corners mapped back to M0 through the inverse of the polycube map h: M0 -> P0 (Han,
 * Xia and He 2011, section 4). Every vertex is regular (four quads) except at P0's corners.
 *
 * Input (port 0): vtkPolyData of triangles, closed and manifold, as vtkPolycubeMap gives it:
 * - point data `PolycubeCoordinates` (3 doubles): the point's position on P0;
 * - cell data `ChartLabel` (int, 0..5 = +X, -X, +Y, -Y, +Z, -Z);
 * - field data `PolycubeLatticeSpacing` (double u > 0: chart planes, polycube edges and
 *   corners lie on u Z^3) and `PolycubeValid` (int, must be 1).
 * Method TRIANGLE_SPLIT needs none of these arrays.
 *
 * Output: vtkPolyData of VTK_QUAD cells on M0, oriented like M0, with
 * - point data `PolycubeCoordinates` (3 doubles): the vertex's lattice point on P0 (not with
 *   TRIANGLE_SPLIT);
 * - point data `SurfaceCellId` (vtkIdType): the cell of M0 that holds the vertex (a start hint
 *   for point location, used by vtkShellHexSweep);
 * - cell data `ChartLabel` (int, 0..5 as above; -1 with TRIANGLE_SPLIT);
 * - field data `LatticeSpacing` (double s), `LatticeSubdivisions` (int k), `NumberOfCorners`
 *   (int: vertices where three or more charts meet), `IrregularVertices` (int: vertices of
 *   valence other than 4) and, with TRIANGLE_SPLIT, `PairedTriangles` (int).
 *
 * Algorithm (Core: quadmesh/PolycubeQuadMesh.h, TriangleSplit.h, QuadSmoothing.h):
 * 1. POLYCUBE_LATTICE: each chart's triangles are rasterised on the s-lattice in the chart's
 *    plane; lattice points are glued across charts through the P0 edges they share (never by
 *    coordinates alone); a lattice square whose centre lies in a chart is a quad; each vertex is
 *    the same barycentric combination of the M0 corners of its P0 triangle. The quads are
 *    checked (closed, manifold, oriented, M0's Euler characteristic) before they are returned.
 *    TRIANGLE_SPLIT: triangles are paired into quads where the pair makes a good quad (best
 *    first, then completed by augmenting paths toward a maximum matching of the good pairs), each
 *    pair split into 2k x 2k quads and every other triangle into three quads, each k x k.
 * 2. Fold-free smoothing (SmoothingIterations): each vertex moves toward the centroid of its
 *    neighbours on M0 (along the edge on a polycube edge), or else to the minimiser of the
 *    untangler's corner energy; a move is kept only if it does not lower the worst quality of
 *    the quads around it, or (a trade, SmoothingTradeFloor) if it raises their summed quality
 *    without lowering any below the floor or growing their chord volume under M0. The quality
 *    of a quad is the smaller of Verdict's quad scaled Jacobian and its corners' scaled
 *    Jacobians around M0's smooth normal.
 * 3. Untangling (Untangle), only if a quad's Verdict scaled Jacobian is below 0.1: the vertices
 *    near such quads minimise an untangling and shape energy of their quad corners in their
 *    tangent plane (Escobar et al. 2003) and are projected back onto M0; the best state seen is
 *    kept and smoothed again. Moved vertices stay on M0 but are no longer exactly h^-1 of their
 *    lattice points (PolycubeCoordinates keeps the lattice point).
 *
 * Threads: the rasterisation, the smoothing and the untangling use vtkSMPTools; vertices move
 * colour by colour (no two of one colour share a quad), so the result does not depend on the
 * number of threads.
 *
 * @warning Refuses (error, empty output) an input without the arrays above, with
 * PolycubeValid != 1, with cells other than triangles, that is not closed and manifold, whose
 * charts are not planar or not on the lattice, or with a flipped triangle on P0; fails if the
 * lattice quads would not form a closed manifold of M0's Euler characteristic (P0 touching
 * itself).
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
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
    TRIANGLE_SPLIT = 1    ///< quads split from M0's triangles, no map needed (irregular)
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
   * Wanted quad edge length, in model units, >= 0. POLYCUBE_LATTICE: on P0, the spacing is
   * s = u / k with k = max(1, round(u / TargetEdgeLength)); 0 = automatic, the target
   * sqrt(area(P0) / N), N the number of points of M0 (about as many quad vertices as M0 has).
   * TRIANGLE_SPLIT: k = max(1, round(0.5 e / TargetEdgeLength)), e the mean edge length of M0,
   * s = 0.5 e / k (about the quads' edge length before smoothing); 0 = automatic, k = 1.
   * Default: 0.
   */
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Sweeps of the fold-free smoothing of the quad vertices on M0, in [0, 100] (run again
   * after an untangling). 0 = none: every vertex is exactly h^-1 of its lattice point unless
   * the untangling moves it. More sweeps even out the quads where h is uneven. Default: 10.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 100);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * The smoothing's trades: a move may lower quads around its vertex down to this quad quality
   * (scaled Jacobian; or to the mesh's worst, if higher, so the worst never falls) where it
   * raises their summed quality and does not grow their chord volume (the depth of the quads'
   * centres under M0 times their area). A higher mean at the cost of some of the best quads.
   * In [0, 1]; 1 = no trade, every move keeps the local minimum. Default: 0.7.
   */
  vtkSetClampMacro(SmoothingTradeFloor, double, 0.0, 1.0);
  vtkGetMacro(SmoothingTradeFloor, double);
  ///@}

  ///@{
  /**
   * Keep the polycube-corner vertices where h^-1 puts them during smoothing and untangling.
   * Off, they move like the others, under the same never-lower-the-minimum rule: where the map
   * squeezes the angles at a corner, only moving the corner mends its quads. Default: off.
   */
  vtkSetMacro(FixCorners, bool);
  vtkGetMacro(FixCorners, bool);
  vtkBooleanMacro(FixCorners, bool);
  ///@}

  ///@{
  /**
   * Untangle quads that h^-1 folds (see the class documentation; it runs only if a quad's
   * Verdict scaled Jacobian is < 0.1 after the smoothing, else this changes nothing). Off: the
   * smoothing alone, whose moves never lower the minimum and so cannot always unfold.
   * Default: on.
   */
  vtkSetMacro(Untangle, bool);
  vtkGetMacro(Untangle, bool);
  vtkBooleanMacro(Untangle, bool);
  ///@}

  ///@{
  /**
   * The number of threads of the run, >= 0; 0 = all cores. The result is the same for any
   * number. Default: 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkPolycubeQuadMesher() = default;
  ~vtkPolycubeQuadMesher() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;

  int Method = POLYCUBE_LATTICE;
  double TargetEdgeLength = 0.0;
  int SmoothingIterations = 10;
  double SmoothingTradeFloor = 0.7;
  bool FixCorners = false;
  bool Untangle = true;

private:
  vtkPolycubeQuadMesher(const vtkPolycubeQuadMesher&) = delete;
  void operator=(const vtkPolycubeQuadMesher&) = delete;
};

#endif
