// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "quadmesh/TriangleSplit.h"
#include "common/Vector3.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hexshell
{
namespace
{
using SplitKey = std::array<std::int64_t, 4>;
struct SplitKeyHash
{
  std::size_t operator()(const SplitKey& key) const
  {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (const std::int64_t x : key)
    {
      std::uint64_t z = static_cast<std::uint64_t>(x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      h ^= z ^ (z >> 31);
    }
    return static_cast<std::size_t>(h);
  }
};

// Unit normal n of triangle t of M0; false (n = 0) where it is degenerate.
bool unitNormal(const std::vector<double>& m0, const Triangle& t, double* n)
{
  double e1[3], e2[3];
  for (int d = 0; d < 3; ++d)
  {
    e1[d] = m0[3 * t[1] + d] - m0[3 * t[0] + d];
    e2[d] = m0[3 * t[2] + d] - m0[3 * t[0] + d];
  }
  cross3(e1, e2, n);
  const double l = std::sqrt(dot3(n, n));
  for (int d = 0; d < 3; ++d)
  {
    n[d] = l > 0 ? n[d] / l : 0;
  }
  return l > 0;
}

struct HalfEdge
{
  std::int64_t lo, hi, tri;
  int corner; // the edge runs from corner to corner + 1 of tri
};

struct Pair
{
  double score;
  std::int64_t t1, t2;
  std::array<std::int64_t, 4> quad;
};

// The triangles' edges sorted by their end points (the two sides of an edge side by side).
std::vector<HalfEdge> sortedHalfEdges(const std::vector<Triangle>& tris)
{
  std::vector<HalfEdge> half;
  half.reserve(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t u = tris[t][i], w = tris[t][(i + 1) % 3];
      half.push_back({ std::min(u, w), std::max(u, w), static_cast<std::int64_t>(t), i });
    }
  }
  std::sort(half.begin(), half.end(),
    [](const HalfEdge& p, const HalfEdge& q)
    { return std::tie(p.lo, p.hi) < std::tie(q.lo, q.hi); });
  return half;
}

// The worst corner scaled Jacobian of quad q around the normal n (-1 at a degenerate corner).
double pairScore(
  const std::vector<double>& m0, const std::array<std::int64_t, 4>& q, const double* n)
{
  double score = 1;
  for (int i = 0; i < 4; ++i)
  {
    double u[3], w[3], cr[3];
    for (int dd = 0; dd < 3; ++dd)
    {
      u[dd] = m0[3 * q[(i + 1) % 4] + dd] - m0[3 * q[i] + dd];
      w[dd] = m0[3 * q[(i + 3) % 4] + dd] - m0[3 * q[i] + dd];
    }
    cross3(u, w, cr);
    const double l = std::sqrt(dot3(u, u) * dot3(w, w) * dot3(n, n));
    score = std::min(score, l > 0 ? dot3(cr, n) / l : -1.0);
  }
  return score;
}

// Every pair of triangles across a manifold, consistently oriented edge that is a good quad
// (score >= pairQuality, the two triangles at most 30 degrees apart).
std::vector<Pair> candidatePairs(
  const std::vector<double>& m0, const std::vector<Triangle>& tris, double pairQuality)
{
  const std::vector<HalfEdge> half = sortedHalfEdges(tris);
  std::vector<Pair> pairs;
  for (std::size_t e = 0; e + 1 < half.size(); ++e)
  {
    const HalfEdge &h1 = half[e], &h2 = half[e + 1];
    if (h1.lo != h2.lo || h1.hi != h2.hi ||
      (e + 2 < half.size() && half[e + 2].lo == h1.lo && half[e + 2].hi == h1.hi))
    {
      continue; // a boundary or non-manifold edge: the final check reports it
    }
    // t1 = (a, b, c) with the shared edge c -> a, t2 = (c, d, a) with it a -> c.
    const Triangle &t1 = tris[h1.tri], &t2 = tris[h2.tri];
    const std::int64_t c = t1[h1.corner], a = t1[(h1.corner + 1) % 3], b = t1[(h1.corner + 2) % 3],
                       d = t2[(h2.corner + 2) % 3];
    if (t2[h2.corner] != a || t2[(h2.corner + 1) % 3] != c || b == d)
    {
      continue; // inconsistently oriented: the final check reports it
    }
    double n1[3], n2[3], n[3];
    if (!unitNormal(m0, t1, n1) || !unitNormal(m0, t2, n2) || dot3(n1, n2) < std::cos(M_PI / 6))
    {
      continue;
    }
    for (int dd = 0; dd < 3; ++dd)
    {
      n[dd] = n1[dd] + n2[dd];
    }
    const std::array<std::int64_t, 4> q = { a, b, c, d };
    const double score = pairScore(m0, q, n);
    if (score >= pairQuality)
    {
      pairs.push_back({ score, h1.tri, h2.tri, q });
    }
  }
  return pairs;
}

// Edmonds' blossom search for an augmenting path on a small graph (local ids, adjacency `adj`,
// `mate` -1 where free): from the free vertex `root`, the free vertex the path ends at (-1:
// none), with `parent` set so that augment() can flip the path.
class BlossomSearch
{
public:
  BlossomSearch(const std::vector<std::vector<int>>& adj, std::vector<int>& mate)
    : adj_(adj)
    , mate_(mate)
    , n_(static_cast<int>(adj.size()))
  {
  }

  int find(int root)
  {
    parent_.assign(n_, -1);
    base_.resize(n_);
    for (int i = 0; i < n_; ++i)
    {
      base_[i] = i;
    }
    used_.assign(n_, 0);
    used_[root] = 1;
    std::vector<int> queue{ root };
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const int v = queue[head];
      for (const int to : adj_[v])
      {
        if (base_[v] == base_[to] || mate_[v] == to)
        {
          continue;
        }
        if (to == root || (mate_[to] != -1 && parent_[mate_[to]] != -1))
        {
          // An odd cycle: contract the blossom onto its base.
          const int cur = commonBase(v, to);
          blossom_.assign(n_, 0);
          markPath(v, cur, to);
          markPath(to, cur, v);
          for (int i = 0; i < n_; ++i)
          {
            if (blossom_[base_[i]])
            {
              base_[i] = cur;
              if (!used_[i])
              {
                used_[i] = 1;
                queue.push_back(i);
              }
            }
          }
        }
        else if (parent_[to] == -1)
        {
          parent_[to] = v;
          if (mate_[to] == -1)
          {
            return to;
          }
          used_[mate_[to]] = 1;
          queue.push_back(mate_[to]);
        }
      }
    }
    return -1;
  }

  // Flips the path found by find() that ends at the free vertex v.
  void augment(int v)
  {
    while (v != -1)
    {
      const int pv = parent_[v], ppv = mate_[pv];
      mate_[v] = pv;
      mate_[pv] = v;
      v = ppv;
    }
  }

private:
  int commonBase(int a, int b)
  {
    std::vector<char> seen(n_, 0);
    for (;;)
    {
      a = base_[a];
      seen[a] = 1;
      if (mate_[a] == -1)
      {
        break;
      }
      a = parent_[mate_[a]];
    }
    for (;;)
    {
      b = base_[b];
      if (seen[b])
      {
        return b;
      }
      b = parent_[mate_[b]];
    }
  }

  void markPath(int v, int b, int child)
  {
    while (base_[v] != b)
    {
      blossom_[base_[v]] = blossom_[base_[mate_[v]]] = 1;
      parent_[v] = child;
      child = mate_[v];
      v = parent_[mate_[v]];
    }
  }

  const std::vector<std::vector<int>>& adj_;
  std::vector<int>& mate_;
  const int n_;
  std::vector<int> parent_, base_;
  std::vector<char> used_, blossom_;
};

// The candidate pairs as a graph on the triangles: for each triangle, (neighbour, pair index),
// best pair first (ties: the lower neighbour id).
std::vector<std::vector<std::pair<std::int64_t, std::size_t>>> pairGraph(
  const std::vector<Pair>& pairs, std::size_t nt)
{
  std::vector<std::vector<std::pair<std::int64_t, std::size_t>>> graph(nt);
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    graph[pairs[i].t1].push_back({ pairs[i].t2, i });
    graph[pairs[i].t2].push_back({ pairs[i].t1, i });
  }
  for (auto& nb : graph)
  {
    std::sort(nb.begin(), nb.end(),
      [&pairs](const auto& p, const auto& q)
      {
        return pairs[p.second].score != pairs[q.second].score
          ? pairs[p.second].score > pairs[q.second].score
          : p.first < q.first;
      });
  }
  return graph;
}

