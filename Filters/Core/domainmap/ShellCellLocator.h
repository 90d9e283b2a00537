// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Point location in a mesh of tetrahedra and trilinear hexahedra, and the interpolation weights
 * of the located point: the inverse of the volumetric map locates a point placed in P in P's
 * image of the reference mesh (its points moved to their places in P, its cells kept) and
 * interpolates the reference's positions in M with the weights found.
 *
 * Cells go into a uniform grid of bins (about one cell per bin) by their bounding boxes; a
 * query tests the cells of its bin whose bounding box holds it: a tet by its barycentric coordinates, a hex by damped
 * Newton on the trilinear map from the unit cube (from the centre; a step is halved while it
 * does not lower the residual; at most 40 steps; converged at a step under 1e-11). A point is inside a cell when its parametric coordinates are within the tolerance of the
 * cell's range; among several (points on shared faces) the one least outside is taken.
 */
#ifndef hexshell_ShellCellLocator_h
#define hexshell_ShellCellLocator_h

#include "common/Result.h"
#include "domainmap/DomainShell.h" // for CellList

#include <cstdint>
#include <vector>

namespace hexshell
{
/// Where a point was found: the cell (-1: none) and the weight of each of its nodes.
struct CellLocation
{
  std::int64_t cell = -1;
  int count = 0;        ///< the cell's nodes: 4 or 8
  double weights[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
  double outside = 0.0; ///< how far outside the parametric range (0: inside)
};

class ShellCellLocator
{
public:
  /**
   * Builds the bins. xyz: 3 doubles per point (copied); cells: 4 or 8 nodes each. Fails on a
   * cell of another size, a node out of range, or no cells.
   */
  Result build(const std::vector<double>& xyz, const CellList& cells);

  /**
   * The cell that contains x, within tolerance in parametric coordinates (a fraction of the
   * cell), and its weights; cell -1 when no cell does.
   */
  CellLocation locate(const double x[3], double tolerance = 1e-7) const;

  /// Weighted sum of values (components doubles per point) over the location's nodes.
  void interpolate(const CellLocation& at, const std::vector<double>& values, int components,
    double* out) const;

  /// The parametric coordinates of x in a hex (8 points in VTK order) by damped Newton;
  /// false when it does not converge. Exposed for tests.
  static bool hexParametric(const double nodes[8][3], const double x[3], double r[3]);
  /// The trilinear weights of the hex's nodes at parametric r.
  static void hexWeights(const double r[3], double w[8]);

private:
  bool inCell(std::int64_t c, const double x[3], CellLocation& at) const;

  std::vector<double> xyz_;
  CellList cells_;
  double lo_[3] = { 0, 0, 0 }, binSize_[3] = { 1, 1, 1 };
  int bins_[3] = { 1, 1, 1 };
  std::vector<std::int64_t> binStart_, binCells_;
  std::vector<double> cellBounds_; // 6 per cell: x min, x max, y min, ...
};
}

#endif
