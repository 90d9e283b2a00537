// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellHexSweep
 * @brief   sweeps a quad mesh of M0 along the integral curves of the harmonic field into layered
 * hexes
 *
 * vtkShellHexSweep builds the layered all-hex mesh of a shell (Han, Xia & He 2011, section
 * 3.4): every vertex p of a quad mesh of M0 is followed along the integral curve of grad f of
 * the shell's harmonic field f, and the hex vertex (p, k) is the point of that curve where
 * f = t_k, for levels 0 = t_0 < t_1 < ... < t_L = 1. Quad q then gives one hex per layer k
 * between its vertices at levels t_k and t_(k+1). As f has no critical point inside the shell
 * and its integral curves never meet, the hexes neither fold nor overlap as long as the quad
 * mesh does not and the curves are traced accurately; every layer has exactly the quad mesh's
 * tessellation.
 *
 * Inputs:
 * - port 0: the shell's tetrahedral mesh (vtkUnstructuredGrid of VTK_TETRA, as
 *   vtkShellHarmonicField gives it) with point data `HarmonicField` (double, 1 component, 0 on
 *   M0, 1 on M1), point data `HarmonicGradient` (3 components) and, optionally, cell data
 *   `HarmonicGradient` (the exact per-tet gradient; computed from f when absent) and point
 *   data `ShellBoundary` (int 0 M0, 1 M1, -1 interior; without it, M0 and M1 are where f is 0
 *   and 1).
 * - port 1: a quad mesh of M0 (of M1 with QuadSurface M1; vtkPolyData of quads, e.g. vtkPolycubeQuadMesher's output or
 *   any quad mesh a user brings). Its vertices are located on M0 (the boundary faces of the
 *   tet mesh whose vertices are on M0) with a cell locator and projected onto it; a vertex
 *   farther than `MaximumDistance` from M0 is an error.
 *
 * Output: a vtkUnstructuredGrid of VTK_HEXAHEDRON only, (L + 1) x (quad-mesh vertices) points
 * (point p + k * Nq is quad vertex p at level k), L x (quads) hexes, layer by layer:
 * - cell data `Layer` (int, 0 on M0 .. L-1 on M1) and `QuadId` (int, the quad it was swept
 *   from);
 * - point data `HarmonicField` (double, t_k: the level the vertex was cut at; a vertex that
 *   the untangling moved keeps its level's value);
 * - field data `ScaledJacobianMin/Mean/Max`, `ConditionMin/Mean/Max`, `OddyMin/Mean/Max`
 *   (doubles) and `InvertedHexes` (vtkIdType): vtkMeshQuality's measures of the hexes;
 *   `QuadsFarFromM0` (vtkIdType): quads whose centre lies farther from M0 than half the local
 *   shell thickness (the quad mesh is too coarse for M0 there; the warning about inverted
 *   hexes names them as the cause).
 *   `UntangledVertices` (vtkIdType): hex vertices moved by the untangling (see Untangle; 0
 *   when it is off); `InvertedHexesBeforeUntangling` (vtkIdType): inverted hexes of the raw
 *   sweep (scaled Jacobian <= 0, a degenerate hex counted as inverted; InvertedHexes
 *   when Untangle is off); `UntangledVerticesOutside` (vtkIdType): vertices of the interior
 *   levels that lie outside the tet mesh after the untangling (0: the untangling only moves
 *   them to positions inside it; 0 when Untangle is off).
 * - point data `DomainCoordinates` (3 doubles), where the quad mesh has that point array (or
 *   else `PolycubeCoordinates`): the quad vertex's value on every level of its curve (the
 *   domain position of the curve's foot).
 * With QuadSurface M1 the sweep starts on M1 and goes down the field (f from 1 to 0): the
 * points of level k lie at f = 1 - t_k, `HarmonicField` holds that value, and `Layer` still
 * counts from M0 (0 at M0 .. L-1 at M1).
 * Hex nodes 0-3 lie on the lower level (toward M0, with either QuadSurface), 4-7 on the upper
 * one; the quads' order is kept or reversed so that the hexes have positive volume (the quads'
 * right-hand normal is compared with the sweep direction: for an outward shell the sweep runs
 * out of the solid, for an inward one into it).
 *
 * @warning Every curve must reach M1: a vertex whose curve leaves the mesh elsewhere, stalls
 * or exceeds the step limit is an error naming how many did (refine the tet mesh or lower
 * StepLength). Quads must be quads (VTK_QUAD or 4-point polygons). Inverted hexes that the
 * untangling leaves are a warning with the likely cause (sweep/SweepDiagnosis.h): quads far
 * from M0 (see QuadsFarFromM0); else curves under them more than twice as long as the median
 * curve (the shell fills a crevice of M0 narrower than twice its thickness); else folded quads
 * or too coarse a tracing.
 *
 * The tracing of the quad vertices runs in parallel with vtkSMPTools (tracing/ShellTracer.h),
 * and so do the untangling's passes: in waves of vertices that share no hex, which gives the
 * serial order's result to the bit for any number of threads (sweep/HexUntangle.h).
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
 *
 * @sa vtkShellHarmonicField vtkShellStreamTracer vtkPolycubeQuadMesher vtkHexShellMesher
 */
