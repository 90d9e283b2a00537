// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "offset/DistanceOracle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hexshell
{
namespace
{
constexpr double kMax = std::numeric_limits<double>::max();
}

void TriangleBins::range(const double bb[6], std::int64_t r[6]) const
{
  for (int k = 0; k < 3; ++k)
  {
    r[2 * k] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((bb[2 * k] - origin[k]) / size)));
    r[2 * k + 1] = std::min<std::int64_t>(
      dims[k] - 1, static_cast<std::int64_t>(std::floor((bb[2 * k + 1] - origin[k]) / size)));
  }
}

void TriangleBins::build(const TriangleSurface& s)
{
  double lo[3] = { kMax, kMax, kMax };
  double hi[3] = { -kMax, -kMax, -kMax };
  double extent = 0;
  for (const Triangle& t : s.tris)
  {
    double bb[6];
    box(s, t, bb);
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], bb[2 * k]);
      hi[k] = std::max(hi[k], bb[2 * k + 1]);
      extent += bb[2 * k + 1] - bb[2 * k];
    }
  }
  extent /= std::max<std::size_t>(1, 3 * s.tris.size());
  const double span = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300 });
  size = std::max({ 2 * extent, span / 200, 1e-300 });
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = lo[k];
    dims[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>((hi[k] - lo[k]) / size) + 1);
  }
  const std::int64_t nb = dims[0] * dims[1] * dims[2];
  offsets.assign(static_cast<std::size_t>(nb + 1), 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<std::int64_t> fill;
    if (pass == 1)
    {
      for (std::int64_t i = 0; i < nb; ++i)
      {
        offsets[i + 1] += offsets[i];
      }
      ids.assign(static_cast<std::size_t>(offsets[nb]), 0);
      fill.assign(offsets.begin(), offsets.end() - 1);
    }
    for (std::size_t t = 0; t < s.tris.size(); ++t)
    {
      double bb[6];
      std::int64_t r[6];
      box(s, s.tris[t], bb);
      range(bb, r);
      for (std::int64_t z = r[4]; z <= r[5]; ++z)
      {
        for (std::int64_t y = r[2]; y <= r[3]; ++y)
        {
          for (std::int64_t x = r[0]; x <= r[1]; ++x)
          {
            const std::int64_t bin = (z * dims[1] + y) * dims[0] + x;
            if (pass == 0)
            {
              ++offsets[bin + 1];
            }
            else
            {
              ids[fill[bin]++] = static_cast<std::int64_t>(t);
            }
          }
        }
      }
    }
  }
}

