// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/OffsetGeometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hexshell
{
namespace
{
inline void sub(const double* a, const double* b, double* r)
{
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}
inline double dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void cross(const double* a, const double* b, double* r)
{
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

TriangleClosestPoint onSegment(const double p[3], const double a[3], const double b[3],
  TriangleFeature atA, TriangleFeature atB, TriangleFeature inside)
{
  TriangleClosestPoint r;
  double ab[3], ap[3];
  sub(b, a, ab);
  sub(p, a, ap);
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(ap, ab) / l2 : 0.0;
  if (t <= 0)
  {
    t = 0;
    r.feature = atA;
  }
  else if (t >= 1)
  {
    t = 1;
    r.feature = atB;
  }
  else
  {
    r.feature = inside;
  }
  for (int k = 0; k < 3; ++k)
  {
    r.point[k] = a[k] + t * ab[k];
  }
  double d[3];
  sub(p, r.point.data(), d);
  r.distance2 = dot(d, d);
  return r;
}
}

TriangleClosestPoint closestPointOnTriangle(const double p[3], const double a[3], const double b[3],
  const double c[3])
{
  double ab[3], ac[3], ap[3], n[3];
  sub(b, a, ab);
  sub(c, a, ac);
  cross(ab, ac, n);
  const double scale = std::max({ dot(ab, ab), dot(ac, ac) });
  if (dot(n, n) <= 1e-28 * scale * scale)
  {
    // Degenerate: the closest of the three edges.
    TriangleClosestPoint e0 = onSegment(p, a, b, TriangleFeature::Vertex0, TriangleFeature::Vertex1,
      TriangleFeature::Edge01);
    TriangleClosestPoint e1 = onSegment(p, b, c, TriangleFeature::Vertex1, TriangleFeature::Vertex2,
      TriangleFeature::Edge12);
    TriangleClosestPoint e2 = onSegment(p, c, a, TriangleFeature::Vertex2, TriangleFeature::Vertex0,
      TriangleFeature::Edge20);
    TriangleClosestPoint best = e0.distance2 <= e1.distance2 ? e0 : e1;
    return e2.distance2 < best.distance2 ? e2 : best;
  }

  TriangleClosestPoint r;
  auto finish = [&](const double* q, TriangleFeature f) {
    r.point = { { q[0], q[1], q[2] } };
    double d[3];
    sub(p, q, d);
    r.distance2 = dot(d, d);
    r.feature = f;
    return r;
  };
  sub(p, a, ap);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return finish(a, TriangleFeature::Vertex0);
  }
  double bp[3];
  sub(p, b, bp);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return finish(b, TriangleFeature::Vertex1);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    const double q[3] = { a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2] };
    return finish(q, TriangleFeature::Edge01);
  }
  double cp[3];
  sub(p, c, cp);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return finish(c, TriangleFeature::Vertex2);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    const double q[3] = { a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2] };
    return finish(q, TriangleFeature::Edge20);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    const double q[3] = { b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2]) };
    return finish(q, TriangleFeature::Edge12);
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  const double q[3] = { a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w,
    a[2] + ab[2] * v + ac[2] * w };
  return finish(q, TriangleFeature::Face);
}

