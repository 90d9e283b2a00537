// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The paper's Fig. 5 case for the tracing tests and benchmark (header only, plain C++ +
 * TetGen): the shell between concentric icospheres of radii 1 (M0) and 0.5 (M1), meshed by
 * TetGen with the boundary preserved, f(r) = (1/r - 1) / (1/0.5 - 1) at the vertices, its P1
 * gradient per tet and the volume-weighted vertex gradient (the contract of
 * ShellHarmonicField's output).
 */
#ifndef HexShellSphereShell_h
#define HexShellSphereShell_h

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include "tetmesh/TetGenInput.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hexshell_test
{
struct SphereShell
{
  std::vector<double> points;            // 3n
  std::vector<std::int64_t> tets;        // 4m
  std::vector<double> field;             // n
  std::vector<double> vertexGradient;    // 3n
  std::vector<double> cellGradient;      // 3m
  std::vector<int> boundary;             // n: 0 on M0 (r = 1), 1 on M1 (r = 0.5), -1 inside
  std::vector<std::array<std::int64_t, 3>> outerTriangles; // M0, outward
  std::vector<std::array<std::int64_t, 3>> innerTriangles; // M1
  std::int64_t numberOfPoints() const { return static_cast<std::int64_t>(field.size()); }
  std::int64_t numberOfTets() const { return static_cast<std::int64_t>(tets.size() / 4); }
};

inline double sphereShellField(double r)
{
  return (1.0 / r - 1.0) / (1.0 / 0.5 - 1.0);
}

/// Icosphere of the given subdivision level and radius, outward triangles.
inline void icosphere(int level, double radius, std::vector<double>& xyz, std::vector<std::array<std::int64_t, 3>>& tris)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t },
    { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<std::int64_t, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  auto normalize = [](std::array<double, 3> p) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{ p[0] / n, p[1] / n, p[2] / n };
  };
  for (auto& p : v)
  {
    p = normalize(p);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> mid;
    auto midpoint = [&](std::int64_t a, std::int64_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      std::array<double, 3> m = { (v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2 };
      v.push_back(normalize(m));
      const std::int64_t id = static_cast<std::int64_t>(v.size()) - 1;
      mid[key] = id;
      return id;
    };
    std::vector<std::array<std::int64_t, 3>> g;
    for (auto& tri : f)
    {
      const std::int64_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({ tri[0], a, c });
      g.push_back({ tri[1], b, a });
      g.push_back({ tri[2], c, b });
      g.push_back({ a, b, c });
    }
    f.swap(g);
  }
  xyz.clear();
  for (auto& p : v)
  {
    xyz.push_back(radius * p[0]);
    xyz.push_back(radius * p[1]);
    xyz.push_back(radius * p[2]);
  }
  tris = f;
}

/// The largest distance of a quad vertex (quadXyz, 3 each) from the plane of the surface
/// triangle that holds it (quadTriangle[v], an index into tris).
inline double offSurface(const std::vector<double>& xyz, const std::vector<std::array<std::int64_t, 3>>& tris,
  const std::vector<double>& quadXyz, const std::vector<std::int64_t>& quadTriangle)
{
  double worst = 0;
  for (std::size_t v = 0; v < quadTriangle.size(); ++v)
  {
    const auto& t = tris[quadTriangle[v]];
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double* p = &quadXyz[3 * v];
    worst = std::max(worst, std::fabs(((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]) / len));
  }
  return worst;
}

/// An ellipsoid 3 x 0.5 x 0.5 (an icosphere of the given level, stretched) bent around the z
/// axis through 240 degrees: its area centroid lies outside it, so a central projection onto
/// a sphere folds. Outward triangles.
inline void makeBentCapsule(int level, std::vector<double>& xyz, std::vector<std::array<std::int64_t, 3>>& tris)
{
  icosphere(level, 1.0, xyz, tris);
  const double pi = 3.14159265358979323846;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    const double angle = -xyz[i] * (2.0 * pi / 3.0); // keeps the orientation
    const double r = 1.5 + 0.5 * xyz[i + 1];
    xyz[i] = r * std::cos(angle);
    xyz[i + 1] = r * std::sin(angle);
    xyz[i + 2] *= 0.5;
  }
}

