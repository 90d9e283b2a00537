// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "quadmesh/SphereQuadMesh.h"

#include "polycube/Polycube.h"
#include "polycube/PolycubeSphere.h"
#include "quadmesh/QuadSmoothing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace hexshell
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
using Vec = std::array<double, 3>;

Vec at(const std::vector<double>& x, std::int64_t i)
{
  return { x[3 * i], x[3 * i + 1], x[3 * i + 2] };
}

double det(const Vec& a, const Vec& b, const Vec& c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

void normalizeInPlace(double* p)
{
  const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (r > 0)
  {
    p[0] /= r;
    p[1] /= r;
    p[2] /= r;
  }
}

// The triangles whose image on the sphere is folded or degenerate.
std::vector<std::int64_t> foldedTriangles(
  const std::vector<double>& sphere, const std::vector<Triangle>& tris)
{
  std::vector<std::int64_t> folded;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (!(det(at(sphere, tris[t][0]), at(sphere, tris[t][1]), at(sphere, tris[t][2])) > 0))
    {
      folded.push_back(static_cast<std::int64_t>(t));
    }
  }
  return folded;
}

// The area centroid of the surface.
Vec areaCentroid(const std::vector<double>& xyz, const std::vector<Triangle>& tris)
{
  Vec c{ 0, 0, 0 };
  double total = 0;
  for (const Triangle& t : tris)
  {
    const Vec a = at(xyz, t[0]), b = at(xyz, t[1]), d = at(xyz, t[2]);
    const Vec e1{ b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const Vec e2{ d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    const Vec n{ e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    total += area;
    for (int k = 0; k < 3; ++k)
    {
      c[k] += area * (a[k] + b[k] + d[k]) / 3.0;
    }
  }
  for (int k = 0; k < 3 && total > 0; ++k)
  {
    c[k] /= total;
  }
  return c;
}

// Moves the vertices of folded triangles (and, as rounds fail, their rings) to the mean
// direction of their neighbours, until no triangle folds or the rounds run out.
void relaxFolds(std::vector<double>& sphere, const std::vector<Triangle>& tris, std::int64_t nv)
{
  std::vector<std::vector<std::int64_t>> ring(nv);
  for (const Triangle& t : tris)
  {
    for (int i = 0; i < 3; ++i)
    {
      ring[t[i]].push_back(t[(i + 1) % 3]);
      ring[t[i]].push_back(t[(i + 2) % 3]);
    }
  }
  std::vector<char> active(nv, 0);
  for (int round = 0; round < 400; ++round)
  {
    const std::vector<std::int64_t> folded = foldedTriangles(sphere, tris);
    if (folded.empty())
    {
      return;
    }
    for (std::int64_t t : folded)
    {
      for (int i = 0; i < 3; ++i)
      {
        active[tris[t][i]] = 1;
      }
    }
    if (round % 20 == 19) // widen the relaxed region where it does not unfold
    {
      std::vector<char> grown = active;
      for (std::int64_t v = 0; v < nv; ++v)
      {
        for (std::int64_t w : ring[v])
        {
          grown[w] = grown[w] || active[v];
        }
      }
      active.swap(grown);
    }
    for (int sweep = 0; sweep < 10; ++sweep)
    {
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (!active[v] || ring[v].empty())
        {
          continue;
        }
        double m[3] = { 0, 0, 0 };
        for (std::int64_t w : ring[v])
        {
          for (int k = 0; k < 3; ++k)
          {
            m[k] += sphere[3 * w + k];
          }
        }
        normalizeInPlace(m);
        std::copy(m, m + 3, &sphere[3 * v]);
      }
    }
  }
}

// The cube-sphere's vertices (the points of the cube's surface lattice {0..n}^3, each once)
// and its quads, counter-clockwise seen from outside.
void cubeSphere(int n, std::vector<double>& sphere, std::vector<std::int64_t>& quads)
{
  std::map<std::array<int, 3>, std::int64_t> ids;
  auto vertex = [&](const std::array<int, 3>& ijk) -> std::int64_t
  {
    auto it = ids.find(ijk);
    if (it != ids.end())
    {
      return it->second;
    }
    const std::int64_t id = static_cast<std::int64_t>(ids.size());
    ids.emplace(ijk, id);
    double p[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = std::tan((2.0 * ijk[k] / n - 1.0) * Pi / 4.0);
    }
    normalizeInPlace(p);
    sphere.insert(sphere.end(), p, p + 3);
    return id;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          std::array<std::int64_t, 4> q;
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> ijk;
            ijk[axis] = side * n;
            ijk[u] = a + du[c];
            ijk[v] = b + dv[c];
            q[c] = vertex(ijk);
          }
          if (side == 0) // e_u x e_v = e_axis: the order faces outward on the + side
          {
            std::swap(q[1], q[3]);
          }
          quads.insert(quads.end(), q.begin(), q.end());
        }
      }
    }
  }
}
}

