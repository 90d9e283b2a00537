// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "common/SurfaceCheck.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace hexshell
{
namespace
{
struct UnionFind
{
  std::vector<std::int64_t> parent;
  explicit UnionFind(std::int64_t n)
    : parent(static_cast<std::size_t>(n))
  {
    std::iota(parent.begin(), parent.end(), 0);
  }
  std::int64_t find(std::int64_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(std::int64_t a, std::int64_t b) { parent[find(a)] = find(b); }
};

struct HalfEdge
{
  std::int64_t lo, hi; // sorted endpoints
  std::int64_t tri;
  int corner;          // local index of the edge's first vertex in the triangle (edge corner -> corner+1)
  bool forward;        // the triangle runs lo -> hi
};
}

bool SurfaceReport::isValidClosedSurface() const
{
  return numberOfTriangles > 0 && nonFinitePoints == 0 && badIndices == 0 &&
    degenerateTriangles == 0 && boundaryEdges == 0 && nonManifoldEdges == 0 &&
    nonManifoldVertices == 0 && orientationConflicts == 0;
}

std::string SurfaceReport::describeProblems() const
{
  std::ostringstream s;
  if (numberOfTriangles == 0)
  {
    s << "The surface has no triangles: give a closed triangle surface. ";
    return s.str();
  }
  if (badIndices)
  {
    s << badIndices << " triangle corners refer to points that do not exist. ";
  }
  if (nonFinitePoints)
  {
    s << nonFinitePoints << " points have NaN or infinite coordinates: fix or remove them. ";
  }
  if (boundaryEdges)
  {
    s << "The surface is open: " << boundaryEdges
      << " edges belong to one triangle only; close its holes (for example with a hole-filling "
         "tool) so that it bounds a solid. ";
  }
  if (nonManifoldEdges)
  {
    s << nonManifoldEdges
      << " edges belong to three or more triangles (non-manifold); remove the extra sheets. ";
  }
  if (nonManifoldVertices)
  {
    s << nonManifoldVertices
      << " vertices are pinched (their triangles form more than one fan, non-manifold); split "
         "or repair them. ";
  }
  if (orientationConflicts)
  {
    s << orientationConflicts
      << " edges are run in the same direction by both their triangles (inconsistent "
         "orientation); orient the surface consistently (vtkPolyDataNormals with "
         "ConsistencyOn). ";
  }
  if (degenerateTriangles)
  {
    s << degenerateTriangles
      << " triangles are degenerate (a repeated corner or zero area); remove them "
         "(vtkCleanPolyData). ";
  }
  std::string out = s.str();
  if (!out.empty() && out.back() == ' ')
  {
    out.pop_back();
  }
  return out;
}

namespace
{
// Phase 1: referenced points, indices, finiteness, bounds; false where an index is bad.
bool checkPoints(const std::vector<double>& xyz, const std::vector<Triangle>& tris, std::int64_t nPts,
  SurfaceReport& r)
{
  std::vector<char> used(static_cast<std::size_t>(nPts), 0);
  for (const Triangle& t : tris)
  {
    for (std::int64_t v : t)
    {
      if (v < 0 || v >= nPts)
      {
        ++r.badIndices;
      }
      else
      {
        used[v] = 1;
      }
    }
  }
  if (r.badIndices)
  {
    return false;
  }
  bool first = true;
  for (std::int64_t p = 0; p < nPts; ++p)
  {
    if (!used[p])
    {
      ++r.unusedPoints;
      continue;
    }
    ++r.numberOfPoints;
    const double* x = &xyz[3 * p];
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      ++r.nonFinitePoints;
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (first || x[k] < r.bounds[2 * k])
      {
        r.bounds[2 * k] = x[k];
      }
      if (first || x[k] > r.bounds[2 * k + 1])
      {
        r.bounds[2 * k + 1] = x[k];
      }
    }
    first = false;
  }
  r.diagonal = std::sqrt(std::pow(r.bounds[1] - r.bounds[0], 2) + std::pow(r.bounds[3] - r.bounds[2], 2) +
    std::pow(r.bounds[5] - r.bounds[4], 2));
  return true;
}

// Phase 2: degenerate triangles and the signed volume.
void checkTriangles(const std::vector<double>& xyz, const std::vector<Triangle>& tris, SurfaceReport& r)
{
  const double areaEps = 1e-14 * r.diagonal * r.diagonal;
  for (const Triangle& t : tris)
  {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      ++r.degenerateTriangles;
      continue;
    }
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    if (0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) <= areaEps)
    {
      ++r.degenerateTriangles;
    }
    r.signedVolume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                        a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
  }
}

