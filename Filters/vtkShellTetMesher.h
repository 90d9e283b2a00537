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
 *   are exactly the input triangles; the Steiner points that TetGen adds follow.
 * - Point data `ShellBoundary` (vtkIntArray, 1 component): 0 on M0, 1 on M1, -1 inside.
 * - Field data (vtkDoubleArray, 1 tuple each): `MinimumDihedralAngle` (degrees, over all tets),
 *   `MaximumRadiusEdgeRatio` (circumradius / shortest edge, over all tets),
 *   `TargetEdgeLength` (the edge length actually used, model units), `EstimatedThickness` (the
 *   thickness estimate behind the automatic edge length, model units); (vtkIntArray)
 *   `SteinerPointsAdded` (points inserted to split tets with four vertices on one boundary).
 * - No tet has its four vertices on one boundary: such a tet would have a zero harmonic
 *   gradient and stop every integral curve that enters it.
 *
 * Algorithm: a constrained Delaunay tetrahedralization of both surfaces (TetGen -pY) splits
 * into regions bounded by the input triangles; the region bounded by both surfaces is the
 * shell, and a point inside each other region becomes a TetGen hole. The quality mesh follows
 * (TetGen -pq<RadiusEdgeRatio>a<volume>, -Y when PreserveBoundary is on), with the volume
 * bound of a regular tet of edge TargetEdgeLength. The centroids of tets with four vertices on
 * one boundary are then inserted (TetGen -ri), round after round, until none is left.
 * TargetEdgeLength 0 picks a third of the shell thickness (its 10th percentile, measured as
 * the distance from the vertices of each surface to the other surface), so that every
 * integral curve from M0 to M1 crosses at least about three tets.
 *
 * @warning Rejected with an error and an empty output: a missing or non-integer
 * `ShellBoundary` array, cells other than triangles, only one boundary present, labels other
 * than 0 and 1, unused points, a point on both surfaces, surfaces that are not nested, and
 * anything TetGen cannot mesh (a self-intersecting input, or M0 and M1 touching, is named as
 * such). With PreserveBoundary on, TetGen rejects every refinement point that encroaches on a
 * kept boundary triangle: where the triangles are larger than the thickness (usual for a thin
 * offset shell) the tets span the shell and can be flat (minimum dihedral angle under a degree
 * on the shared models), and fewer than three tets may lie across it. PreserveBoundary off or
 * a finer M0 helps. TetGen itself is serial.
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

protected:
  vtkShellTetMesher();
  ~vtkShellTetMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  double RadiusEdgeRatio = 1.5;
  bool PreserveBoundary = true;

private:
  vtkShellTetMesher(const vtkShellTetMesher&) = delete;
  void operator=(const vtkShellTetMesher&) = delete;
};

#endif
