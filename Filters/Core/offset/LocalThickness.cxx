// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/LocalThickness.h"
#include "common/Abort.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace hexshell
{
namespace
{
double distance(const double* a, const double* b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Distance along the ray o + s dir (dir unit) to triangle (a, b, c), or -1 (Moller-Trumbore).
double rayHit(const double o[3], const double dir[3], const double* a, const double* b, const double* c)
{
  double e1[3], e2[3], pv[3], tv[3], qv[3];
  for (int k = 0; k < 3; ++k)
  {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
    tv[k] = o[k] - a[k];
  }
  pv[0] = dir[1] * e2[2] - dir[2] * e2[1];
  pv[1] = dir[2] * e2[0] - dir[0] * e2[2];
  pv[2] = dir[0] * e2[1] - dir[1] * e2[0];
  const double det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
  if (std::abs(det) < 1e-300)
  {
    return -1.0;
  }
  const double u = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) / det;
  if (u < 0.0 || u > 1.0)
  {
    return -1.0;
  }
  qv[0] = tv[1] * e1[2] - tv[2] * e1[1];
  qv[1] = tv[2] * e1[0] - tv[0] * e1[2];
  qv[2] = tv[0] * e1[1] - tv[1] * e1[0];
  const double v = (dir[0] * qv[0] + dir[1] * qv[1] + dir[2] * qv[2]) / det;
  if (v < 0.0 || u + v > 1.0)
  {
    return -1.0;
  }
  return (e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) / det;
}

/// First triangle of M0 (not one of v's) hit by the ray from point v along dir, within maxLength;
/// the bins are walked one bin length at a time.
double rayWidth(const DistanceOracle& oracle, std::int64_t v, const double dir[3], double maxLength)
{
  const TriangleSurface& s = *oracle.surface;
  const double* o = &s.xyz[3 * v];
  const double step = std::max(oracle.bins.size, 1e-9 * maxLength);
  const double eps = 1e-9 * maxLength;
  thread_local std::vector<std::int64_t> cand;
  for (double s0 = 0.0; s0 < maxLength; s0 += step)
  {
    const double s1 = std::min(maxLength, s0 + step);
    double bb[6];
    for (int k = 0; k < 3; ++k)
    {
      const double x0 = o[k] + s0 * dir[k], x1 = o[k] + s1 * dir[k];
      bb[2 * k] = std::min(x0, x1) - eps;
      bb[2 * k + 1] = std::max(x0, x1) + eps;
    }
    oracle.bins.query(bb, cand);
    double best = std::numeric_limits<double>::max();
    for (const std::int64_t t : cand)
    {
      const Triangle& tr = s.tris[t];
      if (tr[0] == v || tr[1] == v || tr[2] == v)
      {
        continue;
      }
      const double h = rayHit(o, dir, &s.xyz[3 * tr[0]], &s.xyz[3 * tr[1]], &s.xyz[3 * tr[2]]);
      if (h > eps && h <= s1 + eps)
      {
        best = std::min(best, h);
      }
    }
    if (best <= s1 + eps)
    {
      return best;
    }
  }
  return maxLength;
}

std::vector<std::vector<std::int64_t>> neighbours(const TriangleSurface& m0)
{
  std::vector<std::vector<std::int64_t>> adj(m0.xyz.size() / 3);
  for (const Triangle& t : m0.tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      adj[t[k]].push_back(t[(k + 1) % 3]);
      adj[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  for (auto& a : adj)
  {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

/// t limited to a slope along the edges (Dijkstra from the smallest values), smoothed by
/// lowering passes, clamped to [r D, D].
void limitInPlace(const TriangleSurface& m0, const std::vector<std::vector<std::int64_t>>& adj,
  std::vector<double>& t, const LocalThicknessOptions& o)
{
  using Item = std::pair<double, std::int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t v = 0; v < t.size(); ++v)
  {
    if (t[v] < o.thickness)
    {
      queue.emplace(t[v], static_cast<std::int64_t>(v));
    }
  }
  while (!queue.empty())
  {
    const Item top = queue.top();
    queue.pop();
    if (top.first > t[top.second])
    {
      continue;
    }
    for (const std::int64_t u : adj[top.second])
    {
      const double bound = top.first + o.slope * distance(&m0.xyz[3 * top.second], &m0.xyz[3 * u]);
      if (bound < t[u])
      {
        t[u] = bound;
        queue.emplace(bound, u);
      }
    }
  }
  for (int pass = 0; pass < o.smoothingPasses; ++pass)
  {
    pollAbort();
    std::vector<double> next = t;
    for (std::size_t v = 0; v < t.size(); ++v)
    {
      double sum = 0.0;
      bool lower = false;
      for (const std::int64_t u : adj[v])
      {
        sum += t[u];
        lower |= t[u] < t[v];
      }
      if (lower)
      {
        next[v] = std::min(t[v], 0.5 * t[v] + 0.5 * sum / double(adj[v].size()));
      }
    }
    t.swap(next);
  }
  const double floor = o.minimumRatio * o.thickness;
  for (double& x : t)
  {
    x = std::min(o.thickness, std::max(floor, x));
  }
}
}

std::vector<double> freeSpaceWidths(const DistanceOracle& oracle, const LocalThicknessOptions& o,
  double maxWidth, const ParallelFor& pf)
{
  const TriangleSurface& s = *oracle.surface;
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  const double D = o.thickness;
  std::vector<double> widths(static_cast<std::size_t>(n), maxWidth);
  runParallel(pf, n, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t v = b; v < e; ++v)
    {
      const auto& nv = oracle.normals.vertexNormal(v);
      const double len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
      if (!(len > 0))
      {
        continue;
      }
      const double dir[3] = { o.side * nv[0] / len, o.side * nv[1] / len, o.side * nv[2] / len };
      double w = rayWidth(oracle, v, dir, maxWidth);
      const double* x = &s.xyz[3 * v];
      const double p[3] = { x[0] + D * dir[0], x[1] + D * dir[1], x[2] + D * dir[2] };
      double c[3];
      const double sd = oracle.signedDistance(p, c, nullptr, D * (1 + 1e-6));
      if (o.side * sd < D * (1 - 1e-3) && distance(c, x) > D)
      {
        w = std::min(w, distance(c, x));
      }
      widths[v] = w;
    }
  });
  return widths;
}

std::vector<double> limitThickness(const TriangleSurface& m0, const std::vector<double>& widths,
  const LocalThicknessOptions& o)
{
  std::vector<double> t(widths.size());
  for (std::size_t v = 0; v < widths.size(); ++v)
  {
    t[v] = std::min(o.thickness, o.fraction * widths[v]);
  }
  limitInPlace(m0, neighbours(m0), t, o);
  return t;
}

bool reduceThickness(const TriangleSurface& m0, std::vector<double>& t, const std::vector<char>& flagged,
  double factor, const LocalThicknessOptions& o)
{
  const auto adj = neighbours(m0);
  const double floor = o.minimumRatio * o.thickness;
  std::vector<char> mark(flagged);
  for (std::size_t v = 0; v < flagged.size(); ++v)
  {
    if (flagged[v])
    {
      for (const std::int64_t u : adj[v])
      {
        mark[u] = 1;
      }
    }
  }
  bool lowered = false;
  for (std::size_t v = 0; v < t.size(); ++v)
  {
    if (mark[v] && t[v] > floor)
    {
      t[v] = std::max(floor, factor * t[v]);
      lowered = true;
    }
  }
  limitInPlace(m0, adj, t, o);
  return lowered;
}

LocalThicknessSummary summarizeThickness(const TriangleSurface& m0, const std::vector<double>& t, double D)
{
  LocalThicknessSummary r;
  r.minimum = std::numeric_limits<double>::max();
  double area = 0.0, weighted = 0.0, reduced = 0.0;
  for (const Triangle& tr : m0.tris)
  {
    const double* a = &m0.xyz[3 * tr[0]];
    const double* b = &m0.xyz[3 * tr[1]];
    const double* c = &m0.xyz[3 * tr[2]];
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = b[k] - a[k];
      e2[k] = c[k] - a[k];
    }
    const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                 cz = e1[0] * e2[1] - e1[1] * e2[0];
    const double third = std::sqrt(cx * cx + cy * cy + cz * cz) / 6.0;
    for (const std::int64_t v : tr)
    {
      area += third;
      weighted += third * t[v];
      reduced += t[v] < D ? third : 0.0;
    }
  }
  for (std::size_t v = 0; v < t.size(); ++v)
  {
    if (t[v] < r.minimum)
    {
      r.minimum = t[v];
      r.minimumVertex = static_cast<std::int64_t>(v);
    }
  }
  r.mean = area > 0 ? weighted / area : D;
  r.reducedAreaFraction = area > 0 ? reduced / area : 0.0;
  return r;
}

std::int64_t narrowestPlace(const std::vector<double>& widths, double& width)
{
  std::int64_t best = -1;
  width = std::numeric_limits<double>::max();
  for (std::size_t v = 0; v < widths.size(); ++v)
  {
    if (widths[v] < width)
    {
      width = widths[v];
      best = static_cast<std::int64_t>(v);
    }
  }
  return best;
}
}