// One augmenting path from the unpaired triangle `root`, searched within `rings` rings of the
// candidate graph around it (so that each search costs a bounded amount, whatever M0's size):
// the ball's triangles whose mate is in the ball too (or that are free) form the local graph.
// `accept(changed, before)` sees `mate` with the path flipped (the triangles whose mate changed
// and their mates before) and may refuse it. True (and `mate` updated) where a path was found
// and accepted.
bool augmentFrom(std::int64_t root, int rings,
  const std::vector<std::vector<std::pair<std::int64_t, std::size_t>>>& graph,
  std::vector<std::int64_t>& mate, std::unordered_map<std::int64_t, int>& local,
  const std::function<bool(const std::vector<std::int64_t>&, const std::vector<std::int64_t>&)>&
    accept)
{
  local.clear();
  std::vector<std::int64_t> ball{ root };
  local.emplace(root, 0);
  std::size_t ringStart = 0;
  for (int r = 0; r < rings && ringStart < ball.size(); ++r)
  {
    const std::size_t ringEnd = ball.size();
    for (std::size_t i = ringStart; i < ringEnd; ++i)
    {
      for (const auto& nb : graph[ball[i]])
      {
        if (local.emplace(nb.first, static_cast<int>(ball.size())).second)
        {
          ball.push_back(nb.first);
        }
      }
    }
    ringStart = ringEnd;
  }
  // A triangle whose mate lies outside the ball cannot be on a path inside it.
  const int n = static_cast<int>(ball.size());
  std::vector<char> inside(n, 1);
  for (int i = 0; i < n; ++i)
  {
    const std::int64_t m = mate[ball[i]];
    inside[i] = m < 0 || local.count(m) ? 1 : 0;
  }
  std::vector<std::vector<int>> adj(n);
  std::vector<int> localMate(n, -1);
  for (int i = 0; i < n; ++i)
  {
    if (!inside[i])
    {
      continue;
    }
    for (const auto& nb : graph[ball[i]])
    {
      const auto it = local.find(nb.first);
      if (it != local.end() && inside[it->second])
      {
        adj[i].push_back(it->second);
      }
    }
    if (mate[ball[i]] >= 0)
    {
      localMate[i] = local.at(mate[ball[i]]);
    }
  }
  BlossomSearch search(adj, localMate);
  const int end = search.find(0);
  if (end < 0)
  {
    return false;
  }
  search.augment(end);
  std::vector<std::int64_t> changed;
  for (int i = 0; i < n; ++i)
  {
    if (inside[i] && (localMate[i] < 0 ? -1 : ball[localMate[i]]) != mate[ball[i]])
    {
      changed.push_back(ball[i]);
    }
  }
  std::vector<std::int64_t> before(changed.size());
  for (std::size_t i = 0; i < changed.size(); ++i)
  {
    before[i] = mate[changed[i]];
    mate[changed[i]] = ball[localMate[local.at(changed[i])]];
  }
  if (!accept(changed, before))
  {
    for (std::size_t i = 0; i < changed.size(); ++i)
    {
      mate[changed[i]] = before[i];
    }
    return false;
  }
  return true;
}

