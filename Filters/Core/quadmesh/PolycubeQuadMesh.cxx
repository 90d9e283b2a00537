// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "quadmesh/PolycubeQuadMesh.h"

#include "polycube/PolycubeBijection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace hexshell
{
namespace
{
const char* labelName(int label)
{
  static const char* names[6] = { "+X", "-X", "+Y", "-Y", "+Z", "-Z" };
  return label >= 0 && label < 6 ? names[label] : "?";
}

struct UnionFind
{
  std::vector<std::int64_t> parent;
  explicit UnionFind(std::int64_t n)
    : parent(static_cast<std::size_t>(n))
  {
    std::iota(parent.begin(), parent.end(), std::int64_t(0));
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
  void unite(std::int64_t a, std::int64_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

// A lattice point (or a lattice-square centre) found inside a triangle of a chart.
struct Hit
{
  std::int64_t chart;
  std::int64_t i, j; // s-lattice coordinates along the chart's first and second in-plane axes
  std::int64_t tri;
  double b[3];
  double minBary() const { return std::min({ b[0], b[1], b[2] }); }
};

bool keyLess(const Hit& a, const Hit& b)
{
  return std::tie(a.chart, a.i, a.j) < std::tie(b.chart, b.i, b.j);
}
bool keyEqual(const Hit& a, const Hit& b)
{
  return a.chart == b.chart && a.i == b.i && a.j == b.j;
}

inline double orient(const double* a, const double* b, const double* c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
}

double polycubeArea(const std::vector<double>& pc, const std::vector<Triangle>& tris)
{
  double area = 0;
  for (const Triangle& t : tris)
  {
    const double* a = &pc[3 * t[0]];
    const double* b = &pc[3 * t[1]];
    const double* c = &pc[3 * t[2]];
    const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return area;
}

SurfaceReport analyzeQuadSurface(const std::vector<double>& xyz, const std::vector<Quad>& quads)
{
  // Splitting every quad along the diagonal 0-2 adds one interior edge and one face per quad,
  // so V - E + F, the boundary, the manifoldness and the orientation are unchanged.
  std::vector<Triangle> tris;
  tris.reserve(2 * quads.size());
  for (const Quad& q : quads)
  {
    tris.push_back({ q[0], q[1], q[2] });
    tris.push_back({ q[0], q[2], q[3] });
  }
  return analyzeSurface(xyz, tris);
}

std::vector<int> quadValences(std::int64_t numberOfPoints, const std::vector<Quad>& quads)
{
  std::vector<int> valence(static_cast<std::size_t>(numberOfPoints), 0);
  for (const Quad& q : quads)
  {
    for (std::int64_t v : q)
    {
      if (v >= 0 && v < numberOfPoints)
      {
        ++valence[v];
      }
    }
  }
  return valence;
}

namespace
{
constexpr double baryEps = 1e-9, latticeEps = 1e-7;

// Records the failure `why` in res; returns false.
bool refuse(PolycubeQuadResult& res, const std::ostringstream& why,
  Status status = Status::InvalidInput)
{
  res.fail(status, why.str());
  return false;
}

// Phase 1: the input arrays agree in size, the labels are 0..5, u and s fit.
bool validateInput(const std::vector<double>& m0, const std::vector<double>& pc,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double u, double s,
  PolycubeQuadResult& res)
{
  const std::int64_t nPts = static_cast<std::int64_t>(pc.size() / 3);
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  std::ostringstream why;
  if (pc.size() % 3 || m0.size() != pc.size())
  {
    why << "the polycube coordinates (" << pc.size() / 3 << " points) and the surface points ("
        << m0.size() / 3 << ") differ in number: give PolycubeCoordinates for every point";
    return refuse(res, why);
  }
  if (nTris == 0 || labels.size() != tris.size())
  {
    why << "there are " << nTris << " triangles and " << labels.size()
        << " chart labels: give one ChartLabel per triangle";
    return refuse(res, why);
  }
  if (!(u > 0) || !std::isfinite(u))
  {
    why << "the polycube lattice spacing u = " << u << " is not positive";
    return refuse(res, why);
  }
  const double kReal = u / s;
  if (!(s > 0) || std::fabs(kReal - std::round(kReal)) > 1e-9 * kReal || std::round(kReal) < 1)
  {
    why << "the quad lattice spacing s = " << s << " does not divide u = " << u
        << " an integer number of times";
    return refuse(res, why);
  }
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    for (std::int64_t v : tris[t])
    {
      if (v < 0 || v >= nPts)
      {
        why << "triangle " << t << " refers to point " << v << " outside [0, " << nPts << ")";
        return refuse(res, why);
      }
    }
    if (labels[t] < 0 || labels[t] > 5)
    {
      why << "triangle " << t << " has ChartLabel " << labels[t]
          << ", outside 0..5 (+X, -X, +Y, -Y, +Z, -Z)";
      return refuse(res, why);
    }
  }
  for (double x : pc)
  {
    if (!std::isfinite(x))
    {
      why << "PolycubeCoordinates has a non-finite value";
      return refuse(res, why);
    }
  }
  return true;
}

// Two triangles that share the edge (a, b).
struct Adjacent
{
  std::int64_t a, b, t0, t1;
};

// The charts of P0: the edge-connected components of one label, with their planes.
struct Charts
{
  std::vector<Adjacent> adjacent;    ///< every edge of M0 with its two triangles
  std::vector<std::int64_t> triChart; ///< the chart of each triangle
  std::vector<int> label;            ///< the label of each chart
  std::vector<std::int64_t> plane;   ///< the plane's coordinate in units of s
};

// The edges of M0 with their two triangles; fails unless every edge has exactly two.
bool adjacentTriangles(const std::vector<Triangle>& tris, std::vector<Adjacent>& adjacent,
  PolycubeQuadResult& res)
{
  struct Edge
  {
    std::int64_t a, b, tri;
  };
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  std::vector<Edge> edges;
  edges.reserve(3 * tris.size());
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = tris[t][k], b = tris[t][(k + 1) % 3];
      edges.push_back({ std::min(a, b), std::max(a, b), t });
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const Edge& x, const Edge& y) { return std::tie(x.a, x.b, x.tri) < std::tie(y.a, y.b, y.tri); });
  adjacent.reserve(edges.size() / 2);
  for (std::size_t e = 0; e < edges.size();)
  {
    std::size_t f = e;
    while (f < edges.size() && edges[f].a == edges[e].a && edges[f].b == edges[e].b)
    {
      ++f;
    }
    if (f - e != 2)
    {
      std::ostringstream why;
      why << "edge (" << edges[e].a << ", " << edges[e].b << ") has " << (f - e)
          << " triangles; the surface must be closed and manifold (every edge in exactly two)";
      return refuse(res, why);
    }
    adjacent.push_back({ edges[e].a, edges[e].b, edges[e].tri, edges[e + 1].tri });
    e = f;
  }
  return true;
}

// The charts (union of equally labelled neighbours); fails where opposite labels touch.
bool labelCharts(const std::vector<int>& labels, Charts& charts, PolycubeQuadResult& res)
{
  const std::int64_t nTris = static_cast<std::int64_t>(labels.size());
  UnionFind chartsUf(nTris);
  for (const Adjacent& e : charts.adjacent)
  {
    if (labels[e.t0] == labels[e.t1])
    {
      chartsUf.unite(e.t0, e.t1);
    }
    else if (labels[e.t0] / 2 == labels[e.t1] / 2)
    {
      std::ostringstream why;
      why << "triangles " << e.t0 << " (" << labelName(labels[e.t0]) << ") and " << e.t1 << " ("
          << labelName(labels[e.t1])
          << ") share an edge but have opposite labels; a valid polycube never puts opposite "
             "charts side by side: fix the labeling";
      return refuse(res, why);
    }
  }
  charts.triChart.assign(static_cast<std::size_t>(nTris), -1);
  std::vector<std::int64_t> rootToChart(static_cast<std::size_t>(nTris), -1);
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    const std::int64_t r = chartsUf.find(t);
    if (rootToChart[r] < 0)
    {
      rootToChart[r] = static_cast<std::int64_t>(charts.label.size());
      charts.label.push_back(labels[t]);
    }
    charts.triChart[t] = rootToChart[r];
  }
  res.numberOfCharts = static_cast<int>(charts.label.size());
  return true;
}

// Each chart's plane: planar to tol and on the u-lattice.
bool chartPlanes(const std::vector<double>& pc, const std::vector<Triangle>& tris, double u,
  double tol, double s, Charts& charts, PolycubeQuadResult& res)
{
  const std::vector<int>& chartLabel = charts.label;
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  const std::int64_t nCharts = static_cast<std::int64_t>(chartLabel.size());
  std::vector<double> chartLo(nCharts, 1e300), chartHi(nCharts, -1e300);
  std::vector<std::int64_t> chartTris(nCharts, 0);
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    const std::int64_t c = charts.triChart[t];
    const int axis = chartLabel[c] / 2;
    ++chartTris[c];
    for (std::int64_t v : tris[t])
    {
      chartLo[c] = std::min(chartLo[c], pc[3 * v + axis]);
      chartHi[c] = std::max(chartHi[c], pc[3 * v + axis]);
    }
  }
  charts.plane.resize(nCharts);
  std::ostringstream why;
  for (std::int64_t c = 0; c < nCharts; ++c)
  {
    const char axisName = "XYZ"[chartLabel[c] / 2];
    if (chartHi[c] - chartLo[c] > tol)
    {
      why << "chart " << c << " (" << labelName(chartLabel[c]) << ", " << chartTris[c]
          << " triangles) is not planar: its " << axisName << " coordinates on P0 span ["
          << chartLo[c] << ", " << chartHi[c] << "], more than the tolerance " << tol
          << "; give a valid polycube map (every chart planar and axis-aligned)";
      return refuse(res, why);
    }
    const double mid = 0.5 * (chartLo[c] + chartHi[c]);
    if (std::fabs(mid / u - std::round(mid / u)) * u > tol)
    {
      why << "chart " << c << " (" << labelName(chartLabel[c]) << ") lies on the plane "
          << axisName << " = " << mid << ", not a multiple of the lattice spacing u = " << u
          << "; the polycube's chart positions must be quantized to the lattice";
      return refuse(res, why);
    }
    charts.plane[c] = static_cast<std::int64_t>(std::llround(mid / s));
  }
  return true;
}

// Each triangle of P0 positive around its label's outward axis (h is a bijection).
bool checkOrientation(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, PolycubeQuadResult& res)
{
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  std::int64_t flipped = 0, firstFlipped = -1;
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    const int label = labels[t], axis = label / 2;
    const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    double q[3][2];
    for (int k = 0; k < 3; ++k)
    {
      q[k][0] = pc[3 * tris[t][k] + ua];
      q[k][1] = pc[3 * tris[t][k] + va];
    }
    const double a2 = orient(q[0], q[1], q[2]) * (label % 2 ? -1.0 : 1.0);
    if (!(a2 > 0))
    {
      if (firstFlipped < 0)
      {
        firstFlipped = t;
      }
      ++flipped;
    }
  }
  if (flipped)
  {
    std::ostringstream why;
    why << flipped << " triangles of P0 (the first: " << firstFlipped
        << ") are flipped or degenerate in their chart's plane, so h is not a bijection; give "
           "a valid polycube map";
    return refuse(res, why);
  }
  return true;
}

// No chart overlaps itself in its plane (polycube/PolycubeBijection.h: the check the polycube
// step makes too), so h is a bijection on each chart.
bool checkSelfOverlap(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, double tol, const Charts& charts, PolycubeQuadResult& res)
{
  for (const auto& o : planeOverlaps(pc, tris, labels, tol))
  {
    const std::int64_t c = charts.triChart[o[0]];
    if (c == charts.triChart[o[1]])
    {
      std::ostringstream why;
      why << "chart " << c << " (" << labelName(charts.label[c])
          << ") overlaps itself in its plane (its triangles " << o[0] << " and " << o[1]
          << " overlap): h is not a bijection";
      return refuse(res, why);
    }
  }
  return true;
}

// Phase 2: edges, charts (edge-connected components of one label), chart planes, orientation.
bool buildCharts(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, double u, double tol, double s, Charts& charts,
  PolycubeQuadResult& res)
{
  return adjacentTriangles(tris, charts.adjacent, res) && labelCharts(labels, charts, res) &&
    chartPlanes(pc, tris, u, tol, s, charts, res) && checkOrientation(pc, tris, labels, res) &&
    checkSelfOverlap(pc, tris, labels, tol, charts, res);
}

// The lattice points (centres: lattice-square centres) of triangle t in its chart's plane, with
// their barycentric coordinates, passed to emit.
template <typename Emit>
void rasterTriangle(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const Charts& charts, double s, std::int64_t t, bool centres, const Emit& emit)
{
  const std::int64_t c = charts.triChart[t];
  const int axis = charts.label[c] / 2;
  const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
  double q[3][2];
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (int k = 0; k < 3; ++k)
  {
    q[k][0] = pc[3 * tris[t][k] + ua] / s;
    q[k][1] = pc[3 * tris[t][k] + va] / s;
    for (int d = 0; d < 2; ++d)
    {
      lo[d] = std::min(lo[d], q[k][d]);
      hi[d] = std::max(hi[d], q[k][d]);
    }
  }
  const double off = centres ? 0.5 : 0.0;
  const double area = orient(q[0], q[1], q[2]);
  const std::int64_t i0 = static_cast<std::int64_t>(std::ceil(lo[0] - off - latticeEps));
  const std::int64_t i1 = static_cast<std::int64_t>(std::floor(hi[0] - off + latticeEps));
  const std::int64_t j0 = static_cast<std::int64_t>(std::ceil(lo[1] - off - latticeEps));
  const std::int64_t j1 = static_cast<std::int64_t>(std::floor(hi[1] - off + latticeEps));
  for (std::int64_t i = i0; i <= i1; ++i)
  {
    for (std::int64_t j = j0; j <= j1; ++j)
    {
      const double p[2] = { double(i) + off, double(j) + off };
      Hit h{ c, i, j, t, { orient(p, q[1], q[2]) / area, orient(q[0], p, q[2]) / area, 0 } };
      h.b[2] = 1.0 - h.b[0] - h.b[1];
      if (h.minBary() >= -baryEps)
      {
        emit(h);
      }
    }
  }
}

// Phase 3: point location by rasterisation, in two passes (count, fill) over the triangles, so
// that each pass is a thread-safe parallel loop.
void rasterise(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const Charts& charts, double s, const ParallelFor& parallelFor, std::vector<Hit>& vHits,
  std::vector<Hit>& cHits)
{
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  auto raster = [&](std::int64_t t, bool centres, auto&& emit)
  { rasterTriangle(pc, tris, charts, s, t, centres, emit); };
  std::vector<std::int64_t> vOffset(nTris + 1, 0), cOffset(nTris + 1, 0);
  runParallel(parallelFor, nTris, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      std::int64_t nv = 0, nc = 0;
      raster(t, false, [&](const Hit&) { ++nv; });
      raster(t, true, [&](const Hit&) { ++nc; });
      vOffset[t + 1] = nv;
      cOffset[t + 1] = nc;
    }
  });
  std::partial_sum(vOffset.begin(), vOffset.end(), vOffset.begin());
  std::partial_sum(cOffset.begin(), cOffset.end(), cOffset.begin());
  vHits.resize(static_cast<std::size_t>(vOffset[nTris]));
  cHits.resize(static_cast<std::size_t>(cOffset[nTris]));
  runParallel(parallelFor, nTris, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      std::int64_t nv = vOffset[t], nc = cOffset[t];
      raster(t, false, [&](const Hit& h) { vHits[nv++] = h; });
      raster(t, true, [&](const Hit& h) { cHits[nc++] = h; });
    }
  });
}

