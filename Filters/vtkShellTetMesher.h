// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellTetMesher
 * @brief   fills the shell between two nested closed surfaces with tetrahedra (TetGen)
 *
 * vtkShellTetMesher builds the tetrahedral mesh of a shell, the region between the two
 * boundaries M0 and M1 of the output of vtkOffsetShell: step 2 of the method of Han, Xia and
 * He 2011 ("Constructing hexahedral shell meshes via volumetric polycube maps", section 3.2).
 * Only the shell is meshed: the cavity inside the inner surface and the outside of the outer
 * one are removed, whichever of M0 and M1 is the inner one, for any genus and for thin or
 * non-convex shells.
 *
 * Input (port 0): vtkPolyData of triangles only, holding both boundaries, with the cell array
 * `ShellBoundary` (integer, 1 component: 0 = a triangle of M0, 1 = a triangle of M1). Every
 * point must be used by a triangle, and no point may be shared by M0 and M1. Both surfaces must
 * be closed, disjoint and nested.
 *
 * Output: vtkUnstructuredGrid of VTK_TETRA cells only, every one of positive volume.
 * - Points: with PreserveBoundary on, point i of the output is point i of the input for every
 *   input point (so the vertices of M0 keep their ids) and the boundary triangles of the mesh
 *   are the input triangles (where TetGen merges coplanar neighbours, a triangulation of their
 *   union over the same points); the interior seeds kept, TetGen's Steiner points and the
 *   face centroids of the same-boundary splits follow.
 * - Point data `ShellBoundary` (vtkIntArray, 1 component): 0 on M0, 1 on M1, -1 inside.
 * - Field data (vtkDoubleArray, 1 tuple each): `MinimumDihedralAngle` (degrees, over all tets),
 *   `MaximumRadiusEdgeRatio` (circumradius / shortest edge, over all tets),
 *   `TargetEdgeLength` (the edge length actually used, model units), `EstimatedThickness` (the
 *   thickness estimate behind the automatic edge length, model units), `EstimatedPeakMemory`
 *   (bytes: this process's resident memory before TetGen plus the step's estimate, the
 *   figure checked against the limit below); (vtkIdTypeArray) `EstimatedTets` (the tets
 *   expected before TetGen ran); (vtkIntArray)
 *   `InteriorSeedsUsed` (seed points kept in the mesh), `SteinerPointsAdded` (face centroids
 *   inserted to split tets with four vertices on one boundary), `SpanningTetsSplit` (tets made
 *   of an M0 triangle and an M1 vertex, split at their centroid), `CrossingFacesSplit` (faces
 *   of an M0 vertex and an M1 edge split at their centroid, see below), `RidgeFacesSplit`
 *   (interior faces with three vertices on M1, split at their centroid), `FlatTetsRepaired`
 *   (flat tets, 6 V / h^3 under 1e-8, replaced with a few neighbours by the cone from one
 *   new interior point; the boundary faces stay), `FlatTetsLeft` (tets left under 1e-12).
 * - No tet is flat (6 V / h^3 under 1e-12) where the repair succeeds: the harmonic field has
 *   no gradient in a flat tet and the tracer cannot cross it. The tets that no
 *   re-triangulation removes stay (the mesh is valid and conforming), with a warning naming
 *   where.
 * - No tet has its four vertices on one boundary: such a tet would have a zero harmonic
 *   gradient and stop every integral curve that enters it.
 * - No interior face has its three vertices on M1: the harmonic field would be 1 all over it,
 *   a ridge where integral curves end short of M1.
 *
 * Algorithm (details in Core/tetmesh/ShellTetMesh.h): a constrained Delaunay
 * tetrahedralization of both surfaces (TetGen -pY) splits into regions bounded by the input
 * triangles; the region bounded by both surfaces is the shell, and a point inside each other
 * region becomes a TetGen hole. The quality mesh follows (TetGen -pq<RadiusEdgeRatio>a<volume>
 * o/150, -Y when PreserveBoundary is on; o/150 lets TetGen's optimisation pass work on more of
 * the slivers that a kept boundary leaves), with the volume bound of a regular tet of edge
 * TargetEdgeLength (automatic: the estimated thickness with InteriorSeeds, a third of it
 * without). With PreserveBoundary on, TetGen may not split a boundary triangle and rejects
 * every refinement point that encroaches on one, so where the triangles are larger than the
 * thickness it cannot refine near the boundary and tets span the shell. InteriorSeeds therefore
 * adds columns of points across the shell to TetGen's input: from a vertex v of M0 along its
 * angle-weighted normal (the direction the integral curve leaves in) to the first hit on M1
 * (the closest point of M1 when the ray misses or meets M0 first), the points at k/n,
 * k = 1..n-1 (n = 3 when automatic, else max(3, round(length / TargetEdgeLength))), slightly
 * jittered (exactly collinear seeds make TetGen 1.5.0 fail). Vertices closer than 0.35 times
 * their column's length (or TargetEdgeLength) to a vertex already given a column get none, so
 * fine triangles do not multiply the seeds. Seeds that fall outside the shell are dropped.
 * Then the mesh is split locally, with no further TetGen call: a tet with four vertices on one
 * boundary is split with a neighbour at the centroid of their shared face; a tet made of three
 * vertices of M0 and one of M1 is split at its centroid, so the integral curve from any point
 * inside a triangle of M0 crosses at least three tets; where the curve from a vertex v of M0
 * could leave its first tet through a face holding an M1 edge into a tet with a face on M1, the
 * face of v and that edge is split at its centroid, for the tets whose cone at v comes within
 * 30 degrees of v's normal (the curve leaves v close to its normal; a larger angle multiplies
 * the tets where M0's triangles are large against the thickness); and an interior face with
 * three vertices on M1 is split at its centroid. The estimated thickness is the 10th
 * percentile of the distances from the vertices of each surface to the other surface.
 * Measurements are in bench/README.md.
 *
 * Bounded memory and time: before TetGen, the tets and the memory are estimated from the
 * shell's volume, the volume bound and the points (estimateShellTetMesh in
 * Core/tetmesh/ShellTetMesh.h, about 700 bytes per tet); a mesh whose estimate, added to the
 * process's resident memory, passes the limit (the environment variable HEXSHELL_MEMORY_LIMIT,
 * e.g. "2G", else 80% of the physical memory) is refused before any TetGen call, with the
 * estimate and a TargetEdgeLength that would fit (or, where the points alone are too many, the
 * number of points a coarser surface may have). TetGen's quality
 * refinement gets a CPU time in proportion to the expected tets (at least 20 s); where it runs
 * out (long thin boundary triangles that PreserveBoundary keeps), the shell is meshed without
 * the radius-edge and volume bounds, with a warning.
 *
 * TetGen 1.5.0 aborts the whole process on some inputs (failed assertions); on POSIX systems
 * it runs in a child process (see Core/tetmesh/ShellTetMesh.h), so such a failure is reported
 * as an error (or, with the seeds, the shell is meshed again without them, with a warning)
 * instead of ending ParaView.
 *
 * @warning Rejected with an error and an empty output: a missing or non-integer
 * `ShellBoundary` array, cells other than triangles, only one boundary present, labels other
 * than 0 and 1, unused points, a point on both surfaces, surfaces that are not nested,
 * anything TetGen cannot mesh (a self-intersecting input, or M0 and M1 touching, is named as
 * such), and a mesh without boundary faces on both M0 and M1. With PreserveBoundary on, tets
 * next to big boundary triangles can be flat (a small minimum dihedral angle). The three-tet
 * crossing is guaranteed for curves from inside M0's triangles; a curve from a vertex of M0 is
 * covered by the seed column above it and the face splits within 30 degrees of its normal (not
 * proven: a curve leaving a vertex further off its normal is not covered), a curve from inside
 * an M0 edge only by the seeds. TetGen itself is serial.
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
 *
 * @sa vtkOffsetShell vtkShellHarmonicField
 */
