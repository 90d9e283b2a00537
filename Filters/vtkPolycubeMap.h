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
 *   no triangle of P0 is flipped or degenerate and the labeling is valid; 0 otherwise),
 *   `NumberOfCharts`, `NumberOfCorners` (int), `FlippedTriangles` (int),
 *   `AngleDistortionMean`, `AngleDistortionMax` (double: (s1/s2 + s2/s1)/2 of the Jacobian of h
 *   per triangle, 1 = conformal; mean weighted by area), `AreaDistortionMean`,
 *   `AreaDistortionMax` (double: (r + 1/r)/2 of the area ratio r after the global scale is
 *   removed, 1 = area-preserving).
 * Output 1: P0, M0's triangles at their PolycubeCoordinates, with cell data `ChartLabel` and
 * `ChartId`.
 *
 * Algorithm (see Core/Polycube.h): a few Poisson steps deform the surface toward the axes
 * (Gregson et al. 2011); each triangle takes the axis nearest its deformed normal, then
 * iterated conditional modes trade fidelity to the normal against boundary length
 * (Compactness), never putting opposite labels side by side (Livesu et al. 2013); repairs
 * merge charts that are too small or that cannot be a polycube face and split corners of more
 * than three charts. Positions: per axis, one unknown per chart plane and per free vertex
 * coordinate, in a positive-weight least squares toward the deformed edge vectors; the planes
 * are rounded to the lattice with every polycube edge kept >= u long and in its direction; the
 * free coordinates are solved again; where triangles flip, the chart boundaries are placed by
 * arc length and the chart interiors by least squares or a Tutte embedding, and every candidate
 * is untangled by moving vertices into their kernels (inside a chart in 2D, along a polycube
 * edge in 1D); the best is kept. Where the repairs leave issues, a local search tries
 * relabelings around each one (a vertex's rings, a whole chart, a chart grown into a
 * neighbour) and keeps the one that leaves the fewest; where a valid labeling still gives a
 * few flipped triangles (at most 60), small relabelings next to them are embedded in turn
 * while they lower the count. When the automatic labeling gives no valid polycube, up to
 * NumberOfRetries labelings with other settings are tried. If none is valid and the surface
 * has genus 0, CubeFallback maps it onto one cube: the surface is flowed to a sphere by
 * conformalized mean-curvature flow (Kazhdan et al. 2012), each triangle takes the cube face
 * its direction points to, and each of the six rectangular charts is embedded inside its
 * boundary by positive weights (Tutte), which cannot fold in a convex face. This follows the
 * shape less closely (large area distortion in protrusions such as ears and limbs) but is
 * the polycube with the fewest corners (the trade-off of the paper's section 7). Finally the
 * valid map's distortion is lowered without changing the polycube (NumberOfDistortionIterations
 * Newton steps on a mostly conformal energy from M0: chart-interior vertices move in their
 * planes, edge vertices along their edges, corners stay, no triangle flips; kept only if no
 * mean or worst distortion rises; kitten angle / area mean 1.56 / 1.62 -> 1.24 / 1.27, its quad
 * mesh then folds nowhere).
 *
 * Measured (bench/bench_polycube, default settings): valid with a shape-following labeling
 * on the cube-sphere, vtkSphereSource, a round torus (10 charts, 16 corners),
 * cuboid_torus_with_step (10, 16), eight (14, 24), the bunny (25, 46; angle / area
 * distortion mean 1.38 / 1.33), bob (genus 1; 19, 36), moai (18 charts), kitten (genus 1, 15
 * charts; angle / area mean 1.24 / 1.27) and rocker-arm (genus 1, 29 charts; 1.55 / 3.01, its
 * quads fold in two charts until vtkPolycubeQuadMesher untangles them); blub, fandisk and
 * armadillo through the cube fallback (6 charts, 8 corners; fandisk angle / area mean
 * 1.02 / 1.63, while blub's and armadillo's limbs get few, large quads); fertility (genus 4,
 * 37 charts, 78 corners; angle / area mean 1.42 / 1.35, after session 6's wider facing-side
 * rule and second relabel pass). Not yet on the skull (99 charts, issues left).
 *
 * @warning Where no valid polycube results (for instance a labeling with a corner of four
 * charts, a chart around a handle, or flipped triangles that the untangling cannot remove),
 * the filter warns with the chart ids, labels and reasons, and still produces both outputs
 * with PolycubeValid = 0, for inspection. Consumers must check PolycubeValid. Self-intersection
 * of P0 (two distant parts of the polycube overlapping) is not checked.
 * Input that is not a closed manifold triangle surface gives an error and empty outputs.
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
   * the surface (mean area distortion above 100: the single cube of blub or of the armadillo,
   * whose fins and limbs then get a few lattice cells and quads that span them), in [0, 100];
   * 0 = treat it as any other map (whose reduction is mostly conformal, area weight 0.02).
   * Kept where the mean area distortion falls at least tenfold with no angle distortion above
   * 30. Larger evens the areas more and the angles less: blub at 0.1 area / angle mean 2.38 /
   * 1.22, at 0.5 1.50 / 1.38 (from 36268 / 1.10). Default: 0.1 (the squarer quads);
   * vtkHexShellMesher asks for 0.5, where the shell's volume needs the fins covered.
   */
  vtkSetClampMacro(SqueezedAreaWeight, double, 0.0, 100.0);
  vtkGetMacro(SqueezedAreaWeight, double);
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

  double Compactness = 1.0;
  double MinimumChartArea = 0.002;
  int NumberOfDeformationIterations = 6;
  double LatticeSpacing = 0.0;
  int MaximumNumberOfRepairIterations = 100;
  int NumberOfRetries = 3;
  bool CubeFallback = true;
  int NumberOfDistortionIterations = 30;
  double SqueezedAreaWeight = 0.1;
  bool UseInputLabels = true;

private:
  vtkPolycubeMap(const vtkPolycubeMap&) = delete;
  void operator=(const vtkPolycubeMap&) = delete;
};

#endif