// Phases 5-8, defined after polycubeQuadMesh.
template <typename Lookup>
bool glueCharts(const std::vector<double>& pc, const Charts& charts, double s,
  const Lookup& lookup, UnionFind& vertexUf, PolycubeQuadResult& res);
template <typename Lookup>
bool latticeQuads(std::vector<Hit>& cHits, const Charts& charts, const Lookup& lookup,
  UnionFind& vertexUf, std::vector<std::int64_t>& rootOut, std::int64_t& nOut,
  PolycubeQuadResult& res);
void mapToSurface(const std::vector<double>& m0, const std::vector<Triangle>& tris,
  const Charts& charts, const std::vector<Hit>& slots, UnionFind& vertexUf,
  const std::vector<std::int64_t>& rootOut, std::int64_t nOut, double s, PolycubeQuadResult& res);
bool checkLatticeQuads(const std::vector<double>& m0, const std::vector<double>& pc,
  const std::vector<Triangle>& tris, std::int64_t nOut, PolycubeQuadResult& res);
}

PolycubeQuadResult polycubeQuadMesh(const std::vector<double>& m0, const std::vector<double>& pc,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double u,
  const PolycubeQuadParams& params)
{
  PolycubeQuadResult res;
  auto progress = [&](double f) {
    if (params.progress)
    {
      params.progress(f);
    }
  };
  const double s = params.latticeSpacing;
  std::ostringstream why;

  // Phases 1-3: the input, the charts and their planes, the lattice points in the triangles.
  Charts charts;
  if (!validateInput(m0, pc, tris, labels, u, s, res) ||
    !buildCharts(pc, tris, labels, u, params.tolerance * u, s, charts, res))
  {
    return res;
  }
  const std::vector<int>& chartLabel = charts.label;
  progress(0.15);
  std::vector<Hit> vHits, cHits;
  rasterise(pc, tris, charts, s, params.parallelFor, vHits, cHits);
  progress(0.5);

  // Phase 4: one slot per (chart, i, j), keeping the most interior hit (no chart overlaps
  // itself: checked in phase 2).
  std::sort(vHits.begin(), vHits.end(), [](const Hit& a, const Hit& b) {
    if (!keyEqual(a, b))
    {
      return keyLess(a, b);
    }
    return a.minBary() > b.minBary();
  });
  std::vector<Hit> slots;
  for (std::size_t h = 0; h < vHits.size();)
  {
    std::size_t g = h;
    while (g < vHits.size() && keyEqual(vHits[g], vHits[h]))
    {
      ++g;
    }
    slots.push_back(vHits[h]);
    h = g;
  }
  vHits.clear();
  vHits.shrink_to_fit();
  auto lookup = [&](std::int64_t chart, std::int64_t i, std::int64_t j) -> std::int64_t {
    const Hit key{ chart, i, j, 0, { 0, 0, 0 } };
    auto it = std::lower_bound(slots.begin(), slots.end(), key, keyLess);
    return it != slots.end() && keyEqual(*it, key) ? static_cast<std::int64_t>(it - slots.begin()) : -1;
  };

  // Phases 5-8: the glued lattice points, the quads, their vertices on M0, the check.
  UnionFind vertexUf(static_cast<std::int64_t>(slots.size()));
  if (!glueCharts(pc, charts, s, lookup, vertexUf, res))
  {
    return res;
  }
  progress(0.6);
  std::vector<std::int64_t> rootOut(slots.size(), -1);
  std::int64_t nOut = 0;
  if (!latticeQuads(cHits, charts, lookup, vertexUf, rootOut, nOut, res))
  {
    return res;
  }
  progress(0.7);
  mapToSurface(m0, tris, charts, slots, vertexUf, rootOut, nOut, s, res);
  progress(0.8);
  if (!checkLatticeQuads(m0, pc, tris, nOut, res))
  {
    return res;
  }
  progress(1.0);
  return res;
}

