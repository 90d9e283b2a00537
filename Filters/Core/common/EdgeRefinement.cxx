// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "common/EdgeRefinement.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>
#include <unordered_map>

namespace hexshell
{
namespace
{
std::uint64_t edgeKey(std::int64_t a, std::int64_t b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

double squaredLength(const std::vector<double>& xyz, std::int64_t a, std::int64_t b)
{
  double s = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double d = xyz[3 * a + k] - xyz[3 * b + k];
    s += d * d;
  }
  return s;
}

// The triangles on each edge (at most two; a third marks the edge non-manifold).
struct EdgeTriangles
{
  std::int64_t t[2] = { -1, -1 };
  int count = 0;
  void add(std::int64_t tri)
  {
    if (count < 2)
    {
      t[count] = tri;
    }
    ++count;
  }
  void replace(std::int64_t from, std::int64_t to)
  {
    for (std::int64_t& x : t)
    {
      if (x == from)
      {
        x = to;
        return;
      }
    }
  }
};

struct QueuedEdge
{
  double length2;
  std::int64_t a, b;
  bool operator<(const QueuedEdge& o) const
  {
    // Longest first; ties by the ids, so the order does not depend on the queue's internals.
    if (length2 != o.length2)
    {
      return length2 < o.length2;
    }
    return a != o.a ? a > o.a : b > o.b;
  }
};
}

std::int64_t countLongEdges(
  const std::vector<double>& xyz, const std::vector<Triangle>& triangles, double length)
{
  const double l2 = length * length;
  std::int64_t n = 0;
  for (const Triangle& t : triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      // Each edge of a closed surface is seen from both triangles: count it from one.
      if (t[i] < t[(i + 1) % 3] && squaredLength(xyz, t[i], t[(i + 1) % 3]) > l2)
      {
        ++n;
      }
    }
  }
  return n;
}

EdgeRefinementResult refineLongEdges(const std::vector<double>& xyz,
  const std::vector<Triangle>& triangles, double maximumLength, std::int64_t maximumTriangles)
{
  EdgeRefinementResult r;
  if (!(maximumLength > 0) || !std::isfinite(maximumLength))
  {
    r.fail(Status::InvalidInput, "the maximum edge length must be positive and finite");
    return r;
  }
  r.xyz = xyz;
  r.triangles = triangles;
  r.sourceTriangle.resize(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    r.sourceTriangle[t] = static_cast<std::int64_t>(t);
  }
  std::unordered_map<std::uint64_t, EdgeTriangles> edges;
  edges.reserve(2 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      edges[edgeKey(triangles[t][i], triangles[t][(i + 1) % 3])].add(static_cast<std::int64_t>(t));
    }
  }
  const double max2 = maximumLength * maximumLength;
  std::priority_queue<QueuedEdge> queue;
  for (const auto& [key, on] : edges)
  {
    if (on.count > 2)
    {
      r = EdgeRefinementResult();
      r.fail(Status::InvalidInput, "an edge is shared by more than two triangles");
      return r;
    }
    const std::int64_t a = static_cast<std::int64_t>(key >> 32);
    const std::int64_t b = static_cast<std::int64_t>(key & 0xffffffffu);
    const double l2 = squaredLength(xyz, a, b);
    if (l2 > max2)
    {
      queue.push({ l2, a, b });
    }
  }
  auto push = [&](std::int64_t a, std::int64_t b)
  {
    const double l2 = squaredLength(r.xyz, a, b);
    if (l2 > max2)
    {
      queue.push({ l2, std::min(a, b), std::max(a, b) });
    }
  };
  while (!queue.empty())
  {
    const QueuedEdge e = queue.top();
    queue.pop();
    const auto found = edges.find(edgeKey(e.a, e.b));
    if (found == edges.end())
    {
      continue; // split already
    }
    const EdgeTriangles on = found->second;
    edges.erase(found);
    if (static_cast<std::int64_t>(r.triangles.size()) + on.count > maximumTriangles)
    {
      std::ostringstream why;
      why << "splitting every edge longer than " << maximumLength << " needs more than "
          << maximumTriangles << " triangles";
      EdgeRefinementResult failed;
      failed.fail(Status::InvalidInput, why.str());
      return failed;
    }
    const std::int64_t m = static_cast<std::int64_t>(r.xyz.size() / 3);
    for (int k = 0; k < 3; ++k)
    {
      r.xyz.push_back(0.5 * (r.xyz[3 * e.a + k] + r.xyz[3 * e.b + k]));
    }
    r.parents.push_back({ e.a, e.b });
    ++r.splitEdges;
    for (int s = 0; s < std::min(on.count, 2); ++s)
    {
      const std::int64_t t = on.t[s];
      // The triangle's corners from the split edge on, in its own orientation: (p, q, o).
      Triangle tri = r.triangles[t];
      int i = 0;
      while (!((tri[i] == e.a && tri[(i + 1) % 3] == e.b) ||
        (tri[i] == e.b && tri[(i + 1) % 3] == e.a)))
      {
        ++i;
      }
      const std::int64_t p = tri[i], q = tri[(i + 1) % 3], o = tri[(i + 2) % 3];
      const std::int64_t u = static_cast<std::int64_t>(r.triangles.size());
      r.triangles[t] = { p, m, o };
      r.triangles.push_back({ m, q, o });
      r.sourceTriangle.push_back(r.sourceTriangle[t]);
      edges[edgeKey(p, m)].add(t);
      edges[edgeKey(m, q)].add(u);
      EdgeTriangles& mo = edges[edgeKey(m, o)];
      mo.add(t);
      mo.add(u);
      edges[edgeKey(q, o)].replace(t, u);
      push(m, o);
      if (s == 0)
      {
        push(p, m);
        push(m, q);
      }
    }
  }
  return r;
}
}
