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
 *   are exactly the input triangles; the interior seeds kept, TetGen's Steiner points and the
 *   face centroids of the same-boundary splits follow.
 * - Point data `ShellBoundary` (vtkIntArray, 1 component): 0 on M0, 1 on M1, -1 inside.
 * - Field data (vtkDoubleArray, 1 tuple each): `MinimumDihedralAngle` (degrees, over all tets),
 *   `MaximumRadiusEdgeRatio` (circumradius / shortest edge, over all tets),
 *   `TargetEdgeLength` (the edge length actually used, model units), `EstimatedThickness` (the
 *   thickness estimate behind the automatic edge length, model units); (vtkIntArray)
 *   `InteriorSeedsUsed` (seed points kept in the mesh), `SteinerPointsAdded` (face centroids
 *   inserted to split tets with four vertices on one boundary).
 * - No tet has its four vertices on one boundary: such a tet would have a zero harmonic
 *   gradient and stop every integral curve that enters it.
 *
 * Algorithm: a constrained Delaunay tetrahedralization of both surfaces (TetGen -pY) splits
 * into regions bounded by the input triangles; the region bounded by both surfaces is the
 * shell, and a point inside each other region becomes a TetGen hole. The quality mesh follows
 * (TetGen -pq<RadiusEdgeRatio>a<volume>, -Y when PreserveBoundary is on), with the volume
 * bound of a regular tet of edge TargetEdgeLength. With PreserveBoundary on TetGen may not
 * split a boundary triangle and rejects every refinement point that encroaches on one, so
 * where the triangles are larger than the thickness (the usual case for a thin offset shell)
 * it cannot refine near the boundary and tets span the shell. InteriorSeeds (default on)
 * therefore adds layers of points across the shell to TetGen's input: on the segment from
 * each vertex of M0 to its closest point on M1, the points at k/n, k = 1..n-1,
 * n = max(3, round(length / TargetEdgeLength)), jittered by at most 5% of the layer spacing
 * (exactly collinear seeds make TetGen 1.5.0 fail). Seeds that fall outside the shell are
 * dropped. Finally, for each tet with four vertices on one boundary, an interior face whose
 * other tet reaches off that boundary is split at its centroid (both tets become three), so
 * the new point takes a value of f between the two boundaries. TargetEdgeLength 0 picks a third of the shell thickness (its 10th percentile,
 * measured as the distance from the vertices of each surface to the other surface).
 * Measured (bench/bench_tetgen, |d| = 1% of the diagonal, 500-1000 integral curves per
 * shell, table in bench/README.md): on the bunny, skull, eight, rocker-arm and kitten the
 * median curve crosses 5 to 10 tets and no curve crosses fewer than 3 except one of 1000 on the
 * bunny (without the seeds: 11% to 97% of the curves cross fewer than 3), for 1.4 to 5 times
 * the tets.
 *
 * TetGen 1.5.0 aborts the whole process on some inputs (failed assertions); on POSIX systems
 * it runs in a child process (see Core/ShellTetMesh.h), so such a failure is reported as an
 * error (or, with the seeds, the shell is meshed again without them, with a warning) instead
 * of ending ParaView.
 *
 * @warning Rejected with an error and an empty output: a missing or non-integer
 * `ShellBoundary` array, cells other than triangles, only one boundary present, labels other
 * than 0 and 1, unused points, a point on both surfaces, surfaces that are not nested, and
 * anything TetGen cannot mesh (a self-intersecting input, or M0 and M1 touching, is named as
 * such). With PreserveBoundary on, tets next to big boundary triangles can be flat (minimum
 * dihedral angle under a degree on the shared models), and the seeds only guarantee layers
 * along the segments from M0's vertices: a few integral curves (0.2% on the bunny) still cross
 * fewer than three tets. TetGen itself is serial.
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
   * regular tet with this edge. 0 = automatic: a third of the shell thickness, so that every
   * integral curve crosses at least about three tets. Default: 0.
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
   * Seed layers of interior points across the shell before TetGen meshes it: on the segment
   * from each vertex of M0 to its closest point on M1, the points at k/n (k = 1..n-1,
   * n = max(3, round(length / TargetEdgeLength)), slightly jittered). With PreserveBoundary on,
   * TetGen may not split a boundary triangle and rejects every point that encroaches on one,
   * so where the triangles are larger than the thickness (the usual case for a thin offset
   * shell) only these seeds put vertices inside, and the tets would otherwise span the shell.
   * Off: TetGen's quality mesh alone. Default: on.
   */
  vtkSetMacro(InteriorSeeds, bool);
  vtkGetMacro(InteriorSeeds, bool);
  vtkBooleanMacro(InteriorSeeds, bool);
  ///@}

protected:
  vtkShellTetMesher();
  ~vtkShellTetMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  double RadiusEdgeRatio = 1.5;
  bool PreserveBoundary = true;
  bool InteriorSeeds = true;

private:
  vtkShellTetMesher(const vtkShellTetMesher&) = delete;
  void operator=(const vtkShellTetMesher&) = delete;
};

#endif