// The M0 vertices where the pairs' diagonals (the edges shared by two paired triangles) end:
// a vertex of M0 with n triangles around it and m diagonals has n - m quads around it, which
// must stay >= 3 (two quads sharing two consecutive edges would be flat at the vertex).
class DiagonalCount
{
public:
  DiagonalCount(const std::vector<Triangle>& tris, std::size_t np)
    : tris_(tris)
    , faces_(np, 0)
    , diagonals_(np, 0)
  {
    for (const Triangle& t : tris)
    {
      for (const std::int64_t v : t)
      {
        ++faces_[v];
      }
    }
  }

  // Adds (sign 1) or removes (-1) the diagonal of the pair (t1, t2).
  void change(std::int64_t t1, std::int64_t t2, int sign)
  {
    for (const std::int64_t v : tris_[t1])
    {
      if (std::find(tris_[t2].begin(), tris_[t2].end(), v) != tris_[t2].end())
      {
        diagonals_[v] += sign;
      }
    }
  }

  // True if the pair (t1, t2)'s diagonal ends at vertices that keep >= 3 quads (counted as now).
  bool fits(std::int64_t t1) const
  {
    for (const std::int64_t v : tris_[t1])
    {
      if (faces_[v] - diagonals_[v] < 3)
      {
        return false;
      }
    }
    return true;
  }