SphereMapResult mapToSphere(const std::vector<double>& xyz, const std::vector<Triangle>& tris)
{
  SphereMapResult r;
  const std::int64_t nv = static_cast<std::int64_t>(xyz.size() / 3);
  // The central projection, where it keeps every triangle's orientation.
  const Vec c = areaCentroid(xyz, tris);
  std::copy(c.begin(), c.end(), r.centre);
  r.sphere.resize(xyz.size());
  for (std::int64_t v = 0; v < nv; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      r.sphere[3 * v + k] = xyz[3 * v + k] - c[k];
    }
    normalizeInPlace(&r.sphere[3 * v]);
  }
  if (foldedTriangles(r.sphere, tris).empty())
  {
    return r;
  }
  // Elsewhere the flow to a sphere, projected onto it, its folds relaxed.
  r.method = SphereMapMethod::CurvatureFlow;
  PolycubeMesh mesh;
  const Result built = mesh.build(xyz, tris);
  if (!built.ok())
  {
    r.fail(Status::InvalidInput, built.message);
    return r;
  }
  flowSurfaceToSphere(mesh, r.sphere);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    normalizeInPlace(&r.sphere[3 * v]);
  }
  relaxFolds(r.sphere, tris, nv);
  const std::size_t folded = foldedTriangles(r.sphere, tris).size();
  if (folded)
  {
    r.fail(Status::InvalidInput,
      "no bijective map of the surface onto the sphere was found (" + std::to_string(folded) +
        " of " + std::to_string(tris.size()) +
        " triangles fold on the sphere after the curvature flow)");
  }
  return r;
}