#ifndef vtkShellTetMesher_h
#define vtkShellTetMesher_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkShellTetMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkShellTetMesher* New();
  vtkTypeMacro(vtkShellTetMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Target tet edge length in model units, >= 0. The largest tet volume allowed is that of a
   * regular tet with this edge, and the interior seeds are spaced about this far apart. 0 =
   * automatic: three layers of seeds across the local thickness, columns about a third of the local
   * thickness apart, and a volume bound of edge = the estimated thickness (a third of it
   * without InteriorSeeds). Default: 0.
   */
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Largest radius-edge ratio (circumradius / shortest edge) of a tet, TetGen's -q bound, in
   * [1.05, 100]. Smaller values give better-shaped tets and more of them. Default: 1.5.
   */
  vtkSetClampMacro(RadiusEdgeRatio, double, 1.05, 100.0);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

  ///@{
  /**
   * Keep the input triangles exactly (TetGen -Y): no Steiner point on M0 or M1, the boundary
   * of the tet mesh is the input triangulation. Off lets TetGen split boundary triangles for
   * better tets (the input points still keep their ids). Default: on.
   */
  vtkSetMacro(PreserveBoundary, bool);
  vtkGetMacro(PreserveBoundary, bool);
  vtkBooleanMacro(PreserveBoundary, bool);
  ///@}

  ///@{
  /**
   * Seed columns of interior points across the shell before TetGen meshes it: from each vertex
   * of M0 along its normal to M1, the points at k/n (k = 1..n-1, n = 3 when TargetEdgeLength is
   * automatic, else max(3, round(length / TargetEdgeLength)), slightly jittered), skipping
   * vertices closer than 0.35 times the local thickness to a vertex already seeded. With
   * PreserveBoundary on, TetGen may not split a boundary triangle and rejects every point that
   * encroaches on one, so where the triangles are larger than the thickness (the usual case
   * for a thin offset shell) only these seeds put vertices inside, and the tets would
   * otherwise span the shell. Off: TetGen's quality mesh alone. Default: on.
   */
  vtkSetMacro(InteriorSeeds, bool);
  vtkGetMacro(InteriorSeeds, bool);
  vtkBooleanMacro(InteriorSeeds, bool);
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
  vtkShellTetMesher();
  ~vtkShellTetMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;

  double TargetEdgeLength = 0.0;
  double RadiusEdgeRatio = 1.5;
  bool PreserveBoundary = true;
  bool InteriorSeeds = true;

private:
  vtkShellTetMesher(const vtkShellTetMesher&) = delete;
  void operator=(const vtkShellTetMesher&) = delete;
};

#endif
