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

namespace hexshell
{
namespace
{
/// Connected parts of the vertices with mark[v] set (along M0's edges): a label per vertex
/// (-1 unmarked) and the number of parts.
std::int64_t labelParts(const std::vector<std::vector<std::int64_t>>& adj, const std::vector<char>& mark,
  std::vector<std::int64_t>& label)
{
  label.assign(mark.size(), -1);
  std::int64_t parts = 0;
  std::vector<std::int64_t> stack;
  for (std::size_t s = 0; s < mark.size(); ++s)
  {
    if (!mark[s] || label[s] >= 0)
    {
      continue;
    }
    label[s] = parts;
    stack.assign(1, static_cast<std::int64_t>(s));
    while (!stack.empty())
    {
      const std::int64_t v = stack.back();
      stack.pop_back();
      for (const std::int64_t u : adj[v])
      {
        if (mark[u] && label[u] < 0)
        {
          label[u] = parts;
          stack.push_back(u);
        }
      }
    }
    ++parts;
  }
  return parts;
}

/// Per vertex of M0, the ball of radius floor[v] on the shell's side tangent at v: whether
/// M0 reaches into it (uncovered), and the nearest other sheet that does (not one of v's
/// triangles: distance from v, triangle, point); thin: that sheet faces v (normals more than
/// 120 degrees apart), so the two sheets bound a part thinner than 2 floor[v].
struct BallProbe
{
  std::vector<char> uncovered, thin;
  std::vector<double> facing;
  std::vector<std::int64_t> facingTri;
  std::vector<std::array<double, 3>> facingPoint;
};

BallProbe probeBalls(const DistanceOracle& oracle, const std::vector<double>& floor, int side, const ParallelFor& pf)
{
  const TriangleSurface& s = *oracle.surface;
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  BallProbe p;
  p.uncovered.assign(static_cast<std::size_t>(n), 0);
  p.thin.assign(static_cast<std::size_t>(n), 0);
  p.facing.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::max());
  p.facingTri.assign(static_cast<std::size_t>(n), -1);
  p.facingPoint.resize(static_cast<std::size_t>(n));
  runParallel(pf, n, [&](std::int64_t b, std::int64_t e) {
    std::vector<std::int64_t> cand;
    for (std::int64_t v = b; v < e; ++v)
    {
      const auto& nv = oracle.normals.vertexNormal(v);
      const double len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
      const double rad = floor[v];
      if (!(len > 0) || !(rad > 0))
      {
        continue;
      }
      const double nn[3] = { nv[0] / len, nv[1] / len, nv[2] / len };
      const double* x = &s.xyz[3 * v];
      const double c[3] = { x[0] + side * rad * nn[0], x[1] + side * rad * nn[1], x[2] + side * rad * nn[2] };
      const double bb[6] = { c[0] - rad, c[0] + rad, c[1] - rad, c[1] + rad, c[2] - rad, c[2] + rad };
      oracle.bins.query(bb, cand);
      const double inner2 = (0.99 * rad) * (0.99 * rad), deep2 = (0.8 * rad) * (0.8 * rad);
      for (const std::int64_t t : cand)
      {
        const auto& nt = oracle.normals.faceNormal(t);
        const double cosine = nt[0] * nn[0] + nt[1] * nn[1] + nt[2] * nn[2];
        const Triangle& tr = s.tris[t];
        const double* pa = &s.xyz[3 * tr[0]];
        const double* pb = &s.xyz[3 * tr[1]];
        const double* pc = &s.xyz[3 * tr[2]];
        const double d2 = closestPointOnTriangle(c, pa, pb, pc).distance2;
        if (cosine >= 0.5)
        {
          // v's own sheet: its chords reach into the ball a little on a curved M0; deeper only
          // at a sharp edge or corner on the shell's side (a rim), where the ball sticks out.
          p.uncovered[v] |= d2 < deep2;
          continue;
        }
        if (d2 >= inner2)
        {
          continue;
        }
        p.uncovered[v] = 1;
        if (tr[0] == v || tr[1] == v || tr[2] == v)
        {
          continue; // v's own triangles: a crease or a rim, no other sheet
        }
        p.thin[v] |= cosine < -0.5;
        const TriangleClosestPoint q = closestPointOnTriangle(x, pa, pb, pc);
        const double f = std::sqrt(q.distance2);
        if (f < p.facing[v])
        {
          p.facing[v] = f;
          p.facingTri[v] = t;
          p.facingPoint[v] = q.point;
        }
      }
    }
  });
  return p;
}

/// One third of each triangle's area per corner, and the total in `total`.
std::vector<double> vertexAreas(const TriangleSurface& s, double& total)
{
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  std::vector<double> area(static_cast<std::size_t>(n), 0.0);
  total = 0.0;
  for (const Triangle& tr : s.tris)
  {
    const double* a = &s.xyz[3 * tr[0]];
    const double* b = &s.xyz[3 * tr[1]];
    const double* c = &s.xyz[3 * tr[2]];
    const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2], cz = e1[0] * e2[1] - e1[1] * e2[0];
    const double third = std::sqrt(cx * cx + cy * cy + cz * cz) / 6.0;
    for (const std::int64_t v : tr)
    {
      area[v] += third;
    }
    total += 3 * third;
  }
  return area;
}

