// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "quadmesh/PolycubeQuadMesh.h"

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

void runParallel(const ParallelFor& pf, std::int64_t n,
  const std::function<void(std::int64_t, std::int64_t)>& body)
{
  if (n <= 0)
  {
    return;
  }
  if (pf)
  {
    pf(n, body);
  }
  else
  {
    body(0, n);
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
  const std::int64_t nPts = static_cast<std::int64_t>(pc.size() / 3);
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size());
  const double s = params.latticeSpacing;
  std::ostringstream why;

  // Phase 1: validate the input arrays.
  if (pc.size() % 3 || m0.size() != pc.size())
  {
    why << "the polycube coordinates (" << pc.size() / 3 << " points) and the surface points ("
        << m0.size() / 3 << ") differ in number: give PolycubeCoordinates for every point";
    res.fail(Status::InvalidInput, why.str());
    return res;
  }
  if (nTris == 0 || labels.size() != tris.size())
  {
    why << "there are " << nTris << " triangles and " << labels.size()
        << " chart labels: give one ChartLabel per triangle";
    res.fail(Status::InvalidInput, why.str());
    return res;
  }
  if (!(u > 0) || !std::isfinite(u))
  {
    why << "the polycube lattice spacing u = " << u << " is not positive";
    res.fail(Status::InvalidInput, why.str());
    return res;
  }
  const double kReal = u / s;
  if (!(s > 0) || std::fabs(kReal - std::round(kReal)) > 1e-9 * kReal || std::round(kReal) < 1)
  {
    why << "the quad lattice spacing s = " << s << " does not divide u = " << u
        << " an integer number of times";
    res.fail(Status::InvalidInput, why.str());
    return res;
  }
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    for (std::int64_t v : tris[t])
    {
      if (v < 0 || v >= nPts)
      {
        why << "triangle " << t << " refers to point " << v << " outside [0, " << nPts << ")";
        res.fail(Status::InvalidInput, why.str());
        return res;
      }
    }
    if (labels[t] < 0 || labels[t] > 5)
    {
      why << "triangle " << t << " has ChartLabel " << labels[t]
          << ", outside 0..5 (+X, -X, +Y, -Y, +Z, -Z)";
      res.fail(Status::InvalidInput, why.str());
      return res;
    }
  }
  for (double x : pc)
  {
    if (!std::isfinite(x))
    {
      res.fail(Status::InvalidInput, "PolycubeCoordinates has a non-finite value");
      return res;
    }
  }

  // Phase 2: edges, charts (edge-connected components of one label), chart planes.
  struct Edge
  {
    std::int64_t a, b, tri;
  };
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
  struct Adjacent
  {
    std::int64_t a, b, t0, t1;
  };
  std::vector<Adjacent> adjacent;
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
      why << "edge (" << edges[e].a << ", " << edges[e].b << ") has " << (f - e)
          << " triangles; the surface must be closed and manifold (every edge in exactly two)";
      res.fail(Status::InvalidInput, why.str());
      return res;
    }
    adjacent.push_back({ edges[e].a, edges[e].b, edges[e].tri, edges[e + 1].tri });
    e = f;
  }
  UnionFind chartsUf(nTris);
  for (const Adjacent& e : adjacent)
  {
    if (labels[e.t0] == labels[e.t1])
    {
      chartsUf.unite(e.t0, e.t1);
    }
    else if (labels[e.t0] / 2 == labels[e.t1] / 2)
    {
      why << "triangles " << e.t0 << " (" << labelName(labels[e.t0]) << ") and " << e.t1 << " ("
          << labelName(labels[e.t1])
          << ") share an edge but have opposite labels; a valid polycube never puts opposite "
             "charts side by side: fix the labeling";
      res.fail(Status::InvalidInput, why.str());
      return res;
    }
  }
  std::vector<std::int64_t> triChart(static_cast<std::size_t>(nTris), -1);
  std::vector<std::int64_t> rootToChart(static_cast<std::size_t>(nTris), -1);
  std::vector<int> chartLabel;
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    const std::int64_t r = chartsUf.find(t);
    if (rootToChart[r] < 0)
    {
      rootToChart[r] = static_cast<std::int64_t>(chartLabel.size());
      chartLabel.push_back(labels[t]);
    }
    triChart[t] = rootToChart[r];
  }
  const std::int64_t nCharts = static_cast<std::int64_t>(chartLabel.size());
  res.numberOfCharts = static_cast<int>(nCharts);
  const double tol = params.tolerance * u;
  std::vector<double> chartLo(nCharts, 1e300), chartHi(nCharts, -1e300);
  std::vector<std::int64_t> chartTris(nCharts, 0);
  for (std::int64_t t = 0; t < nTris; ++t)
  {
    const std::int64_t c = triChart[t];
    const int axis = chartLabel[c] / 2;
    ++chartTris[c];
    for (std::int64_t v : tris[t])
    {
      chartLo[c] = std::min(chartLo[c], pc[3 * v + axis]);
      chartHi[c] = std::max(chartHi[c], pc[3 * v + axis]);
    }
  }
  std::vector<std::int64_t> chartPlane(nCharts); // the plane's coordinate in units of s
  for (std::int64_t c = 0; c < nCharts; ++c)
  {
    const char axisName = "XYZ"[chartLabel[c] / 2];
    if (chartHi[c] - chartLo[c] > tol)
    {
      why << "chart " << c << " (" << labelName(chartLabel[c]) << ", " << chartTris[c]
          << " triangles) is not planar: its " << axisName << " coordinates on P0 span ["
          << chartLo[c] << ", " << chartHi[c] << "], more than the tolerance " << tol
          << "; give a valid polycube map (every chart planar and axis-aligned)";
      res.fail(Status::InvalidInput, why.str());
      return res;
    }
    const double mid = 0.5 * (chartLo[c] + chartHi[c]);
    if (std::fabs(mid / u - std::round(mid / u)) * u > tol)
    {
      why << "chart " << c << " (" << labelName(chartLabel[c]) << ") lies on the plane "
          << axisName << " = " << mid << ", not a multiple of the lattice spacing u = " << u
          << "; the polycube's chart positions must be quantized to the lattice";
      res.fail(Status::InvalidInput, why.str());
      return res;
    }
    chartPlane[c] = static_cast<std::int64_t>(std::llround(mid / s));
  }
  // Orientation: each triangle positive around its label's outward axis.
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
    why << flipped << " triangles of P0 (the first: " << firstFlipped
        << ") are flipped or degenerate in their chart's plane, so h is not a bijection; give "
           "a valid polycube map";
    res.fail(Status::InvalidInput, why.str());
    return res;
  }
  progress(0.15);

  // Phase 3: point location by rasterisation, in two passes (count, fill) over the triangles.
  const double baryEps = 1e-9, latticeEps = 1e-7;
  auto raster = [&](std::int64_t t, bool centres, auto&& emit) {
    const std::int64_t c = triChart[t];
    const int axis = chartLabel[c] / 2;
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
  };
  std::vector<std::int64_t> vOffset(nTris + 1, 0), cOffset(nTris + 1, 0);
  runParallel(params.parallelFor, nTris, [&](std::int64_t b, std::int64_t e) {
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
  std::vector<Hit> vHits(static_cast<std::size_t>(vOffset[nTris]));
  std::vector<Hit> cHits(static_cast<std::size_t>(cOffset[nTris]));
  runParallel(params.parallelFor, nTris, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      std::int64_t nv = vOffset[t], nc = cOffset[t];
      raster(t, false, [&](const Hit& h) { vHits[nv++] = h; });
      raster(t, true, [&](const Hit& h) { cHits[nc++] = h; });
    }
  });
  progress(0.5);

  // Phase 4: one slot per (chart, i, j), keeping the most interior hit; a lattice point deep
  // inside two triangles of one chart means the chart overlaps itself in its plane.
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
    int deep = 0;
    while (g < vHits.size() && keyEqual(vHits[g], vHits[h]))
    {
      deep += vHits[g].minBary() > 1e-6 ? 1 : 0;
      ++g;
    }
    if (deep > 1)
    {
      why << "chart " << vHits[h].chart << " (" << labelName(chartLabel[vHits[h].chart])
          << ") overlaps itself in its plane (lattice point (" << vHits[h].i << ", " << vHits[h].j
          << ") lies inside two of its triangles): h is not a bijection";
      res.fail(Status::InvalidInput, why.str());
      return res;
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

  // Phase 5: glue the charts' copies of boundary lattice points along the P0 edges that two
  // charts share (topology, not coordinates).
  UnionFind vertexUf(static_cast<std::int64_t>(slots.size()));
  for (const Adjacent& e : adjacent)
  {
    const std::int64_t cA = triChart[e.t0], cB = triChart[e.t1];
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
      I[aA] = chartPlane[cA];
      I[aB] = chartPlane[cB];
      I[w] = k;
      const std::int64_t sA = lookup(cA, I[(aA + 1) % 3], I[(aA + 2) % 3]);
      const std::int64_t sB = lookup(cB, I[(aB + 1) % 3], I[(aB + 2) % 3]);
      if (sA < 0 || sB < 0)
      {
        why << "the lattice point (" << I[0] * s << ", " << I[1] * s << ", " << I[2] * s
            << ") on the P0 edge (" << e.a << ", " << e.b << ") between charts " << cA << " ("
            << labelName(chartLabel[cA]) << ") and " << cB << " (" << labelName(chartLabel[cB])
            << ") was not found inside chart " << (sA < 0 ? cA : cB)
            << ": the chart boundary is not on the lattice";
        res.fail(Status::InvalidInput, why.str());
        return res;
      }
      vertexUf.unite(sA, sB);
    }
  }
  progress(0.6);

  // Phase 6: the lattice squares whose centre lies in a chart are the quads.
  std::sort(cHits.begin(), cHits.end(), keyLess);
  cHits.erase(std::unique(cHits.begin(), cHits.end(), keyEqual), cHits.end());
  const std::int64_t nSlots = static_cast<std::int64_t>(slots.size());
  std::vector<std::int64_t> outIndex(nSlots, -1);
  std::vector<std::int64_t> rootOut(nSlots, -1);
  std::int64_t nOut = 0;
  res.quads.reserve(cHits.size());
  res.quadLabel.reserve(cHits.size());
  res.quadChart.reserve(cHits.size());
  for (const Hit& sq : cHits)
  {
    const int label = chartLabel[sq.chart];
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
        res.fail(Status::InvalidInput, why.str());
        return res;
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
    res.fail(Status::InvalidInput, why.str());
    return res;
  }
  progress(0.7);

  // Phase 7: vertices back to M0 through h^-1 (same barycentric combination of M0's corners).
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
    const int axis = chartLabel[h.chart] / 2;
    res.polycube[3 * o + axis] = double(chartPlane[h.chart]) * s;
    res.polycube[3 * o + (axis + 1) % 3] = double(h.i) * s;
    res.polycube[3 * o + (axis + 2) % 3] = double(h.j) * s;
    res.vertexTriangle[o] = h.tri;
  }
  progress(0.8);

  // Phase 8: check the quad surface against M0's topology.
  const SurfaceReport qr = analyzeQuadSurface(res.points, res.quads);
  const SurfaceReport mr = analyzeSurface(m0, tris);
  res.eulerCharacteristic = qr.eulerCharacteristic;
  if (qr.boundaryEdges || qr.nonManifoldEdges || qr.nonManifoldVertices || qr.orientationConflicts)
  {
    why << "the lattice quads do not form a closed, manifold, oriented surface ("
        << qr.boundaryEdges << " boundary edges, " << qr.nonManifoldEdges
        << " non-manifold edges, " << qr.nonManifoldVertices << " pinched vertices, "
        << qr.orientationConflicts
        << " orientation conflicts): P0 touches itself at lattice points or its charts are "
           "inconsistent";
    res.fail(Status::Failed, why.str());
    return res;
  }
  if (qr.eulerCharacteristic != mr.eulerCharacteristic || qr.components != mr.components)
  {
    why << "the quad mesh has Euler characteristic " << qr.eulerCharacteristic << " and "
        << qr.components << " components, the surface " << mr.eulerCharacteristic << " and "
        << mr.components << ": P0 is not a valid polycube of M0";
    res.fail(Status::Failed, why.str());
    return res;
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
  progress(1.0);
  return res;
}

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
  auto x = [&m0](std::int64_t v) { return &m0[3 * v]; };
  auto cross = [](const double* u, const double* w, double* o)
  {
    o[0] = u[1] * w[2] - u[2] * w[1];
    o[1] = u[2] * w[0] - u[0] * w[2];
    o[2] = u[0] * w[1] - u[1] * w[0];
  };
  auto dot = [](const double* u, const double* w)
  { return u[0] * w[0] + u[1] * w[1] + u[2] * w[2]; };
  auto unitNormal = [&](const Triangle& t, double* n)
  {
    double e1[3], e2[3];
    for (int d = 0; d < 3; ++d)
    {
      e1[d] = x(t[1])[d] - x(t[0])[d];
      e2[d] = x(t[2])[d] - x(t[0])[d];
    }
    cross(e1, e2, n);
    const double l = std::sqrt(dot(n, n));
    for (int d = 0; d < 3; ++d)
    {
      n[d] = l > 0 ? n[d] / l : 0;
    }
    return l > 0;
  };

  // Phase 1: pair triangles into quads (a, b, c, d) across their shared edge (c, a), greedily,
  // best quad first: the quad's worst corner scaled Jacobian around the two triangles' mean
  // normal, which must reach pairQuality, the two triangles at most 30 degrees apart.
  struct HalfEdge
  {
    std::int64_t lo, hi, tri;
    int corner; // the edge runs from corner to corner + 1 of tri
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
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
  struct Pair
  {
    double score;
    std::int64_t t1, t2;
    std::array<std::int64_t, 4> quad;
  };
  std::vector<Pair> pairs;
  if (pairQuality <= 1)
  {
    for (std::size_t e = 0; e + 1 < half.size(); ++e)
    {
      const HalfEdge &h1 = half[e], &h2 = half[e + 1];
      if (h1.lo != h2.lo || h1.hi != h2.hi ||
        (e + 2 < half.size() && half[e + 2].lo == h1.lo && half[e + 2].hi == h1.hi))
      {
        continue; // a boundary or non-manifold edge: the check below reports it
      }
      // t1 = (a, b, c) with the shared edge c -> a, t2 = (c, d, a) with it a -> c.
      const Triangle &t1 = tris[h1.tri], &t2 = tris[h2.tri];
      const std::int64_t c = t1[h1.corner], a = t1[(h1.corner + 1) % 3],
                         b = t1[(h1.corner + 2) % 3], d = t2[(h2.corner + 2) % 3];
      if (t2[h2.corner] != a || t2[(h2.corner + 1) % 3] != c || b == d)
      {
        continue; // inconsistently oriented: the check below reports it
      }
      double n1[3], n2[3], n[3];
      if (!unitNormal(t1, n1) || !unitNormal(t2, n2) || dot(n1, n2) < std::cos(M_PI / 6))
      {
        continue;
      }
      for (int dd = 0; dd < 3; ++dd)
      {
        n[dd] = n1[dd] + n2[dd];
      }
      const std::array<std::int64_t, 4> q = { a, b, c, d };
      double score = 1;
      for (int i = 0; i < 4; ++i)
      {
        double u[3], w[3], cr[3];
        for (int dd = 0; dd < 3; ++dd)
        {
          u[dd] = x(q[(i + 1) % 4])[dd] - x(q[i])[dd];
          w[dd] = x(q[(i + 3) % 4])[dd] - x(q[i])[dd];
        }
        cross(u, w, cr);
        const double l = std::sqrt(dot(u, u) * dot(w, w) * dot(n, n));
        score = std::min(score, l > 0 ? dot(cr, n) / l : -1.0);
      }
      if (score >= pairQuality)
      {
        pairs.push_back({ score, h1.tri, h2.tri, q });
      }
    }
  }
  std::stable_sort(
    pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) { return p.score > q.score; });
  std::vector<char> paired(nt, 0);
  std::vector<Pair> chosen;
  for (const Pair& p : pairs)
  {
    if (!paired[p.t1] && !paired[p.t2])
    {
      paired[p.t1] = paired[p.t2] = 1;
      chosen.push_back(p);
    }
  }
  std::sort(chosen.begin(), chosen.end(),
    [](const Pair& p, const Pair& q) { return std::min(p.t1, p.t2) < std::min(q.t1, q.t2); });

  // Phase 2: the vertices and quads. A vertex is named by where it lies, so that the quads of
  // neighbouring faces share it: {0, v} a vertex of M0; {1, a, b, n} the n-th of the 2k
  // segments' ends along the edge (a < b) from a; {2, t} the centroid of unpaired triangle t;
  // {3, t, e, n} the n-th point from the midpoint of t's edge e (corners e, e + 1) toward the
  // centroid; {4, t, i, m} a point inside quad i of t; {5, p, m} a point inside pair p.
  const std::int64_t n2 = 2 * static_cast<std::int64_t>(k);
  auto edgeKey = [n2](std::int64_t a, std::int64_t b, std::int64_t n) -> SplitKey
  {
    if (n == 0)
    {
      return { 0, a, 0, 0 };
    }
    if (n == n2)
    {
      return { 0, b, 0, 0 };
    }
    return a < b ? SplitKey{ 1, a, b, n } : SplitKey{ 1, b, a, n2 - n };
  };
  std::unordered_map<SplitKey, std::int64_t, SplitKeyHash> ids;
  const std::size_t expected = nt * static_cast<std::size_t>(3 * k * k + 1) / 2 + 16;
  ids.reserve(expected);
  res.points.reserve(3 * expected);
  res.vertexTriangle.reserve(expected);
  res.quads.reserve(nt * static_cast<std::size_t>(3 * k * k));
  auto vertex = [&](const SplitKey& key, const double* p, std::int64_t tri)
  {
    const auto found = ids.emplace(key, static_cast<std::int64_t>(res.vertexTriangle.size()));
    if (found.second)
    {
      res.points.insert(res.points.end(), p, p + 3);
      res.vertexTriangle.push_back(tri);
    }
    return found.first->second;
  };
  // A pair (a, b, c, d) is the 2k x 2k grid of the unit square (s, t) mapped affinely onto
  // its two triangles: (a, b, c) where s >= t, (a, c, d) where s <= t (so every vertex is on M0
  // and the diagonal s = t is the shared edge a-c); its centre is the midpoint of a-c.
  const std::int64_t side = n2 + 1;
  std::vector<std::int64_t> grid(static_cast<std::size_t>(side * side));
  for (std::size_t pi = 0; pi < chosen.size(); ++pi)
  {
    const Pair& pr = chosen[pi];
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
          key = { 5, static_cast<std::int64_t>(pi), i * side + j, 0 };
        }
        const double su = double(i) / n2, tu = double(j) / n2;
        double p[3];
        for (int dd = 0; dd < 3; ++dd)
        {
          p[dd] = su >= tu ? a[dd] + su * (b[dd] - a[dd]) + tu * (c[dd] - b[dd])
                           : a[dd] + tu * (d[dd] - a[dd]) + su * (c[dd] - d[dd]);
        }
        grid[i * side + j] = vertex(key, p, su >= tu ? pr.t1 : pr.t2);
      }
    }
    for (std::int64_t i = 0; i < n2; ++i)
    {
      for (std::int64_t j = 0; j < n2; ++j)
      {
        res.quads.push_back({ grid[i * side + j], grid[(i + 1) * side + j],
          grid[(i + 1) * side + j + 1], grid[i * side + j + 1] });
      }
    }
  }
  // An unpaired triangle: three quads (v, m1, g, m2), each k x k; a runs from v toward m1
  // (j), b from v toward m2 (l).
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (paired[t])
    {
      continue;
    }
    const Triangle& tri = tris[t];
    const std::int64_t tt = static_cast<std::int64_t>(t);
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
          grid[j * (k + 1) + l] = vertex(key, p, tt);
        }
      }
      for (int j = 0; j < k; ++j)
      {
        for (int l = 0; l < k; ++l)
        {
          res.quads.push_back({ grid[j * (k + 1) + l], grid[(j + 1) * (k + 1) + l],
            grid[(j + 1) * (k + 1) + l + 1], grid[j * (k + 1) + l + 1] });
        }
      }
    }
  }
  res.pairedTriangles = static_cast<std::int64_t>(2 * chosen.size());
  const std::int64_t nOut = static_cast<std::int64_t>(res.vertexTriangle.size());
  res.polycube = res.points;
  res.vertexCharts.assign(static_cast<std::size_t>(nOut), 0);
  res.quadLabel.assign(res.quads.size(), -1);
  res.quadChart.assign(res.quads.size(), 0);
  res.numberOfCharts = 0;

  // The same check as the polycube quads': M0's topology, closed, manifold and oriented.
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
    return res;
  }
  const std::vector<int> valence = quadValences(nOut, res.quads);
  for (std::int64_t v = 0; v < nOut; ++v)
  {
    if (valence[v] != 4)
    {
      ++res.irregularVertices;
      ++res.irregularNonCorners;
    }
  }
  return res;
}
}
