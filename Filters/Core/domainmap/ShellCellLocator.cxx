// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "domainmap/ShellCellLocator.h"

#include "common/Vector3.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexshell
{
namespace
{
// The unit-cube corners of VTK's hexahedron.
const double corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
  { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };

bool solve3(const double m[3][3], const double b[3], double x[3])
{
  double c0[3] = { m[0][0], m[1][0], m[2][0] }, c1[3] = { m[0][1], m[1][1], m[2][1] },
         c2[3] = { m[0][2], m[1][2], m[2][2] };
  double t[3];
  cross3(c1, c2, t);
  const double det = dot3(c0, t);
  if (det == 0.0 || !std::isfinite(det))
  {
    return false;
  }
  // Cramer's rule on the columns.
  x[0] = dot3(b, t) / det;
  cross3(b, c2, t);
  x[1] = dot3(c0, t) / det;
  cross3(c1, b, t);
  x[2] = dot3(c0, t) / det;
  return true;
}
}

void ShellCellLocator::hexWeights(const double r[3], double w[8])
{
  for (int i = 0; i < 8; ++i)
  {
    w[i] = (corner[i][0] ? r[0] : 1 - r[0]) * (corner[i][1] ? r[1] : 1 - r[1]) *
      (corner[i][2] ? r[2] : 1 - r[2]);
  }
}

bool ShellCellLocator::hexParametric(const double nodes[8][3], const double x[3], double r[3])
{
  // The residual F(r) = X(r) - x and its Jacobian J = dX/dr of the trilinear map.
  auto evaluate = [&](const double q[3], double f[3], double J[3][3]) {
    double w[8];
    hexWeights(q, w);
    f[0] = -x[0];
    f[1] = -x[1];
    f[2] = -x[2];
    for (int d = 0; d < 3; ++d)
    {
      J[d][0] = J[d][1] = J[d][2] = 0.0;
    }
    for (int i = 0; i < 8; ++i)
    {
      for (int d = 0; d < 3; ++d)
      {
        f[d] += w[i] * nodes[i][d];
      }
      for (int k = 0; k < 3; ++k)
      {
        double g = corner[i][k] ? 1.0 : -1.0;
        for (int j = 0; j < 3; ++j)
        {
          if (j != k)
          {
            g *= corner[i][j] ? q[j] : 1 - q[j];
          }
        }
        for (int d = 0; d < 3; ++d)
        {
          J[d][k] += g * nodes[i][d];
        }
      }
    }
  };
  double scale = 0.0;
  for (int i = 1; i < 8; ++i)
  {
    scale = std::max(scale, std::sqrt(distance2(nodes[0], nodes[i])));
  }
  r[0] = r[1] = r[2] = 0.5;
  double f[3], J[3][3], last = 1.0;
  evaluate(r, f, J);
  for (int it = 0; it < 40; ++it)
  {
    double dr[3];
    if (!solve3(J, f, dr))
    {
      return false;
    }
    // Damped: halve the step while it does not lower the residual (a distorted hex's map is
    // far from linear, and a full step can overshoot into another branch).
    const double before = norm3(f);
    double t = 1.0, q[3], g[3], K[3][3];
    for (int halving = 0; halving < 12; ++halving, t *= 0.5)
    {
      for (int k = 0; k < 3; ++k)
      {
        q[k] = r[k] - t * dr[k];
      }
      evaluate(q, g, K);
      if (norm3(g) < before || halving == 11)
      {
        break;
      }
    }
    std::copy(q, q + 3, r);
    std::copy(g, g + 3, f);
    std::copy(&K[0][0], &K[0][0] + 9, &J[0][0]);
    // Rounding bounds the step at about 1e-16 |x| over the cell's size: on small cells far
    // from the origin the steps stall near 1e-13, so converged means a step under 1e-11, or
    // under 1e-8 once the iterations are spent.
    last = std::max({ std::abs(dr[0]), std::abs(dr[1]), std::abs(dr[2]) });
    if (last < 1e-11 || norm3(f) <= 1e-15 * scale)
    {
      return std::isfinite(r[0] + r[1] + r[2]);
    }
    // Near a degenerate direction a first step can land far out and come back: only a
    // divergence is given up early.
    if (std::max({ std::abs(r[0]), std::abs(r[1]), std::abs(r[2]) }) > 1e3)
    {
      return false;
    }
  }
  return last < 1e-8 && std::isfinite(r[0] + r[1] + r[2]);
}

Result ShellCellLocator::build(const std::vector<double>& xyz, const CellList& cells)
{
  Result res;
  this->xyz_ = xyz;
  this->cells_ = cells;
  const std::int64_t np = static_cast<std::int64_t>(xyz.size() / 3), nc = cells.size();
  if (nc <= 0)
  {
    res.fail(Status::InvalidInput, "the reference mesh has no cells to locate points in");
    return res;
  }
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d)
  {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = -lo[d];
  }
  for (std::int64_t c = 0; c < nc; ++c)
  {
    const std::int64_t n = cells.offsets[c + 1] - cells.offsets[c];
    if (n != 4 && n != 8)
    {
      res.fail(Status::InvalidInput, "cell " + std::to_string(c) + " has " + std::to_string(n) +
          " points; only tetrahedra (4) and hexahedra (8) can be located in");
      return res;
    }
    for (std::int64_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
    {
      const std::int64_t p = cells.nodes[static_cast<std::size_t>(k)];
      if (p < 0 || p >= np)
      {
        res.fail(Status::InvalidInput, "cell " + std::to_string(c) + " names point " +
            std::to_string(p) + " of " + std::to_string(np));
        return res;
      }
      for (int d = 0; d < 3; ++d)
      {
        lo[d] = std::min(lo[d], xyz[3 * p + d]);
        hi[d] = std::max(hi[d], xyz[3 * p + d]);
      }
    }
  }
  double extent[3], diag = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    diag += (hi[d] - lo[d]) * (hi[d] - lo[d]);
  }
  diag = std::max(std::sqrt(diag), 1e-300);
  for (int d = 0; d < 3; ++d)
  {
    extent[d] = std::max(hi[d] - lo[d], 1e-9 * diag);
  }
  const double size = std::cbrt(extent[0] * extent[1] * extent[2] / static_cast<double>(nc));
  for (int d = 0; d < 3; ++d)
  {
    this->bins_[d] = std::clamp(static_cast<int>(extent[d] / size), 1, 512);
    this->lo_[d] = lo[d];
    this->binSize_[d] = extent[d] / this->bins_[d];
  }
  const std::size_t nb =
    static_cast<std::size_t>(this->bins_[0]) * this->bins_[1] * this->bins_[2];
  std::vector<std::int64_t> count(nb + 1, 0);
  auto forBins = [&](std::int64_t c, auto&& fn) {
    int bl[3] = { this->bins_[0], this->bins_[1], this->bins_[2] }, bh[3] = { -1, -1, -1 };
    for (std::int64_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
    {
      const double* p = &xyz[3 * static_cast<std::size_t>(cells.nodes[static_cast<std::size_t>(k)])];
      for (int d = 0; d < 3; ++d)
      {
        const int b = std::clamp(static_cast<int>(std::floor((p[d] - lo[d]) / this->binSize_[d])),
          0, this->bins_[d] - 1);
        bl[d] = std::min(bl[d], b);
        bh[d] = std::max(bh[d], b);
      }
    }
    for (int k = bl[2]; k <= bh[2]; ++k)
      for (int j = bl[1]; j <= bh[1]; ++j)
        for (int i = bl[0]; i <= bh[0]; ++i)
          fn((static_cast<std::size_t>(k) * this->bins_[1] + j) * this->bins_[0] + i);
  };
  this->cellBounds_.assign(6 * static_cast<std::size_t>(nc), 0.0);
  for (std::int64_t c = 0; c < nc; ++c)
  {
    double* b = &this->cellBounds_[6 * static_cast<std::size_t>(c)];
    for (int d = 0; d < 3; ++d)
    {
      b[2 * d] = std::numeric_limits<double>::max();
      b[2 * d + 1] = -std::numeric_limits<double>::max();
    }
    for (std::int64_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k)
    {
      const double* p = &xyz[3 * static_cast<std::size_t>(cells.nodes[static_cast<std::size_t>(k)])];
      for (int d = 0; d < 3; ++d)
      {
        b[2 * d] = std::min(b[2 * d], p[d]);
        b[2 * d + 1] = std::max(b[2 * d + 1], p[d]);
      }
    }
    // Widened by a millionth of the cell, for the parametric tolerance of locate.
    for (int d = 0; d < 3; ++d)
    {
      const double pad = 1e-6 * (b[2 * d + 1] - b[2 * d]) + 1e-300;
      b[2 * d] -= pad;
      b[2 * d + 1] += pad;
    }
    forBins(c, [&](std::size_t b) { ++count[b + 1]; });
  }
  for (std::size_t b = 0; b < nb; ++b)
  {
    count[b + 1] += count[b];
  }
  this->binStart_ = count;
  this->binCells_.assign(static_cast<std::size_t>(count[nb]), 0);
  for (std::int64_t c = 0; c < nc; ++c)
  {
    forBins(c, [&](std::size_t b) { this->binCells_[static_cast<std::size_t>(count[b]++)] = c; });
  }
  return res;
}

bool ShellCellLocator::inCell(std::int64_t c, const double x[3], CellLocation& at) const
{
  const std::int64_t* nodes = &this->cells_.nodes[static_cast<std::size_t>(this->cells_.offsets[c])];
  const int n = static_cast<int>(this->cells_.offsets[c + 1] - this->cells_.offsets[c]);
  auto p = [&](int i) { return &this->xyz_[3 * static_cast<std::size_t>(nodes[i])]; };
  at.cell = c;
  at.count = n;
  if (n == 4)
  {
    double m[3][3], b[3], l[3];
    for (int d = 0; d < 3; ++d)
    {
      for (int k = 0; k < 3; ++k)
      {
        m[d][k] = p(k + 1)[d] - p(0)[d];
      }
      b[d] = x[d] - p(0)[d];
    }
    if (!solve3(m, b, l))
    {
      return false;
    }
    at.weights[0] = 1.0 - l[0] - l[1] - l[2];
    at.weights[1] = l[0];
    at.weights[2] = l[1];
    at.weights[3] = l[2];
    at.outside = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      at.outside = std::max(at.outside, -at.weights[i]);
    }
    return true;
  }
  double h[8][3], r[3];
  for (int i = 0; i < 8; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      h[i][d] = p(i)[d];
    }
  }
  if (!hexParametric(h, x, r))
  {
    return false;
  }
  hexWeights(r, at.weights);
  at.outside = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    at.outside = std::max({ at.outside, -r[k], r[k] - 1.0 });
  }
  return true;
}

