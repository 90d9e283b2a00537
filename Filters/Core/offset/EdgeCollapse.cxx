// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/EdgeCollapse.h"
#include "common/Abort.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace hexshell
{
namespace
{
double dist2(const double* a, const double* b)
{
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

void triNormal(const double* a, const double* b, const double* c, double n[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
}

struct Candidate
{
  double length2;
  std::int64_t a, b;
  bool operator<(const Candidate& o) const { return length2 > o.length2; } // min-heap
};
}

namespace
{
// The state of one collapse run: the surface, the incidence lists (which shrink and grow as
// edges collapse), what is alive and the queue of short edges, shortest first.
struct Collapser
{
  std::vector<double>& xyz;
  std::vector<Triangle>& tris;
  const std::function<void(double p[3])>& project;
  const std::vector<char>& frozen;
  double min2;
  std::int64_t nPts, nTris;
  std::vector<std::vector<std::int64_t>> star;
  std::vector<char> triAlive, ptAlive;
  std::priority_queue<Candidate> heap;
  std::vector<std::int64_t> nbA, nbB, common;
  EdgeCollapseResult res;

  Collapser(std::vector<double>& x, std::vector<Triangle>& t, double minLength,
    const std::function<void(double p[3])>& p, const std::vector<char>& f)
    : xyz(x)
    , tris(t)
    , project(p)
    , frozen(f)
    , min2(minLength * minLength)
    , nPts(static_cast<std::int64_t>(x.size() / 3))
    , nTris(static_cast<std::int64_t>(t.size()))
  {
  }

  // Phase 1: point -> triangles incidence, and every edge shorter than the minimum queued.
  void build()
  {
    star.resize(static_cast<std::size_t>(nPts));
    for (std::int64_t t = 0; t < nTris; ++t)
    {
      for (std::int64_t v : tris[t])
      {
        star[v].push_back(t);
      }
    }
    triAlive.assign(static_cast<std::size_t>(nTris), 1);
    ptAlive.assign(static_cast<std::size_t>(nPts), 1);
    for (std::int64_t t = 0; t < nTris; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t a = tris[t][k], b = tris[t][(k + 1) % 3];
        if (a < b)
        {
          const double l2 = dist2(&xyz[3 * a], &xyz[3 * b]);
          if (l2 < min2)
          {
            heap.push({ l2, a, b });
          }
        }
        else
        {
          const double l2 = dist2(&xyz[3 * a], &xyz[3 * b]);
          if (l2 < min2)
          {
            heap.push({ l2, b, a });
          }
        }
      }
    }
  }

  void neighbours(std::int64_t v, std::vector<std::int64_t>& out) const
  {
    out.clear();
    for (std::int64_t t : star[v])
    {
      for (std::int64_t w : tris[t])
      {
        if (w != v)
        {
          out.push_back(w);
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  // The triangles of edge ab (the first two in `shared`); their number.
  int sharedTriangles(std::int64_t a, std::int64_t b, std::int64_t shared[2]) const
  {
    int nShared = 0;
    for (std::int64_t t : star[a])
    {
      const Triangle& tr = tris[t];
      if (tr[0] == b || tr[1] == b || tr[2] == b)
      {
        if (nShared < 2)
        {
          shared[nShared] = t;
        }
        ++nShared;
      }
    }
    return nShared;
  }

  // The link condition: the common neighbours of a and b are exactly the two opposite corners,
  // and the neighbourhood has more than 4 points (4 would collapse a tetrahedron into a
  // doubled triangle).
  bool linkCondition(std::int64_t a, std::int64_t b, const std::int64_t shared[2])
  {
    neighbours(a, nbA);
    neighbours(b, nbB);
    common.clear();
    std::set_intersection(nbA.begin(), nbA.end(), nbB.begin(), nbB.end(), std::back_inserter(common));
    bool safe = common.size() == 2;
    if (safe)
    {
      for (int s = 0; s < 2; ++s)
      {
        const Triangle& tr = tris[shared[s]];
        std::int64_t opp = -1;
        for (std::int64_t w : tr)
        {
          if (w != a && w != b)
          {
            opp = w;
          }
        }
        if (opp != common[0] && opp != common[1])
        {
          safe = false;
        }
      }
    }
    if (safe && nbA.size() + nbB.size() - 2 <= 4)
    {
      safe = false;
    }
    return safe;
  }

  // No triangle around a or b (other than the two removed) flips or degenerates when a and b
  // move to m.
  bool noFlip(std::int64_t a, std::int64_t b, const std::int64_t shared[2], const double m[3]) const
  {
    for (std::int64_t v : { a, b })
    {
      for (std::int64_t t : star[v])
      {
        if (t == shared[0] || t == shared[1])
        {
          continue;
        }
        const double* P[3];
        const double* Q[3];
        for (int k = 0; k < 3; ++k)
        {
          const std::int64_t w = tris[t][k];
          P[k] = &xyz[3 * w];
          Q[k] = (w == a || w == b) ? m : &xyz[3 * w];
        }
        double n0[3], n1[3];
        triNormal(P[0], P[1], P[2], n0);
        triNormal(Q[0], Q[1], Q[2], n1);
        const double l0 = std::sqrt(n0[0] * n0[0] + n0[1] * n0[1] + n0[2] * n0[2]);
        const double l1 = std::sqrt(n1[0] * n1[0] + n1[1] * n1[1] + n1[2] * n1[2]);
        const double d = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
        // A triangle that is already degenerate (two coincident corners: the offset's
        // projection puts vertices from both sides of a crease onto the crease line) has no
        // normal to keep; it goes away when its own zero-length edge collapses.
        if (l0 <= 1e-6 * min2)
        {
          continue;
        }
        if (l1 <= 1e-6 * min2 || d < 0.8 * l0 * l1)
        {
          return false;
        }
      }
    }
    return true;
  }

  // b merges into a at m; a's edges that are still short are queued again.
  void commit(std::int64_t a, std::int64_t b, const std::int64_t shared[2], const double m[3])
  {
    xyz[3 * a] = m[0];
    xyz[3 * a + 1] = m[1];
    xyz[3 * a + 2] = m[2];
    for (int s = 0; s < 2; ++s)
    {
      const std::int64_t t = shared[s];
      triAlive[t] = 0;
      for (std::int64_t w : tris[t])
      {
        auto& st = star[w];
        st.erase(std::remove(st.begin(), st.end(), t), st.end());
      }
    }
    for (std::int64_t t : star[b])
    {
      for (auto& w : tris[t])
      {
        if (w == b)
        {
          w = a;
        }
      }
      star[a].push_back(t);
    }
    star[b].clear();
    ptAlive[b] = 0;
    ++res.collapsed;
    for (std::int64_t t : star[a])
    {
      for (std::int64_t w : tris[t])
      {
        if (w != a)
        {
          const double e2 = dist2(&xyz[3 * a], &xyz[3 * w]);
          if (e2 < min2)
          {
            heap.push({ e2, std::min(a, w), std::max(a, w) });
          }
        }
      }
    }
  }

  // Phase 2: collapse, shortest first.
  void collapse()
  {
    while (!heap.empty())
    {
      pollAbort();
      const Candidate c = heap.top();
      heap.pop();
      const std::int64_t a = c.a, b = c.b;
      if (!ptAlive[a] || !ptAlive[b] || (!frozen.empty() && (frozen[a] || frozen[b])))
      {
        continue;
      }
      const double l2 = dist2(&xyz[3 * a], &xyz[3 * b]);
      if (l2 >= min2 || std::abs(l2 - c.length2) > 1e-12 * (l2 + c.length2))
      {
        continue; // stale entry: the edge moved since it was queued
      }
      std::int64_t shared[2];
      const int nShared = sharedTriangles(a, b, shared);
      if (nShared == 0)
      {
        continue; // no longer an edge
      }
      if (nShared != 2)
      {
        ++res.refused;
        continue;
      }
      bool safe = linkCondition(a, b, shared);
      double m[3] = { 0.5 * (xyz[3 * a] + xyz[3 * b]), 0.5 * (xyz[3 * a + 1] + xyz[3 * b + 1]),
        0.5 * (xyz[3 * a + 2] + xyz[3 * b + 2]) };
      if (safe && project)
      {
        project(m);
      }
      if (safe)
      {
        safe = noFlip(a, b, shared, m);
      }
      if (!safe)
      {
        ++res.refused;
        continue;
      }
      commit(a, b, shared, m);
    }
  }

  // Phase 3: compact (the points in their order of first use by the live triangles).
  void compact()
  {
    std::vector<std::int64_t> newId(static_cast<std::size_t>(nPts), -1);
    std::vector<double> newXyz;
    newXyz.reserve(xyz.size());
    std::vector<Triangle> newTris;
    newTris.reserve(tris.size());
    for (std::int64_t t = 0; t < nTris; ++t)
    {
      if (!triAlive[t])
      {
        continue;
      }
      Triangle tr = tris[t];
      for (auto& v : tr)
      {
        if (newId[v] < 0)
        {
          newId[v] = static_cast<std::int64_t>(newXyz.size() / 3);
          newXyz.insert(newXyz.end(), &xyz[3 * v], &xyz[3 * v] + 3);
        }
        v = newId[v];
      }
      newTris.push_back(tr);
    }
    xyz.swap(newXyz);
    tris.swap(newTris);
  }
};
}

EdgeCollapseResult collapseShortEdges(std::vector<double>& xyz, std::vector<Triangle>& tris,
  double minLength, const std::function<void(double p[3])>& project, const std::vector<char>& frozen)
{
  if (minLength <= 0 || tris.empty())
  {
    return EdgeCollapseResult();
  }
  Collapser c(xyz, tris, minLength, project, frozen);
  c.build();
  c.collapse();
  if (c.res.collapsed > 0)
  {
    c.compact();
  }
  return c.res;
}
}
