// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "tetmesh/ShellSeeds.h"

#include "common/Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace hexshell
{
namespace
{
/// Where the column of seeds from x (on M0, vertex normal `normal`) ends on M1 (shellSeeds()).
void seedColumn(const ShellQueries& queries, const double x[3], const double* normal, double end[3])
{
  const double d = queries.closest(1, x, end);
  double dir[3] = { normal[0], normal[1], normal[2] };
  double toward[3];
  sub3(end, x, toward);
  const double side = dot3(dir, toward);
  if (!(d > 0.0) || side == 0.0 || norm3(dir) < 0.5)
  {
    return;
  }
  if (side < 0.0)
  {
    for (double& c : dir)
    {
      c *= -1.0;
    }
  }
  double a[3], b[3], hit[3], m0hit[3];
  for (int c = 0; c < 3; ++c)
  {
    a[c] = x[c] + 1e-3 * d * dir[c];
    b[c] = x[c] + 3.0 * d * dir[c];
  }
  if (!queries.firstHit(1, a, b, hit) || queries.firstHit(0, a, hit, m0hit))
  {
    return;
  }
  std::copy_n(hit, 3, end);
}

/// The squared circumradius of the tet (a, b, c, d); the largest double when it is flat.
double circumradius2(const double* a, const double* b, const double* c, const double* d)
{
  double u[3], v[3], w[3];
  sub3(b, a, u);
  sub3(c, a, v);
  sub3(d, a, w);
  double vw[3], wu[3], uv[3];
  cross3(v, w, vw);
  cross3(w, u, wu);
  cross3(u, v, uv);
  const double det = 2.0 * dot3(u, vw);
  if (det == 0.0)
  {
    return std::numeric_limits<double>::max();
  }
  const double uu = dot3(u, u), vv = dot3(v, v), ww = dot3(w, w);
  double o[3];
  for (int i = 0; i < 3; ++i)
  {
    o[i] = (uu * vw[i] + vv * wu[i] + ww * uv[i]) / det;
  }
  return dot3(o, o);
}
}

std::vector<std::int64_t> boundaryVertices(const std::vector<Triangle>& tris, const std::vector<int>& labels, int s)
{
  std::int64_t n = 0;
  for (const Triangle& t : tris)
  {
    n = std::max({ n, t[0] + 1, t[1] + 1, t[2] + 1 });
  }
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<std::int64_t> vertices;
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (labels[t] != s)
    {
      continue;
    }
    for (const std::int64_t p : tris[t])
    {
      if (!seen[p])
      {
        seen[p] = 1;
        vertices.push_back(p);
      }
    }
  }
  return vertices;
}

double estimateShellThickness(const std::vector<double>& xyz, const std::vector<std::int64_t> vertices[2],
  const ShellQueries& queries)
{
  std::vector<double> distances;
  for (int s = 0; s < 2; ++s)
  {
    const std::size_t stride = std::max<std::size_t>(1, vertices[s].size() / 4000);
    for (std::size_t k = 0; k < vertices[s].size(); k += stride)
    {
      double q[3];
      distances.push_back(queries.closest(1 - s, &xyz[3 * vertices[s][k]], q));
    }
  }
  if (distances.empty())
  {
    return 0.0;
  }
  const std::size_t k = distances.size() / 10;
  std::nth_element(distances.begin(), distances.begin() + k, distances.end());
  return distances[k];
}

std::vector<double> m0VertexNormals(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const std::vector<int>& labels, const std::vector<std::int64_t>& m0Vertices)
{
  std::vector<double> n(xyz.size(), 0.0);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    if (labels[t] != 0)
    {
      continue;
    }
    const double* x[3] = { &xyz[3 * tris[t][0]], &xyz[3 * tris[t][1]], &xyz[3 * tris[t][2]] };
    double e1[3], e2[3], fn[3];
    sub3(x[1], x[0], e1);
    sub3(x[2], x[0], e2);
    cross3(e1, e2, fn);
    if (normalize3(fn) <= 0.0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      double a[3], b[3], ab[3];
      sub3(x[(k + 1) % 3], x[k], a);
      sub3(x[(k + 2) % 3], x[k], b);
      cross3(a, b, ab);
      const double angle = std::atan2(norm3(ab), dot3(a, b));
      for (int c = 0; c < 3; ++c)
      {
        n[3 * tris[t][k] + c] += angle * fn[c];
      }
    }
  }
  for (const std::int64_t v : m0Vertices)
  {
    normalize3(&n[3 * v]);
  }
  return n;
}