/// Per uncovered vertex, the distance along M0's edges between uncovered vertices from those
/// next to a covered part wider than `island` or at the end of an edge longer than twice the
/// ball's diameter (the last edge, partly covered, counts nothing); the largest double where
/// none is reached.
std::vector<double> distancesFromCoverage(const TriangleSurface& s, const std::vector<std::vector<std::int64_t>>& adj,
  const std::vector<char>& uncovered, const std::vector<double>& floor, double island)
{
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  std::vector<char> covered(static_cast<std::size_t>(n), 0);
  for (std::int64_t v = 0; v < n; ++v)
  {
    covered[v] = !uncovered[v];
  }
  std::vector<std::int64_t> coveredPart;
  const std::int64_t nCovered = labelParts(adj, covered, coveredPart);
  const double big = std::numeric_limits<double>::max();
  std::vector<std::array<double, 6>> box(static_cast<std::size_t>(nCovered), { big, -big, big, -big, big, -big });
  for (std::int64_t v = 0; v < n; ++v)
  {
    if (coveredPart[v] >= 0)
    {
      auto& bx = box[coveredPart[v]];
      for (int k = 0; k < 3; ++k)
      {
        bx[2 * k] = std::min(bx[2 * k], s.xyz[3 * v + k]);
        bx[2 * k + 1] = std::max(bx[2 * k + 1], s.xyz[3 * v + k]);
      }
    }
  }
  std::vector<char> wide(static_cast<std::size_t>(nCovered), 0);
  for (std::int64_t p = 0; p < nCovered; ++p)
  {
    const auto& bx = box[p];
    const double dx = bx[1] - bx[0], dy = bx[3] - bx[2], dz = bx[5] - bx[4];
    wide[p] = dx * dx + dy * dy + dz * dz > island * island;
  }
  using Item = std::pair<double, std::int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<double> dist(static_cast<std::size_t>(n), big);
  for (std::int64_t v = 0; v < n; ++v)
  {
    if (!uncovered[v])
    {
      continue;
    }
    for (const std::int64_t u : adj[v])
    {
      // An edge longer than twice the ball's diameter is not sampled finely enough to say that it
      // is uncovered along its length: taken as reaching a covered part.
      if ((coveredPart[u] >= 0 && wide[coveredPart[u]]) ||
        distance(&s.xyz[3 * v], &s.xyz[3 * u]) > 4 * std::max(floor[v], floor[u]))
      {
        dist[v] = 0.0;
        queue.emplace(0.0, v);
        break;
      }
    }
  }
  while (!queue.empty())
  {
    const Item top = queue.top();
    queue.pop();
    if (top.first > dist[top.second])
    {
      continue;
    }
    for (const std::int64_t u : adj[top.second])
    {
      const double du = top.first + distance(&s.xyz[3 * top.second], &s.xyz[3 * u]);
      if (uncovered[u] && du < dist[u])
      {
        dist[u] = du;
        queue.emplace(du, u);
      }
    }
  }
  return dist;
}
}

