// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellStreamTracer
 * @brief   traces the integral curves of the harmonic field's gradient from M0 to M1
 *
 * vtkShellStreamTracer follows, from each seed, the curve of grad f through a tetrahedral
 * shell mesh, where f is the harmonic field of vtkShellHarmonicField (f = 0 on M0, f = 1 on
 * M1). In a shell f has no critical point, so each curve from M0 runs to a unique point of M1;
 * these curves are the sweep lines of the hex mesh (Han, Xia & He 2011, section 3.4).
 *
 * Input port 0: a vtkUnstructuredGrid of VTK_TETRA cells with point data `HarmonicField`
 * (double, 1 component) and `HarmonicGradient` (3 components, the volume-weighted vertex
 * gradient), cell data `HarmonicGradient` (3 components, the per-tet gradient; without it the
 * P1 gradient of f is used) and point data `ShellBoundary` (int: 0 on M0, 1 on M1, -1
 * inside; without it boundary faces are classified by f = 0 / f = 1).
 * Input port 1 (optional, "Seeds"): any vtkDataSet; its points are the seeds. Without it the
 * seeds are the vertices of M0 (ShellBoundary == 0), in point-id order.
 *
 * Output: a vtkPolyData with one polyline per seed, in seed order, with
 * - point data `HarmonicField` (double): f at each curve point (P1 interpolation; NaN at a
 *   seed outside the mesh);
 * - cell data `SeedId` (int): the seed's index (its point id in the seed input, or the M0
 *   vertex id without seed input);
 * - cell data `ReasonForTermination` (int): 1 reached M1, 2 reached M0, 3 left the mesh
 *   elsewhere (or the seed is outside the mesh: its curve is the seed point alone),
 *   4 MaximumNumberOfSteps reached, 5 stagnated (zero gradient).
 * A curve that leaves the mesh ends exactly on the boundary face it crosses (the crossing is
 * computed, not the last step's position).
 *
 * Algorithm (hexshell::ShellTracer): point location walks across tet faces from the current
 * tet (no global search per step; the seeds of input 1 are located once with a
 * vtkStaticCellLocator). Integrator 0 follows the per-tet constant gradient exactly from
 * entry to exit face (the traditional method, which zig-zags); 1 is Euler on the gradient
 * interpolated barycentrically from the vertex gradients (the paper's Algorithm 3); 2 is RK4
 * on the same field. Each step's segment is walked through the tets it crosses. Next to
 * creases of M0, where the vertex gradient can point out of the shell, the first step from a
 * seed is turned into the shell and a step that runs into M0 slides along it (see
 * Core/ShellTracer.h), so the curves from M0 reach M1.
 *
 * Threads: the seeds are traced in parallel with vtkSMPTools; each curve is written into its
 * own slot and the slots are concatenated in seed order, so the output is the same, bit for
 * bit, whatever the number of threads.
 *
 * @warning Cells other than tetrahedra are rejected (error, empty output). Seeds farther
 * from the mesh than about 1e-6 of a tet's size count as outside (reason 3).
 *
 * @sa vtkShellHarmonicField vtkShellTetMesher vtkShellHexSweep vtkStreamTracer
 */
#ifndef vtkShellStreamTracer_h
#define vtkShellStreamTracer_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkShellStreamTracer : public vtkPolyDataAlgorithm
{
public:
  static vtkShellStreamTracer* New();
  vtkTypeMacro(vtkShellStreamTracer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum class IntegratorType : int
  {
    ConstantPerTet = 0,
    Euler = 1,
    RK4 = 2
  };

  ///@{
  /**
   * The integrator: 0 the gradient constant per tet (traditional, exact path tet by tet),
   * 1 Euler on barycentric-interpolated vertex gradients (the paper's Algorithm 3), 2 RK4 on
   * the same. Default: 2 (RK4).
   */
  vtkSetClampMacro(Integrator, int, 0, 2);
  vtkGetMacro(Integrator, int);
  void SetIntegrator(IntegratorType t) { this->SetIntegrator(static_cast<int>(t)); }
  void SetIntegratorToConstantPerTet() { this->SetIntegrator(IntegratorType::ConstantPerTet); }
  void SetIntegratorToEuler() { this->SetIntegrator(IntegratorType::Euler); }
  void SetIntegratorToRK4() { this->SetIntegrator(IntegratorType::RK4); }
  ///@}

  ///@{
  /**
   * Step length of Integrators 1 and 2, as a fraction of the mean edge length of the tet the
   * step starts in, in [1e-3, 10]. Unused by Integrator 0 (it steps from face to face).
   * Default: 0.5. On the sphere shell of bench_tracer (943k tets) the largest angle error is
   * the same at 0.2, 0.5 and 1.0 (0.157 degrees with RK4, 0.149-0.153 with Euler): the
   * discrete gradient field sets it, not the step. 0.5 takes 40% of the steps of 0.2 and
   * keeps a margin below 1.0 for meshes whose gradient turns faster.
   */
  vtkSetClampMacro(StepLength, double, 1e-3, 10.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /**
   * Steps (Integrator 0: tet crossings) after which a curve stops with reason 4, in
   * [1, 1e8]. Default: 2000.
   */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, 100000000);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  /**
   * Connect the optional seed points (input port 1, any vtkDataSet).
   */
  void SetSeedsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkShellStreamTracer();
  ~vtkShellStreamTracer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Integrator = 2;
  double StepLength = 0.5;
  int MaximumNumberOfSteps = 2000;

private:
  vtkShellStreamTracer(const vtkShellStreamTracer&) = delete;
  void operator=(const vtkShellStreamTracer&) = delete;
};

#endif
