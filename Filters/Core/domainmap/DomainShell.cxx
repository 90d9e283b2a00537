// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
#include "domainmap/DomainShell.h"

#include "common/Vector3.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexshell
{
namespace
{
// The faces of a VTK tetrahedron and hexahedron (outward for a positive cell).
const int tetFaces[4][3] = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 2, 1 } };
const int hexFaces[6][4] = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 },
  { 0, 3, 2, 1 }, { 4, 5, 6, 7 } };
}

Result DomainShell::setUp(DomainShape shape, const std::vector<double>& domain,
  const FaceList& p0Faces, double thickness, int direction)
{
  Result r;
  this->shape_ = shape;
  this->thickness_ = thickness;
  this->direction_ = direction < 0 ? -1 : 1;
  const std::size_t np = domain.size() / 3;
  if (np == 0)
  {
    r.fail(Status::InvalidInput, "no domain coordinates to set the domain shell up from");
    return r;
  }
  if (!(thickness > 0.0) || !std::isfinite(thickness))
  {
    r.fail(Status::InvalidInput,
      "the domain shell's thickness must be positive and finite, not " + formatNumber(thickness));
    return r;
  }
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d)
  {
    lo[d] = std::numeric_limits<double>::max();
    hi[d] = -lo[d];
  }
  this->halfHeight_ = 0.0;
  for (std::size_t i = 0; i < np; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      const double v = domain[3 * i + d];
      if (!std::isfinite(v))
      {
        r.fail(Status::InvalidInput,
          "DomainCoordinates of point " + std::to_string(i) + " is not finite");
        return r;
      }
      lo[d] = std::min(lo[d], v);
      hi[d] = std::max(hi[d], v);
    }
    this->halfHeight_ = std::max(this->halfHeight_, std::abs(domain[3 * i + 2]));
  }
  this->diagonal_ = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
    (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  this->tolerance_ = 1e-6 * std::max(this->diagonal_, 1e-300);
  this->faces_.clear();
  if (shape != DomainShape::Polycube)
  {
    return r;
  }

  // Phase 1: each face of P0 as an axis-aligned face (the axis of its largest normal
  // component; P0's faces are axis-aligned, so the other components are rounding). The faces
  // come oriented alike (from consistently oriented cells), but which way is outward is told
  // by the sign of the volume they enclose.
  double volume = 0.0;
  for (std::int64_t f = 0; f < p0Faces.size(); ++f)
  {
    const std::int64_t b = p0Faces.offsets[f], e = p0Faces.offsets[f + 1];
    if (e - b < 3)
    {
      continue;
    }
    double n[3] = { 0, 0, 0 };
    const double* c0 = &domain[3 * p0Faces.nodes[b]];
    AxisFace face;
    for (int d = 0; d < 3; ++d)
    {
      face.lo[d] = face.hi[d] = c0[d];
    }
    for (std::int64_t k = b; k < e; ++k)
    {
      const double* p = &domain[3 * p0Faces.nodes[k]];
      const double* q = &domain[3 * p0Faces.nodes[k + 1 < e ? k + 1 : b]];
      double u[3], v[3], c[3];
      sub3(p, c0, u);
      sub3(q, c0, v);
      cross3(u, v, c);
      volume += dot3(c0, c);
      for (int d = 0; d < 3; ++d)
      {
        n[d] += c[d];
        face.lo[d] = std::min(face.lo[d], p[d]);
        face.hi[d] = std::max(face.hi[d], p[d]);
      }
    }
    if (norm3(n) == 0.0)
    {
      continue; // a degenerate face carries no direction
    }
    int axis = 0;
    for (int d = 1; d < 3; ++d)
    {
      axis = std::abs(n[d]) > std::abs(n[axis]) ? d : axis;
    }
    face.axis = axis;
    face.sign = n[axis] > 0 ? 1.0 : -1.0;
    face.plane = 0.5 * (face.lo[axis] + face.hi[axis]);
    this->faces_.push_back(face);
  }
  for (AxisFace& face : this->faces_)
  {
    face.sign = volume < 0 ? -face.sign : face.sign;
  }
  if (this->faces_.empty())
  {
    r.fail(Status::InvalidInput,
      "the polycube domain needs P0's faces (the reference mesh's faces on M0 or M1), and "
      "there are none");
    return r;
  }

  // Phase 2: bins of about one face each, every face in the bins its box overlaps.
  const double nf = static_cast<double>(this->faces_.size());
  double extent[3];
  for (int d = 0; d < 3; ++d)
  {
    extent[d] = std::max(hi[d] - lo[d], this->tolerance_);
  }
  const double cell = std::cbrt(extent[0] * extent[1] * extent[2] / nf);
  for (int d = 0; d < 3; ++d)
  {
    this->bins_[d] = std::clamp(static_cast<int>(extent[d] / std::max(cell, 1e-300)), 1, 256);
    this->lo_[d] = lo[d];
    this->binSize_[d] = extent[d] / this->bins_[d];
  }
  const std::size_t nb = static_cast<std::size_t>(this->bins_[0]) * this->bins_[1] * this->bins_[2];
  std::vector<std::int64_t> count(nb + 1, 0);
  auto forBins = [&](const AxisFace& f, auto&& fn) {
    double a[3], z[3];
    for (int d = 0; d < 3; ++d)
    {
      a[d] = f.lo[d] - this->tolerance_;
      z[d] = f.hi[d] + this->tolerance_;
    }
    int bl[3], bh[3];
    this->binOf(a, bl);
    this->binOf(z, bh);
    for (int i = bl[0]; i <= bh[0]; ++i)
      for (int j = bl[1]; j <= bh[1]; ++j)
        for (int k = bl[2]; k <= bh[2]; ++k)
          fn((static_cast<std::size_t>(k) * this->bins_[1] + j) * this->bins_[0] + i);
  };
  for (const AxisFace& f : this->faces_)
  {
    forBins(f, [&](std::size_t b) { ++count[b + 1]; });
  }
  for (std::size_t b = 0; b < nb; ++b)
  {
    count[b + 1] += count[b];
  }
  this->binStart_ = count;
  this->binFaces_.assign(static_cast<std::size_t>(count[nb]), 0);
  for (std::size_t i = 0; i < this->faces_.size(); ++i)
  {
    forBins(this->faces_[i],
      [&](std::size_t b) { this->binFaces_[static_cast<std::size_t>(count[b]++)] = i; });
  }
  return r;
}