  bool fitsPair(std::int64_t t1, std::int64_t t2) const
  {
    for (const std::int64_t v : tris_[t1])
    {
      if (std::find(tris_[t2].begin(), tris_[t2].end(), v) != tris_[t2].end() &&
        faces_[v] - diagonals_[v] < 4)
      {
        return false;
      }
    }
    return true;
  }

private:
  const std::vector<Triangle>& tris_;
  std::vector<int> faces_, diagonals_;
};

// Phase 1: the pairs. Best first (greedily by score), then augmenting paths (Edmonds) from
// each unpaired triangle, in order, re-pair the triangles along the path so that two more are
// paired, through candidate pairs only: a maximum matching of the candidate graph wherever the
// paths are found within the searched rings. No pair and no path leaves an M0 vertex with
// fewer than 3 quads. Each triangle is in at most one pair; the pairs are ordered by their
// first triangle; `paired` marks the triangles in a pair.
std::vector<Pair> choosePairs(const std::vector<double>& m0, const std::vector<Triangle>& tris,
  double pairQuality, std::vector<char>& paired)
{
  std::vector<Pair> pairs;
  if (pairQuality <= 1)
  {
    pairs = candidatePairs(m0, tris, pairQuality);
  }
  std::vector<std::size_t> order(pairs.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(),
    [&pairs](std::size_t p, std::size_t q) { return pairs[p].score > pairs[q].score; });
  std::vector<std::int64_t> mate(tris.size(), -1);
  DiagonalCount diagonals(tris, m0.size() / 3);
  for (const std::size_t i : order)
  {
    const Pair& p = pairs[i];
    if (mate[p.t1] < 0 && mate[p.t2] < 0 && diagonals.fitsPair(p.t1, p.t2))
    {
      mate[p.t1] = p.t2;
      mate[p.t2] = p.t1;
      diagonals.change(p.t1, p.t2, 1);
    }
  }
  // A path is kept if every M0 vertex of its triangles keeps >= 3 quads.
  const auto accept =
    [&](const std::vector<std::int64_t>& changed, const std::vector<std::int64_t>& before)
  {
    for (std::size_t i = 0; i < changed.size(); ++i)
    {
      if (before[i] > changed[i])
      {
        diagonals.change(changed[i], before[i], -1);
      }
    }
    for (const std::int64_t t : changed)
    {
      if (mate[t] > t)
      {
        diagonals.change(t, mate[t], 1);
      }
    }
    bool ok = true;
    for (const std::int64_t t : changed)
    {
      ok = ok && diagonals.fits(t);
    }
    if (!ok)
    {
      for (const std::int64_t t : changed)
      {
        if (mate[t] > t)
        {
          diagonals.change(t, mate[t], -1);
        }
      }
      for (std::size_t i = 0; i < changed.size(); ++i)
      {
        if (before[i] > changed[i])
        {
          diagonals.change(changed[i], before[i], 1);
        }
      }
    }
    return ok;
  };
  const auto graph = pairGraph(pairs, tris.size());
  std::unordered_map<std::int64_t, int> local;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (mate[t] < 0 && !graph[t].empty())
    {
      const std::int64_t tt = static_cast<std::int64_t>(t);
      if (!augmentFrom(tt, 8, graph, mate, local, accept))
      {
        augmentFrom(tt, 24, graph, mate, local, accept);
      }
    }
  }
  paired.assign(tris.size(), 0);
  std::vector<Pair> chosen;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const std::int64_t m = mate[t];
    if (m > static_cast<std::int64_t>(t))
    {
      for (const auto& nb : graph[t])
      {
        if (nb.first == m)
        {
          chosen.push_back(pairs[nb.second]);
          break;
        }
      }
      paired[t] = paired[m] = 1;
    }
  }
  return chosen;
}