std::vector<double> shellSeeds(const std::vector<double>& xyz, const std::vector<std::int64_t>& m0Vertices,
  const std::vector<double>& normals, const ShellQueries& queries, double h, double& medianLength)
{
  // Why 0.35: a vertex v left without a column, under a small M1 triangle at height l, makes
  // with it a tet whose circumsphere (centre at about l/2 above v, radius about l/2) holds a
  // seed at height l/3 or 2l/3 only if that seed's column stands within 0.47 l of v; 0.35
  // keeps a margin below that bound.
  constexpr double kSpacing = 0.35;
  struct Column
  {
    double x[3];
    double q[3];
    double length;
  };
  std::vector<Column> columns;
  for (const std::int64_t v : m0Vertices)
  {
    Column c;
    std::copy_n(&xyz[3 * v], 3, c.x);
    seedColumn(queries, c.x, &normals[3 * v], c.q);
    c.length = std::sqrt(distance2(c.x, c.q));
    columns.push_back(c);
  }
  std::vector<double> lengths;
  for (const Column& c : columns)
  {
    lengths.push_back(c.length);
  }
  medianLength = 0.0;
  if (lengths.empty())
  {
    return {};
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  medianLength = lengths[lengths.size() / 2];
  if (!(medianLength > 0.0))
  {
    return {};
  }

  // Greedy thinning on a hash grid of cell size a third of the median length.
  const double cellSize = medianLength / 3.0;
  auto key = [cellSize](const double x[3], int i) { return static_cast<std::int64_t>(std::floor(x[i] / cellSize)); };
  struct KeyHash
  {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const
    {
      return static_cast<std::size_t>((k[0] * 73856093LL) ^ (k[1] * 19349663LL) ^ (k[2] * 83492791LL));
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::size_t>, KeyHash> grid;
  std::vector<double> out;
  std::uint64_t state = 0x2545f4914f6cdd1dULL;
  auto jitter = [&state]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) * (2.0 / 9007199254740992.0) - 1.0; // [-1, 1)
  };
  for (std::size_t i = 0; i < columns.size(); ++i)
  {
    const Column& c = columns[i];
    if (!(c.length > 0.0))
    {
      continue;
    }
    // (At most the median length, so that a long column looks at a few grid cells only.)
    const double r = std::min(h > 0.0 ? std::min(kSpacing * c.length, h) : kSpacing * c.length, medianLength);
    const int reach = static_cast<int>(std::ceil(r / cellSize));
    const std::int64_t k0 = key(c.x, 0), k1 = key(c.x, 1), k2 = key(c.x, 2);
    bool near = false;
    for (std::int64_t a = k0 - reach; a <= k0 + reach && !near; ++a)
    {
      for (std::int64_t b = k1 - reach; b <= k1 + reach && !near; ++b)
      {
        for (std::int64_t z = k2 - reach; z <= k2 + reach && !near; ++z)
        {
          const auto it = grid.find({ a, b, z });
          if (it == grid.end())
          {
            continue;
          }
          for (const std::size_t j : it->second)
          {
            if (distance2(c.x, columns[j].x) < r * r)
            {
              near = true;
              break;
            }
          }
        }
      }
    }
    if (near)
    {
      continue;
    }
    grid[{ k0, k1, k2 }].push_back(i);
    const int n = h > 0.0 ? std::max(3, std::min(1000, static_cast<int>(std::lround(c.length / h)))) : 3;
    const double amplitude = 0.05 * c.length / n;
    for (int k = 1; k < n; ++k)
    {
      const double f = static_cast<double>(k) / n;
      for (int j = 0; j < 3; ++j)
      {
        out.push_back(c.x[j] + f * (c.q[j] - c.x[j]) + amplitude * jitter());
      }
    }
  }
  return out;
}

void tetQuality(const std::vector<double>& p, const std::vector<std::int64_t>& tets, const ParallelFor& pf,
  double& minDihedral, double& maxRadiusEdge)
{
  const std::int64_t nTets = static_cast<std::int64_t>(tets.size() / 4);
  std::vector<double> dihedral(static_cast<std::size_t>(nTets), 180.0), radiusEdge(static_cast<std::size_t>(nTets), 0.0);
  runParallel(pf, nTets, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t t = begin; t < end; ++t)
    {
      const double* x[4];
      for (int k = 0; k < 4; ++k)
      {
        x[k] = &p[3 * tets[4 * t + k]];
      }
      // Face normals pointing away from the opposite vertex: face k is opposite vertex k.
      double nrm[4][3];
      for (int k = 0; k < 4; ++k)
      {
        const double* a = x[(k + 1) % 4];
        double u[3], v[3], w[3];
        sub3(x[(k + 2) % 4], a, u);
        sub3(x[(k + 3) % 4], a, v);
        cross3(u, v, nrm[k]);
        sub3(x[k], a, w);
        if (dot3(nrm[k], w) > 0)
        {
          for (double& c : nrm[k])
          {
            c = -c;
          }
        }
        normalize3(nrm[k]);
      }
      double lmin = 180.0;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          const double c = std::max(-1.0, std::min(1.0, -dot3(nrm[i], nrm[j])));
          lmin = std::min(lmin, std::acos(c) * (180.0 / 3.14159265358979323846));
        }
      }
      dihedral[t] = lmin;
      double shortest2 = std::numeric_limits<double>::max();
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          shortest2 = std::min(shortest2, distance2(x[i], x[j]));
        }
      }
      if (shortest2 > 0)
      {
        radiusEdge[t] = std::sqrt(circumradius2(x[0], x[1], x[2], x[3]) / shortest2);
      }
    }
  });
  minDihedral = 180.0;
  maxRadiusEdge = 0.0;
  for (std::int64_t t = 0; t < nTets; ++t)
  {
    minDihedral = std::min(minDihedral, dihedral[t]);
    maxRadiusEdge = std::max(maxRadiusEdge, radiusEdge[t]);
  }
}
}