void DomainShell::binOf(const double p[3], int b[3]) const
{
  for (int d = 0; d < 3; ++d)
  {
    const double t = std::floor((p[d] - this->lo_[d]) / this->binSize_[d]);
    b[d] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(this->bins_[d] - 1)));
  }
}

double DomainShell::faceDistance(const AxisFace& face, const double p[3]) const
{
  double d2 = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    const double q = d == face.axis ? face.plane : std::clamp(p[d], face.lo[d], face.hi[d]);
    d2 += (p[d] - q) * (p[d] - q);
  }
  return std::sqrt(d2);
}

void DomainShell::polycubeNormal(const double p0[3], double n[3]) const
{
  // The faces within the tolerance of the nearest one: those of the point's bin and its
  // neighbours, or all faces for a point that none of them is near.
  double best = std::numeric_limits<double>::max();
  std::vector<std::int64_t> near;
  int b[3];
  this->binOf(p0, b);
  for (int pass = 0; pass < 2 && near.empty(); ++pass)
  {
    auto consider = [&](std::int64_t i) {
      const double dist = this->faceDistance(this->faces_[static_cast<std::size_t>(i)], p0);
      if (dist < best - this->tolerance_)
      {
        near.clear();
      }
      if (dist <= best + this->tolerance_)
      {
        near.push_back(i);
        best = std::min(best, dist);
      }
    };
    if (pass == 0)
    {
      for (int i = std::max(b[0] - 1, 0); i <= std::min(b[0] + 1, this->bins_[0] - 1); ++i)
        for (int j = std::max(b[1] - 1, 0); j <= std::min(b[1] + 1, this->bins_[1] - 1); ++j)
          for (int k = std::max(b[2] - 1, 0); k <= std::min(b[2] + 1, this->bins_[2] - 1); ++k)
          {
            const std::size_t bin = (static_cast<std::size_t>(k) * this->bins_[1] + j) * this->bins_[0] + i;
            for (std::int64_t s = this->binStart_[bin]; s < this->binStart_[bin + 1]; ++s)
            {
              consider(this->binFaces_[static_cast<std::size_t>(s)]);
            }
          }
      // A face beyond the neighbouring bins could be nearer than one found farther than a bin.
      const double reach = std::min({ this->binSize_[0], this->binSize_[1], this->binSize_[2] });
      if (best > reach)
      {
        near.clear();
        best = std::numeric_limits<double>::max();
      }
    }
    else
    {
      for (std::size_t i = 0; i < this->faces_.size(); ++i)
      {
        consider(static_cast<std::int64_t>(i));
      }
    }
  }
  bool seen[3][2] = { { false, false }, { false, false }, { false, false } };
  n[0] = n[1] = n[2] = 0.0;
  for (std::int64_t i : near)
  {
    const AxisFace& f = this->faces_[static_cast<std::size_t>(i)];
    if (this->faceDistance(f, p0) > best + this->tolerance_)
    {
      continue;
    }
    bool& s = seen[f.axis][f.sign > 0 ? 0 : 1];
    if (!s)
    {
      s = true;
      n[f.axis] += f.sign;
    }
  }
}

