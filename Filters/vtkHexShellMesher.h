// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHexShellMesher
 * @brief   the whole hex shell pipeline in one filter: closed surface in, layered all-hex shell out
 *
 * vtkHexShellMesher runs the steps of the HexShell pipeline (Han, Xia and He 2011) on a closed
 * surface M0 and a signed thickness d, in the order of their numbers: 1 vtkOffsetShell (M1 at
 * distance |d|: the cheap check of the thickness comes first, so a thickness that cannot work
 * is refused in seconds), 2 vtkShellTetMesher (tets of the shell, M0 kept exactly),
 * 3 vtkShellHarmonicField (f = 0 on M0, 1 on M1), 5 vtkPolycubeMap and 6 vtkPolycubeQuadMesher
 * (a regular quad mesh of M0), 7 vtkShellHexSweep (L layers of hexes along the integral curves
 * of grad f; step 4's curves are traced inside the sweep).
 *
 * Inputs:
 * - port 0: a vtkPolyData surface M0 as any reader gives it: polygons are triangulated and
 *   coincident points merged; it must then be closed, manifold and consistently oriented
 *   (an inward-facing surface is reoriented).
 * - port 1 (optional, `SecondSurface`): the other boundary M1, given instead of an offset
 *   (vtkOffsetShell's second input): a closed surface of M0's topology, disjoint from M0 and
 *   enclosing it or inside it. The thickness properties are then unused.
 *
 * QuadSurface chooses the boundary that carries the quads (M0, or M1: the offset or the given
 * second surface); the sweep starts there and runs to the other (down the field from M1).
 * Domain chooses that boundary's parametric domain: the polycube (steps 5-6), or the unit
 * sphere or a capped cylinder for a genus-0 boundary (a bijective map and a cube-sphere or a
 * cylinder grid of quads, quadmesh/SphereQuadMesh.h and CylinderQuadMesh.h, in place of steps
 * 5-6).
 *
 * Output: vtkShellHexSweep's output (VTK_HEXAHEDRON only, cell data `Layer`, `QuadId`, point
 * data `HarmonicField`, field data of the quality summary `ScaledJacobianMin/Mean/Max`,
 * `ConditionMin/Mean/Max`, `OddyMin/Mean/Max`, `InvertedHexes`, `WorstHexId`), plus field data:
 * - `TimeOffsetShell`, `TimeShellTetMesh`, `TimeShellHarmonicField`, `TimePolycubeMap`,
 *   `TimePolycubeQuadMesh`, `TimeShellHexSweep`, `TimeTotal` (double, seconds, wall clock);
 * - `NumberOfThreads` (int: the threads that vtkSMPTools ran the steps on);
 * - `Thickness` (double, the signed nominal d used, model units), `NumberOfLayers`, `Genus`
 *   (int, M0's), `NumberOfTetPoints`, `NumberOfTets`, `HexesPerLayer`, `NumberOfQuads`
 *   (vtkIdType), `LatticeSpacing` (double), `LatticeRefinement` (int k: the quad spacing is
 *   the lattice's u / k), `QuadSmoothingIterations` (int), `VolumeError` (double,
 *   |hex volume - shell volume| / shell volume), `InputPolycubeMapUsed` (int 0/1),
 *   `PolycubeCharts` (int: 6 for the single cube, 0 without a map), `QuadMeshMethod` (int:
 *   0 polycube lattice, 1 triangle split, 2 the sphere domain's cube-sphere, 3 the cylinder
 *   domain's grid), `QualityWarning`
 *   (int 1 when the mesh misses a quality check: an inverted hex, mean scaled Jacobian under
 *   0.9 or worst under 0.1), `QuadSurface` and `Domain` (int, the settings used),
 *   `SphereResolution` (int n, quads per cube edge: 6 n^2 quads; sphere domain only),
 *   `CylinderColumns`, `CylinderRows` (int: quads around and along the side; cylinder only),
 *   `InputEdgesSplit` (vtkIdType: edges of M0 split for steps 1-3, see below);
 * - memory estimates, made before the step they bound (bytes, double): `EstimatedPeakMemory`
 *   (the larger of the next two), `EstimatedTetMeshPeakMemory` (step 2's, before TetGen),
 *   `EstimatedSweepPeakMemory` (the largest over step 7's rounds, from the quads and the
 *   layers); `EstimatedTets` (vtkIdType, step 2's expected tets). Each is the process's
 *   resident memory before the step plus the step's expected growth; a step whose estimate
 *   passes the limit (HEXSHELL_MEMORY_LIMIT, e.g. "2G", else 80% of the physical memory) is
 *   refused with the estimate and a remedy, and an input whose tet mesh cannot fit even by a
 *   lower bound (4 tets per input point) is refused before step 1;
 * - point data `DomainCoordinates` (3 doubles; not with triangle-split quads): the domain
 *   position of the foot of the point's integral curve on the quad-carrying boundary (its
 *   polycube coordinates on P0, its point on the unit sphere, or on the capped cylinder of
 *   radius 1 along z: (cos phi, sin phi, z) on the side, (x, y, +-H/2) on the caps); its level
 *   is `HarmonicField`.
 *
 * Coarse triangulations: where an edge of M0 is longer than 8 |d| (a CAD part's slivers),
 * steps 1-3 work on M0 with every edge longer than 4 |d| split at its midpoint, longest first
 * (common/EdgeRefinement.h): the same surface, finer triangles. TetGen keeps M0's triangles,
 * and next to a triangle many thicknesses long its tets span the shell, which the integral
 * curves follow badly (hexes fold by the thousand). Steps 5-6 keep the input's triangles.
 *
 * Threads: every step runs through vtkSMPTools on NumberOfThreads threads, on the STDThread
 * back-end unless the user chose one (VTK_SMP_BACKEND_IN_USE); the mesh is the same for any
 * number of threads.
 *
 * Processes: under a global vtkMultiProcessController of several processes (pvbatch or
 * pvserver on MPI ranks; every process runs RequestData, as ParaView's parallel pipeline does),
 * the input surfaces are gathered first, from one process or spread over several
 * (HexShellParallel.h: the pieces joined, ghost cells left out, put back in the order of their
 * global cell ids where they carry them); every process then runs all the steps on that same
 * surface, so every process computes the same whole mesh (the steps are deterministic); no step
 * is shared out among the processes: the processes give no speed-up, they take the same time
 * and memory each as one process. Output piece p of n (the pipeline's UPDATE_PIECE_NUMBER and
 * UPDATE_NUMBER_OF_PIECES) is the share of whole hex columns of quads [Q p / n, Q (p + 1) / n)
 * (QuadId order), points renumbered, every array kept, the field data those of the whole mesh;
 * GatherOutput on: the whole mesh in piece 0. GetTetMesh and the other intermediate results are
 * whole on every process. With one process, or no controller, nothing of this runs.
 *
 * Progress rises once from 0 to 1 through the steps, with the step's name as progress text.
 * An error of any step is passed on with the step named ("Step 2 (ShellTetMesh) failed: ...")
 * and the output is then empty; so is an aborted run.
 *
 * @warning A thickness that no offset of M0 can have (see vtkOffsetShell's AdaptiveThickness)
 * is refused at step 1. A surface without a valid polycube map, or whose lattice cannot be
 * built, is meshed from triangle-split quads, with a warning that names the reason (QuadMethod
 * AUTOMATIC), or refused (POLYCUBE_ONLY). With the automatic quad size, a mesh that misses
 * the checks of an inverted hex or a mean scaled Jacobian under 0.9 is swept again on up to
 * three finer lattices (k + 1 each, while a layer stays under 2e5 quads), the best one kept
 * (LatticeRefinement says which): over M0's creases the hexes lean, and finer quads leave fewer
 * of them. On the polycube domain the sweep smooths the hexes under the check's 0.9 for the
 * mean (vtkShellHexSweep's MeanQualityTarget 0.9; 0 on the sphere and cylinder domains, whose
 * DomainCoordinates stay those of exact curve points). A mesh that still misses a quality
 * check gets a one-line warning naming where its worst hex is.
 *
 * @sa vtkOffsetShell vtkShellTetMesher vtkShellHarmonicField vtkPolycubeMap
 * vtkPolycubeQuadMesher vtkShellHexSweep vtkHexShellMeshWriter
 */
#ifndef vtkHexShellMesher_h
#define vtkHexShellMesher_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <cstdint> // for std::int64_t
#include <string>  // for std::string

class vtkPolyData;

class HEXSHELLFILTERS_EXPORT vtkHexShellMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkHexShellMesher* New();
  vtkTypeMacro(vtkHexShellMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The units of Thickness (vtkOffsetShell's).
  enum ThicknessUnitsType
  {
    PERCENT_OF_DIAGONAL = 0, ///< percent of M0's bounding-box diagonal
    MODEL_UNITS = 1          ///< the units of M0's coordinates
  };

  ///@{
  /**
   * Signed shell thickness d: > 0 the shell grows outward from M0, < 0 inward; zero is an
   * error. In ThicknessUnits. Default: 1 (with the default units: 1% of the diagonal, outward).
   */
  vtkSetMacro(Thickness, double);
  vtkGetMacro(Thickness, double);
  ///@}

  ///@{
  /**
   * The units of Thickness: PERCENT_OF_DIAGONAL (0) or MODEL_UNITS (1).
   * Default: PERCENT_OF_DIAGONAL.
   */
  vtkSetClampMacro(ThicknessUnits, int, PERCENT_OF_DIAGONAL, MODEL_UNITS);
  vtkGetMacro(ThicknessUnits, int);
  void SetThicknessUnitsToPercentOfDiagonal() { this->SetThicknessUnits(PERCENT_OF_DIAGONAL); }
  void SetThicknessUnitsToModelUnits() { this->SetThicknessUnits(MODEL_UNITS); }
  ///@}

  ///@{
  /**
   * Step 1's AdaptiveThickness: keep |d| wherever the shell fits, and reduce it smoothly only
   * where the solid is thinner, or parts are closer, than 2|d|. Off: exactly |d| or a refusal
   * that names where. Default: on.
   */
  vtkSetMacro(AdaptiveThickness, bool);
  vtkGetMacro(AdaptiveThickness, bool);
  vtkBooleanMacro(AdaptiveThickness, bool);
  ///@}

  ///@{
  /**
   * Step 1's MinimumThicknessRatio, in (0, 1]: the adaptive thickness never goes below this
   * fraction of |d|. Default: 0.25.
   */
  vtkSetClampMacro(MinimumThicknessRatio, double, 1e-3, 1.0);
  vtkGetMacro(MinimumThicknessRatio, double);
  ///@}

  ///@{
  /**
   * Step 1's ThicknessArray: the name of a point-data array of M0 with a per-vertex thickness
   * magnitude in model units (the side is Thickness's sign); empty: none. Default: empty.
   */
  vtkSetStringMacro(ThicknessArray);
  vtkGetStringMacro(ThicknessArray);
  ///@}

  ///@{
  /**
   * Number of hex layers L, >= 1 (0 or less is an error). Default: 3.
   */
  vtkSetMacro(NumberOfLayers, int);
  vtkGetMacro(NumberOfLayers, int);
  ///@}

  ///@{
  /**
   * Target quad edge length on M0 in model units (step 6's), >= 0; 0 = automatic. Default: 0.
   */
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Target tet edge length in model units (step 2's), >= 0; 0 = automatic. Default: 0.
   */
  vtkSetClampMacro(TetTargetEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(TetTargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Step 2's InteriorSeeds: columns of interior points across the shell, so that tets do not
   * span the shell where M0's triangles are larger than its thickness. Default: on.
   */
  vtkSetMacro(InteriorSeeds, bool);
  vtkGetMacro(InteriorSeeds, bool);
  vtkBooleanMacro(InteriorSeeds, bool);
  ///@}

  ///@{
  /**
   * Use the polycube map that the input carries (vtkPolycubeMap's output contract: point data
   * `PolycubeCoordinates`, cell data `ChartLabel`, field data `PolycubeLatticeSpacing` and
   * `PolycubeValid` = 1) instead of computing one (step 5 is then skipped; the input must face
   * outward). Default: on.
   */
  vtkSetMacro(UseInputPolycubeMap, vtkTypeBool);
  vtkGetMacro(UseInputPolycubeMap, vtkTypeBool);
  vtkBooleanMacro(UseInputPolycubeMap, vtkTypeBool);
  ///@}

  ///@{
  /**
   * With the automatic quad size: the largest relative difference between the hexes' volume
   * and the shell's, in [0, 1]. The quads' faces are chords of the curved boundaries, so a
   * lattice too coarse for a thin shell loses volume; it is refined (spacing u / k, up to three
   * times, 2e6 quads, and while each refinement cuts the error by a third) until the volume is
   * within this tolerance. A refined lattice of a map with more than six charts gets 3k times
   * the quad smoothing (at most 100 iterations) so that the smoothing reaches as far on M0;
   * the single cube's stays, since its charts cross creases (for the same reason only a map
   * with more than six charts gets the smoothing's trades, vtkPolycubeQuadMesher's
   * SmoothingTradeFloor 0.7; others 1). 0 = never refine. Default: 0.015.
   */
  vtkSetClampMacro(MaximumVolumeError, double, 0.0, 1.0);
  vtkGetMacro(MaximumVolumeError, double);
  ///@}

  ///@{
  /**
   * Step 5's SqueezedAreaWeight, in [0, 100]: on a map that squeezes thin parts (mean area
   * distortion above 100), the weight with which the distortion reduction evens the areas out
   * first, so that those parts get quads of the size of the rest. Default: 0.5.
   */
  vtkSetClampMacro(SqueezedAreaWeight, double, 0.0, 100.0);
  vtkGetMacro(SqueezedAreaWeight, double);
  ///@}

  ///@{
  /**
   * Step 5's MaximumWorkPerTriangle, in [0, 1e6] (0 = no limit): the work budget of the
   * labeling search, in deterministic units per triangle. Where it is spent without a valid
   * map, QuadMethod Automatic falls back to split quads and says so. Default: 6000.
   */
  vtkSetClampMacro(PolycubeMaximumWorkPerTriangle, double, 0.0, 1e6);
  vtkGetMacro(PolycubeMaximumWorkPerTriangle, double);
  ///@}

  enum QuadMethods
  {
    AUTOMATIC = 0,     ///< the polycube lattice; triangle-split quads where it cannot be built
    POLYCUBE_ONLY = 1, ///< the polycube lattice, or fail
    TRIANGLE_SPLIT = 2 ///< triangle-split quads, no polycube map (step 5 skipped)
  };

  ///@{
  /**
   * Where the quads come from. AUTOMATIC: the polycube lattice (every vertex regular but at
   * polycube corners), and where steps 5-6 cannot give one (no valid map, or a lattice that
   * cannot be built), a warning naming why and vtkPolycubeQuadMesher's TRIANGLE_SPLIT quads
   * (conforming hexes, but irregular vertices and a quality that follows M0's triangles).
   * POLYCUBE_ONLY: the lattice or a failure. TRIANGLE_SPLIT: always the split quads.
   * Default: AUTOMATIC.
   */
  vtkSetClampMacro(QuadMethod, int, AUTOMATIC, TRIANGLE_SPLIT);
  vtkGetMacro(QuadMethod, int);
  ///@}

  ///@{
  /**
   * The given other boundary M1 (optional input port 1, `SecondSurface`): a closed surface of
   * M0's topology, disjoint from M0, enclosing it or inside it; replaces step 1's offset.
   */
  void SetSecondSurfaceData(vtkDataObject* input) { this->SetInputData(1, input); }
  void SetSecondSurfaceConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  ///@}

  enum QuadSurfaceType
  {
    QUAD_SURFACE_M0 = 0,    ///< the input surface M0 (f = 0)
    QUAD_SURFACE_SECOND = 1 ///< the other boundary M1 (f = 1): the offset or the second surface
  };

  ///@{
  /**
   * The boundary that carries the quads and where the sweep starts: QUAD_SURFACE_M0 (0) or
   * QUAD_SURFACE_SECOND (1, e.g. an outer sphere around the model, swept inward).
   * Default: QUAD_SURFACE_M0.
   */
  vtkSetClampMacro(QuadSurface, int, QUAD_SURFACE_M0, QUAD_SURFACE_SECOND);
  vtkGetMacro(QuadSurface, int);
  ///@}

  enum DomainType
  {
    DOMAIN_POLYCUBE = 0, ///< the polycube map and its lattice (steps 5-6), any genus
    DOMAIN_SPHERE = 1,   ///< the unit sphere and its cube-sphere quads, genus 0 only
    DOMAIN_CYLINDER = 2  ///< a capped cylinder along the long axis and its grid, genus 0 only
  };

  ///@{
  /**
   * The parametric domain of the quad-carrying boundary: DOMAIN_POLYCUBE (0) or DOMAIN_SPHERE
   * (1: a bijective map onto the unit sphere and a cube-sphere of n x n quads per cube face,
   * n from TargetEdgeLength (automatic: the boundary's mean edge length); the only irregular
   * vertices are the cube's 8 corners; a boundary of genus > 0 is an error) or DOMAIN_CYLINDER
   * (2: a bijective map onto a capped cylinder along the principal axis of the boundary's
   * vertices, a regular grid of m columns on the side and an O-grid on each cap, sized by
   * TargetEdgeLength as the sphere's; the only irregular vertices are the 4 corners of each
   * cap's central square around its pole; genus > 0 is an error; quadmesh/CylinderQuadMesh.h).
   * QuadMethod and UseInputPolycubeMap apply to the polycube only. Default: DOMAIN_POLYCUBE.
   */
  vtkSetClampMacro(Domain, int, DOMAIN_POLYCUBE, DOMAIN_CYLINDER);
  vtkGetMacro(Domain, int);
  void SetDomainToPolycube() { this->SetDomain(DOMAIN_POLYCUBE); }
  void SetDomainToSphere() { this->SetDomain(DOMAIN_SPHERE); }
  void SetDomainToCylinder() { this->SetDomain(DOMAIN_CYLINDER); }
  ///@}

  /// The intermediate results of the last run (nullptr before a run or after a failed step).
  vtkUnstructuredGrid* GetTetMesh();
  vtkPolyData* GetQuadMesh();
  vtkPolyData* GetShellBoundaries();

  ///@{
  /**
   * The number of threads of the run, >= 0; 0 = all cores. The result is the same for any
   * number. Default: 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Under several processes (see "Processes" above): off, each piece of the output is its share
   * of the hex columns; on, piece 0 is the whole mesh and the other pieces are empty. With one
   * process the output is the whole mesh either way. Default: off.
   */
  vtkSetMacro(GatherOutput, bool);
  vtkGetMacro(GatherOutput, bool);
  vtkBooleanMacro(GatherOutput, bool);
  ///@}

protected:
  vtkHexShellMesher();
  ~vtkHexShellMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;
  bool GatherOutput = false;

  double Thickness = 1.0;
  int ThicknessUnits = PERCENT_OF_DIAGONAL;
  bool AdaptiveThickness = true;
  double MinimumThicknessRatio = 0.25;
  char* ThicknessArray = nullptr;
  int NumberOfLayers = 3;
  double TargetEdgeLength = 0.0;
  double TetTargetEdgeLength = 0.0;
  bool InteriorSeeds = true;
  double MaximumVolumeError = 0.015;
  double SqueezedAreaWeight = 0.5;
  double PolycubeMaximumWorkPerTriangle = 6000.0;
  vtkTypeBool UseInputPolycubeMap = 1;
  int QuadMethod = AUTOMATIC;
  int QuadSurface = QUAD_SURFACE_M0;
  int Domain = DOMAIN_POLYCUBE;

private:
  vtkHexShellMesher(const vtkHexShellMesher&) = delete;
  void operator=(const vtkHexShellMesher&) = delete;
  struct Internals;
  Internals* Internal;

  // The phases of RequestData; each returns false where its step failed or the run was aborted.
  struct Run;
  bool CheckInput(Run& run, vtkPolyData* input);
  bool CheckMemory(Run& run, vtkPolyData* input, std::int64_t points);
  void SplitLongEdges(Run& run);
  bool RunOffsetShell(Run& run);
  bool RunTetMesh(Run& run);
  bool RunHarmonicField(Run& run);
  bool ChooseQuadSurface(Run& run);
  bool RunSphereQuadMesh(Run& run);
  bool RunPolycubeMap(Run& run, vtkPolyData* input);
  bool RunQuadMesh(Run& run);
  bool RunSweep(Run& run);
  struct SweepRounds; // step 7's state across its rounds (vtkHexShellMesher.cxx)
  bool RefineForVolume(Run& run, SweepRounds& rounds);
  bool RefineForQuality(Run& run, SweepRounds& rounds);
  void FallBackToSplitQuads(Run& run, int step, const char* what, const std::string& why);
  void WarnAboutQuality(Run& run);
  void AssembleOutput(Run& run, vtkUnstructuredGrid* output);
};

#endif