// Phase 2: the vertices and quads. A vertex is named by where it lies, so that the quads of
// neighbouring faces share it: {0, v} a vertex of M0; {1, a, b, n} the n-th of the 2k
// segments' ends along the edge (a < b) from a; {2, t} the centroid of unpaired triangle t;
// {3, t, e, n} the n-th point from the midpoint of t's edge e (corners e, e + 1) toward the
// centroid; {4, t, i, m} a point inside quad i of t; {5, p, m} a point inside pair p.
class SplitBuilder
{
public:
  SplitBuilder(const std::vector<double>& m0, std::size_t nt, int k, PolycubeQuadResult& res)
    : m0_(m0)
    , k_(k)
    , n2_(2 * static_cast<std::int64_t>(k))
    , res_(res)
  {
    const std::size_t expected = nt * static_cast<std::size_t>(3 * k * k + 1) / 2 + 16;
    ids_.reserve(expected);
    res_.points.reserve(3 * expected);
    res_.vertexTriangle.reserve(expected);
    res_.quads.reserve(nt * static_cast<std::size_t>(3 * k * k));
    grid_.resize(static_cast<std::size_t>((n2_ + 1) * (n2_ + 1)));
  }

  void splitPair(const Pair& pr, std::int64_t pi);
  void splitTriangle(const Triangle& tri, std::int64_t tt);

private:
  const double* x(std::int64_t v) const { return &m0_[3 * v]; }

  SplitKey edgeKey(std::int64_t a, std::int64_t b, std::int64_t n) const
  {
    if (n == 0)
    {
      return { 0, a, 0, 0 };
    }
    if (n == n2_)
    {
      return { 0, b, 0, 0 };
    }
    return a < b ? SplitKey{ 1, a, b, n } : SplitKey{ 1, b, a, n2_ - n };
  }

  std::int64_t vertex(const SplitKey& key, const double* p, std::int64_t tri)
  {
    const auto found = ids_.emplace(key, static_cast<std::int64_t>(res_.vertexTriangle.size()));
    if (found.second)
    {
      res_.points.insert(res_.points.end(), p, p + 3);
      res_.vertexTriangle.push_back(tri);
    }
    return found.first->second;
  }

