// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellStreamTracer
 * @brief   step 4: the integral curves of the harmonic field's gradient, from M0 to M1
 *
 * Follows, from each seed, the curve of grad f through a tetrahedral shell mesh, f being the
 * harmonic field of vtkShellHarmonicField (f = 0 on M0, f = 1 on M1). f has no critical point
 * inside the shell, so each curve from M0 runs to a unique point of M1: these curves are the
 * sweep lines of the hex mesh (Han, Xia & He 2011, section 3.4). The tracing is
 * hexshell::ShellTracer (Core/tracing/ShellTracer.h).
 *
 * Input port 0: a vtkUnstructuredGrid of VTK_TETRA cells with point data `HarmonicField`
 * (1 component) and `HarmonicGradient` (3 components); optional cell data `HarmonicGradient`
 * (3 components; without it the P1 gradient of f) and point data `ShellBoundary` (0 on M0, 1 on
 * M1, -1 inside; without it boundary faces are classified by f = 0 / f = 1).
 * Input port 1 (optional, "Seeds"): any vtkDataSet; its points are the seeds, located once with
 * a vtkStaticCellLocator. Without it the seeds are the vertices of M0, in point-id order.
 *
 * Output: a vtkPolyData with one polyline per seed, in seed order:
 * - point data `HarmonicField` (double): f at each curve point (NaN at a seed outside the mesh);
 * - cell data `SeedId` (int): the seed's point id in the seed input (or the M0 vertex id);
 * - cell data `ReasonForTermination` (int): 1 reached M1, 2 reached M0, 3 left the mesh
 *   elsewhere (or the seed is outside it: the curve is the seed alone), 4 MaximumNumberOfSteps
 *   reached, 5 stagnated (zero gradient).
 * A curve that leaves the mesh ends exactly on the boundary face it crosses. A curve that
 * stalls in the interpolated gradient (a sink or a cycle of the vertex averages, where tets are
 * slivers) goes on by the steepest ascent of the piecewise-linear f, which rises at every step.
 *
 * Seeds are traced in parallel with vtkSMPTools, each curve into its own slot, so the output is
 * the same, bit for bit, for any number of threads.
 *
 * @warning Cells other than tetrahedra or missing field arrays are errors (empty output).
 * Seeds outside the mesh by more than about 1e-6 of a tet's size count as outside (reason 3).
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
 *
 * @sa vtkShellHarmonicField vtkShellHexSweep vtkStreamTracer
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
   * The integrator: 0 = ConstantPerTet (the per-tet gradient followed exactly from face to
   * face, the traditional method), 1 = Euler and 2 = RK4 on the gradient interpolated
   * barycentrically from the vertex gradients (the paper's method). Default: 2.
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
   * step starts in, in [1e-3, 1]. Integrator 0 uses it only for the Euler steps that bridge
   * where the per-tet field has no continuation. Default: 0.2 (as vtkShellHexSweep's).
   */
  vtkSetClampMacro(StepLength, double, 1e-3, 1.0);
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

  ///@{
  /**
   * The number of threads of the run, >= 0; 0 = all cores. The result is the same for any
   * number. Default: 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkShellStreamTracer();
  ~vtkShellStreamTracer() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;

  int Integrator = 2;
  double StepLength = 0.2;
  int MaximumNumberOfSteps = 2000;

private:
  vtkShellStreamTracer(const vtkShellStreamTracer&) = delete;
  void operator=(const vtkShellStreamTracer&) = delete;
};

#endif
