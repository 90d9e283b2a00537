// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/TriangleIntersection.h"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h> // Shewchuk's adaptive exact orient3d

#include <algorithm>
#include <array>
#include <mutex>
#include <cmath>
#include <vector>

namespace hexshell
{
namespace
{
/// The sign of the volume of (a, b, c, d), exactly (Shewchuk's adaptive predicate): zero only
/// for four coplanar points, whatever the rounding of the coordinates' differences.
double orient3d(const double a[3], const double b[3], const double c[3], const double d[3])
{
  double A[3] = { a[0], a[1], a[2] }, B[3] = { b[0], b[1], b[2] }, C[3] = { c[0], c[1], c[2] },
         D[3] = { d[0], d[1], d[2] };
  return ::orient3d(A, B, C, D);
}

int sign(double x)
{
  return (x > 0) - (x < 0);
}

/// The orientation of three points of a plane, exactly: orient3d of the points lifted to z = 0
/// and a point above the first (the sign is the same for every call, which is all the tests
/// below compare).
double orient2d(const double a[2], const double b[2], const double c[2])
{
  const double A[3] = { a[0], a[1], 0 }, B[3] = { b[0], b[1], 0 }, C[3] = { c[0], c[1], 0 }, D[3] = { a[0], a[1], 1 };
  return orient3d(A, B, C, D);
}

bool onSegment2d(const double a[2], const double b[2], const double p[2])
{
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
    p[1] <= std::max(a[1], b[1]);
}

bool segmentsIntersect2d(const double a[2], const double b[2], const double c[2], const double d[2])
{
  const int o1 = sign(orient2d(a, b, c)), o2 = sign(orient2d(a, b, d));
  const int o3 = sign(orient2d(c, d, a)), o4 = sign(orient2d(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0)
  {
    return true;
  }
  return (o1 == 0 && onSegment2d(a, b, c)) || (o2 == 0 && onSegment2d(a, b, d)) ||
    (o3 == 0 && onSegment2d(c, d, a)) || (o4 == 0 && onSegment2d(c, d, b));
}

bool inTriangle2d(const double p[2], const double a[2], const double b[2], const double c[2])
{
  const int s0 = sign(orient2d(a, b, p)), s1 = sign(orient2d(b, c, p)), s2 = sign(orient2d(c, a, p));
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

std::array<double, 3> normalOf(const double a[3], const double b[3], const double c[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  return { { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] } };
}

/// The coordinate axis along which `n` is largest (the plane of the other two sees a
/// polygon of normal n without folding it).
int dominantAxis(const std::array<double, 3>& n)
{
  int drop = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(n[k]) > std::abs(n[drop]))
    {
      drop = k;
    }
  }
  return drop;
}

void project2d(const double* x, int drop, double out[2])
{
  out[0] = x[(drop + 1) % 3];
  out[1] = x[(drop + 2) % 3];
}

/// Coplanar polygons of 2 (a segment) or 3 points: in the coordinate plane most perpendicular
/// to their normal `n`.
bool coplanarIntersect(const double* const* P, int np, const double* const Q[3], const std::array<double, 3>& n)
{
  const int drop = dominantAxis(n);
  double p[3][2], q[3][2];
  for (int k = 0; k < 3; ++k)
  {
    if (k < np)
    {
      project2d(P[k], drop, p[k]);
    }
    project2d(Q[k], drop, q[k]);
  }
  const int pEdges = np == 2 ? 1 : 3;
  for (int a = 0; a < pEdges; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      if (segmentsIntersect2d(p[a], p[(a + 1) % np], q[b], q[(b + 1) % 3]))
      {
        return true;
      }
    }
  }
  return inTriangle2d(p[0], q[0], q[1], q[2]) || (np == 3 && inTriangle2d(q[0], p[0], p[1], p[2]));
}

/// Segment (s, e) meets the non-degenerate triangle (a, b, c).
bool segmentMeetsTriangle(const double s[3], const double e[3], const double a[3], const double b[3],
  const double c[3])
{
  const int ds = sign(orient3d(a, b, c, s)), de = sign(orient3d(a, b, c, e));
  if (ds * de > 0)
  {
    return false;
  }
  if (ds == 0 && de == 0)
  {
    const double* const S[2] = { s, e };
    const double* const T[3] = { a, b, c };
    return coplanarIntersect(S, 2, T, normalOf(a, b, c));
  }
  const int o0 = sign(orient3d(s, e, a, b)), o1 = sign(orient3d(s, e, b, c)), o2 = sign(orient3d(s, e, c, a));
  return (o0 >= 0 && o1 >= 0 && o2 >= 0) || (o0 <= 0 && o1 <= 0 && o2 <= 0);
}

bool isZero(const std::array<double, 3>& n)
{
  return n[0] == 0 && n[1] == 0 && n[2] == 0;
}
}