namespace
{
// Phase 5: glue the charts' copies of boundary lattice points along the P0 edges that two
// charts share (topology, not coordinates).
template <typename Lookup>
bool glueCharts(const std::vector<double>& pc, const Charts& charts, double s,
  const Lookup& lookup, UnionFind& vertexUf, PolycubeQuadResult& res)
{
  const std::vector<int>& chartLabel = charts.label;
  for (const Adjacent& e : charts.adjacent)
  {
    const std::int64_t cA = charts.triChart[e.t0], cB = charts.triChart[e.t1];
    if (cA == cB)
    {
      continue;
    }
    const int aA = chartLabel[cA] / 2, aB = chartLabel[cB] / 2, w = 3 - aA - aB;
    const double pa = pc[3 * e.a + w] / s, pb = pc[3 * e.b + w] / s;
    const std::int64_t k0 = static_cast<std::int64_t>(std::ceil(std::min(pa, pb) - latticeEps));
    const std::int64_t k1 = static_cast<std::int64_t>(std::floor(std::max(pa, pb) + latticeEps));
    for (std::int64_t k = k0; k <= k1; ++k)
    {
      std::int64_t I[3];
      I[aA] = charts.plane[cA];
      I[aB] = charts.plane[cB];
      I[w] = k;
      const std::int64_t sA = lookup(cA, I[(aA + 1) % 3], I[(aA + 2) % 3]);
      const std::int64_t sB = lookup(cB, I[(aB + 1) % 3], I[(aB + 2) % 3]);
      if (sA < 0 || sB < 0)
      {
        std::ostringstream why;
        why << "the lattice point (" << I[0] * s << ", " << I[1] * s << ", " << I[2] * s
            << ") on the P0 edge (" << e.a << ", " << e.b << ") between charts " << cA << " ("
            << labelName(chartLabel[cA]) << ") and " << cB << " (" << labelName(chartLabel[cB])
            << ") was not found inside chart " << (sA < 0 ? cA : cB)
            << ": the chart boundary is not on the lattice";
        return refuse(res, why);
      }
      vertexUf.unite(sA, sB);
    }
  }
  return true;
}

// Phase 6: the lattice squares whose centre lies in a chart are the quads, wound
// counter-clockwise around the label's outward axis; rootOut numbers the glued lattice points
// that are quad corners (nOut of them). Fails where a lattice point is a corner of no quad.
template <typename Lookup>
bool latticeQuads(std::vector<Hit>& cHits, const Charts& charts, const Lookup& lookup,
  UnionFind& vertexUf, std::vector<std::int64_t>& rootOut, std::int64_t& nOut,
  PolycubeQuadResult& res)
{
  std::sort(cHits.begin(), cHits.end(), keyLess);
  cHits.erase(std::unique(cHits.begin(), cHits.end(), keyEqual), cHits.end());
  const std::int64_t nSlots = static_cast<std::int64_t>(rootOut.size());
  nOut = 0;
  res.quads.reserve(cHits.size());
  res.quadLabel.reserve(cHits.size());
  res.quadChart.reserve(cHits.size());
  std::ostringstream why;
  for (const Hit& sq : cHits)
  {
    const int label = charts.label[sq.chart];
    static const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
    Quad q;
    for (int k = 0; k < 4; ++k)
    {
      // (u, v, axis) is right-handed: counter-clockwise in (i, j) faces +axis; reverse for -axis.
      const int kk = label % 2 ? (4 - k) % 4 : k;
      const std::int64_t slot = lookup(sq.chart, sq.i + di[kk], sq.j + dj[kk]);
      if (slot < 0)
      {
        why << "a corner of the lattice square (" << sq.i << ", " << sq.j << ") of chart "
            << sq.chart << " (" << labelName(label)
            << ") is not inside the chart: the chart boundary is not on the lattice";
        return refuse(res, why);
      }
      const std::int64_t r = vertexUf.find(slot);
      if (rootOut[r] < 0)
      {
        rootOut[r] = nOut++;
      }
      q[k] = rootOut[r];
    }
    res.quads.push_back(q);
    res.quadLabel.push_back(label);
    res.quadChart.push_back(sq.chart);
  }
  std::int64_t unused = 0;
  for (std::int64_t sl = 0; sl < nSlots; ++sl)
  {
    if (rootOut[vertexUf.find(sl)] < 0)
    {
      ++unused;
    }
  }
  if (unused)
  {
    why << unused << " lattice points of P0 are a corner of no lattice square (a chart thinner "
        << "than the lattice spacing, or a chart boundary off the lattice)";
    return refuse(res, why);
  }
  return true;
}

// Phase 7: vertices back to M0 through h^-1 (same barycentric combination of M0's corners).
void mapToSurface(const std::vector<double>& m0, const std::vector<Triangle>& tris,
  const Charts& charts, const std::vector<Hit>& slots, UnionFind& vertexUf,
  const std::vector<std::int64_t>& rootOut, std::int64_t nOut, double s, PolycubeQuadResult& res)
{
  const std::int64_t nSlots = static_cast<std::int64_t>(slots.size());
  res.points.assign(3 * nOut, 0.0);
  res.polycube.assign(3 * nOut, 0.0);
  res.vertexTriangle.assign(nOut, -1);
  res.vertexCharts.assign(nOut, 0);
  for (std::int64_t sl = 0; sl < nSlots; ++sl)
  {
    const std::int64_t r = vertexUf.find(sl);
    const std::int64_t o = rootOut[r];
    ++res.vertexCharts[o];
    if (r != sl)
    {
      continue;
    }
    const Hit& h = slots[sl];
    const Triangle& t = tris[h.tri];
    for (int d = 0; d < 3; ++d)
    {
      res.points[3 * o + d] =
        h.b[0] * m0[3 * t[0] + d] + h.b[1] * m0[3 * t[1] + d] + h.b[2] * m0[3 * t[2] + d];
    }
    const int axis = charts.label[h.chart] / 2;
    res.polycube[3 * o + axis] = double(charts.plane[h.chart]) * s;
    res.polycube[3 * o + (axis + 1) % 3] = double(h.i) * s;
    res.polycube[3 * o + (axis + 2) % 3] = double(h.j) * s;
    res.vertexTriangle[o] = h.tri;
  }
}

// Phase 8: check the quad surface against M0's topology; count corners and irregular vertices.
bool checkLatticeQuads(const std::vector<double>& m0, const std::vector<double>& pc,
  const std::vector<Triangle>& tris, std::int64_t nOut, PolycubeQuadResult& res)
{
  const SurfaceReport qr = analyzeQuadSurface(res.points, res.quads);
  const SurfaceReport mr = analyzeSurface(m0, tris);
  res.eulerCharacteristic = qr.eulerCharacteristic;
  std::ostringstream why;
  if (qr.boundaryEdges || qr.nonManifoldEdges || qr.nonManifoldVertices || qr.orientationConflicts)
  {
    why << "the lattice quads do not form a closed, manifold, oriented surface ("
        << qr.boundaryEdges << " boundary edges, " << qr.nonManifoldEdges
        << " non-manifold edges, " << qr.nonManifoldVertices << " pinched vertices, "
        << qr.orientationConflicts
        << " orientation conflicts): P0 touches itself at lattice points or its charts are "
           "inconsistent";
    return refuse(res, why, Status::Failed);
  }
  if (qr.eulerCharacteristic != mr.eulerCharacteristic || qr.components != mr.components)
  {
    why << "the quad mesh has Euler characteristic " << qr.eulerCharacteristic << " and "
        << qr.components << " components, the surface " << mr.eulerCharacteristic << " and "
        << mr.components << ": P0 is not a valid polycube of M0";
    return refuse(res, why, Status::Failed);
  }
  const std::vector<int> valence = quadValences(nOut, res.quads);
  for (std::int64_t v = 0; v < nOut; ++v)
  {
    const bool corner = res.vertexCharts[v] >= 3;
    res.numberOfCorners += corner ? 1 : 0;
    if (valence[v] != 4)
    {
      ++res.irregularVertices;
      res.irregularNonCorners += corner ? 0 : 1;
    }
  }
  res.polycubeArea = polycubeArea(pc, tris);
  return true;
}
}
}
