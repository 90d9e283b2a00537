// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "harmonic/HypreSolver.h"

#ifdef HEXSHELL_HAVE_HYPRE
#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cstdlib>
#include <vector>
#endif

namespace hexshell
{
#ifdef HEXSHELL_HAVE_HYPRE
namespace
{
// MPI and hypre once per process; MPI is finalized at exit only where it was started here.
void initializeOnce()
{
  static const bool done = []()
  {
    int running = 0;
    MPI_Initialized(&running);
    if (!running)
    {
      MPI_Init(nullptr, nullptr);
      std::atexit(
        []()
        {
          int finished = 0;
          MPI_Finalized(&finished);
          if (!finished)
          {
            MPI_Finalize();
          }
        });
    }
    HYPRE_Init();
    return true;
  }();
  (void)done;
}
}

bool hypreAvailable()
{
  return true;
}

AmgOutcome boomerAmgPcg(std::int64_t n, const int* outer, const int* inner, const double* val,
  const double* b, double* x, double tolerance, int maxIterations)
{
  AmgOutcome out;
  initializeOnce();
  const HYPRE_BigInt last = static_cast<HYPRE_BigInt>(n) - 1;
  HYPRE_IJMatrix ij;
  HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, last, 0, last, &ij);
  HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
  std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i)
  {
    sizes[i] = outer[i + 1] - outer[i];
  }
  HYPRE_IJMatrixSetRowSizes(ij, sizes.data());
  HYPRE_IJMatrixInitialize(ij);
  std::vector<HYPRE_BigInt> rows(static_cast<std::size_t>(n)), cols(inner, inner + outer[n]);
  for (std::int64_t i = 0; i < n; ++i)
  {
    rows[i] = static_cast<HYPRE_BigInt>(i);
  }
  HYPRE_IJMatrixSetValues(ij, static_cast<HYPRE_Int>(n), sizes.data(), rows.data(), cols.data(), val);
  HYPRE_IJMatrixAssemble(ij);
  HYPRE_ParCSRMatrix A;
  HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&A));

  auto vector = [&](const double* values, HYPRE_IJVector& v)
  {
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, last, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    HYPRE_IJVectorSetValues(v, static_cast<HYPRE_Int>(n), rows.data(), values);
    HYPRE_IJVectorAssemble(v);
    HYPRE_ParVector p;
    HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&p));
    return p;
  };
  HYPRE_IJVector ijb, ijx;
  HYPRE_ParVector pb = vector(b, ijb), px = vector(x, ijx);

  HYPRE_Solver pcg, amg;
  HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
  HYPRE_PCGSetTol(pcg, tolerance);
  HYPRE_PCGSetMaxIter(pcg, maxIterations);
  HYPRE_PCGSetTwoNorm(pcg, 1);
  HYPRE_PCGSetPrintLevel(pcg, 0);
  HYPRE_BoomerAMGCreate(&amg);
  // The cheap setup (PMIS, one level of aggressive coarsening, l1-Jacobi) wins over HMIS and
  // l1-Gauss-Seidel here: the setup, not the iterations, is the cost of this size of system.
  HYPRE_BoomerAMGSetCoarsenType(amg, 8);
  HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
  HYPRE_BoomerAMGSetInterpType(amg, 6);
  HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.5);
  HYPRE_BoomerAMGSetRelaxType(amg, 18);
  HYPRE_BoomerAMGSetNumSweeps(amg, 1);
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetMaxIter(amg, 1);
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
    reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
  HYPRE_ParCSRPCGSetup(pcg, A, pb, px);
  HYPRE_ParCSRPCGSolve(pcg, A, pb, px);
  HYPRE_Int iterations = 0;
  HYPRE_Real residual = 0;
  HYPRE_PCGGetNumIterations(pcg, &iterations);
  HYPRE_PCGGetFinalRelativeResidualNorm(pcg, &residual);
  out.iterations = static_cast<int>(iterations);
  out.residual = residual;
  out.converged = residual <= tolerance;
  HYPRE_IJVectorGetValues(ijx, static_cast<HYPRE_Int>(n), rows.data(), x);
  HYPRE_BoomerAMGDestroy(amg);
  HYPRE_ParCSRPCGDestroy(pcg);
  HYPRE_IJVectorDestroy(ijb);
  HYPRE_IJVectorDestroy(ijx);
  HYPRE_IJMatrixDestroy(ij);
  return out;
}
#else
bool hypreAvailable()
{
  return false;
}

AmgOutcome boomerAmgPcg(std::int64_t, const int*, const int*, const double*, const double*,
  double*, double, int)
{
  AmgOutcome out;
  out.error = "this build has no hypre (install libhypre-dev and configure again)";
  return out;
}
#endif
}
