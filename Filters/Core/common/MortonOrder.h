// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Morton (Z-order) keys of points in their bounding box, 21 bits per axis: sorting by the key
 * puts points that are close in space close in memory. The harmonic solver and the tracer both
 * renumber TetGen's vertices and tets this way, because TetGen emits them in refinement order,
 * which is nearly random in space.
 */
#ifndef hexshell_MortonOrder_h
#define hexshell_MortonOrder_h

#include <algorithm>
#include <cstdint>

namespace hexshell
{
class MortonFrame
{
public:
  /// The bounding box of the n points (3 doubles each).
  MortonFrame(const double* points, std::int64_t n)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->Lo[c] = n > 0 ? points[c] : 0.0;
    }
    double hi[3] = { this->Lo[0], this->Lo[1], this->Lo[2] };
    for (std::int64_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Lo[c] = std::min(this->Lo[c], points[3 * i + c]);
        hi[c] = std::max(hi[c], points[3 * i + c]);
      }
    }
    this->Span = std::max({ hi[0] - this->Lo[0], hi[1] - this->Lo[1], hi[2] - this->Lo[2], 1e-300 });
  }

  /// The key of a point (points outside the box are clamped to it).
  std::uint64_t key(const double* x) const
  {
    std::uint64_t k = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double u = (x[c] - this->Lo[c]) / this->Span * 2097151.0;
      k |= spread(static_cast<std::uint64_t>(std::min(2097151.0, std::max(0.0, u)))) << c;
    }
    return k;
  }

private:
  /// The 21 low bits of x, two zero bits after each.
  static std::uint64_t spread(std::uint64_t x)
  {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
  }

  double Lo[3];
  double Span = 1.0;
};
}

#endif