CellLocation ShellCellLocator::locate(const double x[3], double tolerance) const
{
  CellLocation best;
  best.outside = std::numeric_limits<double>::max();
  int b[3];
  for (int d = 0; d < 3; ++d)
  {
    const double t = std::floor((x[d] - this->lo_[d]) / this->binSize_[d]);
    if (t < -1.0 || t > this->bins_[d])
    {
      return CellLocation();
    }
    b[d] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(this->bins_[d] - 1)));
  }
  const std::size_t bin = (static_cast<std::size_t>(b[2]) * this->bins_[1] + b[1]) * this->bins_[0] + b[0];
  for (std::int64_t s = this->binStart_[bin]; s < this->binStart_[bin + 1]; ++s)
  {
    const std::int64_t c = this->binCells_[static_cast<std::size_t>(s)];
    const double* cb = &this->cellBounds_[6 * static_cast<std::size_t>(c)];
    if (x[0] < cb[0] || x[0] > cb[1] || x[1] < cb[2] || x[1] > cb[3] || x[2] < cb[4] || x[2] > cb[5])
    {
      continue;
    }
    CellLocation at;
    if (this->inCell(c, x, at) && at.outside < best.outside)
    {
      best = at;
      if (best.outside <= 0.0)
      {
        break;
      }
    }
  }
  if (best.cell < 0 || best.outside > tolerance)
  {
    return CellLocation();
  }
  return best;
}

void ShellCellLocator::interpolate(
  const CellLocation& at, const std::vector<double>& values, int components, double* out) const
{
  for (int k = 0; k < components; ++k)
  {
    out[k] = 0.0;
  }
  if (at.cell < 0)
  {
    return;
  }
  const std::int64_t* nodes =
    &this->cells_.nodes[static_cast<std::size_t>(this->cells_.offsets[at.cell])];
  for (int i = 0; i < at.count; ++i)
  {
    const double* v = &values[static_cast<std::size_t>(nodes[i]) * components];
    for (int k = 0; k < components; ++k)
    {
      out[k] += at.weights[i] * v[k];
    }
  }
}
}
