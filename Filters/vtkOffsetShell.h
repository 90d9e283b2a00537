// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOffsetShell
 * @brief   builds the two boundaries of a shell: a closed surface and its offset
 *
 * Step 1 of the HexShell pipeline (section 3.2 of Han, Xia & He, "Constructing hexahedral
 * shell meshes via volumetric polycube maps", CAD 2011). Takes a closed triangle surface M0
 * and a signed thickness d and computes M1 at distance |d| from M0 inside (d < 0) or outside
 * (d > 0) the solid that M0 bounds; M0 and M1 bound the shell that vtkShellTetMesher fills.
 *
 * Inputs:
 * - port 0: vtkPolyData, a closed, manifold, consistently oriented triangle surface (M0).
 *   Polygons and strips are triangulated and exactly equal points merged; vertex and line
 *   cells are ignored (with a warning). A surface facing inward is reoriented.
 * - port 1 (optional, `SecondSurface`): a given M1: closed, manifold, of M0's topology,
 *   disjoint from M0 and nested with it. The thickness properties are then unused.
 *
 * Output: one vtkPolyData of triangles, M0's (the input triangulation, in input order) then
 * M1's, both facing outward.
 * - cell data `ShellBoundary` (int): 0 on M0, 1 on M1.
 * - point data `LocalThickness` (double, signed like d, model units): on M0's points the
 *   thickness used there; on M1's points the value at their closest point of M0.
 * - field data `Thickness` (d, model units), `LocalThicknessMinimum`, `LocalThicknessMean`
 *   (magnitudes, model units), `ReducedAreaFraction` (share of M0's area where the local
 *   thickness is below |d|), `SampleSpacing` (grid spacing used), `OffsetDeviationMaximum`,
 *   `OffsetDeviationMean` (over M1's vertices, | dist(v, M0) - t | / t with t the local
 *   thickness). Without SecondSurface only, except SampleSpacing (then 0).
 *
 * Method (Core/offset/ShellOffset.h): the exact signed distance to M0 (closest triangle from triangle bins,
 * sign from angle-weighted pseudo-normals) sampled in a narrow band of a grid; the iso-surface
 * s = d by vtkFlyingEdges3D; each vertex moved onto the exact offset by Newton steps; short
 * edges collapsed without changing the topology, except near the places where the collapses
 * would make M1 meet M0 or itself (there the fine contour is kept); then M1 is checked, after
 * its last change: closed, manifold, M0's components and Euler characteristic, no
 * intersection with M0 or itself (exact triangle-triangle tests; neighbouring triangles that
 * fold over each other count, as TetGen rejects them), every vertex on one side at a positive
 * distance. A fine contour that meets itself (a fold at a crease of the offset) is made again
 * on a grid 1.5 times finer; where that fails too, the adaptive mode lowers the thickness there.
 * Where this fails and AdaptiveThickness is on, a local thickness t(v) in
 * [MinimumThicknessRatio |d|, |d|] is derived from the width of the free space at each vertex
 * of M0 (0.4 of it, limited in slope and smoothed), M1 is the level set s(x) = t(c(x)) with
 * c(x) the closest point of M0, and t is lowered further where the checks still fail, for a
 * few rounds: on the uniform grid until a round loses the topology, then on a grid twice as
 * fine. Where the uniform offset passes, the adaptive path does not run, so the output is the
 * same with it on or off.
 *
 * Errors (empty output, a message naming the problem and a remedy): empty or non-finite
 * input; open, non-manifold, inconsistently oriented or self-intersecting M0; zero or
 * non-finite thickness; an offset that cannot keep M0's topology (with AdaptiveThickness off:
 * the largest safe uniform thickness and the narrowest place; on: the narrowest place and its
 * width); an offset that meets M0 or itself (the place of the first crossing); a grid over
 * MaximumNumberOfVoxels; a bad ThicknessArray; a bad SecondSurface.
 *
 * @warning Sharp creases of the offset are cut by a chamfer about one grid cell wide.
 *
 * Threaded with vtkSMPTools; results do not depend on the number of threads.
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
 *
 * @sa vtkShellTetMesher vtkHexShellSurfaceReader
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
   * Where the uniform offset at |d| cannot keep M0's topology (the solid thinner than 2|d|
   * inward, parts closer than 2|d| outward): on, the thickness is lowered smoothly there only,
   * never below MinimumThicknessRatio |d|; off, the filter refuses and names the narrowest
   * place. Where the uniform offset works the result is the same either way. Default: on.
   */
  vtkSetMacro(AdaptiveThickness, bool);
  vtkGetMacro(AdaptiveThickness, bool);
  vtkBooleanMacro(AdaptiveThickness, bool);
  ///@}

  ///@{
  /**
   * The smallest local thickness the adaptive mode may use, as a fraction of |d|, in
   * [0.001, 1]. Default: 0.25.
   */
  vtkSetClampMacro(MinimumThicknessRatio, double, 0.001, 1.0);
  vtkGetMacro(MinimumThicknessRatio, double);
  ///@}

  ///@{
  /**
   * The name of a one-component point-data array of M0 giving a positive thickness magnitude
   * per point, in model units (the side is the sign of Thickness); empty (the default) = the
   * uniform thickness |d|. Between the points the thickness is interpolated linearly.
   */
  vtkSetStringMacro(ThicknessArray);
  vtkGetStringMacro(ThicknessArray);
  ///@}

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

  ///@{
  /**
   * After an update: the smallest local thickness used (model units, magnitude) and the share
   * of M0's area where it is below |d|; 0 before an update or after an error.
   */
  vtkGetMacro(LocalThicknessMinimum, double);
  vtkGetMacro(ReducedAreaFraction, double);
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
  vtkOffsetShell();
  ~vtkOffsetShell() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;

  double Thickness = 1.0;
  int ThicknessUnits = 0;
  bool AdaptiveThickness = true;
  double MinimumThicknessRatio = 0.25;
  char* ThicknessArray = nullptr;
  double SampleSpacing = 0.0;
  double MaximumNumberOfVoxels = 2e7;

  double ThicknessUsed = 0.0;
  double MaximumDeviation = 0.0;
  double MeanDeviation = 0.0;
  double LocalThicknessMinimum = 0.0;
  double ReducedAreaFraction = 0.0;
  vtkIdType NumberOfOffsetTriangles = 0;

private:
  vtkOffsetShell(const vtkOffsetShell&) = delete;
  void operator=(const vtkOffsetShell&) = delete;
};

#endif