  // The quads of the n x n grid of grid_ (row length `side`).
  void gridQuads(std::int64_t n, std::int64_t side)
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      for (std::int64_t j = 0; j < n; ++j)
      {
        res_.quads.push_back({ grid_[i * side + j], grid_[(i + 1) * side + j],
          grid_[(i + 1) * side + j + 1], grid_[i * side + j + 1] });
      }
    }
  }

  const std::vector<double>& m0_;
  const int k_;
  const std::int64_t n2_;
  PolycubeQuadResult& res_;
  std::unordered_map<SplitKey, std::int64_t, SplitKeyHash> ids_;
  std::vector<std::int64_t> grid_;
};

// A pair (a, b, c, d) is the 2k x 2k grid of the unit square (s, t) mapped affinely onto its two
// triangles: (a, b, c) where s >= t, (a, c, d) where s <= t (so every vertex is on M0 and the
// diagonal s = t is the shared edge a-c); its centre is the midpoint of a-c.
void SplitBuilder::splitPair(const Pair& pr, std::int64_t pi)
{
  const std::int64_t n2 = n2_, side = n2 + 1;
  const double *a = x(pr.quad[0]), *b = x(pr.quad[1]), *c = x(pr.quad[2]), *d = x(pr.quad[3]);
  for (std::int64_t i = 0; i <= n2; ++i)
  {
    for (std::int64_t j = 0; j <= n2; ++j)
    {
      SplitKey key;
      if (j == 0)
      {
        key = edgeKey(pr.quad[0], pr.quad[1], i);
      }
      else if (i == n2)
      {
        key = edgeKey(pr.quad[1], pr.quad[2], j);
      }
      else if (j == n2)
      {
        key = edgeKey(pr.quad[3], pr.quad[2], i);
      }
      else if (i == 0)
      {
        key = edgeKey(pr.quad[0], pr.quad[3], j);
      }
      else
      {
        key = { 5, pi, i * side + j, 0 };
      }
      const double su = double(i) / n2, tu = double(j) / n2;
      double p[3];
      for (int dd = 0; dd < 3; ++dd)
      {
        p[dd] = su >= tu ? a[dd] + su * (b[dd] - a[dd]) + tu * (c[dd] - b[dd])
                         : a[dd] + tu * (d[dd] - a[dd]) + su * (c[dd] - d[dd]);
      }
      grid_[i * side + j] = vertex(key, p, su >= tu ? pr.t1 : pr.t2);
    }
  }
  gridQuads(n2, side);
}

// An unpaired triangle: three quads (v, m1, g, m2), each k x k; a runs from v toward m1 (j), b
// from v toward m2 (l).
void SplitBuilder::splitTriangle(const Triangle& tri, std::int64_t tt)
{
  const int k = k_;
  double g[3];
  for (int dd = 0; dd < 3; ++dd)
  {
    g[dd] = (x(tri[0])[dd] + x(tri[1])[dd] + x(tri[2])[dd]) / 3;
  }
  for (int i = 0; i < 3; ++i)
  {
    const std::int64_t v = tri[i], next = tri[(i + 1) % 3], prev = tri[(i + 2) % 3];
    const double* xv = x(v);
    double m1[3], m2[3];
    for (int dd = 0; dd < 3; ++dd)
    {
      m1[dd] = 0.5 * (xv[dd] + x(next)[dd]);
      m2[dd] = 0.5 * (xv[dd] + x(prev)[dd]);
    }
    for (int j = 0; j <= k; ++j)
    {
      for (int l = 0; l <= k; ++l)
      {
        SplitKey key;
        if (l == 0)
        {
          key = edgeKey(v, next, j);
        }
        else if (j == 0)
        {
          key = edgeKey(v, prev, l);
        }
        else if (j == k && l == k)
        {
          key = { 2, tt, 0, 0 };
        }
        else if (j == k)
        {
          key = { 3, tt, i, l };
        }
        else if (l == k)
        {
          key = { 3, tt, (i + 2) % 3, j };
        }
        else
        {
          key = { 4, tt, i, j * (k + 1) + l };
        }
        const double aa = double(j) / k, bb = double(l) / k;
        double p[3];
        for (int dd = 0; dd < 3; ++dd)
        {
          p[dd] = (1 - aa) * (1 - bb) * xv[dd] + aa * (1 - bb) * m1[dd] + aa * bb * g[dd] +
            (1 - aa) * bb * m2[dd];
        }
        grid_[j * (k + 1) + l] = vertex(key, p, tt);
      }
    }
    gridQuads(k, k + 1);
  }
}