SphereQuadResult sphereQuadMesh(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<double>& sphere, const SphereQuadParams& params)
{
  SphereQuadResult r;
  // Phase 1: the resolution from the surface's area and the target edge length.
  double area = 0, edges = 0;
  for (const Triangle& t : tris)
  {
    const Vec a = at(xyz, t[0]), b = at(xyz, t[1]), d = at(xyz, t[2]);
    const Vec e1{ b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const Vec e2{ d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    area += 0.5 * std::hypot(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0]);
    edges += std::hypot(e1[0], e1[1], e1[2]) + std::hypot(e2[0], e2[1], e2[2]) +
      std::hypot(d[0] - b[0], d[1] - b[1], d[2] - b[2]);
  }
  const double h = params.targetEdgeLength > 0 ? params.targetEdgeLength
                                               : edges / std::max<double>(1, 3.0 * tris.size());
  const double R = std::sqrt(area / (4.0 * Pi));
  const double n = h > 0 ? std::ceil(0.5 * Pi * R / h) : params.minimumResolution;
  r.resolution = static_cast<int>(std::min<double>(
    params.maximumResolution, std::max<double>(params.minimumResolution, n)));

  // Phase 2: the cube-sphere, each vertex carried to the surface.
  cubeSphere(r.resolution, r.sphere, r.quads);
  const std::int64_t nq = static_cast<std::int64_t>(r.sphere.size() / 3);
  const SphereMapLocator locator(xyz, tris, sphere);
  r.xyz.resize(3 * nq);
  r.triangle.resize(nq);
  for (std::int64_t v = 0; v < nq; ++v)
  {
    double w[3] = { 0, 0, 0 };
    const std::int64_t t = locator.locate(&r.sphere[3 * v], w);
    if (t < 0)
    {
      const double* p = &r.sphere[3 * v];
      r.fail(Status::InvalidInput,
        "the sphere map does not cover the sphere (no triangle holds the direction (" +
          std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
          "))");
      return r;
    }
    r.triangle[v] = t;
    locator.surfacePoint(t, w, &r.xyz[3 * v]);
  }
  return r;
}

SphereMapLocator::SphereMapLocator(
  const std::vector<double>& xyz, const std::vector<Triangle>& tris, const std::vector<double>& sphere)
  : xyz_(xyz)
  , tris_(tris)
  , sphere_(sphere)
{
  // Each triangle in the bins its bounding box meets, widened by its longest edge (which
  // covers the cap between a chord triangle and the sphere).
  g_ = std::max(4, std::min(128, static_cast<int>(std::sqrt(static_cast<double>(tris.size())))));
  bins_.resize(static_cast<std::size_t>(g_) * g_ * g_);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    double lo[3] = { 2, 2, 2 }, hi[3] = { -2, -2, -2 }, edge = 0;
    for (int i = 0; i < 3; ++i)
    {
      const Vec a = at(sphere, tris[t][i]), b = at(sphere, tris[t][(i + 1) % 3]);
      edge = std::max(edge, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], a[k]);
        hi[k] = std::max(hi[k], a[k]);
      }
    }
    int l[3], h[3];
    for (int k = 0; k < 3; ++k)
    {
      l[k] = cell(lo[k] - edge);
      h[k] = cell(hi[k] + edge);
    }
    for (int i = l[0]; i <= h[0]; ++i)
      for (int j = l[1]; j <= h[1]; ++j)
        for (int k = l[2]; k <= h[2]; ++k)
          bins_[index(i, j, k)].push_back(static_cast<std::int64_t>(t));
  }
  all_.resize(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i)
  {
    all_[i] = static_cast<std::int64_t>(i);
  }
}

int SphereMapLocator::cell(double x) const
{
  return std::min(g_ - 1, std::max(0, static_cast<int>((x + 1.0) * 0.5 * g_)));
}

std::size_t SphereMapLocator::index(int i, int j, int k) const
{
  return (static_cast<std::size_t>(i) * g_ + j) * g_ + k;
}

// The best of the candidates (the largest smallest weight), -1 where none holds p within
// `tolerance` (a smallest weight >= -tolerance).
std::int64_t SphereMapLocator::best(const double pp[3],
  const std::vector<std::int64_t>& candidates, double w[3], double tolerance) const
{
  const Vec p{ pp[0], pp[1], pp[2] };
  std::int64_t found = -1;
  double bestMin = -tolerance;
  for (std::int64_t t : candidates)
  {
    const Vec a = at(sphere_, tris_[t][0]), b = at(sphere_, tris_[t][1]),
              c = at(sphere_, tris_[t][2]);
    if (p[0] * (a[0] + b[0] + c[0]) + p[1] * (a[1] + b[1] + c[1]) + p[2] * (a[2] + b[2] + c[2]) <=
      0)
    {
      continue;
    }
    const double wa = det(p, b, c), wb = det(a, p, c), wc = det(a, b, p);
    const double sum = wa + wb + wc;
    if (!(sum > 0))
    {
      continue;
    }
    const double m = std::min({ wa, wb, wc }) / sum;
    if (m > bestMin)
    {
      bestMin = m;
      found = t;
      w[0] = wa / sum;
      w[1] = wb / sum;
      w[2] = wc / sum;
    }
  }
  return found;
}