bool trianglesIntersect(const double p0[3], const double p1[3], const double p2[3], const double q0[3],
  const double q1[3], const double q2[3])
{
  const double* const P[3] = { p0, p1, p2 };
  const double* const Q[3] = { q0, q1, q2 };
  const std::array<double, 3> np = normalOf(p0, p1, p2), nq = normalOf(q0, q1, q2);
  const bool degP = isZero(np), degQ = isZero(nq);
  if (degP && degQ)
  {
    return false;
  }
  // Each non-degenerate triangle's plane: the other one wholly on one side, or in it.
  for (int which = 0; which < 2; ++which)
  {
    const double* const* A = which == 0 ? P : Q;
    const double* const* B = which == 0 ? Q : P;
    if (which == 0 ? degP : degQ)
    {
      continue;
    }
    const int s0 = sign(orient3d(A[0], A[1], A[2], B[0])), s1 = sign(orient3d(A[0], A[1], A[2], B[1])),
              s2 = sign(orient3d(A[0], A[1], A[2], B[2]));
    if ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0))
    {
      return false;
    }
    if (s0 == 0 && s1 == 0 && s2 == 0)
    {
      return coplanarIntersect(P, 3, Q, which == 0 ? np : nq);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if ((!degQ && segmentMeetsTriangle(P[k], P[(k + 1) % 3], q0, q1, q2)) ||
      (!degP && segmentMeetsTriangle(Q[k], Q[(k + 1) % 3], p0, p1, p2)))
    {
      return true;
    }
  }
  return false;
}

namespace
{
/// Non-degenerate triangles (v, a, b) and (v, c, d) that share exactly the vertex v (as
/// points: a, b, c, d distinct from v and from each other) meet elsewhere than at v. Their
/// intersection is convex and contains v; if it holds another point, one of its corners
/// other than v is a corner of one triangle inside the other or a crossing of an edge with
/// an edge, and every such corner lies on an edge opposite v (two edges from v meet away
/// from v only when one contains the other's far end). So: ab meets (v, c, d) or cd meets
/// (v, a, b).
bool vertexNeighboursOverlap(const double* v, const double* a, const double* b, const double* c, const double* d)
{
  return segmentMeetsTriangle(a, b, v, c, d) || segmentMeetsTriangle(c, d, v, a, b);
}

/// Non-degenerate triangles (v, w, a) and (v, w, b) that share the edge vw meet elsewhere
/// than on it only when they are coplanar and a and b lie on the same side of vw (a fold).
bool edgeNeighboursOverlap(const double* v, const double* w, const double* a, const double* b)
{
  if (sign(orient3d(v, w, a, b)) != 0)
  {
    return false;
  }
  const int drop = dominantAxis(normalOf(v, w, a));
  double V[2], W[2], A[2], B[2];
  project2d(v, drop, V);
  project2d(w, drop, W);
  project2d(a, drop, A);
  project2d(b, drop, B);
  return sign(orient2d(V, W, A)) * sign(orient2d(V, W, B)) > 0;
}
}

