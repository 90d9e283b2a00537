// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOffsetShell.h"

#include "offset/EdgeCollapse.h"
#include "HexShellData.h"
#include "offset/OffsetGeometry.h"
#include "common/SurfaceCheck.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkIntersectionPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkCellLocator.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkOffsetShell);

namespace
{
// HEXSHELL_OFFSET_TIMING=1 prints the time of each phase to stderr (for tuning).
struct PhaseTimer
{
  bool on = std::getenv("HEXSHELL_OFFSET_TIMING") != nullptr;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void mark(const char* what)
  {
    if (on)
    {
      const auto t1 = std::chrono::steady_clock::now();
      std::cerr << "  [offset] " << what << ": " << std::chrono::duration<double>(t1 - t0).count() << " s\n";
      t0 = t1;
    }
  }
};
}

namespace
{
using hexshell::Triangle;

struct Surface
{
  std::vector<double> xyz;
  std::vector<Triangle> tris;
};

vtkSmartPointer<vtkPolyData> toPolyData(const Surface& s)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(s.xyz.size() / 3));
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    pts->SetPoint(i, &s.xyz[3 * i]);
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(s.tris.size()), 3 * static_cast<vtkIdType>(s.tris.size()));
  for (const Triangle& t : s.tris)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  return pd;
}

void flip(Surface& s)
{
  for (Triangle& t : s.tris)
  {
    std::swap(t[1], t[2]);
  }
}

/// Triangles binned in a uniform grid by their bounding boxes, for box queries from threads
/// (vtkStaticCellLocator::FindCellsWithinBounds is serial and inserts ids one by one).
struct TriangleBins
{
  double origin[3] = { 0, 0, 0 };
  double size = 1.0;
  vtkIdType dims[3] = { 1, 1, 1 };
  std::vector<vtkIdType> offsets, ids;

  void range(const double bb[6], vtkIdType r[6]) const
  {
    for (int k = 0; k < 3; ++k)
    {
      r[2 * k] = std::max<vtkIdType>(0, static_cast<vtkIdType>(std::floor((bb[2 * k] - origin[k]) / size)));
      r[2 * k + 1] =
        std::min<vtkIdType>(dims[k] - 1, static_cast<vtkIdType>(std::floor((bb[2 * k + 1] - origin[k]) / size)));
    }
  }