void DomainShell::normal(const double p0[3], double n[3]) const
{
  switch (this->shape_)
  {
    case DomainShape::Sphere:
    {
      n[0] = p0[0];
      n[1] = p0[1];
      n[2] = p0[2];
      if (normalize3(n) == 0.0)
      {
        n[2] = 1.0;
      }
      return;
    }
    case DomainShape::Cylinder:
    {
      const double r = std::sqrt(p0[0] * p0[0] + p0[1] * p0[1]);
      const double dz = this->halfHeight_ - std::abs(p0[2]);
      bool onCap = dz <= this->tolerance_;
      bool onSide = r >= 1.0 - this->tolerance_;
      if (!onCap && !onSide)
      {
        // Off the domain: the nearer one's normal.
        (dz < 1.0 - r ? onCap : onSide) = true;
      }
      n[0] = n[1] = n[2] = 0.0;
      if (onCap)
      {
        n[2] = p0[2] >= 0 ? 1.0 : -1.0;
      }
      if (onSide && r > 0.0)
      {
        n[0] = p0[0] / r;
        n[1] = p0[1] / r;
      }
      return;
    }
    case DomainShape::Polycube:
    default:
      this->polycubeNormal(p0, n);
      return;
  }
}

void DomainShell::place(const double p0[3], double f, double X[3]) const
{
  double n[3];
  this->normal(p0, n);
  const double t = this->direction_ * this->thickness_ * f;
  for (int d = 0; d < 3; ++d)
  {
    X[d] = p0[d] + t * n[d];
  }
}

void DomainShell::project(double p[3]) const
{
  if (this->shape_ == DomainShape::Sphere)
  {
    double n[3] = { p[0], p[1], p[2] };
    if (normalize3(n) > 0.0)
    {
      std::copy(n, n + 3, p);
    }
  }
  else if (this->shape_ == DomainShape::Cylinder)
  {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    const double dz = this->halfHeight_ - std::abs(p[2]);
    if (std::abs(dz) < std::abs(1.0 - r) || r == 0.0)
    {
      p[2] = p[2] >= 0 ? this->halfHeight_ : -this->halfHeight_;
      if (r > 1.0)
      {
        p[0] /= r;
        p[1] /= r;
      }
    }
    else
    {
      p[0] /= r;
      p[1] /= r;
      if (dz < 0.0)
      {
        p[2] = p[2] >= 0 ? this->halfHeight_ : -this->halfHeight_;
      }
    }
  }
}

bool DomainShell::invert(const double X[3], double p0[3], double& f) const
{
  const double sh = this->direction_ * this->thickness_;
  double q[3] = { X[0], X[1], X[2] }, t = 0.0;
  double n[3];
  this->normal(p0, n);
  switch (this->shape_)
  {
    case DomainShape::Sphere:
    {
      // X = q (1 + t): q is X's direction.
      t = normalize3(q) - 1.0;
      if (!(t > -1.0))
      {
        return false;
      }
      break;
    }
    case DomainShape::Cylinder:
    {
      if (n[2] != 0.0 && n[0] == 0.0 && n[1] == 0.0)
      {
        // A cap: X = q + t (0, 0, +-1), q on the cap's plane.
        q[2] = n[2] > 0 ? this->halfHeight_ : -this->halfHeight_;
        t = (X[2] - q[2]) * n[2];
        if (q[0] * q[0] + q[1] * q[1] > 1.0)
        {
          return false;
        }
      }
      else if (n[2] == 0.0)
      {
        // The side: X = q + t (q_x, q_y, 0), q on the unit circle at X's height.
        const double r = std::sqrt(X[0] * X[0] + X[1] * X[1]);
        if (!(r > 0.0) || std::abs(X[2]) > this->halfHeight_)
        {
          return false;
        }
        q[0] = X[0] / r;
        q[1] = X[1] / r;
        t = r - 1.0;
      }
      else
      {
        return false; // a rim
      }
      break;
    }
    case DomainShape::Polycube:
    {
      // One face: X = q + t n, q in the face's plane (p0's coordinate along the axis).
      int axis = -1;
      for (int d = 0; d < 3; ++d)
      {
        if (n[d] != 0.0)
        {
          if (axis >= 0 || std::abs(n[d]) != 1.0)
          {
            return false; // an edge or a corner
          }
          axis = d;
        }
      }
      if (axis < 0)
      {
        return false;
      }
      q[axis] = p0[axis];
      t = (X[axis] - q[axis]) * n[axis];
      double m[3];
      this->normal(q, m);
      if (m[0] != n[0] || m[1] != n[1] || m[2] != n[2])
      {
        return false; // q left the face
      }
      break;
    }
  }
  std::copy(q, q + 3, p0);
  f = t / sh;
  return true;
}

