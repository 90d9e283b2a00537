// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "polycube/PolycubeBijection.h"

#include "polycube/Polycube.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <utility>

namespace hexshell
{
namespace
{
/// Barycentric margin of an overlap: a point counts as inside a triangle where all three of its
/// barycentric coordinates exceed this.
constexpr double overlapMargin = 1e-6;

/// A triangle of one plane in that plane's two in-plane coordinates, shrunk about its centroid
/// to the points whose barycentric coordinates are all at least overlapMargin.
struct FlatTriangle
{
  std::int64_t id;
  double q[3][2];
  double lo[2], hi[2];
  double sign; ///< +1 counter-clockwise, -1 clockwise
};

double orient2(const double* a, const double* b, const double* c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// Whether some edge of `a` has all of `b` on its outer side (or on it).
bool separatedByEdgeOf(const FlatTriangle& a, const FlatTriangle& b)
{
  for (int k = 0; k < 3; ++k)
  {
    const double* p = a.q[k];
    const double* r = a.q[(k + 1) % 3];
    bool allOutside = true;
    for (int m = 0; m < 3 && allOutside; ++m)
    {
      allOutside = a.sign * orient2(p, r, b.q[m]) <= 0;
    }
    if (allOutside)
    {
      return true;
    }
  }
  return false;
}

/// Two convex polygons in the plane are disjoint iff an edge of one separates them.
bool interiorsOverlap(const FlatTriangle& a, const FlatTriangle& b)
{
  return !separatedByEdgeOf(a, b) && !separatedByEdgeOf(b, a);
}

bool boxesOverlap(const FlatTriangle& a, const FlatTriangle& b)
{
  return a.lo[0] < b.hi[0] && b.lo[0] < a.hi[0] && a.lo[1] < b.hi[1] && b.lo[1] < a.hi[1];
}

/// A uniform grid over the flattened triangles of one plane: cells about the median triangle
/// size, at most 2 sqrt(n) + 1 (and 1024) a side.
struct PlaneGrid
{
  double lo[2] = { 1e300, 1e300 };
  double cell[2] = { 1, 1 };
  std::int64_t n[2] = { 1, 1 };

  explicit PlaneGrid(const std::vector<FlatTriangle>& flat)
  {
    double hi[2] = { -1e300, -1e300 };
    std::vector<double> extent;
    extent.reserve(flat.size());
    for (const FlatTriangle& f : flat)
    {
      for (int d = 0; d < 2; ++d)
      {
        lo[d] = std::min(lo[d], f.lo[d]);
        hi[d] = std::max(hi[d], f.hi[d]);
      }
      extent.push_back(std::max(f.hi[0] - f.lo[0], f.hi[1] - f.lo[1]));
    }
    std::nth_element(extent.begin(), extent.begin() + extent.size() / 2, extent.end());
    const double h = extent[extent.size() / 2];
    const double cap = std::min(1024.0, 2 * std::ceil(std::sqrt(double(flat.size()))) + 1);
    for (int d = 0; d < 2; ++d)
    {
      const double w = hi[d] - lo[d];
      n[d] = h > 0 ? static_cast<std::int64_t>(std::min(cap, std::max(1.0, std::ceil(w / h)))) : 1;
      cell[d] = w > 0 ? w / double(n[d]) : 1.0;
    }
  }
  std::int64_t index(double x, int d) const
  {
    const double c = std::floor((x - lo[d]) / cell[d]);
    return static_cast<std::int64_t>(std::min<double>(double(n[d] - 1), std::max(0.0, c)));
  }
};

/// Pairs (indices into `flat`) whose boxes overlap, each once: in the grid cell that holds the
/// lower corner of the intersection of their boxes.
std::vector<std::pair<std::int64_t, std::int64_t>> candidatePairs(
  const std::vector<FlatTriangle>& flat)
{
  const PlaneGrid grid(flat);
  std::vector<std::pair<std::int64_t, std::int64_t>> entries; // (cell, triangle)
  for (std::size_t k = 0; k < flat.size(); ++k)
  {
    const FlatTriangle& f = flat[k];
    for (std::int64_t i = grid.index(f.lo[0], 0); i <= grid.index(f.hi[0], 0); ++i)
    {
      for (std::int64_t j = grid.index(f.lo[1], 1); j <= grid.index(f.hi[1], 1); ++j)
      {
        entries.emplace_back(i * grid.n[1] + j, static_cast<std::int64_t>(k));
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  for (std::size_t b = 0; b < entries.size();)
  {
    std::size_t e = b;
    while (e < entries.size() && entries[e].first == entries[b].first)
    {
      ++e;
    }
    const std::int64_t ci = entries[b].first / grid.n[1], cj = entries[b].first % grid.n[1];
    for (std::size_t x = b; x < e; ++x)
    {
      for (std::size_t y = x + 1; y < e; ++y)
      {
        const FlatTriangle& p = flat[entries[x].second];
        const FlatTriangle& q = flat[entries[y].second];
        if (boxesOverlap(p, q) && grid.index(std::max(p.lo[0], q.lo[0]), 0) == ci &&
          grid.index(std::max(p.lo[1], q.lo[1]), 1) == cj)
        {
          pairs.emplace_back(entries[x].second, entries[y].second);
        }
      }
    }
    b = e;
  }
  return pairs;
}

/// The triangles of one plane (axis `axis`), flattened and shrunk; degenerate ones left out.
std::vector<FlatTriangle> flatten(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const std::vector<std::int64_t>& group, int axis)
{
  const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
  std::vector<FlatTriangle> flat;
  flat.reserve(group.size());
  for (std::int64_t t : group)
  {
    FlatTriangle f;
    f.id = t;
    double c[2] = { 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      f.q[k][0] = pc[3 * tris[t][k] + ua];
      f.q[k][1] = pc[3 * tris[t][k] + va];
      c[0] += f.q[k][0] / 3;
      c[1] += f.q[k][1] / 3;
    }
    const double scale = 1 - 3 * overlapMargin;
    for (int d = 0; d < 2; ++d)
    {
      f.lo[d] = 1e300;
      f.hi[d] = -1e300;
      for (int k = 0; k < 3; ++k)
      {
        f.q[k][d] = c[d] + scale * (f.q[k][d] - c[d]);
        f.lo[d] = std::min(f.lo[d], f.q[k][d]);
        f.hi[d] = std::max(f.hi[d], f.q[k][d]);
      }
    }
    const double a = orient2(f.q[0], f.q[1], f.q[2]);
    if (a == 0 || !std::isfinite(a))
    {
      continue;
    }
    f.sign = a > 0 ? 1.0 : -1.0;
    flat.push_back(f);
  }
  return flat;
}

/// Overlapping pairs among the triangles of one plane.
void overlapsInPlane(const std::vector<double>& pc, const std::vector<Triangle>& tris,
  const std::vector<std::int64_t>& group, int axis,
  std::vector<std::array<std::int64_t, 2>>& out)
{
  const std::vector<FlatTriangle> flat = flatten(pc, tris, group, axis);
  if (flat.size() < 2)
  {
    return;
  }
  const std::vector<std::pair<std::int64_t, std::int64_t>> pairs = candidatePairs(flat);
  for (const auto& p : pairs)
  {
    if (interiorsOverlap(flat[p.first], flat[p.second]))
    {
      const std::int64_t s = flat[p.first].id, t = flat[p.second].id;
      out.push_back({ std::min(s, t), std::max(s, t) });
    }
  }
}
}

std::vector<std::array<std::int64_t, 2>> planeOverlaps(const std::vector<double>& pc,
  const std::vector<Triangle>& tris, const std::vector<int>& labels, double planeTolerance,
  std::size_t limit)
{
  // The triangles ordered by (axis, plane coordinate, id); a plane is a run whose consecutive
  // coordinates differ by at most the tolerance.
  const std::int64_t n = static_cast<std::int64_t>(tris.size());
  auto coordinate = [&](std::int64_t t) { return pc[3 * tris[t][0] + labels[t] / 2]; };
  std::vector<std::int64_t> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), std::int64_t(0));
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    const int xa = labels[a] / 2, xb = labels[b] / 2;
    if (xa != xb)
    {
      return xa < xb;
    }
    const double ca = coordinate(a), cb = coordinate(b);
    return ca != cb ? ca < cb : a < b;
  });
  std::vector<std::array<std::int64_t, 2>> out;
  for (std::size_t b = 0; b < order.size();)
  {
    std::size_t e = b + 1;
    while (e < order.size() && labels[order[e]] / 2 == labels[order[b]] / 2 &&
      coordinate(order[e]) - coordinate(order[e - 1]) <= planeTolerance)
    {
      ++e;
    }
    const std::vector<std::int64_t> group(order.begin() + b, order.begin() + e);
    overlapsInPlane(pc, tris, group, labels[order[b]] / 2, out);
    b = e;
  }
  std::sort(out.begin(), out.end());
  if (limit > 0 && out.size() > limit)
  {
    out.resize(limit);
  }
  return out;
}

std::vector<ChartIssue> bijectionIssues(const std::vector<Triangle>& tris,
  const ChartStructure& cs, const std::vector<int>& labels, const std::vector<double>& coords,
  double latticeSpacing)
{
  std::vector<ChartIssue> issues;
  const double u = latticeSpacing;
  // Per chart (c, c) or pair of charts (c < d): the number of overlapping triangle pairs and one
  // vertex; an ordered map, so that the issues come in chart order.
  std::map<std::pair<int, int>, std::pair<std::int64_t, std::int64_t>> overlaps;
  for (const auto& p : planeOverlaps(coords, tris, labels, 1e-6 * u))
  {
    const int c = cs.chartOfTriangle[p[0]], d = cs.chartOfTriangle[p[1]];
    auto& entry = overlaps[{ std::min(c, d), std::max(c, d) }];
    if (entry.first++ == 0)
    {
      entry.second = tris[p[0]][0];
    }
  }
  for (const auto& o : overlaps)
  {
    const int c = o.first.first, d = o.first.second;
    ChartIssue is;
    is.kind = ChartIssue::Kind::Embedding;
    is.chart = c;
    is.label = cs.chartLabel[c];
    is.vertex = o.second.second;
    std::ostringstream why;
    if (c == d)
    {
      why << "overlaps itself in its plane (" << o.second.first
          << " pairs of its triangles overlap on P0): h is not a bijection";
    }
    else
    {
      is.related.push_back(d);
      why << "overlaps chart " << d << " (" << labelName(cs.chartLabel[d]) << ") on their plane ("
          << o.second.first << " pairs of triangles): h is not a bijection";
    }
    is.reason = why.str();
    issues.push_back(is);
  }
  if (!(u > 0))
  {
    return issues;
  }
  std::vector<char> seen(cs.chartLabel.size(), 0);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    const int c = cs.chartOfTriangle[t];
    if (seen[c])
    {
      continue;
    }
    seen[c] = 1;
    const double x = coords[3 * tris[t][0] + labelAxis(cs.chartLabel[c])];
    if (std::abs(x / u - std::round(x / u)) > 1e-6)
    {
      ChartIssue is;
      is.kind = ChartIssue::Kind::Embedding;
      is.chart = c;
      is.label = cs.chartLabel[c];
      is.vertex = tris[t][0];
      std::ostringstream why;
      why << "lies on the plane " << "XYZ"[labelAxis(cs.chartLabel[c])] << " = " << x
          << ", not a multiple of the lattice spacing " << u;
      is.reason = why.str();
      issues.push_back(is);
    }
  }
  return issues;
}

void checkBijection(const std::vector<Triangle>& tris, PolycubeResult& res)
{
  if (!res.ok() || !res.valid)
  {
    return;
  }
  std::vector<ChartIssue> more =
    bijectionIssues(tris, res.charts, res.labels, res.coordinates, res.latticeSpacing);
  if (!more.empty())
  {
    res.issues.insert(res.issues.end(), more.begin(), more.end());
    res.valid = false;
  }
}
}