  void build(const Surface& s)
  {
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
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
      dims[k] = std::max<vtkIdType>(1, static_cast<vtkIdType>((hi[k] - lo[k]) / size) + 1);
    }
    const vtkIdType nb = dims[0] * dims[1] * dims[2];
    offsets.assign(static_cast<std::size_t>(nb + 1), 0);
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<vtkIdType> fill;
      if (pass == 1)
      {
        for (vtkIdType i = 0; i < nb; ++i)
        {
          offsets[i + 1] += offsets[i];
        }
        ids.assign(static_cast<std::size_t>(offsets[nb]), 0);
        fill.assign(offsets.begin(), offsets.end() - 1);
      }
      for (std::size_t t = 0; t < s.tris.size(); ++t)
      {
        double bb[6];
        vtkIdType r[6];
        box(s, s.tris[t], bb);
        range(bb, r);
        for (vtkIdType z = r[4]; z <= r[5]; ++z)
        {
          for (vtkIdType y = r[2]; y <= r[3]; ++y)
          {
            for (vtkIdType x = r[0]; x <= r[1]; ++x)
            {
              const vtkIdType bin = (z * dims[1] + y) * dims[0] + x;
              if (pass == 0)
              {
                ++offsets[bin + 1];
              }
              else
              {
                ids[fill[bin]++] = static_cast<vtkIdType>(t);
              }
            }
          }
        }
      }
    }
  }

  /// Triangles whose bins overlap the box (sorted, unique).
  void query(const double bb[6], std::vector<vtkIdType>& out) const
  {
    out.clear();
    vtkIdType r[6];
    range(bb, r);
    for (vtkIdType z = r[4]; z <= r[5]; ++z)
    {
      for (vtkIdType y = r[2]; y <= r[3]; ++y)
      {
        for (vtkIdType x = r[0]; x <= r[1]; ++x)
        {
          const vtkIdType bin = (z * dims[1] + y) * dims[0] + x;
          out.insert(out.end(), ids.begin() + offsets[bin], ids.begin() + offsets[bin + 1]);
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  static void box(const Surface& s, const Triangle& t, double bb[6])
  {
    for (int k = 0; k < 3; ++k)
    {
      const double a = s.xyz[3 * t[0] + k], b = s.xyz[3 * t[1] + k], c = s.xyz[3 * t[2] + k];
      bb[2 * k] = std::min({ a, b, c });
      bb[2 * k + 1] = std::max({ a, b, c });
    }
  }
};

bool boxesOverlap(const double a[6], const double b[6])
{
  return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] && b[4] <= a[5];
}

/// Exact signed distance to a closed surface: the closest triangle from a search of the
/// triangle bins (growing boxes around the point), the sign from the pseudo-normals. Const and
/// thread-safe once built. (vtkStaticCellLocator / vtkCellLocator answered the same queries
/// 10-50 times slower here: see the commit message.)
class DistanceOracle
{
public:
  bool build(const Surface& s, std::string& why)
  {
    this->surface = &s;
    this->bins.build(s);
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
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
    hexshell::Result r = this->normals.build(s.xyz, s.tris);
    why = r.message;
    return r.ok();
  }

  /// Closest triangle to p within `radius` (-1 if none); `dist2` its squared distance.
  vtkIdType closestWithin(const double p[3], double radius, double& dist2) const
  {
    thread_local std::vector<vtkIdType> cand;
    const double bb[6] = { p[0] - radius, p[0] + radius, p[1] - radius, p[1] + radius, p[2] - radius,
      p[2] + radius };
    this->bins.query(bb, cand);
    vtkIdType best = -1;
    dist2 = radius * radius;
    const Surface& s = *this->surface;
    for (const vtkIdType t : cand)
    {
      const Triangle& tr = s.tris[t];
      const hexshell::TriangleClosestPoint cp =
        hexshell::closestPointOnTriangle(p, &s.xyz[3 * tr[0]], &s.xyz[3 * tr[1]], &s.xyz[3 * tr[2]]);
      if (cp.distance2 <= dist2)
      {
        dist2 = cp.distance2;
        best = t;
      }
    }
    return best;
  }

  /// Signed distance of p; `closest` receives the closest point, `tri` its triangle.
  /// `radius`: a distance within which M0 is likely to be (0: searchRadius); the search
  /// doubles its radius until it finds a triangle.
  double signedDistance(const double p[3], vtkGenericCell*, double closest[3], vtkIdType* tri = nullptr,
    double radius = 0.0) const
  {
    double r = radius > 0 ? radius : this->searchRadius;
    double d2;
    vtkIdType t = -1;
    for (int i = 0; i < 64 && t < 0; ++i, r *= 2)
    {
      t = this->closestWithin(p, r, d2);
    }
    if (t < 0)
    {
      return VTK_DOUBLE_MAX;
    }
    if (tri)
    {
      *tri = t;
    }
    return this->normals.signedDistance(p, t, closest);
  }

  /// Move p onto the level set s = d by Newton steps along the exact gradient; returns the
  /// final |s - d|.
  double project(double p[3], double d, vtkGenericCell* cell, double firstRadius) const
  {
    double best[3] = { p[0], p[1], p[2] };
    double bestErr = VTK_DOUBLE_MAX;
    for (int it = 0; it < 12; ++it)
    {
      double c[3];
      vtkIdType tri = -1;
      // After a step p is at |d| from the previous closest point, so M0 is within |d|.
      const double radius = it == 0 ? firstRadius : std::abs(d) * (1 + 1e-6) + 1e-12;
      const double s = this->signedDistance(p, cell, c, &tri, radius);
      if (tri < 0)
      {
        break;
      }
      const double err = std::abs(s - d);
      if (err < bestErr)
      {
        bestErr = err;
        std::copy(p, p + 3, best);
      }
      if (err <= 1e-7 * std::abs(d))
      {
        break;
      }
      double g[3];
      const double a = std::abs(s);
      if (a > 1e-12 * std::abs(d))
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
      // Exact where the closest point does not change: p <- c + d grad s. Past the first
      // steps (a point near the medial axis, where the closest point jumps between branches)
      // damp the step so that alternating projections settle on the crease.
      const double damp = it < 4 ? 1.0 : 0.5;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = p[k] + damp * ((c[k] + d * g[k]) - p[k]);
      }
    }
    std::copy(best, best + 3, p);
    return bestErr;
  }

  const Surface* surface = nullptr;
  double searchRadius = 1.0; ///< first radius tried by signedDistance() without a hint
  double diagonal = 0.0;
  TriangleBins bins;
  hexshell::PseudoNormals normals;
};

struct Grid
{
  double origin[3];
  double h;
  vtkIdType dims[3];
  double voxels() const { return double(dims[0]) * double(dims[1]) * double(dims[2]); }
};

Grid makeGrid(const Surface& m0, double d, double h)
{
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (std::size_t i = 0; i < m0.xyz.size(); i += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], m0.xyz[i + k]);
      hi[k] = std::max(hi[k], m0.xyz[i + k]);
    }
  }
  Grid g;
  g.h = h;
  const double pad = (d > 0 ? d : 0.0) + 3 * h;
  for (int k = 0; k < 3; ++k)
  {
    g.origin[k] = lo[k] - pad;
    g.dims[k] = static_cast<vtkIdType>(std::ceil((hi[k] - lo[k] + 2 * pad) / h)) + 1;
  }
  return g;
}