bool neighboursIntersect(const TriangleSurface& s, const Triangle& ta, const Triangle& tb)
{
  int shared = 0;
  int ia = -1, ib = -1; // the corners of ta and tb at a shared vertex
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (ta[i] == tb[j])
      {
        ++shared;
        ia = i;
        ib = j;
      }
    }
  }
  const auto P = [&](const Triangle& t, int k) { return &s.xyz[3 * t[(k + 3) % 3]]; };
  if (shared == 0)
  {
    return trianglesIntersect(P(ta, 0), P(ta, 1), P(ta, 2), P(tb, 0), P(tb, 1), P(tb, 2));
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  if (isZero(normalOf(P(ta, 0), P(ta, 1), P(ta, 2))) || isZero(normalOf(P(tb, 0), P(tb, 1), P(tb, 2))))
  {
    return false; // no plane: the surface checks report degenerate triangles
  }
  if (shared == 1)
  {
    return vertexNeighboursOverlap(P(ta, ia), P(ta, ia + 1), P(ta, ia + 2), P(tb, ib + 1), P(tb, ib + 2));
  }
  // Shared edge: the corners of ta and tb that are not on it.
  int oa = 0, ob = 0;
  for (int k = 0; k < 3; ++k)
  {
    if (std::find(tb.begin(), tb.end(), ta[k]) == tb.end())
    {
      oa = k;
    }
    if (std::find(ta.begin(), ta.end(), tb[k]) == ta.end())
    {
      ob = k;
    }
  }
  return edgeNeighboursOverlap(P(ta, oa + 1), P(ta, oa + 2), P(ta, oa), P(tb, ob));
}

void initializePredicates()
{
  // Exact arithmetic on, no static filter (its bounds would depend on the coordinates).
  exactinit(0, 0, 1, 1.0, 1.0, 1.0);
}

std::vector<std::array<std::int64_t, 2>> findIntersections(const TriangleSurface& a, const TriangleSurface& b,
  const TriangleBins& bBins, bool same, const ParallelFor& pf)
{
  initializePredicates();
  std::mutex lock;
  std::vector<std::array<std::int64_t, 2>> pairs;
  runParallel(pf, static_cast<std::int64_t>(a.tris.size()), [&](std::int64_t begin, std::int64_t end) {
    std::vector<std::int64_t> cand;
    std::vector<std::array<std::int64_t, 2>> local;
    for (std::int64_t t = begin; t < end; ++t)
    {
      const Triangle& ta = a.tris[t];
      double bbA[6];
      TriangleBins::box(a, ta, bbA);
      bBins.query(bbA, cand);
      for (const std::int64_t u : cand)
      {
        if (same && u <= t)
        {
          continue;
        }
        const Triangle& tb = b.tris[u];
        double bbB[6];
        TriangleBins::box(b, tb, bbB);
        if (bbA[0] > bbB[1] || bbB[0] > bbA[1] || bbA[2] > bbB[3] || bbB[2] > bbA[3] || bbA[4] > bbB[5] ||
          bbB[4] > bbA[5])
        {
          continue;
        }
        const bool meet = same ? neighboursIntersect(a, ta, tb)
                               : trianglesIntersect(&a.xyz[3 * ta[0]], &a.xyz[3 * ta[1]], &a.xyz[3 * ta[2]],
                                   &b.xyz[3 * tb[0]], &b.xyz[3 * tb[1]], &b.xyz[3 * tb[2]]);
        if (meet)
        {
          local.push_back({ { t, u } });
        }
      }
    }
    const std::lock_guard<std::mutex> guard(lock);
    pairs.insert(pairs.end(), local.begin(), local.end());
  });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::int64_t countIntersections(const TriangleSurface& a, const TriangleSurface& b, const TriangleBins& bBins,
  bool same, const ParallelFor& pf)
{
  return static_cast<std::int64_t>(findIntersections(a, b, bBins, same, pf).size());
}
}
