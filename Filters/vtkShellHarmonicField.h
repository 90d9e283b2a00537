// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellHarmonicField
 * @brief   step 3: the harmonic field f of a shell: f = 0 on M0, f = 1 on M1, Laplace inside
 *
 * Solves Laplace's equation on a tetrahedral mesh of a shell with the Dirichlet conditions
 * f = 0 on M0 and f = 1 on M1 (Han, Xia & He 2011, section 3.3): the P1 finite-element
 * stiffness matrix (the paper's cotangent weights) and the system of the interior points,
 * solved as Solver says. The numerics are hexshell::solveHarmonicField (Core/harmonic). f has
 * no critical point inside the shell, so its integral curves run from M0 to M1 without meeting
 * (vtkShellStreamTracer, vtkShellHexSweep).
 *
 * Input: any vtkDataSet of VTK_TETRA cells only (e.g. vtkShellTetMesher's output) with the
 * point array `ShellBoundary` (1 component): 0 = M0, 1 = M1, anything else (-1) = interior.
 * Both 0 and 1 must occur. Points that no tet uses get f = 0 and a zero gradient.
 *
 * Output: a vtkUnstructuredGrid, the input mesh (shallow copy) plus
 * - point data `HarmonicField` (double): f, exactly 0 on M0 and 1 on M1;
 * - point data `HarmonicGradient` (3 doubles): the volume-weighted mean of the gradients of the
 *   point's tets;
 * - cell data `HarmonicGradient` (3 doubles): the exact constant gradient of f in the tet (in a
 *   flat tet, of zero volume, the mean of its corners' point gradients);
 * - field data `SolverName` (string), `SolverIterations` (int, 0 for a direct solver),
 *   `SolverResidual` (double, ||b - A x|| / ||b|| recomputed after the solve),
 *   `VerticesOutsideRange` (int: points with f < -1e-9 or f > 1 + 1e-9), `InteriorExtrema`
 *   (int: interior points above or below all their edge neighbours, each a critical point that
 *   would break the sweep) and `ClippedCouplings` (int: couplings dropped by
 *   EnforceMaximumPrinciple; 0 = the exact P1 solution), `FlatTets` (int: tets flatter than
 *   1e-12 of their longest edge cubed, left out of the solve as of measure zero; a warning).
 *
 * @warning Cells other than VTK_TETRA, a missing or multi-component `ShellBoundary`, a missing
 * boundary value, NaN coordinates, a tet that repeats a corner, a point in flat tets only and
 * interior parts that touch no boundary are errors (empty output). A solve that stops before Tolerance gives the output and a warning.
 *
 * Threads: vtkSMPTools on NumberOfThreads threads, on the STDThread back-end unless the user
 * chose one (VTK_SMP_BACKEND_IN_USE); the result is the same for any number of threads.
 *
 * Under several processes (MPI ranks: pvbatch, pvserver), the inputs are gathered to process 0,
 * which alone runs the step and holds the whole output; the other processes' outputs are empty
 * (HexShellParallel.h).
 *
 * @sa vtkShellTetMesher vtkShellStreamTracer vtkShellHexSweep
 */
#ifndef vtkShellHarmonicField_h
#define vtkShellHarmonicField_h

#include "HexShellFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class HEXSHELLFILTERS_EXPORT vtkShellHarmonicField : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkShellHarmonicField* New();
  vtkTypeMacro(vtkShellHarmonicField, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The linear solvers (values of Solver).
  enum class SolverType : int
  {
    ConjugateGradient = 0, ///< Jacobi-preconditioned CG, threaded
    ConjugateGradientIncompleteCholesky = 1, ///< Eigen's CG with incomplete Cholesky (serial)
    SimplicialLDLT = 2, ///< Eigen's sparse LDLT (direct, serial)
    Cholmod = 3,        ///< CHOLMOD supernodal Cholesky (direct; only if built with SuiteSparse)
    ConjugateGradientGaussSeidel = 4 ///< CG preconditioned by symmetric Gauss-Seidel (default)
  };

  ///@{
  /**
   * Relative residual ||b - A x|| / ||b|| at which the iterative solvers stop, in [1e-16, 1].
   * Smaller values cost more iterations; the direct solvers ignore it. Default: 1e-8.
   */
  vtkSetClampMacro(Tolerance, double, 1e-16, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * The linear solver: 0 = ConjugateGradient (Jacobi-preconditioned, threaded, no factor
   * memory), 1 = ConjugateGradientIncompleteCholesky, 2 = SimplicialLDLT, 3 = Cholmod (an error
   * where the build has no SuiteSparse), 4 = ConjugateGradientGaussSeidel (preconditioned by
   * symmetric Gauss-Seidel, serial, no factor memory). Default: 4 (the fastest, also on busy
   * cores; bench/bench_harmonic).
   */
  vtkSetClampMacro(Solver, int, 0, 4);
  vtkGetMacro(Solver, int);
#ifndef __VTK_WRAP__
  void SetSolver(SolverType s) { this->SetSolver(static_cast<int>(s)); }
#endif
  void SetSolverToConjugateGradient() { this->SetSolver(0); }
  void SetSolverToConjugateGradientIncompleteCholesky() { this->SetSolver(1); }
  void SetSolverToSimplicialLDLT() { this->SetSolver(2); }
  void SetSolverToCholmod() { this->SetSolver(3); }
  void SetSolverToConjugateGradientGaussSeidel() { this->SetSolver(4); }
  ///@}

  ///@{
  /**
   * Start the iterative solvers from f0 = d0 / (d0 + d1), d0 and d1 the edge counts of the
   * shortest paths to M0 and M1, instead of from 0. It saves about as much as it costs
   * (bench/README.md). Default: off.
   */
  vtkSetMacro(WarmStart, bool);
  vtkGetMacro(WarmStart, bool);
  vtkBooleanMacro(WarmStart, bool);
  ///@}

  ///@{
  /**
   * Keep the discrete maximum principle: the P1 Laplacian is not an M-matrix across obtuse
   * dihedral angles, and there its solution can leave [0, 1] or have interior extrema. Where it
   * does, the positive couplings around those vertices are dropped and the system is solved
   * again, until none is left (at worst every positive coupling goes, which makes the matrix an
   * M-matrix). Meshes without such vertices get the exact P1 solution; `ClippedCouplings`
   * counts the dropped couplings. Default: on.
   */
  vtkSetMacro(EnforceMaximumPrinciple, bool);
  vtkGetMacro(EnforceMaximumPrinciple, bool);
  vtkBooleanMacro(EnforceMaximumPrinciple, bool);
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
  vtkShellHarmonicField() = default;
  ~vtkShellHarmonicField() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // RequestData's work, run by hexshell::runRequest (threads, abort).
  int ExecuteRequest(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  int NumberOfThreads = 0;

  double Tolerance = 1e-8;
  int Solver = 4;
  bool WarmStart = false;
  bool EnforceMaximumPrinciple = true;

private:
  vtkShellHarmonicField(const vtkShellHarmonicField&) = delete;
  void operator=(const vtkShellHarmonicField&) = delete;
};

#endif