/// Phases 1-2 of the method: the narrow-band signed distance on `g` and its iso-surface
/// s = d (unprojected). Returns false with `why` on failure.
bool levelSet(DistanceOracle& oracle, const Surface& m0, double d, const Grid& g, Surface& out,
  std::string& why)
{
  const double h = g.h;
  const double w = std::abs(d) + 2 * h; // band half-width
  const vtkIdType nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const vtkIdType n = nx * ny * nz;
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("SignedDistance");
  scalars->SetNumberOfValues(n);
  double* F = scalars->GetPointer(0);
  // band[v]: 1 = exact value in the band, 0 = farther than w (filled below), 2 = filled.
  std::vector<unsigned char> band(static_cast<std::size_t>(n), 0);
  std::vector<std::int32_t> closestTri(static_cast<std::size_t>(n), -1);
  const double w2 = w * w;
  std::fill(F, F + n, w2);

  // Band voxels, with their exact distance: each triangle scans the voxels of its bounding
  // box dilated by w and keeps, per voxel, the nearest triangle so far. A voxel within w of
  // M0 lies in the dilated box of its nearest triangle, so its distance is exact. Threads
  // own slabs of z-planes, so no two threads write the same voxel.
  const vtkIdType slab = 4;
  const vtkIdType nSlabs = (nz + slab - 1) / slab;
  std::vector<std::vector<std::int32_t>> slabTris(static_cast<std::size_t>(nSlabs));
  std::vector<std::array<vtkIdType, 6>> ranges(m0.tris.size());
  for (std::size_t t = 0; t < m0.tris.size(); ++t)
  {
    const Triangle& tr = m0.tris[t];
    auto& r = ranges[t];
    for (int k = 0; k < 3; ++k)
    {
      const double a = m0.xyz[3 * tr[0] + k], b = m0.xyz[3 * tr[1] + k], c = m0.xyz[3 * tr[2] + k];
      const double lo = std::min({ a, b, c }) - w, hi = std::max({ a, b, c }) + w;
      r[2 * k] = std::max<vtkIdType>(0, static_cast<vtkIdType>(std::ceil((lo - g.origin[k]) / h)));
      r[2 * k + 1] =
        std::min<vtkIdType>(g.dims[k] - 1, static_cast<vtkIdType>(std::floor((hi - g.origin[k]) / h)));
    }
    for (vtkIdType sl = r[4] / slab; sl <= r[5] / slab && sl < nSlabs; ++sl)
    {
      slabTris[sl].push_back(static_cast<std::int32_t>(t));
    }
  }
  vtkSMPTools::For(0, nSlabs, [&](vtkIdType sb, vtkIdType se) {
    for (vtkIdType sl = sb; sl < se; ++sl)
    {
      const vtkIdType z0 = sl * slab, z1 = std::min(nz - 1, z0 + slab - 1);
      for (std::int32_t t : slabTris[sl])
      {
        const Triangle& tr = m0.tris[t];
        const double* A = &m0.xyz[3 * tr[0]];
        const double* B = &m0.xyz[3 * tr[1]];
        const double* C = &m0.xyz[3 * tr[2]];
        const auto& r = ranges[t];
        for (vtkIdType z = std::max(z0, r[4]); z <= std::min(z1, r[5]); ++z)
        {
          for (vtkIdType y = r[2]; y <= r[3]; ++y)
          {
            const vtkIdType row = (z * ny + y) * nx;
            double p[3] = { 0, g.origin[1] + h * y, g.origin[2] + h * z };
            for (vtkIdType x = r[0]; x <= r[1]; ++x)
            {
              p[0] = g.origin[0] + h * x;
              const hexshell::TriangleClosestPoint cp = hexshell::closestPointOnTriangle(p, A, B, C);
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
  // Signs from the pseudo-normal of the nearest feature. A value equal to the iso-value would
  // give marching cubes a vertex on a grid point (degenerate triangles): nudge it off.
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType id = b; id < e; ++id)
    {
      if (closestTri[id] < 0)
      {
        continue;
      }
      const double p[3] = { g.origin[0] + h * (id % nx), g.origin[1] + h * ((id / nx) % ny),
        g.origin[2] + h * (id / (nx * ny)) };
      double s = oracle.normals.signedDistance(p, closestTri[id]);
      if (std::abs(s - d) < 1e-6 * h)
      {
        s = d + (s >= d ? 1e-6 : -1e-6) * h;
      }
      F[id] = s;
      band[id] = 1;
    }
  });

  // Voxels outside the band: +-w with the sign of their connected region (M0 cannot pass
  // between two 6-adjacent voxels that are both farther than w > h from it).
  {
    std::vector<vtkIdType> queue;
    vtkNew<vtkGenericCell> cell;
    for (vtkIdType seed = 0; seed < n; ++seed)
    {
      if (band[seed])
      {
        continue;
      }
      const double p[3] = { g.origin[0] + h * (seed % nx), g.origin[1] + h * ((seed / nx) % ny),
        g.origin[2] + h * (seed / (nx * ny)) };
      double c[3];
      const double s = oracle.signedDistance(p, cell, c);
      const double value = s < 0 ? -w : w;
      band[seed] = 2;
      F[seed] = value;
      queue.assign(1, seed);
      while (!queue.empty())
      {
        const vtkIdType v = queue.back();
        queue.pop_back();
        const vtkIdType x = v % nx, y = (v / nx) % ny, z = v / (nx * ny);
        const vtkIdType nb[6] = { x > 0 ? v - 1 : -1, x + 1 < nx ? v + 1 : -1, y > 0 ? v - nx : -1,
          y + 1 < ny ? v + nx : -1, z > 0 ? v - nx * ny : -1, z + 1 < nz ? v + nx * ny : -1 };
        for (vtkIdType u : nb)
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

  vtkNew<vtkImageData> image;
  image->SetDimensions(static_cast<int>(nx), static_cast<int>(ny), static_cast<int>(nz));
  image->SetOrigin(g.origin);
  image->SetSpacing(h, h, h);
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, d);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->InterpolateAttributesOff();
  contour->Update();
  vtkPolyData* iso = contour->GetOutput();

  out.xyz.resize(static_cast<std::size_t>(3 * iso->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < iso->GetNumberOfPoints(); ++i)
  {
    iso->GetPoint(i, &out.xyz[3 * i]);
  }
  out.tris.clear();
  out.tris.reserve(static_cast<std::size_t>(iso->GetNumberOfPolys()));
  auto it = vtk::TakeSmartPointer(iso->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType np;
    const vtkIdType* ids;
    it->GetCurrentCell(np, ids);
    if (np == 3 && ids[0] != ids[1] && ids[1] != ids[2] && ids[0] != ids[2])
    {
      out.tris.push_back({ ids[0], ids[1], ids[2] });
    }
  }
  if (out.tris.empty())
  {
    why = "the offset surface is empty";
    return false;
  }
  return true;
}

/// Number of triangle pairs (a from A, b from B) that intersect, skipping pairs that share a
/// point when A and B are the same surface. Threaded.
vtkIdType countIntersections(const Surface& a, const Surface& b, const TriangleBins& bBins, bool same)
{
  std::atomic<vtkIdType> count(0);
  vtkSMPThreadLocal<std::vector<vtkIdType>> lists;
  vtkSMPTools::For(0, static_cast<vtkIdType>(a.tris.size()), [&](vtkIdType begin, vtkIdType end) {
    std::vector<vtkIdType>& cand = lists.Local();
    vtkIdType local = 0;
    for (vtkIdType t = begin; t < end; ++t)
    {
      const Triangle& ta = a.tris[t];
      double bbA[6];
      TriangleBins::box(a, ta, bbA);
      double P[3][3];
      for (int i = 0; i < 3; ++i)
      {
        for (int k = 0; k < 3; ++k)
        {
          P[i][k] = a.xyz[3 * ta[i] + k];
        }
      }
      bBins.query(bbA, cand);
      for (const vtkIdType u : cand)
      {
        const Triangle& tb = b.tris[u];
        if (same)
        {
          if (u <= t)
          {
            continue;
          }
          bool sharesPoint = false;
          for (auto x : ta)
          {
            for (auto y : tb)
            {
              sharesPoint |= (x == y);
            }
          }
          if (sharesPoint)
          {
            continue;
          }
        }
        double bbB[6];
        TriangleBins::box(b, tb, bbB);
        if (!boxesOverlap(bbA, bbB))
        {
          continue;
        }
        double Q[3][3];
        for (int i = 0; i < 3; ++i)
        {
          for (int k = 0; k < 3; ++k)
          {
            Q[i][k] = b.xyz[3 * tb[i] + k];
          }
        }
        int coplanar = 0;
        double x0[3], x1[3], sid[2];
        if (vtkIntersectionPolyDataFilter::TriangleTriangleIntersection(
              P[0], P[1], P[2], Q[0], Q[1], Q[2], coplanar, x0, x1, sid, 0.0))
        {
          ++local;
        }
      }
    }
    count += local;
  });
  return count.load();
}

/// True if the iso-surface at signed thickness t, on a grid of at most maxVoxels voxels, has
/// M0's components and Euler characteristic (no projection: only the topology is wanted).
bool topologyMatches(DistanceOracle& oracle, const Surface& m0, const hexshell::SurfaceReport& rep0,
  double t, double maxVoxels)
{
  double h = 0.5 * std::abs(t);
  Grid g = makeGrid(m0, t, h);
  if (g.voxels() > maxVoxels)
  {
    h *= std::cbrt(g.voxels() / maxVoxels) * 1.01;
    g = makeGrid(m0, t, h);
  }
  Surface s;
  std::string why;
  if (!levelSet(oracle, m0, t, g, s, why))
  {
    return false;
  }
  const hexshell::SurfaceReport r = hexshell::analyzeSurface(s.xyz, s.tris);
  // Degenerate triangles are allowed here: the slivers are only removed on the full path.
  return r.nonFinitePoints == 0 && r.boundaryEdges == 0 && r.nonManifoldEdges == 0 &&
    r.nonManifoldVertices == 0 && r.components == rep0.components &&
    r.eulerCharacteristic == rep0.eulerCharacteristic;
}

/// The largest thickness (same sign as d, |t| < |d|) whose offset keeps M0's topology, by
/// halving and then bisection on coarser grids; 0 if even |d| / 64 fails.
double safeThickness(DistanceOracle& oracle, const Surface& m0, const hexshell::SurfaceReport& rep0,
  double d, double maxVoxels)
{
  const double sign = d < 0 ? -1.0 : 1.0;
  double hi = std::abs(d), lo = 0.0, t = 0.5 * hi;
  for (int i = 0; i < 6 && lo == 0.0; ++i)
  {
    if (topologyMatches(oracle, m0, rep0, sign * t, maxVoxels))
    {
      lo = t;
    }
    else
    {
      hi = t;
      t *= 0.5;
    }
  }
  if (lo == 0.0)
  {
    return 0.0;
  }
  for (int i = 0; i < 5; ++i)
  {
    const double m = 0.5 * (lo + hi);
    (topologyMatches(oracle, m0, rep0, sign * m, maxVoxels) ? lo : hi) = m;
  }
  return sign * lo;
}

std::string num(double v)
{
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}

//------------------------------------------------------------------------------
vtkOffsetShell::vtkOffsetShell()
{
  this->SetNumberOfInputPorts(2);
}

vtkOffsetShell::~vtkOffsetShell() = default;

int vtkOffsetShell::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
/// Convert a polydata to a surface: polygons and strips triangulated, vertex and line cells
/// dropped, exactly equal points merged and unused points removed (in first-use order; when
/// nothing needs merging or removing the points keep their ids).
bool prepareSurface(vtkPolyData* input, const std::string& what, Surface& s,
  hexshell::SurfaceReport& report, std::string& why, std::string& warning)
{
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    why = what + " is empty: give a closed triangle surface.";
    return false;
  }
  if (input->GetNumberOfPolys() == 0 && input->GetNumberOfStrips() == 0)
  {
    std::ostringstream o;
    o << what << " has no polygons, only " << input->GetNumberOfVerts() << " vertex cells and "
      << input->GetNumberOfLines() << " lines: give a closed triangle surface.";
    why = o.str();
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream o;
      o << what << " has NaN or infinite coordinates (point " << i
        << " first): fix or remove those points.";
      why = o.str();
      return false;
    }
  }
  vtkSmartPointer<vtkPolyData> tri = input;
  bool needsTriangulation = input->GetNumberOfVerts() || input->GetNumberOfLines() || input->GetNumberOfStrips();
  if (!needsTriangulation)
  {
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal() && !needsTriangulation; it->GoToNextCell())
    {
      needsTriangulation = it->GetCurrentCell()->GetNumberOfIds() != 3;
    }
  }
  if (input->GetNumberOfVerts() || input->GetNumberOfLines())
  {
    std::ostringstream o;
    o << what << ": " << input->GetNumberOfVerts() << " vertex cells and " << input->GetNumberOfLines()
      << " lines are ignored (only its polygons make the surface).";
    warning = o.str();
  }
  if (needsTriangulation)
  {
    vtkNew<vtkPolyData> polysOnly;
    polysOnly->SetPoints(input->GetPoints());
    polysOnly->SetPolys(input->GetPolys());
    polysOnly->SetStrips(input->GetStrips());
    vtkNew<vtkTriangleFilter> tf;
    tf->SetInputData(polysOnly);
    tf->PassVertsOff();
    tf->PassLinesOff();
    tf->Update();
    tri = tf->GetOutput();
  }
  std::string conv;
  std::vector<double> xyz;
  std::vector<Triangle> tris;
  if (!hexshell::polyDataToTriangles(tri, xyz, tris, conv))
  {
    why = what + " is not a triangle surface: " + conv + ".";
    return false;
  }
  // Merge exactly equal points (sorted by coordinates), drop unused ones.
  const std::int64_t np = static_cast<std::int64_t>(xyz.size() / 3);
  std::vector<std::int64_t> order(static_cast<std::size_t>(np));
  for (std::int64_t i = 0; i < np; ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    for (int k = 0; k < 3; ++k)
    {
      if (xyz[3 * a + k] != xyz[3 * b + k])
      {
        return xyz[3 * a + k] < xyz[3 * b + k];
      }
    }
    return a < b;
  });
  std::vector<std::int64_t> rep(static_cast<std::size_t>(np));
  std::int64_t duplicates = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const std::int64_t a = order[i];
    if (i > 0)
    {
      const std::int64_t b = order[i - 1];
      if (xyz[3 * a] == xyz[3 * b] && xyz[3 * a + 1] == xyz[3 * b + 1] && xyz[3 * a + 2] == xyz[3 * b + 2])
      {
        rep[a] = rep[b];
        ++duplicates;
        continue;
      }
    }
    rep[a] = a;
  }
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  for (Triangle& t : tris)
  {
    for (auto& v : t)
    {
      v = rep[v];
      used[v] = 1;
    }
  }
  const bool compact = duplicates > 0 || std::find(used.begin(), used.end(), 0) != used.end();
  if (compact)
  {
    std::vector<std::int64_t> newId(static_cast<std::size_t>(np), -1);
    s.xyz.clear();
    for (Triangle& t : tris)
    {
      for (auto& v : t)
      {
        if (newId[v] < 0)
        {
          newId[v] = static_cast<std::int64_t>(s.xyz.size() / 3);
          s.xyz.insert(s.xyz.end(), &xyz[3 * v], &xyz[3 * v] + 3);
        }
        v = newId[v];
      }
    }
  }
  else
  {
    s.xyz.swap(xyz);
  }
  // Drop triangles that merging made degenerate only if they are exact repeats; report others.
  s.tris.swap(tris);
  report = hexshell::analyzeSurface(s.xyz, s.tris);
  if (!report.isValidClosedSurface())
  {
    why = what + " is not a valid closed surface. " + report.describeProblems();
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
int vtkOffsetShell::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* second = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ThicknessUsed = 0.0;
  this->MaximumDeviation = 0.0;
  this->MeanDeviation = 0.0;
  this->NumberOfOffsetTriangles = 0;

  // Phase 0: M0, checked and oriented outward.
  PhaseTimer timer;
  this->UpdateProgress(0.0);
  Surface m0;
  hexshell::SurfaceReport rep0;
  std::string why, warning;
  hexshell::PreparedInput prepared(this, output);
  if (!prepared.prepare(input, why))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  input = prepared.surface();
  if (!prepareSurface(input, "The input surface", m0, rep0, why, warning))
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  if (rep0.signedVolume < 0)
  {
    flip(m0);
  }
  DistanceOracle oracle0;
  if (!oracle0.build(m0, why))
  {
    vtkErrorMacro(<< "The input surface: " << why);
    return 0;
  }
  {
    const vtkIdType self = countIntersections(m0, m0, oracle0.bins, true);
    if (self > 0)
    {
      vtkErrorMacro(<< "The input surface intersects itself (" << self
                    << " pairs of non-adjacent triangles cross): the inside of the solid and "
                       "the sign of the distance are undefined; repair the self-intersections "
                       "(for example with a remeshing or mesh-repair tool).");
      return 0;
    }
  }
  this->UpdateProgress(0.1);
  timer.mark("input checks");

  Surface m1, fine;
  double h = 0.0;
  // The thickness used, in model units.
  const bool percent = this->ThicknessUnits == static_cast<int>(ThicknessUnitsType::PercentOfDiagonal);
  const double thickness = percent ? 0.01 * this->Thickness * rep0.diagonal : this->Thickness;
  // How to suggest another thickness in an error message: in the units the user set.
  auto suggest = [&](double value) {
    return percent ? "Thickness = " + num(100.0 * value / rep0.diagonal) + " (percent of the diagonal)"
                   : "Thickness = " + num(value);
  };
  std::function<bool()> retry;
  const bool given = second != nullptr;
  if (given)
  {
    // Phase 1 (given M1): checks of the SecondSurface input.
    hexshell::SurfaceReport rep1;
    if (!prepareSurface(second, "The SecondSurface input", m1, rep1, why, warning))
    {
      vtkErrorMacro(<< why);
      return 0;
    }
    if (rep1.components != rep0.components || rep1.eulerCharacteristic != rep0.eulerCharacteristic)
    {
      vtkErrorMacro(<< "The SecondSurface input has " << rep1.components << " components and Euler "
                    << "characteristic " << rep1.eulerCharacteristic << " (genus " << rep1.genus
                    << ") but the input surface has " << rep0.components << " and "
                    << rep0.eulerCharacteristic << " (genus " << rep0.genus
                    << "): give a second surface of the same topology.");
      return 0;
    }
    if (rep1.signedVolume < 0)
    {
      flip(m1);
    }
  }
  else
  {
    const double d = thickness;
    if (!std::isfinite(d) || d == 0.0)
    {
      vtkErrorMacro(<< "Thickness is " << num(this->Thickness)
                    << (percent ? " percent of the diagonal" : " model units")
                    << ": give a non-zero thickness (negative grows the shell inward, positive "
                       "outward; for example Thickness = 1 with ThicknessUnits PercentOfDiagonal).");
      return 0;
    }
    this->ThicknessUsed = d;
    const double ad = std::abs(d);
    // Phase 1: the grid.
    h = this->SampleSpacing > 0 ? this->SampleSpacing : 0.5 * ad;
    Grid grid = makeGrid(m0, d, h);
    if (grid.voxels() > this->MaximumNumberOfVoxels)
    {
      if (this->SampleSpacing > 0)
      {
        vtkErrorMacro(<< "SampleSpacing " << h << " needs a grid of " << grid.voxels()
                      << " voxels, more than MaximumNumberOfVoxels (" << this->MaximumNumberOfVoxels
                      << "): increase SampleSpacing or MaximumNumberOfVoxels.");
        return 0;
      }
      h *= std::cbrt(grid.voxels() / this->MaximumNumberOfVoxels) * 1.01;
      grid = makeGrid(m0, d, h);
      if (h > ad)
      {
        vtkErrorMacro(<< "|Thickness| = " << ad << " is too small for this model ("
                      << "bounding-box diagonal " << rep0.diagonal << "): the grid spacing "
                      << "would have to be " << h << " > |Thickness| to stay under "
                      << "MaximumNumberOfVoxels (" << this->MaximumNumberOfVoxels
                      << "); increase |Thickness| or MaximumNumberOfVoxels.");
        return 0;
      }
    }
    if (h > ad)
    {
      vtkWarningMacro(<< "SampleSpacing " << h << " is larger than |Thickness| " << ad
                      << ": thin parts of the offset may be missed.");
    }

    double meanEdge0 = 0.0;
    for (const Triangle& t : m0.tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double* a = &m0.xyz[3 * t[k]];
        const double* b = &m0.xyz[3 * t[(k + 1) % 3]];
        meanEdge0 += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      }
    }
    meanEdge0 /= 3.0 * double(m0.tris.size());

    // Phases 2-4 as one step, run again on a finer grid if M1 comes out folded (below).
    auto makeM1 = [&]() -> bool {
      // Phase 2: narrow-band signed distance and its iso-surface.
      oracle0.searchRadius = 2 * ad + 4 * h;
      const Grid grid = makeGrid(m0, d, h);
      if (!levelSet(oracle0, m0, d, grid, m1, why))
      {
        const double safe = safeThickness(oracle0, m0, rep0, d, std::min(this->MaximumNumberOfVoxels, 4e6));
        vtkErrorMacro(<< "Thickness " << d << " is too large for this model: " << why
                      << " (the solid is nowhere thicker than 2|d|); use a smaller |Thickness|"
                      << (safe != 0.0 ? ", for example " + suggest(0.9 * safe) + " (the largest safe "
                                        "thickness found is about " + num(safe) + ")"
                                      : std::string())
                      << ".");
        return false;
      }
      this->UpdateProgress(0.5);
    timer.mark("distance field + contour");

      // Phase 3: Newton projection of every vertex onto the exact offset (threaded).
      {
        vtkSMPThreadLocalObject<vtkGenericCell> cells;
        vtkSMPTools::For(0, static_cast<vtkIdType>(m1.xyz.size() / 3), [&](vtkIdType b, vtkIdType e) {
          vtkGenericCell* cell = cells.Local();
          for (vtkIdType i = b; i < e; ++i)
          {
            oracle0.project(&m1.xyz[3 * i], d, cell, ad + 1.5 * h);
          }
        });
      }
      this->UpdateProgress(0.7);
    timer.mark("projection");

      // Phase 4: collapse the slivers of marching cubes (edges much shorter than h), then
      // coarsen M1 to edges of about |d| (the grid resolves the offset's shape; M1 does not need
      // the grid's density). The coarse M1 is checked first and the fine one kept as fallback.
      {
        vtkNew<vtkGenericCell> cell;
        hexshell::collapseShortEdges(m1.xyz, m1.tris, 0.2 * h,
          [&](double p[3]) { oracle0.project(p, d, cell, ad + 0.5 * h); });
        fine = m1;
        hexshell::collapseShortEdges(m1.xyz, m1.tris, std::max(0.2 * h, std::min(0.8 * ad, meanEdge0)),
          [&](double p[3]) { oracle0.project(p, d, cell, 1.5 * ad); });
      }
      this->UpdateProgress(0.8);
      timer.mark("edge collapse");
      return true;
    };
    if (!makeM1())
    {
      return 0;
    }
    retry = [&]() -> bool {
      // A fold of M1 (where vertices from both sides of a crease of the offset were projected
      // onto it) is a sampling artefact: a finer grid resolves the crease.
      const double h2 = h / 1.5;
      if (this->SampleSpacing > 0 || makeGrid(m0, d, h2).voxels() > this->MaximumNumberOfVoxels)
      {
        return false;
      }
      h = h2;
      m1 = Surface();
      fine = Surface();
      return makeM1();
    };
  }

  // Phase 5: checks of M1 (orientation, topology, disjointness, self-intersection).
  DistanceOracle oracle1;
  auto verify = [&](Surface& cand, std::string& msg) -> int {
    if (hexshell::signedVolume(cand.xyz, cand.tris) < 0)
    {
      flip(cand);
    }
    const hexshell::SurfaceReport rep1 = hexshell::analyzeSurface(cand.xyz, cand.tris);
    if (!given &&
      (!rep1.isValidClosedSurface() || rep1.components != rep0.components ||
        rep1.eulerCharacteristic != rep0.eulerCharacteristic))
    {
      std::ostringstream o;
      o << "Thickness " << thickness << " is too large for this model: the offset surface has "
        << rep1.components << " components and Euler characteristic " << rep1.eulerCharacteristic
        << " (genus " << rep1.genus << ") where the input has " << rep0.components << " and "
        << rep0.eulerCharacteristic << " (genus " << rep0.genus << ")";
      if (!rep1.isValidClosedSurface())
      {
        o << " and is not a valid closed surface (" << rep1.describeProblems() << ")";
      }
      o << ": the offset "
        << (thickness < 0 ? "splits or loses a handle where the solid is thinner than 2|d|"
                                : "merges or fills a handle where parts are closer than 2|d|");
      msg = o.str();
      return 1;
    }
    std::string w;
    if (!oracle1.build(cand, w))
    {
      msg = (given ? "The SecondSurface input: " : "The offset surface: ") + w;
      return 2;
    }
    const vtkIdType cross01 = countIntersections(cand, m0, oracle0.bins, false);
    const vtkIdType self1 = countIntersections(cand, cand, oracle1.bins, true);
    if (cross01 || self1)
    {
      std::ostringstream o;
      o << (given ? "The SecondSurface input" : "The offset surface") << " intersects the input "
        << "surface in " << cross01 << " triangle pairs and itself in " << self1;
      msg = o.str();
      return 2;
    }
    return 0;
  };
  std::string msg;
  int status = verify(m1, msg);
  if (status == 2 && !given && !fine.tris.empty())
  {
    std::string msgFine;
    if (verify(fine, msgFine) != 0 && retry && retry())
    {
      status = verify(m1, msg);
    }
  }
  if (status != 0 && !given && !fine.tris.empty())
  {
    std::string msgFine;
    const int statusFine = verify(fine, msgFine);
    if (statusFine == 0)
    {
      m1.xyz.swap(fine.xyz);
      m1.tris.swap(fine.tris);
      oracle1.build(m1, msgFine); // it pointed at `fine`
    }
    status = statusFine;
    msg = statusFine ? msgFine : std::string();
  }
  if (status != 0)
  {
    if (given)
    {
      vtkErrorMacro(<< msg << ": give a second surface disjoint from the input surface.");
    }
    else if (status == 1)
    {
      this->UpdateProgress(0.85);
      const double safe =
        safeThickness(oracle0, m0, rep0, thickness, std::min(this->MaximumNumberOfVoxels, 4e6));
      std::ostringstream o;
      o << msg << ". ";
      if (safe != 0.0)
      {
        o << "The largest safe thickness found is about " << num(safe)
          << " (bisection on a coarser grid); use for example " << suggest(0.9 * safe) << ".";
      }
      else
      {
        o << "No thickness down to |d|/64 keeps the topology: check the input surface.";
      }
      vtkErrorMacro(<< o.str());
    }
    else
    {
      vtkErrorMacro(<< msg << ": use a smaller |Thickness| or a smaller SampleSpacing.");
    }
    return 0;
  }
  timer.mark("M1 checks");

  // Every M1 vertex at a positive distance from M0, on one side; nesting by the sign.
  double minDist = VTK_DOUBLE_MAX, maxDev = 0.0, sumDev = 0.0;
  int side = 0;
  bool mixed = false;
  {
    const double ad = std::abs(thickness);
    const vtkIdType n1 = static_cast<vtkIdType>(m1.xyz.size() / 3);
    std::vector<double> sd(static_cast<std::size_t>(n1));
    vtkSMPThreadLocalObject<vtkGenericCell> cells;
    vtkSMPTools::For(0, n1, [&](vtkIdType b, vtkIdType e) {
      vtkGenericCell* cell = cells.Local();
      for (vtkIdType i = b; i < e; ++i)
      {
        double c[3];
        sd[i] = oracle0.signedDistance(&m1.xyz[3 * i], cell, c, nullptr, given ? 0.0 : ad * (1 + 1e-3));
      }
    });
    for (const double s : sd)
    {
      minDist = std::min(minDist, std::abs(s));
      const int sgn = s < 0 ? -1 : 1;
      if (side == 0)
      {
        side = sgn;
      }
      mixed |= sgn != side;
      if (!given)
      {
        const double dev = std::abs(std::abs(s) - ad) / ad;
        maxDev = std::max(maxDev, dev);
        sumDev += dev;
      }
    }
  }
  if (minDist <= 0 || mixed)
  {
    vtkErrorMacro(<< (given ? "The SecondSurface input" : "The offset surface")
                  << " touches or crosses the input surface (closest vertex distance " << minDist
                  << (mixed ? ", vertices on both sides" : "") << "): "
                  << (given ? "give a second surface disjoint from the input."
                            : "use a smaller |Thickness|."));
    return 0;
  }
  if (given && side > 0)
  {
    // M1 outside M0: M0 must then lie inside M1.
    vtkNew<vtkGenericCell> cell;
    double c[3];
    if (oracle1.signedDistance(&m0.xyz[0], cell, c) >= 0)
    {
      vtkErrorMacro(<< "The SecondSurface input and the input surface are not nested (neither "
                       "lies inside the other): give a second surface that encloses the input "
                       "or lies inside it.");
      return 0;
    }
  }
  this->UpdateProgress(0.95);

  // Phase 6: output, M0 then M1.
  const std::size_t n0 = m0.xyz.size() / 3;
  Surface both = m0;
  both.xyz.insert(both.xyz.end(), m1.xyz.begin(), m1.xyz.end());
  for (Triangle t : m1.tris)
  {
    for (auto& v : t)
    {
      v += static_cast<std::int64_t>(n0);
    }
    both.tris.push_back(t);
  }
  vtkSmartPointer<vtkPolyData> pd = toPolyData(both);
  output->ShallowCopy(pd);
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("ShellBoundary");
  boundary->SetNumberOfValues(static_cast<vtkIdType>(both.tris.size()));
  for (std::size_t t = 0; t < both.tris.size(); ++t)
  {
    boundary->SetValue(static_cast<vtkIdType>(t), t < m0.tris.size() ? 0 : 1);
  }
  output->GetCellData()->AddArray(boundary);
  if (!given)
  {
    hexshell::setFieldValue(output->GetFieldData(), "Thickness", thickness);
    this->MaximumDeviation = maxDev;
    this->MeanDeviation = m1.xyz.empty() ? 0.0 : sumDev / double(m1.xyz.size() / 3);
    hexshell::setFieldValue(output->GetFieldData(), "OffsetDeviationMaximum", this->MaximumDeviation);
    hexshell::setFieldValue(output->GetFieldData(), "OffsetDeviationMean", this->MeanDeviation);
  }
  hexshell::setFieldValue(output->GetFieldData(), "SampleSpacing", h);
  this->NumberOfOffsetTriangles = static_cast<vtkIdType>(m1.tris.size());
  this->UpdateProgress(1.0);
  timer.mark("output");
  return 1;
}

//------------------------------------------------------------------------------
void vtkOffsetShell::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thickness: " << this->Thickness << "\n";
  os << indent << "ThicknessUnits: "
     << (this->ThicknessUnits == static_cast<int>(ThicknessUnitsType::ModelUnits) ? "ModelUnits"
                                                                                   : "PercentOfDiagonal")
     << "\n";
  os << indent << "ThicknessUsed: " << this->ThicknessUsed << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "MaximumNumberOfVoxels: " << this->MaximumNumberOfVoxels << "\n";
  os << indent << "MaximumDeviation: " << this->MaximumDeviation << "\n";
  os << indent << "MeanDeviation: " << this->MeanDeviation << "\n";
  os << indent << "NumberOfOffsetTriangles: " << this->NumberOfOffsetTriangles << "\n";
}
