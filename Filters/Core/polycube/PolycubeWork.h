// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The work budget of the polycube step: a deterministic count of the work done, so that the
 * labeling search, the embeddings it tries and the cube fallback stop after the same amount
 * of work on every run, whatever the machine, its load or the thread count.
 *
 * A unit is one visit of a triangle (or of a mesh element of an untangled patch) by a pass of
 * the search: an analysis of a labeling costs one unit per triangle, an evaluation of the
 * untangling energy one per element, a Gauss-Seidel or kernel pass one per triangle it scans
 * (a kernel round of the local untangling: its flipped triangles and 8 per vertex it moves),
 * a sparse solve solveWork per triangle. computePolycube installs a WorkBudget of
 * PolycubeParams::workPerTriangle units per triangle (counting at least workMinimumTriangles)
 * for its search; the phases charge their work with chargeWork(), which throws WorkBudgetSpent
 * (on the thread that installed the budget) when a budget is spent. The search catches it
 * where it holds a result (the best embedding so far) and returns that result, flagged as
 * stopped by the budget.
 *
 * Budgets nest (a phase may get a part of the whole): a charge counts against every budget of
 * the calling thread up to the innermost isolating one, and the exception names the innermost
 * budget that is spent. An isolating, unlimited budget runs work that is bounded by its own
 * iteration counts (the distortion reduction, the report of a stopped search) outside the
 * search's budget. The polycube step is serial; charges from other threads are not counted,
 * so a parallel section must charge its work on the calling thread, before or after it.
 */
#ifndef hexshell_PolycubeWork_h
#define hexshell_PolycubeWork_h

namespace hexshell
{
class WorkBudget;

/// Units per triangle charged for one sparse direct solve (a factorization with its solves) of
/// the polycube step's Laplacian-like systems.
constexpr double solveWork = 10.0;
/// The search's budget counts at least this many triangles: its local searches have budgets of
/// their own that do not shrink with the surface, so a small surface needs more work per
/// triangle than a large one.
constexpr double workMinimumTriangles = 50000.0;
/// Units per triangle charged at the start of an embedding for its sparse solves (the free
/// planes, the coordinates on the lattice, the candidates' interiors).
constexpr double embeddingSolveWork = 6.0 * solveWork;

/// Thrown by chargeWork; deliberately not a std::exception (as hexshell::Aborted).
struct WorkBudgetSpent
{
  const WorkBudget* budget; ///< the innermost budget that was spent
};

/// A budget of `units` (> 0; a non-positive value counts without limit) for the calling
/// thread, until it goes out of scope. With `isolate`, the charges made while it is the
/// innermost budget do not count against the budgets outside it.
class WorkBudget
{
public:
  explicit WorkBudget(double units, bool isolate = false);
  ~WorkBudget();
  WorkBudget(const WorkBudget&) = delete;
  WorkBudget& operator=(const WorkBudget&) = delete;

  double units() const { return units_; }
  double spent() const { return spent_; }
  /// Whether a charge went over the budget (the work counted stops there).
  bool exceeded() const { return exceeded_; }

private:
  double units_;
  double spent_ = 0.0;
  bool exceeded_ = false;
  bool isolate_;
  WorkBudget* previous_;
  friend void chargeWork(double units);
};

/// Counts `units` of work against every budget of the calling thread; throws WorkBudgetSpent
/// when one of them is spent (and on every later charge while it is).
void chargeWork(double units);

/// The units spent under the innermost budget of the calling thread (0 without one).
double workSpent();
}

#endif