void TriangleBins::query(const double bb[6], std::vector<std::int64_t>& out) const
{
  out.clear();
  std::int64_t r[6];
  range(bb, r);
  for (std::int64_t z = r[4]; z <= r[5]; ++z)
  {
    for (std::int64_t y = r[2]; y <= r[3]; ++y)
    {
      for (std::int64_t x = r[0]; x <= r[1]; ++x)
      {
        const std::int64_t bin = (z * dims[1] + y) * dims[0] + x;
        out.insert(out.end(), ids.begin() + offsets[bin], ids.begin() + offsets[bin + 1]);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void TriangleBins::box(const TriangleSurface& s, const Triangle& t, double bb[6])
{
  for (int k = 0; k < 3; ++k)
  {
    const double a = s.xyz[3 * t[0] + k], b = s.xyz[3 * t[1] + k], c = s.xyz[3 * t[2] + k];
    bb[2 * k] = std::min({ a, b, c });
    bb[2 * k + 1] = std::max({ a, b, c });
  }
}

double ThicknessField::at(std::int64_t tri, const double c[3]) const
{
  const Triangle& t = surface->tris[tri];
  const double* a = &surface->xyz[3 * t[0]];
  const double* b = &surface->xyz[3 * t[1]];
  const double* q = &surface->xyz[3 * t[2]];
  // Barycentric coordinates of c (on the triangle) from the normal equations.
  double e0[3], e1[3], e2[3];
  for (int k = 0; k < 3; ++k)
  {
    e0[k] = b[k] - a[k];
    e1[k] = q[k] - a[k];
    e2[k] = c[k] - a[k];
  }
  const double d00 = e0[0] * e0[0] + e0[1] * e0[1] + e0[2] * e0[2];
  const double d01 = e0[0] * e1[0] + e0[1] * e1[1] + e0[2] * e1[2];
  const double d11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double d20 = e2[0] * e0[0] + e2[1] * e0[1] + e2[2] * e0[2];
  const double d21 = e2[0] * e1[0] + e2[1] * e1[1] + e2[2] * e1[2];
  const double den = d00 * d11 - d01 * d01;
  const double va = values[t[0]], vb = values[t[1]], vc = values[t[2]];
  if (!(std::abs(den) > 1e-300))
  {
    return std::min({ va, vb, vc }, [](double x, double y) { return std::abs(x) < std::abs(y); });
  }
  const double v = std::min(1.0, std::max(0.0, (d11 * d20 - d01 * d21) / den));
  const double w = std::min(1.0 - v, std::max(0.0, (d00 * d21 - d01 * d20) / den));
  return (1.0 - v - w) * va + v * vb + w * vc;
}

Result DistanceOracle::build(const TriangleSurface& s)
{
  this->surface = &s;
  this->bins.build(s);
  double lo[3] = { kMax, kMax, kMax };
  double hi[3] = { -kMax, -kMax, -kMax };
  for (std::size_t i = 0; i < s.xyz.size(); i += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], s.xyz[i + k]);
      hi[k] = std::max(hi[k], s.xyz[i + k]);
    }
  }
  this->diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  this->searchRadius = std::max(0.02 * this->diagonal, this->bins.size);
  return this->normals.build(s.xyz, s.tris);
}

std::int64_t DistanceOracle::closestWithin(const double p[3], double radius, double& dist2) const
{
  thread_local std::vector<std::int64_t> cand;
  const double bb[6] = { p[0] - radius, p[0] + radius, p[1] - radius, p[1] + radius, p[2] - radius,
    p[2] + radius };
  this->bins.query(bb, cand);
  std::int64_t best = -1;
  dist2 = radius * radius;
  const TriangleSurface& s = *this->surface;
  for (const std::int64_t t : cand)
  {
    const Triangle& tr = s.tris[t];
    const TriangleClosestPoint cp =
      closestPointOnTriangle(p, &s.xyz[3 * tr[0]], &s.xyz[3 * tr[1]], &s.xyz[3 * tr[2]]);
    if (cp.distance2 <= dist2)
    {
      dist2 = cp.distance2;
      best = t;
    }
  }
  return best;
}

double DistanceOracle::signedDistance(const double p[3], double closest[3], std::int64_t* tri, double radius) const
{
  double r = radius > 0 ? radius : this->searchRadius;
  double d2;
  std::int64_t t = -1;
  for (int i = 0; i < 64 && t < 0; ++i, r *= 2)
  {
    t = this->closestWithin(p, r, d2);
  }
  if (t < 0)
  {
    return kMax;
  }
  if (tri)
  {
    *tri = t;
  }
  return this->normals.signedDistance(p, t, closest);
}

double DistanceOracle::project(double p[3], double d, double firstRadius, const ThicknessField* field) const
{
  double best[3] = { p[0], p[1], p[2] };
  double bestErr = kMax;
  double target = d;
  for (int it = 0; it < 12; ++it)
  {
    double c[3];
    std::int64_t tri = -1;
    // After a step p is at |t| from the previous closest point, so M0 is within |t|.
    const double radius = it == 0 ? firstRadius : std::abs(target) * (1 + 1e-6) + 1e-12;
    const double s = this->signedDistance(p, c, &tri, radius);
    if (tri < 0)
    {
      break;
    }
    if (field)
    {
      target = field->at(tri, c);
    }
    const double err = std::abs(s - target);
    if (err < bestErr)
    {
      bestErr = err;
      std::copy(p, p + 3, best);
    }
    if (err <= 1e-7 * std::abs(target))
    {
      break;
    }
    double g[3];
    const double a = std::abs(s);
    if (a > 1e-12 * std::abs(target))
    {
      // grad s = (p - c) / s (unit, pointing to increasing s).
      for (int k = 0; k < 3; ++k)
      {
        g[k] = (p[k] - c[k]) / s;
      }
    }
    else
    {
      const auto& n = this->normals.faceNormal(tri);
      g[0] = n[0];
      g[1] = n[1];
      g[2] = n[2];
    }
    // Exact where the closest point does not change: p <- c + t grad s. Past the first
    // steps (a point near the medial axis, where the closest point jumps between branches)
    // damp the step so that alternating projections settle on the crease.
    const double damp = it < 4 ? 1.0 : 0.5;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = p[k] + damp * ((c[k] + target * g[k]) - p[k]);
    }
  }
  std::copy(best, best + 3, p);
  return bestErr;
}