double cellVolumeSign(const std::int64_t* nodes, int count, const std::vector<double>& xyz)
{
  auto p = [&](int i) { return &xyz[3 * static_cast<std::size_t>(nodes[i])]; };
  double a[3], b[3], c[3], x[3];
  if (count == 4)
  {
    sub3(p(1), p(0), a);
    sub3(p(2), p(0), b);
    sub3(p(3), p(0), c);
  }
  else if (count == 8)
  {
    // The trilinear map's derivatives at the centre: the mean edge vector in each direction.
    const int edges[3][4][2] = { { { 0, 1 }, { 3, 2 }, { 4, 5 }, { 7, 6 } },
      { { 0, 3 }, { 1, 2 }, { 4, 7 }, { 5, 6 } }, { { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } } };
    double* out[3] = { a, b, c };
    for (int dir = 0; dir < 3; ++dir)
    {
      out[dir][0] = out[dir][1] = out[dir][2] = 0.0;
      for (const auto& e : edges[dir])
      {
        for (int d = 0; d < 3; ++d)
        {
          out[dir][d] += p(e[1])[d] - p(e[0])[d];
        }
      }
    }
  }
  else
  {
    return 0.0;
  }
  cross3(b, c, x);
  return dot3(a, x);
}

int orientationSign(
  const std::vector<double>& points, const std::vector<double>& image, const CellList& cells)
{
  std::int64_t agree = 0, disagree = 0;
  for (std::int64_t c = 0; c < cells.size(); ++c)
  {
    const int n = static_cast<int>(cells.offsets[c + 1] - cells.offsets[c]);
    const std::int64_t* nodes = &cells.nodes[static_cast<std::size_t>(cells.offsets[c])];
    const double vm = cellVolumeSign(nodes, n, points), vp = cellVolumeSign(nodes, n, image);
    if (vm != 0.0 && vp != 0.0)
    {
      ((vm > 0) == (vp > 0) ? agree : disagree)++;
    }
  }
  return disagree > agree ? -1 : 1;
}

std::int64_t countInvertedCells(
  const std::vector<double>& points, const std::vector<double>& image, const CellList& cells)
{
  std::int64_t inverted = 0;
  for (std::int64_t c = 0; c < cells.size(); ++c)
  {
    const int n = static_cast<int>(cells.offsets[c + 1] - cells.offsets[c]);
    const std::int64_t* nodes = &cells.nodes[static_cast<std::size_t>(cells.offsets[c])];
    const double vm = cellVolumeSign(nodes, n, points), vp = cellVolumeSign(nodes, n, image);
    inverted += (vp == 0.0 || (vm > 0) != (vp > 0)) ? 1 : 0;
  }
  return inverted;
}

FaceList levelFaces(const CellList& cells, const std::vector<double>& level, double tolerance)
{
  FaceList out;
  for (int side = 0; side < 2 && out.size() == 0; ++side)
  {
    auto onSide = [&](std::int64_t p) {
      const double f = level[static_cast<std::size_t>(p)];
      return side == 0 ? f <= tolerance : f >= 1.0 - tolerance;
    };
    for (std::int64_t c = 0; c < cells.size(); ++c)
    {
      const std::int64_t* nodes = &cells.nodes[static_cast<std::size_t>(cells.offsets[c])];
      const std::int64_t n = cells.offsets[c + 1] - cells.offsets[c];
      auto add = [&](const int* face, int k) {
        for (int i = 0; i < k; ++i)
        {
          if (!onSide(nodes[face[i]]))
          {
            return;
          }
        }
        for (int i = 0; i < k; ++i)
        {
          out.nodes.push_back(nodes[face[i]]);
        }
        out.offsets.push_back(static_cast<std::int64_t>(out.nodes.size()));
      };
      if (n == 4)
      {
        for (const auto& f : tetFaces)
        {
          add(f, 3);
        }
      }
      else if (n == 8)
      {
        for (const auto& f : hexFaces)
        {
          add(f, 4);
        }
      }
    }
  }
  return out;
}
}
