// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Shared by the Core offset tests (TestCoreShellOffset, TestCoreThinParts): a contour function
// without VTK (marching tetrahedra) and closed surfaces of unions of boxes with known widths.
#ifndef CoreOffsetTestTools_h
#define CoreOffsetTestTools_h

#include "offset/ShellOffset.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <vector>

namespace hexshell_test
{
using hexshell::OffsetGrid;
using hexshell::Triangle;
using hexshell::TriangleSurface;

/// Marching tetrahedra (six Kuhn tetrahedra a cube, welded points on grid edges), each
/// triangle wound toward increasing values: a ContourFunction without VTK.
inline void marchingTetrahedra(const std::vector<double>& v, const OffsetGrid& g, double iso, std::vector<double>& xyz,
  std::vector<Triangle>& tris)
{
  const std::int64_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const auto index = [&](std::int64_t i, std::int64_t j, std::int64_t k) { return i + nx * (j + ny * k); };
  const auto position = [&](std::int64_t n, double p[3]) {
    const std::int64_t ijk[3] = { n % nx, (n / nx) % ny, n / (nx * ny) };
    for (int a = 0; a < 3; ++a)
    {
      p[a] = g.origin[a] + g.h * double(ijk[a]);
    }
  };
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> onEdge;
  const auto point = [&](std::int64_t a, std::int64_t b) {
    const auto key = std::minmax(a, b);
    const auto found = onEdge.find(key);
    if (found != onEdge.end())
    {
      return found->second;
    }
    double pa[3], pb[3];
    position(a, pa);
    position(b, pb);
    const double t = (iso - v[a]) / (v[b] - v[a]);
    const std::int64_t id = static_cast<std::int64_t>(xyz.size() / 3);
    for (int c = 0; c < 3; ++c)
    {
      xyz.push_back(pa[c] + t * (pb[c] - pa[c]));
    }
    onEdge[key] = id;
    return id;
  };
  const auto emit = [&](std::int64_t p0, std::int64_t p1, std::int64_t p2, const double up[3]) {
    const double* a = &xyz[3 * p0];
    const double* b = &xyz[3 * p1];
    const double* c = &xyz[3 * p2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    if (n[0] * up[0] + n[1] * up[1] + n[2] * up[2] >= 0)
    {
      tris.push_back({ p0, p1, p2 });
    }
    else
    {
      tris.push_back({ p0, p2, p1 });
    }
  };
  static const int kuhn[6][4] = { { 0, 1, 3, 7 }, { 0, 3, 2, 7 }, { 0, 2, 6, 7 }, { 0, 6, 4, 7 }, { 0, 4, 5, 7 },
    { 0, 5, 1, 7 } };
  for (std::int64_t k = 0; k + 1 < nz; ++k)
  {
    for (std::int64_t j = 0; j + 1 < ny; ++j)
    {
      for (std::int64_t i = 0; i + 1 < nx; ++i)
      {
        std::int64_t corner[8];
        for (int c = 0; c < 8; ++c)
        {
          corner[c] = index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        }
        for (const auto& tet : kuhn)
        {
          std::array<std::int64_t, 4> in{}, out{};
          int nIn = 0, nOut = 0;
          for (int c : tet)
          {
            (v[corner[c]] < iso ? in[nIn++] : out[nOut++]) = corner[c];
          }
          if (nIn == 0 || nOut == 0)
          {
            continue;
          }
          // "up": from the inside corners' centroid to the outside ones'.
          double up[3] = { 0, 0, 0 }, p[3];
          for (int m = 0; m < nOut; ++m)
          {
            position(out[m], p);
            for (int c = 0; c < 3; ++c)
            {
              up[c] += p[c] / nOut;
            }
          }
          for (int m = 0; m < nIn; ++m)
          {
            position(in[m], p);
            for (int c = 0; c < 3; ++c)
            {
              up[c] -= p[c] / nIn;
            }
          }
          if (nIn == 1)
          {
            emit(point(in[0], out[0]), point(in[0], out[1]), point(in[0], out[2]), up);
          }
          else if (nOut == 1)
          {
            emit(point(out[0], in[0]), point(out[0], in[1]), point(out[0], in[2]), up);
          }
          else
          {
            const std::int64_t q[4] = { point(in[0], out[0]), point(in[0], out[1]), point(in[1], out[1]),
              point(in[1], out[0]) };
            emit(q[0], q[1], q[2], up);
            emit(q[0], q[2], q[3], up);
          }
        }
      }
    }
  }
}

/// The closed, outward-oriented boundary of a union of cells of the rectilinear grid xs x ys x zs
/// (sorted coordinates): the cells (i, j, k) with inside(i, j, k), each boundary face split in
/// two triangles. Manifold where no two cells touch along an edge or a corner only.
inline TriangleSurface boxUnion(const std::vector<double>& xs, const std::vector<double>& ys,
  const std::vector<double>& zs, const std::function<bool(int, int, int)>& inside)
{
  const int n[3] = { int(xs.size()) - 1, int(ys.size()) - 1, int(zs.size()) - 1 };
  const auto in = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2] && inside(i, j, k);
  };
  TriangleSurface s;
  std::map<std::array<int, 3>, std::int64_t> ids;
  const auto node = [&](int i, int j, int k) {
    const auto found = ids.find({ i, j, k });
    if (found != ids.end())
    {
      return found->second;
    }
    const std::int64_t id = static_cast<std::int64_t>(s.xyz.size() / 3);
    s.xyz.insert(s.xyz.end(), { xs[i], ys[j], zs[k] });
    ids[{ i, j, k }] = id;
    return id;
  };
  const auto quad = [&](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
    s.tris.push_back({ a, b, c });
    s.tris.push_back({ a, c, d });
  };
  for (int i = 0; i < n[0]; ++i)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int k = 0; k < n[2]; ++k)
      {
        if (!in(i, j, k))
        {
          continue;
        }
        // Each face counter-clockwise seen from outside.
        if (!in(i + 1, j, k))
        {
          quad(node(i + 1, j, k), node(i + 1, j + 1, k), node(i + 1, j + 1, k + 1), node(i + 1, j, k + 1));
        }
        if (!in(i - 1, j, k))
        {
          quad(node(i, j, k), node(i, j, k + 1), node(i, j + 1, k + 1), node(i, j + 1, k));
        }
        if (!in(i, j + 1, k))
        {
          quad(node(i, j + 1, k), node(i, j + 1, k + 1), node(i + 1, j + 1, k + 1), node(i + 1, j + 1, k));
        }
        if (!in(i, j - 1, k))
        {
          quad(node(i, j, k), node(i + 1, j, k), node(i + 1, j, k + 1), node(i, j, k + 1));
        }
        if (!in(i, j, k + 1))
        {
          quad(node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1));
        }
        if (!in(i, j, k - 1))
        {
          quad(node(i, j, k), node(i, j + 1, k), node(i + 1, j + 1, k), node(i + 1, j, k));
        }
      }
    }
  }
  return s;
}

/// Coordinates lo, lo + step, ..., hi (hi included, within rounding) and the extra values,
/// sorted.
inline std::vector<double> gridLines(double lo, double hi, double step, std::vector<double> extra = {})
{
  const int count = int((hi - lo) / step + 0.5);
  for (int i = 0; i <= count; ++i)
  {
    extra.push_back(lo + (hi - lo) * i / count);
  }
  std::sort(extra.begin(), extra.end());
  return extra;
}
}

#endif