OffsetGrid makeOffsetGrid(const TriangleSurface& m0, double d, double h)
{
  double lo[3] = { kMax, kMax, kMax };
  double hi[3] = { -kMax, -kMax, -kMax };
  for (std::size_t i = 0; i < m0.xyz.size(); i += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], m0.xyz[i + k]);
      hi[k] = std::max(hi[k], m0.xyz[i + k]);
    }
  }
  OffsetGrid g;
  g.h = h;
  const double pad = (d > 0 ? d : 0.0) + 3 * h;
  for (int k = 0; k < 3; ++k)
  {
    g.origin[k] = lo[k] - pad;
    g.dims[k] = static_cast<std::int64_t>(std::ceil((hi[k] - lo[k] + 2 * pad) / h)) + 1;
  }
  return g;
}

namespace
{
/// Squared distance to the nearest triangle and that triangle, for every voxel within w of
/// M0: each triangle scans the voxels of its bounding box dilated by w and keeps, per voxel,
/// the nearest triangle so far. A voxel within w of M0 lies in the dilated box of its nearest
/// triangle, so its distance is exact. Threads own slabs of z-planes, so no two threads write
/// the same voxel.
void nearestTriangles(const TriangleSurface& m0, const OffsetGrid& g, double w, std::vector<double>& F,
  std::vector<std::int32_t>& closestTri, const ParallelFor& pf)
{
  const double h = g.h;
  const std::int64_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::int64_t slab = 4;
  const std::int64_t nSlabs = (nz + slab - 1) / slab;
  std::vector<std::vector<std::int32_t>> slabTris(static_cast<std::size_t>(nSlabs));
  std::vector<std::array<std::int64_t, 6>> ranges(m0.tris.size());
  for (std::size_t t = 0; t < m0.tris.size(); ++t)
  {
    const Triangle& tr = m0.tris[t];
    auto& r = ranges[t];
    for (int k = 0; k < 3; ++k)
    {
      const double a = m0.xyz[3 * tr[0] + k], b = m0.xyz[3 * tr[1] + k], c = m0.xyz[3 * tr[2] + k];
      const double lo = std::min({ a, b, c }) - w, hi = std::max({ a, b, c }) + w;
      r[2 * k] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil((lo - g.origin[k]) / h)));
      r[2 * k + 1] =
        std::min<std::int64_t>(g.dims[k] - 1, static_cast<std::int64_t>(std::floor((hi - g.origin[k]) / h)));
    }
    for (std::int64_t sl = r[4] / slab; sl <= r[5] / slab && sl < nSlabs; ++sl)
    {
      slabTris[sl].push_back(static_cast<std::int32_t>(t));
    }
  }
  runParallel(pf, nSlabs, [&](std::int64_t sb, std::int64_t se) {
    for (std::int64_t sl = sb; sl < se; ++sl)
    {
      const std::int64_t z0 = sl * slab, z1 = std::min(nz - 1, z0 + slab - 1);
      for (std::int32_t t : slabTris[sl])
      {
        const Triangle& tr = m0.tris[t];
        const double* A = &m0.xyz[3 * tr[0]];
        const double* B = &m0.xyz[3 * tr[1]];
        const double* C = &m0.xyz[3 * tr[2]];
        const auto& r = ranges[t];
        for (std::int64_t z = std::max(z0, r[4]); z <= std::min(z1, r[5]); ++z)
        {
          for (std::int64_t y = r[2]; y <= r[3]; ++y)
          {
            const std::int64_t row = (z * ny + y) * nx;
            double p[3] = { 0, g.origin[1] + h * y, g.origin[2] + h * z };
            for (std::int64_t x = r[0]; x <= r[1]; ++x)
            {
              p[0] = g.origin[0] + h * x;
              const TriangleClosestPoint cp = closestPointOnTriangle(p, A, B, C);
              if (cp.distance2 < F[row + x])
              {
                F[row + x] = cp.distance2;
                closestTri[row + x] = t;
              }
            }
          }
        }
      }
    }
  });
}

