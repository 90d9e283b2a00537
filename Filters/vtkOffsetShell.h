// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOffsetShell
 * @brief   builds the two boundaries of a shell: a closed surface and its exact offset
 *
 * vtkOffsetShell takes a closed triangle surface M0 and a signed thickness d and computes M1,
 * the surface at distance |d| from M0 on the inside (d < 0) or the outside (d > 0) of the
 * solid that M0 bounds. M0 and M1 together bound the shell that vtkShellTetMesher fills with
 * tetrahedra (step 1 of the HexShell pipeline; section 3.2 of Han, Xia & He, "Constructing
 * hexahedral shell meshes via volumetric polycube maps", CAD 2011).
 *
 * Inputs:
 * - port 0: vtkPolyData, a closed, manifold, consistently oriented triangle surface (M0).
 *   Polygons and strips are triangulated and points with exactly equal coordinates merged;
 *   vertex and line cells are ignored (with a warning). No arrays are needed. A surface whose
 *   triangles face inward (signed volume < 0) is reoriented; the sign of the thickness keeps
 *   its meaning (negative = into the solid).
 * - port 1 (optional, `SecondSurface`): vtkPolyData, a given M1 (for example the paper's duck
 *   inside a sphere). It must be a closed, manifold triangle surface with M0's number of
 *   components and Euler characteristic (so M0's genus), disjoint from M0 (no triangle pair
 *   intersects, every vertex at a positive distance) and nested with it (one inside the
 *   other). Thickness, ThicknessUnits and SampleSpacing are then unused.
 *
 * Output: one vtkPolyData of triangles: M0's triangles first (the input triangulation, in the
 * input order; if the input needed no triangulation and has no duplicate or unused points,
 * points 0..N0-1 are exactly the input points), then M1's triangles. Both surfaces face
 * outward with respect to the solid each one encloses (signed volume > 0 each).
 * - cell data `ShellBoundary` (vtkIntArray, 1 component): 0 on M0's triangles, 1 on M1's.
 * - field data `Thickness` (vtkDoubleArray, 1 value): the signed thickness used; absent when
 *   M1 came from the SecondSurface input.
 * - field data `SampleSpacing` (vtkDoubleArray, 1 value): the grid spacing actually used
 *   (0 when M1 came from the SecondSurface input).
 * - field data `OffsetDeviationMaximum`, `OffsetDeviationMean` (vtkDoubleArray, 1 value
 *   each): max and mean over M1's vertices of | dist(v, M0) - |d| | / |d| (absent with a
 *   SecondSurface).
 *
 * Algorithm. (1) An exact signed distance s to M0 is sampled on a vtkImageData of spacing h,
 * but only in a narrow band of half-width |d| + 2h around M0: band voxels are found by
 * rasterising the triangles' bounding boxes dilated by the band width; each band voxel gets
 * its closest triangle from a vtkStaticCellLocator and the sign of the angle-weighted
 * pseudo-normal of the closest feature (hexshell::PseudoNormals, Baerentzen & Aanaes 2005).
 * Voxels outside the band get +-(band width), with the sign of their connected region of
 * non-band voxels (one exact query per region). (2) vtkFlyingEdges3D extracts the iso-surface
 * s = d. (3) Each vertex of it is moved onto the exact offset by Newton steps along the exact
 * distance gradient, p <- c + d * grad s (c: closest point of M0), which is exact in one step
 * away from the medial axis. (4) Edges much shorter than h (the slivers of marching cubes) are
 * collapsed where the link condition holds and no triangle flips, so M1 stays manifold and
 * keeps its topology. This also closes the creases of the offset (an inward offset of a convex
 * edge, an outward one of a reflex edge, as on CAD shapes): the projection puts vertices from
 * both sides onto the crease line, as pairs of coincident points joined by zero-area
 * triangles, and those zero-length edges collapse (the already-degenerate triangles do not
 * count against a collapse). (5) M1 is checked: closed, manifold, M0's components and Euler
 * characteristic, no intersection with M0 or with itself.
 *
 * Threaded with vtkSMPTools (band distances, projection, intersection checks).
 *
 * @warning Sharp features are not preserved: M1's vertices lie on the exact offset, but its
 * triangles cut each crease of the offset with a chamfer about one grid cell wide (on the box
 * torus at -1% of the diagonal, M1 encloses 0.13% less volume than the exact offset).
 * Rejected, with an error naming the problem and a remedy, and an empty output: an
 * empty input; an input with only vertex or line cells; NaN or infinite coordinates; an open,
 * non-manifold (for example a pinched vertex), inconsistently oriented or self-intersecting
 * surface; a zero or non-finite thickness; a thickness so large that M1 changes genus, splits,
 * vanishes or touches M0 (the error gives the largest safe thickness, found by bisection on a
 * coarser grid); a grid that would need more than MaximumNumberOfVoxels voxels; a
 * SecondSurface that is open, of another topology, intersecting or not nested.
 *
 * @sa vtkShellTetMesher vtkHexShellSurfaceReader vtkImplicitPolyDataDistance
 */
