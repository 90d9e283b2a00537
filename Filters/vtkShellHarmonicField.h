// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShellHarmonicField
 * @brief   harmonic field f of a shell: f = 0 on M0, f = 1 on M1, Laplace's equation inside
 *
 * vtkShellHarmonicField solves Laplace's equation on a tetrahedral mesh of a shell with the
 * Dirichlet conditions f = 0 on the points marked as M0 and f = 1 on the points marked as M1
 * (Han, Xia & He 2011, "Constructing hexahedral shell meshes via volumetric polycube maps",
 * section 3.3). The field has no critical point inside the shell, so its integral curves run
 * from M0 to M1 without meeting (vtkShellStreamTracer, vtkShellHexSweep).
 *
 * Input (port 0): any vtkDataSet whose cells are all VTK_TETRA (typically the output of
 * vtkShellTetMesher) with the point array `ShellBoundary` (integer values, one component):
 * 0 = M0 (f = 0), 1 = M1 (f = 1), any other value (ShellTetMesh uses -1) = interior. Both 0
 * and 1 must occur. Points that no tet uses get f = 0 and a zero gradient.
 *
 * Output: a vtkUnstructuredGrid, the input mesh (shallow copy) plus
 * - point data `HarmonicField` (double, 1 component): f; exactly 0 on M0 and 1 on M1;
 * - point data `HarmonicGradient` (double, 3 components): the volume-weighted average of the
 *   gradients of the tets around the point;
 * - cell data `HarmonicGradient` (double, 3 components): the exact constant gradient of the
 *   piecewise linear f in the tet;
 * - field data `SolverName` (string), `SolverIterations` (int, 0 for a direct solver),
 *   `SolverResidual` (double, ||b - A x|| / ||b|| of the reduced system, recomputed after the
 *   solve), `VerticesOutsideRange` (int: points with f < -1e-9 or f > 1 + 1e-9; the maximum
 *   principle says 0, but meshes with obtuse dihedral angles can break it unless
 *   EnforceMaximumPrinciple is on),
 *   `InteriorExtrema` (int: interior points whose f is greater than, or smaller than, that of
 *   every edge neighbour; each would be a critical point that breaks the sweep; both are 0
 *   with EnforceMaximumPrinciple on), `ClippedCouplings` (int: positive stiffness couplings
 *   dropped by EnforceMaximumPrinciple; 0 means the exact P1 solution).
 *
 * Algorithm: the P1 finite-element stiffness matrix (the paper's cotangent weights: the entry
 * of edge ij is the sum over its tets of |t| grad(phi_i) . grad(phi_j)) is assembled row by
 * row, the Dirichlet values move to the right-hand side, and the symmetric positive definite
 * system of the interior points is solved (see Solver). The numerics live in Core
 * (HarmonicSolver.h).
 *
 * @warning Cells other than VTK_TETRA, a missing or multi-component `ShellBoundary`, a missing
 * boundary value (no point with 0, or none with 1), NaN coordinates, degenerate tets and
 * interior parts that touch no boundary are errors: the output is then empty. A solve that
 * stops before Tolerance gives the output with a warning.
 *
 * The element matrices, the assembly, the conjugate gradient and the gradients are threaded
 * with vtkSMPTools; the result does not depend on the number of threads. ParaView 5.11's VTK
 * starts with the Sequential backend: set VTK_SMP_BACKEND_IN_USE=STDThread (or call
 * vtkSMPTools::SetBackend) to use the cores.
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
    ConjugateGradient = 0, ///< Jacobi-preconditioned CG, threaded (default)
    ConjugateGradientIncompleteCholesky = 1, ///< Eigen's CG with incomplete Cholesky (serial)
    SimplicialLDLT = 2, ///< Eigen's sparse LDLT (direct, serial)
    Cholmod = 3         ///< CHOLMOD supernodal Cholesky (direct; only if built with SuiteSparse)
  };

  ///@{
  /**
   * Relative residual ||b - A x|| / ||b|| at which the iterative solvers stop, in
   * [1e-16, 1]. Smaller values cost more iterations; the direct solvers ignore it.
   * Default: 1e-8.
   */
  vtkSetClampMacro(Tolerance, double, 1e-16, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * The linear solver: 0 = ConjugateGradient (Jacobi-preconditioned, threaded; the fastest
   * measured, see bench/bench_harmonic.cxx), 1 = ConjugateGradientIncompleteCholesky,
   * 2 = SimplicialLDLT, 3 = Cholmod (an error where the build has no SuiteSparse).
   * Default: 0.
   */
  vtkSetClampMacro(Solver, int, 0, 3);
  vtkGetMacro(Solver, int);
#ifndef __VTK_WRAP__
  void SetSolver(SolverType s) { this->SetSolver(static_cast<int>(s)); }
#endif
  void SetSolverToConjugateGradient() { this->SetSolver(0); }
  void SetSolverToConjugateGradientIncompleteCholesky() { this->SetSolver(1); }
  void SetSolverToSimplicialLDLT() { this->SetSolver(2); }
  void SetSolverToCholmod() { this->SetSolver(3); }
  ///@}

  ///@{
  /**
   * Start the iterative solvers from f0 = d0 / (d0 + d1), d0 and d1 the edge counts of the
   * shortest paths to M0 and M1, instead of from 0. It saves few iterations (3 of ~100 on the
   * Fig. 5 shell, 3 of 24 on a thin shell) for about their cost. Default: off.
   */
  vtkSetMacro(WarmStart, bool);
  vtkGetMacro(WarmStart, bool);
  vtkBooleanMacro(WarmStart, bool);
  ///@}

  ///@{
  /**
   * Keep the discrete maximum principle: the P1 Laplacian is not an M-matrix across obtuse
   * dihedral angles, and on thin shells meshed with one or two tets across its solution can
   * leave [0, 1] by a few percent next to such edges or have interior extrema. When the
   * solution has such vertices, the positive couplings around them are dropped and the system
   * is solved again, until none is left (at worst every positive coupling is dropped, which
   * makes the matrix an M-matrix). Meshes without such vertices get the exact P1 solution.
   * Field data `ClippedCouplings` counts the dropped couplings. Default: on.
   */
  vtkSetMacro(EnforceMaximumPrinciple, bool);
  vtkGetMacro(EnforceMaximumPrinciple, bool);
  vtkBooleanMacro(EnforceMaximumPrinciple, bool);
  ///@}

protected:
  vtkShellHarmonicField() = default;
  ~vtkShellHarmonicField() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Tolerance = 1e-8;
  int Solver = 0;
  bool WarmStart = false;
  bool EnforceMaximumPrinciple = true;

private:
  vtkShellHarmonicField(const vtkShellHarmonicField&) = delete;
  void operator=(const vtkShellHarmonicField&) = delete;
};

#endif