/// Voxels outside the band: +-w with the sign of their connected region (M0 cannot pass
/// between two 6-adjacent voxels that are both farther than w > h from it).
void fillOutsideBand(const DistanceOracle& oracle, const OffsetGrid& g, double w, std::vector<double>& F,
  std::vector<unsigned char>& band)
{
  const double h = g.h;
  const std::int64_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::int64_t n = nx * ny * nz;
  std::vector<std::int64_t> queue;
  for (std::int64_t seed = 0; seed < n; ++seed)
  {
    if (band[seed])
    {
      continue;
    }
    const double p[3] = { g.origin[0] + h * (seed % nx), g.origin[1] + h * ((seed / nx) % ny),
      g.origin[2] + h * (seed / (nx * ny)) };
    double c[3];
    const double s = oracle.signedDistance(p, c);
    const double value = s < 0 ? -w : w;
    band[seed] = 2;
    F[seed] = value;
    queue.assign(1, seed);
    while (!queue.empty())
    {
      const std::int64_t v = queue.back();
      queue.pop_back();
      const std::int64_t x = v % nx, y = (v / nx) % ny, z = v / (nx * ny);
      const std::int64_t nb[6] = { x > 0 ? v - 1 : -1, x + 1 < nx ? v + 1 : -1, y > 0 ? v - nx : -1,
        y + 1 < ny ? v + nx : -1, z > 0 ? v - nx * ny : -1, z + 1 < nz ? v + nx * ny : -1 };
      for (std::int64_t u : nb)
      {
        if (u >= 0 && !band[u])
        {
          band[u] = 2;
          F[u] = value;
          queue.push_back(u);
        }
      }
    }
  }
}
}

std::vector<double> sampleNarrowBand(const DistanceOracle& oracle, const TriangleSurface& m0, double d,
  const OffsetGrid& g, const ThicknessField* field, const ParallelFor& pf)
{
  const double h = g.h;
  double reach = std::abs(d);
  if (field)
  {
    for (const double t : field->values)
    {
      reach = std::max(reach, std::abs(t));
    }
  }
  const double w = reach + 2 * h; // band half-width
  const std::int64_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::int64_t n = nx * ny * nz;
  std::vector<double> F(static_cast<std::size_t>(n), w * w);
  // band[v]: 1 = exact value in the band, 0 = farther than w (filled below), 2 = filled.
  std::vector<unsigned char> band(static_cast<std::size_t>(n), 0);
  std::vector<std::int32_t> closestTri(static_cast<std::size_t>(n), -1);
  nearestTriangles(m0, g, w, F, closestTri, pf);
  // Signs from the pseudo-normal of the nearest feature. A value equal to the iso-value would
  // give marching cubes a vertex on a grid point (degenerate triangles): nudge it off.
  runParallel(pf, n, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t id = b; id < e; ++id)
    {
      if (closestTri[id] < 0)
      {
        continue;
      }
      const double p[3] = { g.origin[0] + h * (id % nx), g.origin[1] + h * ((id / nx) % ny),
        g.origin[2] + h * (id / (nx * ny)) };
      double s;
      if (field)
      {
        double c[3];
        s = oracle.normals.signedDistance(p, closestTri[id], c);
        s = s - field->at(closestTri[id], c) + d;
      }
      else
      {
        s = oracle.normals.signedDistance(p, closestTri[id]);
      }
      if (std::abs(s - d) < 1e-6 * h)
      {
        s = d + (s >= d ? 1e-6 : -1e-6) * h;
      }
      F[id] = s;
      band[id] = 1;
    }
  });
  fillOutsideBand(oracle, g, w, F, band);
  return F;
}
}
