// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The harmonic field's algebraic-multigrid solve: hypre's conjugate gradient preconditioned by
 * one V-cycle of BoomerAMG (PMIS coarsening with one aggressive level, extended+i interpolation
 * truncated to 4 entries a row, strength threshold 0.5, one l1-Jacobi sweep up and down), on
 * one process (MPI_COMM_SELF; MPI is initialized on first use where nobody did). Built only with
 * the CMake option HEXSHELL_USE_HYPRE (HEXSHELL_HAVE_HYPRE); elsewhere hypreAvailable() is false
 * and the solve fails with a message that says so.
 */
#ifndef hexshell_HypreSolver_h
#define hexshell_HypreSolver_h

#include <cstdint>
#include <string>

namespace hexshell
{
struct AmgOutcome
{
  int iterations = 0;
  double residual = 0.0; ///< hypre's final relative residual ||r|| / ||b||
  bool converged = false;
  std::string error;     ///< non-empty where hypre could not run
};

/// True where this build has hypre.
bool hypreAvailable();

/**
 * Solves A x = b, A symmetric positive definite of n rows in compressed rows (outer: n + 1
 * offsets, inner: column ids, val: values; both triangles stored), starting from x, until
 * ||b - A x|| / ||b|| <= tolerance or maxIterations.
 */
AmgOutcome boomerAmgPcg(std::int64_t n, const int* outer, const int* inner, const double* val,
  const double* b, double* x, double tolerance, int maxIterations);
}

#endif
