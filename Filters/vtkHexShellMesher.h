// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellMesher
 * @brief   the whole hex shell pipeline in one filter: closed surface in, layered all-hex shell out
 *
 * vtkHexShellMesher runs the HexShell pipeline (DESIGN.md) on a closed surface M0 and a
 * signed thickness d, in this order (cheapest first, so that a surface without a valid
 * polycube fails fast): 1 vtkPolycubeMap (M0's polycube) -> 2 vtkPolycubeQuadMesher (regular
 * quad mesh of M0); 3 vtkOffsetShell (M1 at distance |d|, outward for d > 0, inward for
 * d < 0) -> 4 vtkShellTetMesher (tet mesh of the shell, M0 kept exactly) ->
 * 5 vtkShellHarmonicField (f = 0 on M0, 1 on M1); 6 vtkShellHexSweep (L layers of hexes
 * along the integral curves of grad f). It follows Han, Xia and He 2011.
 *
 * Input: a vtkPolyData of triangles, closed, manifold, consistently oriented (inward-facing
 * input is reoriented). Output: the output of vtkShellHexSweep (VTK_HEXAHEDRON only, cell
 * data `Layer`, `QuadId`, point data `HarmonicField`, field data of the quality summary
 * `ScaledJacobianMin/Mean/Max`, `ConditionMin/Mean/Max`, `OddyMin/Mean/Max`,
 * `InvertedHexes`, `QuadsFarFromM0`, `UntangledVertices`, `InvertedHexesBeforeUntangling`;
 * the sweep's untangling is on), plus field data:
 * - `TimeOffsetShell`, `TimeShellTetMesh`, `TimeShellHarmonicField`, `TimePolycubeMap`,
 *   `TimePolycubeQuadMesh`, `TimeShellHexSweep`, `TimeTotal` (double, seconds, wall clock);
 * - `Thickness` (double, the signed d used, model units), `NumberOfLayers` (int),
 *   `Genus` (int, M0's), `NumberOfTetPoints`, `NumberOfTets`, `HexesPerLayer` (vtkIdType),
 *   `NumberOfQuads` (= HexesPerLayer), `LatticeSpacing` (double, the quad mesh's),
 *   `LatticeRefinement` (int k: the quad lattice spacing is the polycube's u / k),
 *   `QuadSmoothingIterations` (int, of the final quad mesh: vtkPolycubeQuadMesher's default
 *   10, times k on a refined lattice of a shape-following map, at most 100),
 *   `VolumeError` (double, |hex volume - shell volume| / shell volume),
 *   `InputPolycubeMapUsed` (int 1 when the input's own polycube map was used, see
 *   UseInputPolycubeMap), `PolycubeCharts` (int, the map's number of charts: 6 for the
 *   single cube, more where the map follows the shape; 0 if the given map does not say or
 *   there is no map), `QuadMeshMethod` (int, vtkPolycubeQuadMesher's Method of the quads:
 *   0 the polycube lattice, 1 the triangle split; see QuadMethod).
 * With the automatic quad size, step 2 and 6 are repeated on a finer lattice while the hexes'
 * volume is farther than MaximumVolumeError from the shell's (see there).
 * Progress runs over the six steps (each step's own progress is forwarded); an error of any
 * step is passed through with the step named ("Step 4 (ShellTetMesh) failed: ..."), and the
 * output is then empty.
 *
 * @warning Thickness 0 means automatic (1% of the bounding-box diagonal, outward); a
 * thickness too large for the model is rejected by vtkOffsetShell (its message suggests a
 * safe value). A surface whose automatic polycube map is not valid (the skull) is meshed
 * with triangle-split quads instead, with a warning (QuadMethod AUTOMATIC, the default), or
 * rejected at step 1 (POLYCUBE_ONLY).
 *
 * @sa vtkOffsetShell vtkShellTetMesher vtkShellHarmonicField vtkPolycubeMap
 * vtkPolycubeQuadMesher vtkShellHexSweep vtkHexShellMeshWriter
 */
#ifndef vtkHexShellMesher_h
#define vtkHexShellMesher_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkPolyData;

class HEXSHELLFILTERS_EXPORT vtkHexShellMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHexShellMesher* New();
  vtkTypeMacro(vtkHexShellMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Signed shell thickness d in model units: > 0 the shell grows outward from M0, < 0
   * inward. 0 = automatic: 1% of M0's bounding-box diagonal, outward. Default: 0.
   */
  vtkSetMacro(Thickness, double);
  vtkGetMacro(Thickness, double);
  ///@}

  ///@{
  /**
   * Number of hex layers L, >= 1 (0 or negative: an error "zero layers"). Default: 3.
   */
  vtkSetMacro(NumberOfLayers, int);
  vtkGetMacro(NumberOfLayers, int);
  ///@}

  ///@{
  /**
   * Target quad edge length on M0 in model units (vtkPolycubeQuadMesher's), >= 0;
   * 0 = automatic. Default: 0.
   */
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Target tet edge length in model units (vtkShellTetMesher's), >= 0; 0 = automatic.
   * Default: 0.
   */
  vtkSetClampMacro(TetTargetEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(TetTargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Seed columns of interior points across the shell before the tet mesher meshes it
   * (vtkShellTetMesher's InteriorSeeds): without them, where M0's triangles are larger than
   * the shell's thickness the tets span the shell. Default: true (on, as vtkShellTetMesher).
   */
  vtkSetMacro(InteriorSeeds, bool);
  vtkGetMacro(InteriorSeeds, bool);
  vtkBooleanMacro(InteriorSeeds, bool);
  ///@}

  ///@{
  /**
   * Use the polycube map that the input carries, when it has one (point data
   * `PolycubeCoordinates`, cell data `ChartLabel`, field data `PolycubeLatticeSpacing` and
   * `PolycubeValid` = 1: vtkPolycubeMap's output contract, e.g. vtkHexShellShapeSource's
   * exact maps) instead of computing one (step 1 is then skipped; the input must face
   * outward). Default: 1 (on).
   */
  vtkSetMacro(UseInputPolycubeMap, vtkTypeBool);
  vtkGetMacro(UseInputPolycubeMap, vtkTypeBool);
  vtkBooleanMacro(UseInputPolycubeMap, vtkTypeBool);
  ///@}

  ///@{
  /**
   * With the automatic quad size (TargetEdgeLength 0): the largest relative difference
   * between the hexes' total volume and the shell's (its tet mesh's), in [0, 1]. The quads'
   * bilinear faces are chords of the curved M0 and M1; when the automatic lattice is too
   * coarse for the shell's thickness, it is refined (spacing u / k, k = 2, 3, ...; up to
   * three refinements and 2e6 quads, and while each one cuts the error by a third) until the
   * volume is within this tolerance. 0 = never
   * refine. Default: 0.015 (a margin under the project's 2% target). A refined lattice of a
   * shape-following map (more than 6 charts) gets k times the quad smoothing iterations (at
   * most 100), so that the smoothing reaches as far on M0 as on the coarse lattice (fertility
   * -1%: mean scaled Jacobian 0.896 -> 0.908); the single cube's stays at 10, as more
   * smoothing pulls its quads over creases that cross its charts (fandisk -1% then inverts).
   */
  vtkSetClampMacro(MaximumVolumeError, double, 0.0, 1.0);
  vtkGetMacro(MaximumVolumeError, double);
  ///@}

  ///@{
  /**
   * Step 1's vtkPolycubeMap::SqueezedAreaWeight, in [0, 100]: on a map that squeezes fins or
   * limbs (the single cube of blub or of the armadillo, mean area distortion above 100), the
   * area weight with which the distortion reduction evens out the areas first. Default: 0.5,
   * not vtkPolycubeMap's 0.1: the shell needs the squeezed parts covered by quads of the size
   * of the rest, or the hexes miss their volume. Blub +1% at 0.5: volume -1.37%, 0 inverted
   * hexes at u/6; at 0.1 the lattice refines to u/10 and the sweep keeps 11 inverted hexes;
   * without it (0) the hexes miss 19.8% of the volume.
   */
  vtkSetClampMacro(SqueezedAreaWeight, double, 0.0, 100.0);
  vtkGetMacro(SqueezedAreaWeight, double);
  ///@}

  enum QuadMethods
  {
    AUTOMATIC = 0,     ///< the polycube lattice; triangle-split quads where no valid map exists
    POLYCUBE_ONLY = 1, ///< the polycube lattice, or fail at step 1
    TRIANGLE_SPLIT = 2 ///< triangle-split quads, no polycube map (step 1 skipped)
  };

  ///@{
  /**
   * Where the quads come from. AUTOMATIC (0): step 1's polycube map and its lattice (the
   * method, every vertex regular but at polycube corners); where step 1 finds no valid map,
   * a warning names the reason and the quads are vtkPolycubeQuadMesher's TRIANGLE_SPLIT ones
   * (M0's triangles paired into quads where the pair makes a good one, the rest split in
   * three, smoothed on M0): the hexes are conforming like the lattice's, but about one vertex
   * in eight is irregular on scanned models and the quality follows M0's triangles (skull
   * +1%, whose 99-chart labeling has no valid map: mean scaled Jacobian 0.82; forced on the
   * bunny 0.876 where the lattice gives 0.952, on bob 0.992 where it gives 0.971).
   * POLYCUBE_ONLY (1): the polycube lattice or a failure at step 1. TRIANGLE_SPLIT (2): the
   * split quads on any surface (step 1 skipped). With the automatic quad size, split quads
   * are refined k x k like the lattice (see
   * MaximumVolumeError). Default: AUTOMATIC.
   */
  vtkSetClampMacro(QuadMethod, int, AUTOMATIC, TRIANGLE_SPLIT);
  vtkGetMacro(QuadMethod, int);
  ///@}

  /// The intermediate results of the last run (nullptr before a run or after a failed step).
  vtkUnstructuredGrid* GetTetMesh();
  vtkPolyData* GetQuadMesh();
  vtkPolyData* GetShellBoundaries();

protected:
  vtkHexShellMesher();
  ~vtkHexShellMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Thickness = 0.0;
  int NumberOfLayers = 3;
  double TargetEdgeLength = 0.0;
  double TetTargetEdgeLength = 0.0;
  bool InteriorSeeds = true;
  double MaximumVolumeError = 0.015;
  double SqueezedAreaWeight = 0.5;
  vtkTypeBool UseInputPolycubeMap = 1;
  int QuadMethod = AUTOMATIC;

private:
  vtkHexShellMesher(const vtkHexShellMesher&) = delete;
  void operator=(const vtkHexShellMesher&) = delete;
  struct Internals;
  Internals* Internal;
};

#endif