#ifndef vtkOffsetShell_h
#define vtkOffsetShell_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkOffsetShell : public vtkPolyDataAlgorithm
{
public:
  static vtkOffsetShell* New();
  vtkTypeMacro(vtkOffsetShell, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How Thickness is given.
  enum class ThicknessUnitsType : int
  {
    PercentOfDiagonal = 0, ///< percent of M0's bounding-box diagonal
    ModelUnits = 1         ///< the units of M0's coordinates
  };

  ///@{
  /**
   * Signed thickness d of the shell: negative grows the shell into the solid that M0 bounds,
   * positive outward. In ThicknessUnits. Zero or non-finite is an error. Default: 1.0.
   */
  vtkSetMacro(Thickness, double);
  vtkGetMacro(Thickness, double);
  ///@}

  ///@{
  /**
   * Units of Thickness: 0 = PercentOfDiagonal (percent of M0's bounding-box diagonal),
   * 1 = ModelUnits. Default: 0, so the default shell is 1% of the diagonal outward.
   */
  vtkSetClampMacro(ThicknessUnits, int, 0, 1);
  vtkGetMacro(ThicknessUnits, int);
  void SetThicknessUnits(ThicknessUnitsType u) { this->SetThicknessUnits(static_cast<int>(u)); }
  void SetThicknessUnitsToPercentOfDiagonal()
  {
    this->SetThicknessUnits(ThicknessUnitsType::PercentOfDiagonal);
  }
  void SetThicknessUnitsToModelUnits() { this->SetThicknessUnits(ThicknessUnitsType::ModelUnits); }
  ///@}

  /**
   * After an update: the signed nominal thickness d used, in model units (Thickness converted
   * by ThicknessUnits); 0 before an update or when the thickness was invalid.
   */
  vtkGetMacro(ThicknessUsed, double);

  ///@{
  /**
   * Spacing of the distance grid, in model units, >= 0. 0 = automatic: |d| / 2, enlarged
   * if the grid would exceed MaximumNumberOfVoxels. Smaller spacings resolve thinner features
   * of the offset and give more triangles on M1. Default: 0.
   */
  vtkSetClampMacro(SampleSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /**
   * Largest number of voxels of the distance grid, in [1e4, 1e9]. An automatic spacing is
   * enlarged to respect it (an error if it must exceed |d|); an explicit SampleSpacing
   * that exceeds it is an error. Default: 2e7 (about 160 MB of doubles).
   */
  vtkSetClampMacro(MaximumNumberOfVoxels, double, 1e4, 1e9);
  vtkGetMacro(MaximumNumberOfVoxels, double);
  ///@}

  ///@{
  /**
   * The given M1 (optional input port 1): a closed surface nested with M0 and disjoint from it.
   */
  void SetSecondSurfaceData(vtkDataObject* input) { this->SetInputData(1, input); }
  void SetSecondSurfaceConnection(vtkAlgorithmOutput* algOutput)
  {
    this->SetInputConnection(1, algOutput);
  }
  ///@}

  ///@{
  /**
   * After an update: the largest and mean deviation of M1's vertices from the exact offset,
   * | dist(v, M0) - |d| | / |d|; the number of M1 triangles. 0 before an update or after an error.
   */
  vtkGetMacro(MaximumDeviation, double);
  vtkGetMacro(MeanDeviation, double);
  vtkGetMacro(NumberOfOffsetTriangles, vtkIdType);
  ///@}

protected:
  vtkOffsetShell();
  ~vtkOffsetShell() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Thickness = 1.0;
  int ThicknessUnits = 0;
  double SampleSpacing = 0.0;
  double MaximumNumberOfVoxels = 2e7;

  double ThicknessUsed = 0.0;
  double MaximumDeviation = 0.0;
  double MeanDeviation = 0.0;
  vtkIdType NumberOfOffsetTriangles = 0;

private:
  vtkOffsetShell(const vtkOffsetShell&) = delete;
  void operator=(const vtkOffsetShell&) = delete;
};

#endif