/// Tet-mesh the shell between an icosphere of radius 1 (level outerLevel) and one of radius
/// 0.5 (level innerLevel) with TetGen ("pq<quality>a<maxVolume>Y": boundary preserved, so
/// the surface points keep their ids: outer first, then inner). Returns false on failure.
inline bool makeSphereShell(int outerLevel, int innerLevel, double maxVolume, SphereShell& s,
  double quality = 1.5, std::string* why = nullptr)
{
  std::vector<double> xo, xi;
  icosphere(outerLevel, 1.0, xo, s.outerTriangles);
  icosphere(innerLevel, 0.5, xi, s.innerTriangles);
  const std::int64_t no = static_cast<std::int64_t>(xo.size() / 3);
  for (auto& t : s.innerTriangles)
  {
    for (auto& i : t)
    {
      i += no;
    }
    std::swap(t[1], t[2]); // M1 faces outward from the shell, i.e. towards the centre
  }
  std::vector<double> xyz = xo;
  xyz.insert(xyz.end(), xi.begin(), xi.end());
  std::vector<std::array<std::int64_t, 3>> all = s.outerTriangles;
  all.insert(all.end(), s.innerTriangles.begin(), s.innerTriangles.end());

  tetgenio in, out;
  hexshell::fillTetGenInput(in, xyz, all);
  in.numberofholes = 1;
  in.holelist = new REAL[3]{ 0, 0, 0 };
  char sw[64];
  std::snprintf(sw, sizeof(sw), "pq%ga%.10fYQ", quality, maxVolume);
  try
  {
    tetrahedralize(sw, &in, &out);
  }
  catch (int code)
  {
    if (why)
    {
      *why = "TetGen failed with code " + std::to_string(code);
    }
    return false;
  }
  const std::int64_t n = out.numberofpoints, m = out.numberoftetrahedra;
  if (n < in.numberofpoints || m <= 0)
  {
    if (why)
    {
      *why = "TetGen gave no tets";
    }
    return false;
  }
  s.points.assign(out.pointlist, out.pointlist + 3 * n);
  for (std::int64_t i = 0; i < 3 * static_cast<std::int64_t>(in.numberofpoints); ++i)
  {
    if (s.points[i] != xyz[i])
    {
      if (why)
      {
        *why = "TetGen moved an input point";
      }
      return false;
    }
  }
  s.tets.resize(4 * m);
  for (std::int64_t i = 0; i < 4 * m; ++i)
  {
    s.tets[i] = out.tetrahedronlist[i];
  }
  s.field.resize(n);
  s.boundary.assign(n, -1);
  for (std::int64_t i = 0; i < n; ++i)
  {
    const double* p = &s.points[3 * i];
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    s.field[i] = sphereShellField(r);
    if (i < no)
    {
      s.boundary[i] = 0;
      s.field[i] = 0.0;
    }
    else if (i < in.numberofpoints)
    {
      s.boundary[i] = 1;
      s.field[i] = 1.0;
    }
  }
  // P1 gradient per tet; positive orientation; volume-weighted vertex gradient.
  s.cellGradient.assign(3 * m, 0.0);
  s.vertexGradient.assign(3 * n, 0.0);
  std::vector<double> vsum(n, 0.0);
  for (std::int64_t t = 0; t < m; ++t)
  {
    std::int64_t* v = &s.tets[4 * t];
    double c[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        c[i][k] = s.points[3 * v[i + 1] + k] - s.points[3 * v[0] + k];
      }
    }
    auto cross = [](const double* a, const double* b, double* r) {
      r[0] = a[1] * b[2] - a[2] * b[1];
      r[1] = a[2] * b[0] - a[0] * b[2];
      r[2] = a[0] * b[1] - a[1] * b[0];
    };
    double g[3][3];
    cross(c[1], c[2], g[0]);
    cross(c[2], c[0], g[1]);
    cross(c[0], c[1], g[2]);
    double det = c[0][0] * g[0][0] + c[0][1] * g[0][1] + c[0][2] * g[0][2];
    if (det < 0)
    {
      std::swap(v[2], v[3]);
      --t; // recompute with the new orientation
      continue;
    }
    const double vol = det / 6.0;
    double df[3] = { s.field[v[1]] - s.field[v[0]], s.field[v[2]] - s.field[v[0]], s.field[v[3]] - s.field[v[0]] };
    double* cg = &s.cellGradient[3 * t];
    for (int k = 0; k < 3; ++k)
    {
      cg[k] = (df[0] * g[0][k] + df[1] * g[1][k] + df[2] * g[2][k]) / det;
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        s.vertexGradient[3 * v[i] + k] += vol * cg[k];
      }
      vsum[v[i]] += vol;
    }
  }
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      s.vertexGradient[3 * i + k] /= vsum[i];
    }
  }
  return true;
}

/// Angle in degrees between the directions of a and b (as seen from the origin).
inline double radialAngleDegrees(const double* a, const double* b)
{
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb);
  c = std::max(-1.0, std::min(1.0, c));
  // atan2 of |a x b| and a.b is accurate for small angles.
  const double x[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
  const double sn = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) / (na * nb);
  return std::atan2(sn, c) * 180.0 / 3.14159265358979323846;
}

/// Distance from p to the triangle (a, b, c).
inline double pointTriangleDistance(const double* p, const double* a, const double* b, const double* c)
{
  // Ericson, Real-Time Collision Detection, 5.1.5.
  auto sub = [](const double* u, const double* v, double* r) {
    r[0] = u[0] - v[0];
    r[1] = u[1] - v[1];
    r[2] = u[2] - v[2];
  };
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  double ab[3], ac[3], ap[3], bp[3], cp[3], q[3];
  sub(b, a, ab);
  sub(c, a, ac);
  sub(p, a, ap);
  auto at = [&](const double* o, const double* d1, double s1, const double* d2, double s2) {
    for (int k = 0; k < 3; ++k)
    {
      q[k] = o[k] + s1 * d1[k] + s2 * d2[k];
    }
    double d[3];
    sub(p, q, d);
    return std::sqrt(dot(d, d));
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
    return at(a, ab, 0, ac, 0);
  sub(p, b, bp);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
    return at(b, ab, 0, ac, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return at(a, ab, d1 / (d1 - d3), ac, 0);
  sub(p, c, cp);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
    return at(c, ab, 0, ac, 0);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return at(a, ab, 0, ac, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    double bc[3];
    sub(c, b, bc);
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(b, bc, w, ab, 0);
  }
  const double denom = 1.0 / (va + vb + vc);
  return at(a, ab, vb * denom, ac, vc * denom);
}
}

#endif