namespace hexshell
{
namespace
{
std::int64_t findRoot(std::vector<std::int64_t>& parent, std::int64_t x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}

std::vector<char> flagFailures(const DistanceOracle& oracle0, const TriangleSurface& m1,
  const ThicknessField& field, std::int64_t components, double tolerance, const ParallelFor& pf)
{
  const TriangleSurface& m0 = *oracle0.surface;
  const std::int64_t n1 = static_cast<std::int64_t>(m1.xyz.size() / 3);
  std::vector<char> bad(static_cast<std::size_t>(n1), 0);
  // Components of M1 beyond the largest `components`.
  std::vector<std::int64_t> parent(static_cast<std::size_t>(n1));
  for (std::int64_t i = 0; i < n1; ++i)
  {
    parent[i] = i;
  }
  for (const Triangle& t : m1.tris)
  {
    parent[findRoot(parent, t[0])] = findRoot(parent, t[1]);
    parent[findRoot(parent, t[1])] = findRoot(parent, t[2]);
  }
  std::vector<std::int64_t> size(static_cast<std::size_t>(n1), 0);
  for (std::int64_t i = 0; i < n1; ++i)
  {
    ++size[findRoot(parent, i)];
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> roots;
  for (std::int64_t i = 0; i < n1; ++i)
  {
    if (parent[i] == i && size[i] > 0)
    {
      roots.emplace_back(-size[i], i);
    }
  }
  std::sort(roots.begin(), roots.end());
  std::vector<char> small(static_cast<std::size_t>(n1), 0);
  for (std::size_t k = static_cast<std::size_t>(std::max<std::int64_t>(0, components)); k < roots.size(); ++k)
  {
    small[roots[k].second] = 1;
  }
  std::vector<char> inSmall(static_cast<std::size_t>(n1), 0);
  for (std::int64_t i = 0; i < n1; ++i)
  {
    inSmall[i] = small[findRoot(parent, i)];
  }
  std::vector<std::int64_t> closest(static_cast<std::size_t>(n1), -1);
  runParallel(pf, n1, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      double c[3];
      std::int64_t tri = -1;
      const double s = oracle0.signedDistance(&m1.xyz[3 * i], c, &tri);
      if (tri >= 0 && (inSmall[i] || std::abs(s - field.at(tri, c)) > tolerance))
      {
        closest[i] = tri;
      }
    }
  });
  std::vector<char> flagged(m0.xyz.size() / 3, 0);
  for (const std::int64_t tri : closest)
  {
    if (tri >= 0)
    {
      for (const std::int64_t v : m0.tris[tri])
      {
        flagged[v] = 1;
      }
    }
  }
  return flagged;
}
}
