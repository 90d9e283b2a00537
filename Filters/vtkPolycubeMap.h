// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPolycubeMap
 * @brief   computes a polycube map h: M0 -> P0 of a closed triangle surface
 *
 * vtkPolycubeMap labels every triangle of a closed surface M0 with one of the six axis
 * directions, groups the triangles into charts (connected sets of one label), and computes
 * the position of every vertex on a polycube P0: each chart lies in one axis-aligned plane, each
 * plane sits on the lattice u Z, and no triangle of P0 flips, so that h is a bijection. The
 * lattice squares on P0's faces, mapped back through h, are the quad mesh of M0
 * (vtkPolycubeQuadMesher).
 *
 * Input (port 0): a vtkPolyData of triangles only, closed, manifold, consistently oriented, of
 * any genus. An inward-facing surface (signed volume < 0) is reoriented. An optional cell array
 * `ChartLabel` (int, one component, values 0..5) is the user's labeling and is used as given
 * (when UseInputLabels is on); it is still validated.
 *
 * Output 0: M0 (the input's points and point data, its triangles oriented outward) with
 * - point data `PolycubeCoordinates` (double, 3 components): the vertex's position on P0;
 * - cell data `ChartLabel` (int): 0 = +X, 1 = -X, 2 = +Y, 3 = -Y, 4 = +Z, 5 = -Z;
 * - cell data `ChartId` (int): the chart of the triangle, 0..NumberOfCharts-1;
 * - field data `PolycubeLatticeSpacing` (double u > 0: every chart's constant coordinate is an
 *   integer multiple of u), `PolycubeValid` (int: 1 if every chart is planar and axis-aligned,
 *   no triangle of P0 is flipped or degenerate, no chart overlaps itself or another chart on
 *   its plane and the labeling is valid, so that h is a bijection; 0 otherwise),
 *   `NumberOfCharts`, `NumberOfCorners` (int), `FlippedTriangles` (int),
 *   `AngleDistortionMean`, `AngleDistortionMax` (double: (s1/s2 + s2/s1)/2 of the Jacobian of h
 *   per triangle, 1 = conformal; mean weighted by area), `AreaDistortionMean`,
 *   `AreaDistortionMax` (double: (r + 1/r)/2 of the area ratio r after the global scale is
 *   removed, 1 = area-preserving), `PolycubeWork` and `PolycubeWorkBudget` (double: the work
 *   units the automatic map's search spent and its budget, MaximumWorkPerTriangle times the
 *   triangles; 0 with a given labeling), `PolycubeBudgetSpent` (int: 1 where the search
 *   stopped at the budget).
 * Output 1: P0, M0's triangles at their PolycubeCoordinates, with cell data `ChartLabel` and
 * `ChartId`.
 *
 * Algorithm (Core polycube/Polycube.h, step 5 of the pipeline), in named phases:
 * - labeling: the surface is deformed toward the axes (Gregson et al. 2011), each triangle takes
 *   the axis nearest its deformed normal, iterated conditional modes trade fidelity to the
 *   normal against boundary length (Compactness), never putting opposite labels side by side
 *   (Livesu et al. 2013), and repairs and a local search remove what cannot be a polycube;
 * - validation: charts of disk topology, corners of three charts, no zero-length edge;
 * - positions: per axis, a positive-weight least squares for the chart planes and the free
 *   vertex coordinates;
 * - quantization: chart planes on the lattice u Z, every polycube edge in its direction and at
 *   least u long;
 * - untangling: where triangles flip, chart boundaries and interiors are placed again and
 *   vertices moved into their kernels; small relabelings next to flips are tried while they
 *   lower their number;
 * - distortion reduction: Newton steps on a mostly conformal energy that keep the polycube and
 *   flip no triangle (NumberOfDistortionIterations, SqueezedAreaWeight);
 * - check: every triangle on its plane and positive, and h a bijection (no chart overlapping
 *   itself, no two charts overlapping on one plane).
 * Where the automatic labeling gives no valid polycube, NumberOfRetries labelings with other
 * settings are tried, and a genus-0 surface falls back to one cube (CubeFallback: the surface
 * flowed to a sphere by conformalized mean-curvature flow, Kazhdan et al. 2012), which follows
 * the shape less closely but has the fewest corners.
 *
 * @warning Where no valid polycube results, the filter warns with the chart ids, labels and
 * reasons, and still produces both outputs with PolycubeValid = 0, for inspection. Consumers
 * must check PolycubeValid. Input that is not a closed manifold triangle surface gives an error
 * and empty outputs.
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
 *
 * @sa vtkPolycubeQuadMesher vtkShellHexSweep
 */
#ifndef vtkPolycubeMap_h
#define vtkPolycubeMap_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkPolycubeMap : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeMap* New();
  vtkTypeMacro(vtkPolycubeMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Weight of the chart boundary length against the fidelity to the normals, >= 0. Higher
   * values give fewer charts and corners (a coarser polycube), lower values a polycube that
   * follows the shape more closely. Default: 1.
   */
  vtkSetClampMacro(Compactness, double, 0.0, 100.0);
  vtkGetMacro(Compactness, double);
  ///@}

  ///@{
  /**
   * Charts whose area is below this fraction of the surface area are merged into a
   * neighbour, in [0, 0.5]. Default: 0.002.
   */
  vtkSetClampMacro(MinimumChartArea, double, 0.0, 0.5);
  vtkGetMacro(MinimumChartArea, double);
  ///@}

  ///@{
  /**
   * Number of Poisson steps that deform the surface toward the axes before labeling, in
   * [0, 100]; 0 labels the input's own normals. Default: 6.
   */
  vtkSetClampMacro(NumberOfDeformationIterations, int, 0, 100);
  vtkGetMacro(NumberOfDeformationIterations, int);
  ///@}

  ///@{
  /**
   * Lattice spacing u of P0, in model units, >= 0; every chart plane is a multiple of u.
   * 0 = automatic: the bounding-box diagonal / 40. Default: 0.
   */
  vtkSetClampMacro(LatticeSpacing, double, 0.0, 1e300);
  vtkGetMacro(LatticeSpacing, double);
  ///@}

  ///@{
  /**
   * Maximum number of rounds of labeling repairs, in [0, 1000]. Default: 100.
   */
  vtkSetClampMacro(MaximumNumberOfRepairIterations, int, 0, 1000);
  vtkGetMacro(MaximumNumberOfRepairIterations, int);
  ///@}

  ///@{
  /**
   * Number of further automatic labelings, with other settings (stronger or weaker
   * compactness, more deformation), tried when the first gives no valid polycube, in [0, 10];
   * the first valid one (else the one with the fewest problems) is kept. Not used with a
   * given labeling. Default: 3.
   */
  vtkSetClampMacro(NumberOfRetries, int, 0, 10);
  vtkGetMacro(NumberOfRetries, int);
  ///@}

  ///@{
  /**
   * For a genus-0 surface whose automatic labelings give no valid polycube: map it onto a
   * single cube (six charts, eight corners) from the surface flowed to a sphere. Not used with
   * a given labeling or at genus >= 1. Default: on.
   */
  vtkSetMacro(CubeFallback, bool);
  vtkGetMacro(CubeFallback, bool);
  vtkBooleanMacro(CubeFallback, bool);
  ///@}

  ///@{
  /**
   * Newton steps of the distortion reduction of a valid map (Core/PolycubeDistortion.h), in
   * [0, 200]; 0 = off. Default: 30.
   */
  vtkSetClampMacro(NumberOfDistortionIterations, int, 0, 200);
  vtkGetMacro(NumberOfDistortionIterations, int);
  ///@}

  ///@{
  /**
   * The area weight that the distortion reduction tries first on a map that squeezes parts of
   * the surface (mean area distortion above 100, where thin parts get few, large quads), in
   * [0, 100]; 0 = treat it as any other map (mostly conformal, area weight 0.02). Kept where
   * the mean area distortion falls at least tenfold with no angle distortion above 30. Larger
   * evens the areas more, smaller keeps the quads squarer. Default: 0.5 (as vtkHexShellMesher).
   */
  vtkSetClampMacro(SqueezedAreaWeight, double, 0.0, 100.0);
  vtkGetMacro(SqueezedAreaWeight, double);
  ///@}

  ///@{
  /**
   * Work budget of the automatic map's search (labelings, their local search, the embeddings
   * it tries, the retries and the cube fallback), in work units per triangle (one unit is
   * about one visit of a triangle; Core polycube/PolycubeWork.h), in [0, 1e6]; 0 = no limit.
   * The count is deterministic: a surface gives the same map on every run and thread count.
   * Where the budget is spent, the best map found is output (PolycubeValid = 0 unless it is a
   * bijection) and the warning says so. A surface of fewer than 50,000 triangles gets the
   * budget of 50,000. Not used with a given labeling. Default: 6000.
   */
  vtkSetClampMacro(MaximumWorkPerTriangle, double, 0.0, 1e6);
  vtkGetMacro(MaximumWorkPerTriangle, double);
  ///@}

  ///@{
  /**
   * Use a `ChartLabel` cell array of the input as the labeling (instead of computing one).
   * Default: on.
   */
  vtkSetMacro(UseInputLabels, bool);
  vtkGetMacro(UseInputLabels, bool);
  vtkBooleanMacro(UseInputLabels, bool);
  ///@}

protected:
  vtkPolycubeMap();
  ~vtkPolycubeMap() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  double Compactness = 1.0;
  double MinimumChartArea = 0.002;
  int NumberOfDeformationIterations = 6;
  double LatticeSpacing = 0.0;
  int MaximumNumberOfRepairIterations = 100;
  int NumberOfRetries = 3;
  bool CubeFallback = true;
  int NumberOfDistortionIterations = 30;
  double SqueezedAreaWeight = 0.5;
  double MaximumWorkPerTriangle = 6000.0;
  bool UseInputLabels = true;

private:
  vtkPolycubeMap(const vtkPolycubeMap&) = delete;
  void operator=(const vtkPolycubeMap&) = delete;
};

#endif