// Phase 3: edges, sorted so that the triangles of one edge are adjacent: boundary, non-manifold
// and inconsistently oriented edges; the triangles' components and the corners' fans united.
void checkEdges(const std::vector<Triangle>& tris, SurfaceReport& r, UnionFind& triSets,
  UnionFind& cornerSets)
{
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  std::vector<HalfEdge> he;
  he.reserve(static_cast<std::size_t>(3 * nTris));
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = tris[t][k];
      const std::int64_t b = tris[t][(k + 1) % 3];
      if (a == b)
      {
        continue;
      }
      he.push_back({ std::min(a, b), std::max(a, b), t, k, a < b });
    }
  }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri);
  });

  for (std::size_t i = 0; i < he.size();)
  {
    std::size_t j = i;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi)
    {
      ++j;
    }
    ++r.numberOfEdges;
    const std::size_t count = j - i;
    if (count == 1)
    {
      ++r.boundaryEdges;
    }
    else if (count > 2)
    {
      ++r.nonManifoldEdges;
    }
    else
    {
      const HalfEdge& e0 = he[i];
      const HalfEdge& e1 = he[i + 1];
      if (e0.forward == e1.forward)
      {
        ++r.orientationConflicts;
      }
      triSets.unite(e0.tri, e1.tri);
      // Link the corners of the same vertex in the two triangles.
      const auto cornerOf = [&](const HalfEdge& e, std::int64_t v) {
        for (int k = 0; k < 3; ++k)
        {
          if (tris[e.tri][k] == v)
          {
            return 3 * e.tri + k;
          }
        }
        return 3 * e.tri;
      };
      cornerSets.unite(cornerOf(e0, e0.lo), cornerOf(e1, e1.lo));
      cornerSets.unite(cornerOf(e0, e0.hi), cornerOf(e1, e1.hi));
    }
    i = j;
  }
}

// Phase 4: fans per vertex (a vertex with two is pinched) and components.
void checkFans(const std::vector<Triangle>& tris, std::int64_t nPts, SurfaceReport& r,
  UnionFind& triSets, UnionFind& cornerSets)
{
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  std::vector<std::int64_t> fanRoot(static_cast<std::size_t>(nPts), -1);
  std::vector<char> pinched(static_cast<std::size_t>(nPts), 0);
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t v = tris[t][k];
      const std::int64_t root = cornerSets.find(3 * t + k);
      if (fanRoot[v] < 0)
      {
        fanRoot[v] = root;
      }
      else if (fanRoot[v] != root && !pinched[v])
      {
        pinched[v] = 1;
        ++r.nonManifoldVertices;
      }
    }
  }
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    if (triSets.find(t) == t)
    {
      ++r.components;
    }
  }
}
}

SurfaceReport analyzeSurface(const std::vector<double>& xyz, const std::vector<Triangle>& tris)
{
  SurfaceReport r;
  const std::int64_t nPts = static_cast<std::int64_t>(xyz.size() / 3);
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  r.numberOfTriangles = nTris;
  if (nTris == 0)
  {
    r.unusedPoints = nPts;
    return r;
  }
  if (!checkPoints(xyz, tris, nPts, r))
  {
    return r;
  }
  checkTriangles(xyz, tris, r);
  UnionFind triSets(nTris);
  UnionFind cornerSets(3 * nTris); // corner (t, k) = 3t + k; one set per fan around a vertex
  checkEdges(tris, r, triSets, cornerSets);
  checkFans(tris, nPts, r, triSets, cornerSets);
  r.eulerCharacteristic = static_cast<int>(r.numberOfPoints - r.numberOfEdges + r.numberOfTriangles);
  if (r.isValidClosedSurface() && r.components == 1)
  {
    r.genus = (2 - r.eulerCharacteristic) / 2;
  }
  return r;
}
}
