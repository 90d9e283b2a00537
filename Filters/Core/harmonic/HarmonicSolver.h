// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Step 3, the harmonic field of a shell (Han, Xia & He 2011, section 3.3), in plain C++: the P1
 * finite-element Laplacian of a tet mesh (the paper's cotangent weights), Dirichlet conditions
 * f = 0 on M0 and f = 1 on M1, the solve of the reduced system, the exact per-tet gradients and
 * their volume-weighted per-vertex means, and two checks of the result (the maximum principle
 * and interior local extrema).
 *
 * The stiffness matrix is K_ij = sum over the tets t that hold edge ij of |t| grad(phi_i) .
 * grad(phi_j); its diagonal is minus the sum of the row's off-diagonal entries, so constants
 * lie in its kernel exactly. The unknowns are the used vertices whose boundary code is neither
 * 0 nor 1; K_II f_I = -K_IB f_B is symmetric positive definite when every free vertex is
 * connected to a boundary vertex.
 *
 * Maximum principle: P1 elements satisfy the discrete maximum principle only where the
 * off-diagonal entries are <= 0 (no obtuse dihedral angle). Where the solution breaks it (f
 * outside [0, 1], or an interior local extremum) HarmonicParams::enforceMaximumPrinciple drops
 * the positive couplings around the offending vertices and solves again;
 * HarmonicResult::clippedEdges says how many.
 *
 * Memory order: the solve runs on an internal copy whose vertices follow a Morton curve and
 * whose tets are sorted by their smallest vertex, so that a matrix row, its tets and the vector
 * entries it reads are close in memory (meshers emit points and tets in refinement order,
 * nearly random in space); the pattern is built row by row in two threaded passes straight into
 * compressed rows, and large work arrays ask for transparent huge pages on Linux (first touches
 * of fresh memory are page faults). Every result is in the caller's numbering.
 *
 * Threads: the per-tet, per-vertex and vector loops run through the ParallelFor callback of
 * the parameters (the VTK filter passes one built on vtkSMPTools); without one they run
 * serially. Every reduction is split into fixed blocks and summed in block order, so the
 * result does not depend on the number of threads.
 */
#ifndef hexshell_HarmonicSolver_h
#define hexshell_HarmonicSolver_h

#include "common/Parallel.h"
#include "common/Result.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hexshell
{

/// The linear solvers of the reduced system.
enum class HarmonicSolverType
{
  /// Conjugate gradient with the Jacobi (diagonal) preconditioner, threaded through
  /// ParallelFor; no factor memory.
  ConjugateGradient = 0,
  /// Eigen's ConjugateGradient with its IncompleteCholesky preconditioner (serial).
  ConjugateGradientIncompleteCholesky = 1,
  /// Eigen's SimplicialLDLT sparse direct solver (serial), the reference.
  SimplicialLDLT = 2,
  /// CHOLMOD's supernodal Cholesky (SuiteSparse), where the build found it.
  Cholmod = 3,
  /// hypre's conjugate gradient preconditioned by BoomerAMG (harmonic/HypreSolver.h), serial,
  /// where the build has it (CMake option HEXSHELL_USE_HYPRE).
  BoomerAMG = 4,
  /// Conjugate gradient preconditioned by symmetric Gauss-Seidel (SSOR with omega = 1, in
  /// Eisenstat's form: an iteration costs one product with A, as Jacobi's does), serial. About
  /// a third of Jacobi's iterations on a shell; no factor memory. The default: the fastest
  /// (bench/bench_harmonic), also when the cores are busy.
  ConjugateGradientGaussSeidel = 5
};

/// Name of a solver as reported in the results ("ConjugateGradient(Jacobi)" and so on).
std::string harmonicSolverName(HarmonicSolverType type);

/// True if this build can run that solver (Cholmod needs SuiteSparse at build time).
bool harmonicSolverAvailable(HarmonicSolverType type);

struct HarmonicParams
{
  /// Relative residual ||b - A x|| / ||b|| at which the iterative solvers stop.
  double tolerance = 1e-8;
  HarmonicSolverType solver = HarmonicSolverType::ConjugateGradientGaussSeidel;
  /// Iteration limit of the iterative solvers; 0 = automatic (max(1000, unknowns), at most 1e6).
  int maxIterations = 0;
  /// Start the iterative solvers from the guess f0 = d0 / (d0 + d1) (d0, d1: edge counts of
  /// the shortest paths to M0 and M1) instead of from zero. Off by default: it saves about as
  /// much as it costs (bench/README.md).
  bool warmStart = false;
  /// Values further than this outside [0, 1] count in HarmonicResult::verticesOutsideRange.
  double rangeEpsilon = 1e-9;
  /// Maximum-principle repair: where the solution has free vertices outside [0, 1] or interior
  /// local extrema (the P1 Laplacian is not an M-matrix across obtuse dihedral angles), drop
  /// the positive off-diagonal couplings around them and solve again, until none is left (at
  /// worst all positive couplings go, which makes the matrix an M-matrix). Meshes without such
  /// vertices are not affected. Default on. With the iterative solvers, values outside [0, 1]
  /// by less than 10 * tolerance (the solver's error, not a failure of the principle) are
  /// clamped to [0, 1] and do not count as violations (whether or not the repair is on).
  bool enforceMaximumPrinciple = true;
  /// The threading callback; empty = serial.
  ParallelFor parallelFor;
};

struct HarmonicResult : Result
{
  std::vector<double> field;         ///< f, one per point (0 for points no tet uses)
  std::vector<double> cellGradient;  ///< 3 per tet: the exact constant gradient of f in it
  std::vector<double> pointGradient; ///< 3 per point: volume-weighted mean of its tets' ones
  std::string solverName;
  int iterations = 0;        ///< solver iterations, all solves (0 for the direct solvers)
  double residual = 0.0;     ///< ||b - A x|| / ||b|| of the reduced system, recomputed
  std::int64_t numberOfUnknowns = 0;
  std::int64_t numberOfNonZeros = 0; ///< of the reduced matrix
  std::int64_t unusedPoints = 0;     ///< points that no tet uses (left out of the solve)
  /// tets flatter than 1e-12 of their longest edge cubed: left out of the solve (measure zero),
  /// their cell gradient the mean of their corners' point gradients
  std::int64_t flatTets = 0;
  std::int64_t verticesOutsideRange = 0; ///< f < -eps or f > 1 + eps
  /// free vertices above or below all their neighbours (by more than rangeEpsilon)
  std::int64_t interiorExtrema = 0;
  std::int64_t clippedEdges = 0;     ///< positive couplings dropped by the repair (0: pure P1)
  int repairRounds = 0;              ///< extra solves of the maximum-principle repair
  double minimumValue = 0.0, maximumValue = 0.0;
  double assemblySeconds = 0.0; ///< element matrices, pattern and reduced matrix
  double solveSeconds = 0.0;    ///< warm start, factorization or iterations
  double gradientSeconds = 0.0; ///< gradients and the checks
};

/**
 * Solve for the harmonic field on a tet mesh.
 * @param points     3 * numberOfPoints coordinates
 * @param tets       4 * numberOfTets point ids
 * @param boundary   numberOfPoints codes: 0 = M0 (f = 0), 1 = M1 (f = 1), anything else free
 * Fails (InvalidInput) on an empty mesh, ids out of range, non-finite coordinates, a tet that
 * repeats a corner, a free point in flat tets only, a boundary value missing, or free vertices
 * not connected to any boundary vertex;
 * NotConverged if the iterative solver stopped before the tolerance (the field is then still
 * filled with the last iterate).
 */
HarmonicResult solveHarmonicField(const double* points, std::int64_t numberOfPoints,
  const std::int64_t* tets, std::int64_t numberOfTets, const int* boundary,
  const HarmonicParams& params);
}

#endif