ThinPlaces findThinPlaces(const DistanceOracle& oracle, const std::vector<double>& floor, int side, double island,
  double bridgeRatio, const ParallelFor& pf)
{
  const TriangleSurface& s = *oracle.surface;
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  ThinPlaces r;
  const BallProbe probe = probeBalls(oracle, floor, side, pf);
  const std::vector<char>& uncovered = probe.uncovered;
  const std::vector<char>& thin = probe.thin;
  const std::vector<double>& facing = probe.facing;
  pollAbort();
  const auto adj = neighbours(s);
  double total = 0.0;
  const std::vector<double> area = vertexAreas(s, total);
  double uncoveredArea = 0.0;
  for (std::int64_t v = 0; v < n; ++v)
  {
    r.uncovered += uncovered[v];
    uncoveredArea += uncovered[v] ? area[v] : 0.0;
  }
  r.uncoveredAreaFraction = total > 0 ? uncoveredArea / total : 0.0;
  if (r.uncovered == 0)
  {
    return r;
  }

  // Regions: the uncovered vertices and their one-ring.
  std::vector<char> grown(uncovered);
  for (std::int64_t v = 0; v < n; ++v)
  {
    if (uncovered[v])
    {
      for (const std::int64_t u : adj[v])
      {
        grown[u] = 1;
      }
    }
  }
  std::vector<std::int64_t> region;
  const std::int64_t regions = labelParts(adj, grown, region);
  std::vector<std::int64_t> thinCount(static_cast<std::size_t>(regions), 0);
  for (std::int64_t v = 0; v < n; ++v)
  {
    thinCount[region[v] >= 0 ? region[v] : 0] += thin[v];
  }

  // Lost: the uncovered vertex farthest from the covered parts, in a region with at least
  // three thin vertices (a sharp edge or a coarse corner alone is no thin part).
  const std::vector<double> dist = distancesFromCoverage(s, adj, uncovered, floor, island);
  for (std::int64_t v = 0; v < n; ++v)
  {
    if (uncovered[v] && thinCount[region[v]] >= 3 && (r.lostVertex < 0 || dist[v] > r.lostDistance))
    {
      r.lostVertex = v;
      r.lostDistance = dist[v];
    }
  }
  if (r.lostVertex >= 0)
  {
    const std::int64_t lost = region[r.lostVertex];
    std::vector<double> widths;
    double lostArea = 0.0;
    for (std::int64_t v = 0; v < n; ++v)
    {
      if (uncovered[v] && region[v] == lost)
      {
        lostArea += area[v];
        if (thin[v])
        {
          widths.push_back(facing[v]);
        }
      }
    }
    std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
    r.lostWidth = widths[widths.size() / 2];
    r.lostWidthMaximum = *std::max_element(widths.begin(), widths.end());
    r.lostAreaFraction = total > 0 ? lostArea / total : 0.0;
  }

  // Bridges: a close other sheet whose corners lie in other regions only.
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  for (std::int64_t v = 0; v < n; ++v)
  {
    const std::int64_t t = probe.facingTri[v];
    if (!uncovered[v] || t < 0 || !(facing[v] < bridgeRatio * floor[v]))
    {
      continue;
    }
    std::int64_t other = -1;
    bool own = false;
    for (const std::int64_t u : s.tris[t])
    {
      own |= region[u] == region[v];
      if (uncovered[u] && region[u] != region[v])
      {
        other = region[u];
      }
    }
    if (own || other < 0)
    {
      continue;
    }
    pairs.emplace_back(std::min(region[v], other), std::max(region[v], other));
    if (r.bridgeVertex < 0 || facing[v] < r.bridgeWidth)
    {
      r.bridgeVertex = v;
      r.bridgeWidth = facing[v];
      r.bridgeFacing = probe.facingPoint[v];
    }
  }
  std::sort(pairs.begin(), pairs.end());
  r.bridges = static_cast<std::int64_t>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
  return r;
}
}