#ifndef vtkShellHexSweep_h
#define vtkShellHexSweep_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkShellHexSweep : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkShellHexSweep* New();
  vtkTypeMacro(vtkShellHexSweep, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum class Spacing : int
  {
    Uniform = 0,
    Graded = 1
  };

  /// Set the quad mesh of M0 (input port 1).
  void SetQuadMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetQuadMeshData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /**
   * Number of hex layers L, >= 1 (0 or negative: an error "zero layers"). Default: 3.
   */
  vtkSetMacro(NumberOfLayers, int);
  vtkGetMacro(NumberOfLayers, int);
  ///@}

  ///@{
  /**
   * How the levels t_k of f are spaced: 0 Uniform (t_k = k / L), 1 Graded (the first L-1
   * layers have f-thickness FirstLayerThickness * GrowthRatio^k, the last layer the rest).
   * Default: 0 (Uniform).
   */
  vtkSetClampMacro(LayerSpacing, int, 0, 1);
  vtkGetMacro(LayerSpacing, int);
  void SetLayerSpacing(Spacing s) { this->SetLayerSpacing(static_cast<int>(s)); }
  void SetLayerSpacingToUniform() { this->SetLayerSpacing(Spacing::Uniform); }
  void SetLayerSpacingToGraded() { this->SetLayerSpacing(Spacing::Graded); }
  ///@}

  ///@{
  /**
   * Graded spacing: f-thickness of the layer on M0, a fraction of f's range, in (0, 1).
   * Default: 0.1.
   */
  vtkSetClampMacro(FirstLayerThickness, double, 1e-6, 0.999999);
  vtkGetMacro(FirstLayerThickness, double);
  ///@}

  ///@{
  /**
   * Graded spacing: ratio of consecutive layers' f-thickness, in [0.01, 100]. Default: 1.2.
   */
  vtkSetClampMacro(GrowthRatio, double, 0.01, 100.0);
  vtkGetMacro(GrowthRatio, double);
  ///@}

  ///@{
  /**
   * Largest distance of a quad-mesh vertex from M0, as a fraction of the tet mesh's
   * bounding-box diagonal, in [0, 1]. Farther vertices are an error (the quad mesh is not a
   * mesh of this M0). Default: 1e-3.
   */
  vtkSetClampMacro(MaximumDistance, double, 0.0, 1.0);
  vtkGetMacro(MaximumDistance, double);
  ///@}

  ///@{
  /**
   * Integrator of the curves: 0 the gradient constant per tet, 1 Euler and 2 RK4 on the
   * barycentric-interpolated vertex gradients (vtkShellStreamTracer's codes). Default: 2.
   */
  vtkSetClampMacro(Integrator, int, 0, 2);
  vtkGetMacro(Integrator, int);
  ///@}

  ///@{
  /**
   * Step length of Integrators 1 and 2, as a fraction of the local mean edge length (of the tet
   * the step starts in), in [1e-3, 1]; unused by Integrator 0. Lower it if curves fail to reach
   * M1. Default: 0.2.
   */
  vtkSetClampMacro(StepLength, double, 1e-3, 1.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /**
   * Steps after which a curve is abandoned (an error), in [1, 1e7]. Default: 2000.
   */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, 10000000);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  /// The boundary the quad mesh lies on and the sweep starts from.
  enum QuadSurfaceType
  {
    QUAD_SURFACE_M0 = 0, ///< M0 (f = 0): the sweep goes up the field
    QUAD_SURFACE_M1 = 1  ///< M1 (f = 1): the sweep goes down the field
  };

  ///@{
  /**
   * Where the quad mesh (port 1) lies and the sweep starts: QUAD_SURFACE_M0 (0) or
   * QUAD_SURFACE_M1 (1, e.g. quads on a given outer surface swept inward). The quads are then
   * located on that boundary and every curve runs to the other one. Default: 0 (M0).
   */
  vtkSetClampMacro(QuadSurface, int, QUAD_SURFACE_M0, QUAD_SURFACE_M1);
  vtkGetMacro(QuadSurface, int);
  ///@}

  ///@{
  /**
   * Untangle and optimise the hexes after the sweep (sweep/HexUntangle.h): the
   * vertices of every hex whose scaled Jacobian is below 0.6 move, each move raising the worst
   * scaled Jacobian of the vertex's hexes; level-0 vertices slide on M0 and level-L vertices on
   * M1 (projected onto their triangles), interior vertices stay within four mean edge lengths
   * of their curve point and inside the tet mesh. Level-L points that a curve reached short of
   * M1 (on an interior face whose three vertices lie on M1) are first snapped onto M1. Then
   * quality rounds raise the worst hex further, each kept only if it did. The mesh's worst hex
   * never gets worse. Off: the hex vertices are exactly the curves' level points.
   * Default: true (on).
   */
  vtkSetMacro(Untangle, bool);
  vtkGetMacro(Untangle, bool);
  vtkBooleanMacro(Untangle, bool);
  ///@}

  ///@{
  /**
   * With Untangle on, the hexes whose scaled Jacobian is below this value are then smoothed
   * for the mean: their vertices move (as in the untangling, and never by less than half of
   * their shortest edge) where that raises the summed scaled Jacobian of the vertex's hexes,
   * inverts none of them and lowers none below the smaller of its value and max(0.5, the
   * mesh's worst), so the mean rises and the worst hex never falls. The moved vertices leave
   * their curves (the hexes' edges no longer follow grad f exactly, and a moved vertex keeps
   * its column's DomainCoordinates). In [0, 1]; 0 = off.
   * Default: 0.
   */
  vtkSetClampMacro(MeanQualityTarget, double, 0.0, 1.0);
  vtkGetMacro(MeanQualityTarget, double);
  ///@}

  ///@{
  /**
   * Whether the output carries the quality field data (the ScaledJacobian, Condition and Oddy
   * measures, InvertedHexes, WorstHexId), QuadsFarFromM0, the untangling's counts and the
   * warning about inverted hexes. Off: none of them, for a program that only needs the hexes
   * (vtkHexShellMesher's rounds that measure the hexes' volume on a finer lattice); the
   * measures cost about as much as the sweep itself on a large mesh. Not a ParaView property.
   * Default: true (on).
   */
  vtkSetMacro(QualitySummary, bool);
  vtkGetMacro(QualitySummary, bool);
  vtkBooleanMacro(QualitySummary, bool);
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
  vtkShellHexSweep();
  ~vtkShellHexSweep() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;

  int NumberOfLayers = 3;
  int LayerSpacing = 0;
  double FirstLayerThickness = 0.1;
  double GrowthRatio = 1.2;
  double MaximumDistance = 1e-3;
  int Integrator = 2;
  double StepLength = 0.2;
  int MaximumNumberOfSteps = 2000;
  bool Untangle = true;
  double MeanQualityTarget = 0.0;
  bool QualitySummary = true;
  int QuadSurface = QUAD_SURFACE_M0;

private:
  vtkShellHexSweep(const vtkShellHexSweep&) = delete;
  void operator=(const vtkShellHexSweep&) = delete;

  struct Sweep; // one RequestData's working data (vtkShellHexSweep.cxx)
  bool CheckInputs(Sweep& s);
  bool BuildTracer(Sweep& s);
  bool CollectQuads(Sweep& s);
  bool LocateQuadVertices(Sweep& s);
  bool TraceLevelPoints(Sweep& s);
  void BuildHexes(Sweep& s);
  bool UntangleSweep(Sweep& s);
  void FillOutput(const Sweep& s, vtkUnstructuredGrid* output);
  void CountFarQuads(Sweep& s);
  void AddSweepFieldData(const Sweep& s, vtkUnstructuredGrid* output, vtkIdType inverted);
  void AddDomainCoordinates(const Sweep& s, vtkUnstructuredGrid* output);
  void ReverseLevels(const Sweep& s, vtkUnstructuredGrid* output);
};

#endif