// Phase 3: the same check as the polycube quads': M0's topology, closed, manifold and oriented;
// then the irregular vertices.
void checkSplit(
  const std::vector<double>& m0, const std::vector<Triangle>& tris, PolycubeQuadResult& res)
{
  const SurfaceReport qr = analyzeQuadSurface(res.points, res.quads);
  const SurfaceReport mr = analyzeSurface(m0, tris);
  res.eulerCharacteristic = qr.eulerCharacteristic;
  if (qr.boundaryEdges || qr.nonManifoldEdges || qr.nonManifoldVertices ||
    qr.orientationConflicts || qr.eulerCharacteristic != mr.eulerCharacteristic ||
    qr.components != mr.components)
  {
    std::ostringstream why;
    why << "the split quads are not a closed, manifold, oriented surface of M0's topology ("
        << qr.boundaryEdges << " boundary edges, " << qr.nonManifoldEdges << " non-manifold edges, "
        << qr.nonManifoldVertices << " pinched vertices, " << qr.orientationConflicts
        << " orientation conflicts, Euler characteristic " << qr.eulerCharacteristic << " for M0's "
        << mr.eulerCharacteristic << "): the triangles are not a closed oriented manifold";
    res.fail(Status::Failed, why.str());
    return;
  }
  const std::int64_t nOut = static_cast<std::int64_t>(res.vertexTriangle.size());
  const std::vector<int> valence = quadValences(nOut, res.quads);
  for (std::int64_t v = 0; v < nOut; ++v)
  {
    if (valence[v] != 4)
    {
      ++res.irregularVertices;
      ++res.irregularNonCorners;
    }
  }
}
}

PolycubeQuadResult triangleSplitQuadMesh(
  const std::vector<double>& m0, const std::vector<Triangle>& tris, int k, double pairQuality)
{
  PolycubeQuadResult res;
  const std::int64_t np = static_cast<std::int64_t>(m0.size() / 3);
  if (k < 1)
  {
    res.fail(Status::InvalidInput,
      "triangleSplitQuadMesh: " + std::to_string(k) + " subdivisions; give k >= 1");
    return res;
  }
  for (const Triangle& t : tris)
  {
    for (const std::int64_t v : t)
    {
      if (v < 0 || v >= np)
      {
        res.fail(Status::InvalidInput,
          "triangleSplitQuadMesh: a triangle uses point id " + std::to_string(v) +
            " out of range (" + std::to_string(np) + " points)");
        return res;
      }
    }
  }
  const std::size_t nt = tris.size();
  std::vector<char> paired;
  const std::vector<Pair> chosen = choosePairs(m0, tris, pairQuality, paired);
  SplitBuilder split(m0, nt, k, res);
  for (std::size_t pi = 0; pi < chosen.size(); ++pi)
  {
    split.splitPair(chosen[pi], static_cast<std::int64_t>(pi));
  }
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (!paired[t])
    {
      split.splitTriangle(tris[t], static_cast<std::int64_t>(t));
    }
  }
  res.pairedTriangles = static_cast<std::int64_t>(2 * chosen.size());
  res.polycube = res.points;
  res.vertexCharts.assign(res.vertexTriangle.size(), 0);
  res.quadLabel.assign(res.quads.size(), -1);
  res.quadChart.assign(res.quads.size(), 0);
  res.numberOfCharts = 0;
  checkSplit(m0, tris, res);
  return res;
}
}