Result PseudoNormals::build(const std::vector<double>& xyz, const std::vector<Triangle>& tris)
{
  Result res;
  xyz_ = &xyz;
  tris_ = &tris;
  const std::size_t nPts = xyz.size() / 3, nTris = tris.size();
  faceNormal_.assign(nTris, { { 0, 0, 0 } });
  vertexNormal_.assign(nPts, { { 0, 0, 0 } });
  edgeNormal_.assign(3 * nTris, { { 0, 0, 0 } });

  for (std::size_t t = 0; t < nTris; ++t)
  {
    const double* P[3] = { &xyz[3 * tris[t][0]], &xyz[3 * tris[t][1]], &xyz[3 * tris[t][2]] };
    double e1[3], e2[3], n[3];
    sub(P[1], P[0], e1);
    sub(P[2], P[0], e2);
    cross(e1, e2, n);
    const double len = std::sqrt(dot(n, n));
    if (len > 0)
    {
      for (double& x : n)
      {
        x /= len;
      }
    }
    faceNormal_[t] = { { n[0], n[1], n[2] } };
    // Angle at each corner (robust atan2 form).
    for (int k = 0; k < 3; ++k)
    {
      double u[3], v[3], uv[3];
      sub(P[(k + 1) % 3], P[k], u);
      sub(P[(k + 2) % 3], P[k], v);
      cross(u, v, uv);
      const double angle = std::atan2(std::sqrt(dot(uv, uv)), dot(u, v));
      auto& vn = vertexNormal_[tris[t][k]];
      for (int j = 0; j < 3; ++j)
      {
        vn[j] += angle * n[j];
      }
    }
  }

  // Edge pseudo-normals: the two triangles of each edge, found by sorting the half-edges.
  struct HalfEdge
  {
    std::int64_t lo, hi, slot; // slot = 3 * triangle + corner
    bool forward;
  };
  std::vector<HalfEdge> he;
  he.reserve(3 * nTris);
  for (std::size_t t = 0; t < nTris; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = tris[t][k], b = tris[t][(k + 1) % 3];
      he.push_back({ std::min(a, b), std::max(a, b), static_cast<std::int64_t>(3 * t + k), a < b });
    }
  }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.slot < y.slot);
  });
  std::int64_t bad = 0;
  for (std::size_t i = 0; i < he.size();)
  {
    std::size_t j = i;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi)
    {
      ++j;
    }
    if (j - i != 2 || he[i].forward == he[i + 1].forward)
    {
      ++bad;
    }
    else
    {
      const auto& n0 = faceNormal_[he[i].slot / 3];
      const auto& n1 = faceNormal_[he[i + 1].slot / 3];
      const std::array<double, 3> s = { { n0[0] + n1[0], n0[1] + n1[1], n0[2] + n1[2] } };
      edgeNormal_[he[i].slot] = s;
      edgeNormal_[he[i + 1].slot] = s;
    }
    i = j;
  }
  if (bad)
  {
    std::ostringstream s;
    s << bad << " edges do not have exactly two consistently oriented triangles: the sign of the "
      << "distance is undefined; give a closed, manifold, oriented surface.";
    res.fail(Status::InvalidInput, s.str());
  }
  return res;
}

std::array<double, 3> PseudoNormals::normal(std::int64_t tri, TriangleFeature feature) const
{
  const Triangle& t = (*tris_)[tri];
  switch (feature)
  {
    case TriangleFeature::Vertex0:
      return vertexNormal_[t[0]];
    case TriangleFeature::Vertex1:
      return vertexNormal_[t[1]];
    case TriangleFeature::Vertex2:
      return vertexNormal_[t[2]];
    case TriangleFeature::Edge01:
      return edgeNormal_[3 * tri + 0];
    case TriangleFeature::Edge12:
      return edgeNormal_[3 * tri + 1];
    case TriangleFeature::Edge20:
      return edgeNormal_[3 * tri + 2];
    case TriangleFeature::Face:
    default:
      return faceNormal_[tri];
  }
}

double PseudoNormals::signedDistance(const double p[3], std::int64_t tri, double closest[3]) const
{
  const std::vector<double>& xyz = *xyz_;
  const Triangle& t = (*tris_)[tri];
  const TriangleClosestPoint cp =
    closestPointOnTriangle(p, &xyz[3 * t[0]], &xyz[3 * t[1]], &xyz[3 * t[2]]);
  if (closest)
  {
    closest[0] = cp.point[0];
    closest[1] = cp.point[1];
    closest[2] = cp.point[2];
  }
  const std::array<double, 3> n = normal(tri, cp.feature);
  double d[3];
  sub(p, cp.point.data(), d);
  const double dist = std::sqrt(cp.distance2);
  return dot(d, n.data()) < 0 ? -dist : dist;
}

double signedVolume(const std::vector<double>& xyz, const std::vector<Triangle>& tris)
{
  double v = 0.0;
  for (const Triangle& t : tris)
  {
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    double bc[3];
    cross(b, c, bc);
    v += dot(a, bc) / 6.0;
  }
  return v;
}
}