std::int64_t SphereMapLocator::locate(const double p[3], double w[3]) const
{
  std::int64_t t = best(p, bins_[index(cell(p[0]), cell(p[1]), cell(p[2]))], w, 1e-9);
  t = t >= 0 ? t : best(p, all_, w, 1e-9);
  if (t < 0)
  {
    // Tiny images (a protrusion that the flow shrank) can leave rounding gaps between
    // neighbours: the nearest triangle within 1e-4 of its weights, clamped into it.
    t = best(p, all_, w, 1e-4);
    if (t >= 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        w[k] = std::max(0.0, w[k]);
      }
      const double sum = w[0] + w[1] + w[2];
      for (int k = 0; k < 3; ++k)
      {
        w[k] /= sum;
      }
    }
  }
  return t;
}

void SphereMapLocator::surfacePoint(std::int64_t t, const double w[3], double x[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    x[k] = w[0] * xyz_[3 * tris_[t][0] + k] + w[1] * xyz_[3 * tris_[t][1] + k] +
      w[2] * xyz_[3 * tris_[t][2] + k];
  }
}

void SphereMapLocator::spherePoint(std::int64_t t, const double w[3], double s[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    s[k] = w[0] * sphere_[3 * tris_[t][0] + k] + w[1] * sphere_[3 * tris_[t][1] + k] +
      w[2] * sphere_[3 * tris_[t][2] + k];
  }
  normalizeInPlace(s);
}

void SphereMapLocator::weights(std::int64_t t, const double x[3], double w[3]) const
{
  const Vec a = at(xyz_, tris_[t][0]), b = at(xyz_, tris_[t][1]), c = at(xyz_, tris_[t][2]);
  const Vec e1{ b[0] - a[0], b[1] - a[1], b[2] - a[2] }, e2{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const Vec d{ x[0] - a[0], x[1] - a[1], x[2] - a[2] };
  auto dot = [](const Vec& u, const Vec& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2);
  const double b1 = dot(d, e1), b2 = dot(d, e2), den = a11 * a22 - a12 * a12;
  double u = den > 0 ? (a22 * b1 - a12 * b2) / den : 0, v = den > 0 ? (a11 * b2 - a12 * b1) / den : 0;
  u = std::max(0.0, u);
  v = std::max(0.0, v);
  if (u + v > 1)
  {
    const double s = u + v;
    u /= s;
    v /= s;
  }
  w[0] = 1 - u - v;
  w[1] = u;
  w[2] = v;
}

double smoothQuadsOnSurface(const std::vector<double>& surfaceXyz,
  const std::vector<Triangle>& tris, const SphereMapLocator& locator,
  const std::vector<std::int64_t>& quads, int iterations, std::vector<double>& xyz,
  std::vector<std::int64_t>& triangle, std::vector<double>& domainOnSphere)
{
  PolycubeQuadResult res;
  res.points = xyz;
  res.vertexTriangle = triangle;
  res.quads.resize(quads.size() / 4);
  for (std::size_t q = 0; q < res.quads.size(); ++q)
  {
    res.quads[q] = { quads[4 * q], quads[4 * q + 1], quads[4 * q + 2], quads[4 * q + 3] };
  }
  res.quadChart.assign(res.quads.size(), 0);
  QuadSmoothingParams params;
  params.smoothingIterations = iterations;
  smoothQuadMesh(surfaceXyz, tris, res, params);
  xyz = res.points;
  triangle = res.vertexTriangle;
  domainOnSphere.resize(xyz.size());
  double worst = 1;
  for (std::size_t v = 0; v < triangle.size(); ++v)
  {
    double w[3];
    locator.weights(triangle[v], &xyz[3 * v], w);
    locator.spherePoint(triangle[v], w, &domainOnSphere[3 * v]);
  }
  for (const Quad& q : res.quads)
  {
    const double* p[4] = { &xyz[3 * q[0]], &xyz[3 * q[1]], &xyz[3 * q[2]], &xyz[3 * q[3]] };
    worst = std::min(worst, quadScaledJacobian(p));
  }
  return worst;
}
}
