// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Steps 4-5 of Polycube.h: positions on P0, quantization to the lattice, checks, distortion.
#include "Polycube.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace hexshell
{

namespace
{
struct DisjointSets
{
  std::vector<int> parent;
  explicit DisjointSets(int n)
    : parent(n)
  {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int a)
  {
    while (parent[a] != a)
    {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

/// A polycube edge: the chain of boundary vertices between two corners, between two charts.
struct Segment
{
  std::int64_t from = -1, to = -1;
  int chartA = -1, chartB = -1;
  std::vector<std::int64_t> chain; ///< from .. to
};

double dist3(const double* a, const double* b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

/// Chains of chart-boundary edges between corners (loops without a corner are skipped: the
/// labeling check reports them).
std::vector<Segment> extractSegments(const PolycubeMesh& mesh, const ChartStructure& cs)
{
  const std::int64_t nv = mesh.numberOfPoints;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<std::vector<std::int64_t>> bnbr(nv);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      if (a < b && cs.chartOfTriangle[t] != cs.chartOfTriangle[mesh.adjacent[t][i]])
      {
        bnbr[a].push_back(b);
        bnbr[b].push_back(a);
      }
    }
  }
  auto isCorner = [&](std::int64_t v) { return cs.chartsOfVertex[v].size() >= 3; };
  auto edgeCharts = [&](std::int64_t a, std::int64_t b, int& ca, int& cb) {
    for (std::int64_t t : mesh.fans[a])
    {
      for (int i = 0; i < 3; ++i)
      {
        if (mesh.tris[t][i] == a && mesh.tris[t][(i + 1) % 3] == b)
        {
          ca = cs.chartOfTriangle[t];
          cb = cs.chartOfTriangle[mesh.adjacent[t][i]];
          return;
        }
      }
    }
  };
  std::vector<Segment> segs;
  std::vector<char> visitedStart(nv, 0);
  for (std::int64_t c : cs.corners)
  {
    for (std::int64_t first : bnbr[c])
    {
      // Walk once per direction; keep the segment only from its smaller end (or both ends
      // equal: a segment from a corner back to itself, kept once by its first edge order).
      Segment s;
      s.from = c;
      s.chain.push_back(c);
      std::int64_t prev = c, cur = first;
      edgeCharts(c, first, s.chartA, s.chartB);
      std::size_t guard = 0;
      while (!isCorner(cur) && guard++ < static_cast<std::size_t>(nv))
      {
        s.chain.push_back(cur);
        std::int64_t nxt = -1;
        for (std::int64_t w : bnbr[cur])
        {
          if (w != prev)
          {
            nxt = w;
            break;
          }
        }
        if (nxt < 0)
        {
          break;
        }
        prev = cur;
        cur = nxt;
      }
      s.chain.push_back(cur);
      s.to = cur;
      const std::int64_t second = s.chain[1];
      const std::int64_t penult = s.chain[s.chain.size() - 2];
      if (s.from < s.to || (s.from == s.to && second < penult) ||
        (s.from == s.to && second == penult && s.chain.size() <= 2 && first < c))
      {
        segs.push_back(std::move(s));
      }
    }
  }
  (void)visitedStart;
  return segs;
}

/// Per axis d, the least squares of sum w |p_i - p_j - (y_i - y_j)|^2 (targetWeight 1) or of
/// sum w |p_i - p_j|^2 (targetWeight 0) over the unknowns, every other coordinate held at
/// `coords`; `unknownOf[v]` is the unknown of vertex v in this axis (or -1: held), unknowns
/// [0, nUnknowns). Plus a tiny anchor to `target` that removes the null space.
bool solveAxis(const PolycubeMesh& mesh, const std::vector<double>& target,
  const std::vector<std::array<double, 3>>& w, int d, const std::vector<int>& unknownOf,
  int nUnknowns, double targetWeight, std::vector<double>& coords, std::vector<double>* unknownValues)
{
  if (nUnknowns == 0)
  {
    return true;
  }
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(12 * nt);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nUnknowns);
  std::vector<double> diag(nUnknowns, 0.0), anchorSum(nUnknowns, 0.0);
  std::vector<int> members(nUnknowns, 0);
  double wsum = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      const int ua = unknownOf[a], ub = unknownOf[b];
      const double wi = w[t][i];
      wsum += wi;
      const double g = targetWeight * (target[3 * a + d] - target[3 * b + d]);
      if (ua >= 0 && ua == ub)
      {
        continue;
      }
      if (ua >= 0)
      {
        trip.emplace_back(ua, ua, wi);
        rhs[ua] += wi * g;
        if (ub >= 0)
        {
          trip.emplace_back(ua, ub, -wi);
        }
        else
        {
          rhs[ua] += wi * coords[3 * b + d];
        }
      }
      if (ub >= 0)
      {
        trip.emplace_back(ub, ub, wi);
        rhs[ub] -= wi * g;
        if (ua >= 0)
        {
          trip.emplace_back(ub, ua, -wi);
        }
        else
        {
          rhs[ub] += wi * coords[3 * a + d];
        }
      }
    }
  }
  const double eps = 1e-8 * wsum / static_cast<double>(3 * nt);
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    const int u = unknownOf[v];
    if (u >= 0)
    {
      trip.emplace_back(u, u, eps);
      rhs[u] += eps * target[3 * v + d];
    }
  }
  Eigen::SparseMatrix<double> A(nUnknowns, nUnknowns);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    if (unknownOf[v] >= 0)
    {
      coords[3 * v + d] = x[unknownOf[v]];
    }
  }
  if (unknownValues)
  {
    unknownValues->assign(x.data(), x.data() + nUnknowns);
  }
  return true;
}

/// Signed area (w.r.t. the label's outward axis) of triangle t on P0.
double faceArea(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& x, std::int64_t t)
{
  const int l = labels[t], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
  const double* x0 = &x[3 * mesh.tris[t][0]];
  const double* x1 = &x[3 * mesh.tris[t][1]];
  const double* x2 = &x[3 * mesh.tris[t][2]];
  return 0.5 * labelSign(l) *
    ((x1[pu] - x0[pu]) * (x2[pv] - x0[pv]) - (x1[pv] - x0[pv]) * (x2[pu] - x0[pu]));
}

/// Moves vertex v to the centre of its kernel: the points of its plane (interior vertex: 2D)
/// or of its polycube edge (boundary vertex: 1D) from which every triangle around it has
/// positive area (at least `margin` times its opposite edge squared). Corners do not move.
/// Returns false when the kernel is empty (v stays).
bool moveIntoKernel(const PolycubeMesh& mesh, const ChartStructure& cs, const std::vector<int>& labels,
  std::vector<double>& x, std::int64_t v, double margin)
{
  const auto& cv = cs.chartsOfVertex[v];
  const auto& fan = mesh.fans[v];
  if (cv.size() == 1)
  {
    const int l = cs.chartLabel[cv[0]], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
    const double s = labelSign(l);
    // Half-planes g . p >= h, then Sutherland-Hodgman clipping of a box around the ring.
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    std::vector<std::array<double, 3>> hp;
    for (std::int64_t f : fan)
    {
      int k = 0;
      while (mesh.tris[f][k] != v)
      {
        ++k;
      }
      const double* b = &x[3 * mesh.tris[f][(k + 1) % 3]];
      const double* c = &x[3 * mesh.tris[f][(k + 2) % 3]];
      const double bu = b[pu], bv = b[pv], cu = c[pu], cvv = c[pv];
      const double len2 = (bu - cu) * (bu - cu) + (bv - cvv) * (bv - cvv);
      hp.push_back({ s * (bv - cvv), s * (cu - bu), margin * len2 - s * (bu * cvv - bv * cu) });
      lo[0] = std::min({ lo[0], bu, cu });
      lo[1] = std::min({ lo[1], bv, cvv });
      hi[0] = std::max({ hi[0], bu, cu });
      hi[1] = std::max({ hi[1], bv, cvv });
    }
    std::vector<std::array<double, 2>> poly = { { lo[0], lo[1] }, { hi[0], lo[1] },
      { hi[0], hi[1] }, { lo[0], hi[1] } };
    std::vector<std::array<double, 2>> out;
    for (const auto& h : hp)
    {
      out.clear();
      const std::size_t n = poly.size();
      for (std::size_t i = 0; i < n; ++i)
      {
        const auto& P = poly[i];
        const auto& Q = poly[(i + 1) % n];
        const double dp = h[0] * P[0] + h[1] * P[1] - h[2];
        const double dq = h[0] * Q[0] + h[1] * Q[1] - h[2];
        if (dp >= 0)
        {
          out.push_back(P);
        }
        if ((dp >= 0) != (dq >= 0))
        {
          const double r = dp / (dp - dq);
          out.push_back({ P[0] + r * (Q[0] - P[0]), P[1] + r * (Q[1] - P[1]) });
        }
      }
      poly.swap(out);
      if (poly.size() < 3)
      {
        return false;
      }
    }
    // Area centroid of the kernel.
    double A = 0, cx = 0, cy = 0;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto& P = poly[i];
      const auto& Q = poly[(i + 1) % n];
      const double cr = P[0] * Q[1] - Q[0] * P[1];
      A += cr;
      cx += (P[0] + Q[0]) * cr;
      cy += (P[1] + Q[1]) * cr;
    }
    if (std::abs(A) < 1e-300)
    {
      return false;
    }
    x[3 * v + pu] = cx / (3 * A);
    x[3 * v + pv] = cy / (3 * A);
    return true;
  }
  if (cv.size() == 2)
  {
    const int a0 = labelAxis(cs.chartLabel[cv[0]]), a1 = labelAxis(cs.chartLabel[cv[1]]);
    if (a0 == a1)
    {
      return false;
    }
    const int t = 3 - a0 - a1;
    double lo = -1e300, hi = 1e300;
    for (std::int64_t f : fan)
    {
      const int l = labels[f], a = labelAxis(l), pu = (a + 1) % 3, pv = (a + 2) % 3;
      const double s = labelSign(l);
      int k = 0;
      while (mesh.tris[f][k] != v)
      {
        ++k;
      }
      const double* b = &x[3 * mesh.tris[f][(k + 1) % 3]];
      const double* c = &x[3 * mesh.tris[f][(k + 2) % 3]];
      const double bu = b[pu], bv = b[pv], cu = c[pu], cvv = c[pv];
      const double len2 = (bu - cu) * (bu - cu) + (bv - cvv) * (bv - cvv);
      double coef, cst;
      if (t == pu)
      {
        coef = s * (bv - cvv);
        cst = s * ((bu * cvv - bv * cu) + x[3 * v + pv] * (cu - bu));
      }
      else
      {
        coef = s * (cu - bu);
        cst = s * ((bu * cvv - bv * cu) + x[3 * v + pu] * (bv - cvv));
      }
      const double need = margin * len2 - cst;
      if (std::abs(coef) < 1e-300)
      {
        if (need > 0)
        {
          return false;
        }
        continue;
      }
      if (coef > 0)
      {
        lo = std::max(lo, need / coef);
      }
      else
      {
        hi = std::min(hi, need / coef);
      }
    }
    if (!(lo < hi) || lo < -1e299 || hi > 1e299)
    {
      return false;
    }
    x[3 * v + t] = 0.5 * (lo + hi);
    return true;
  }
  return false;
}

/// Local untangling: vertices of flipped triangles (and, when that stalls, a widening ring
/// around them) move into their kernels, Gauss-Seidel, until no triangle is flipped. A move
/// never flips a triangle, so the count of flipped triangles never rises.
void untangle(const PolycubeMesh& mesh, const ChartStructure& cs, const std::vector<int>& labels,
  std::vector<double>& x, int rounds)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const std::int64_t nv = mesh.numberOfPoints;
  std::int64_t best = -1;
  int ring = 0, stall = 0;
  std::vector<int> mark(nv, -1);
  for (int r = 0; r < rounds; ++r)
  {
    std::vector<std::int64_t> active;
    std::int64_t flipped = 0;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      if (faceArea(mesh, labels, x, t) <= 0)
      {
        ++flipped;
        for (int k = 0; k < 3; ++k)
        {
          const std::int64_t v = mesh.tris[t][k];
          if (mark[v] != r)
          {
            mark[v] = r;
            active.push_back(v);
          }
        }
      }
    }
    if (flipped == 0)
    {
      return;
    }
    if (best < 0 || flipped < best)
    {
      best = flipped;
      stall = 0;
    }
    else if (++stall >= 3)
    {
      ++ring;
      stall = 0;
      if (ring > 12)
      {
        return;
      }
    }
    for (int g = 0; g < ring; ++g)
    {
      const std::size_t n = active.size();
      for (std::size_t i = 0; i < n; ++i)
      {
        for (std::int64_t f : mesh.fans[active[i]])
        {
          for (int k = 0; k < 3; ++k)
          {
            const std::int64_t w = mesh.tris[f][k];
            if (mark[w] != r)
            {
              mark[w] = r;
              active.push_back(w);
            }
          }
        }
      }
    }
    for (std::int64_t v : active)
    {
      // A move is kept only if every triangle around v ends positive (a kernel that is
      // nearly a segment gives an unreliable centre), so the flipped count never rises.
      const double old[3] = { x[3 * v], x[3 * v + 1], x[3 * v + 2] };
      bool ok = false;
      for (double margin : { 1e-3, 1e-6 })
      {
        if (!moveIntoKernel(mesh, cs, labels, x, v, margin))
        {
          continue;
        }
        ok = true;
        for (std::int64_t f : mesh.fans[v])
        {
          ok &= faceArea(mesh, labels, x, f) > 0;
        }
        if (ok)
        {
          break;
        }
      }
      if (!ok)
      {
        x[3 * v] = old[0];
        x[3 * v + 1] = old[1];
        x[3 * v + 2] = old[2];
      }
    }
  }
}

void distortion(const PolycubeMesh& mesh, const std::vector<double>& coords, double& angleMean,
  double& angleMax, double& areaMean, double& areaMax)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  double totalP = 0;
  std::vector<double> areaP(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const double* p0 = &coords[3 * mesh.tris[t][0]];
    const double* p1 = &coords[3 * mesh.tris[t][1]];
    const double* p2 = &coords[3 * mesh.tris[t][2]];
    const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
    const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] };
    areaP[t] = 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    totalP += areaP[t];
  }
  const double scale = totalP > 0 ? mesh.totalArea / totalP : 1.0;
  angleMean = areaMean = 0;
  angleMax = areaMax = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    // Local 2D frames of the triangle on M0 and on P0; J maps the first to the second.
    auto frame = [&](const std::vector<double>& x, double q[3][2]) {
      const double* p0 = &x[3 * mesh.tris[t][0]];
      const double* p1 = &x[3 * mesh.tris[t][1]];
      const double* p2 = &x[3 * mesh.tris[t][2]];
      double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
      const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
      const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
      const double x2 = l1 > 0 ? (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1 : 0;
      const double e2n = std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
      const double y2 = std::sqrt(std::max(0.0, e2n * e2n - x2 * x2));
      q[0][0] = 0;
      q[0][1] = 0;
      q[1][0] = l1;
      q[1][1] = 0;
      q[2][0] = x2;
      q[2][1] = y2;
    };
    double a[3][2], b[3][2];
    frame(mesh.xyz, a);
    frame(coords, b);
    const double s = std::sqrt(scale);
    // J = B A^-1 with A = [a1 a2], B = [b1 b2] (columns).
    const double detA = a[1][0] * a[2][1] - a[2][0] * a[1][1];
    if (std::abs(detA) < 1e-300)
    {
      continue;
    }
    const double Ai[2][2] = { { a[2][1] / detA, -a[2][0] / detA }, { -a[1][1] / detA, a[1][0] / detA } };
    double J[2][2];
    for (int r = 0; r < 2; ++r)
    {
      for (int c = 0; c < 2; ++c)
      {
        J[r][c] = s * (b[1][r] * Ai[0][c] + b[2][r] * Ai[1][c]);
      }
    }
    const double fro = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
    const double det = std::abs(J[0][0] * J[1][1] - J[0][1] * J[1][0]);
    // Conformal distortion (s1/s2 + s2/s1)/2 = |J|_F^2 / (2 det); area (det + 1/det)/2.
    const double ang = det > 1e-300 ? fro / (2 * det) : 1e300;
    const double ar = det > 1e-300 ? 0.5 * (det + 1.0 / det) : 1e300;
    const double wgt = mesh.area[t] / mesh.totalArea;
    angleMean += wgt * std::min(ang, 1e6);
    areaMean += wgt * std::min(ar, 1e6);
    angleMax = std::max(angleMax, ang);
    areaMax = std::max(areaMax, ar);
  }
}
}

void checkPolycube(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& coords, std::int64_t& offPlane, std::int64_t& flipped,
  std::vector<std::int64_t>* flippedList)
{
  offPlane = flipped = 0;
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (std::int64_t v = 0; v < mesh.numberOfPoints; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], coords[3 * v + c]);
      hi[c] = std::max(hi[c], coords[3 * v + c]);
    }
  }
  const double size = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300 });
  // Degenerate: the area seen along the axis must exceed a tiny fraction of size^2.
  const double minArea = 1e-14 * size * size;
  for (std::size_t t = 0; t < mesh.tris.size(); ++t)
  {
    const int l = labels[t];
    const int a = labelAxis(l), u = (a + 1) % 3, w = (a + 2) % 3;
    const double* p0 = &coords[3 * mesh.tris[t][0]];
    const double* p1 = &coords[3 * mesh.tris[t][1]];
    const double* p2 = &coords[3 * mesh.tris[t][2]];
    if (std::abs(p1[a] - p0[a]) > 1e-9 * size || std::abs(p2[a] - p0[a]) > 1e-9 * size)
    {
      ++offPlane;
    }
    const double cr = (p1[u] - p0[u]) * (p2[w] - p0[w]) - (p1[w] - p0[w]) * (p2[u] - p0[u]);
    if (labelSign(l) * cr * 0.5 <= minArea)
    {
      ++flipped;
      if (flippedList)
      {
        flippedList->push_back(static_cast<std::int64_t>(t));
      }
    }
  }
}

PolycubeResult computeEmbedding(const PolycubeMesh& mesh, const std::vector<int>& labels,
  const std::vector<double>& target, const PolycubeParams& params, const ProgressFunction& progress)
{
  PolycubeResult res;
  res.labels = labels;
  const std::int64_t nv = mesh.numberOfPoints;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  if (progress)
  {
    progress(0.6, "charts and corners");
  }
  res.charts = analyzeCharts(mesh, labels);
  const ChartStructure& cs = res.charts;
  res.issues = cs.issues;
  const int nc = cs.numberOfCharts();

  // Plane groups: charts of one axis that share a vertex share a plane.
  DisjointSets groups(nc);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    const auto& cv = cs.chartsOfVertex[v];
    for (std::size_t a = 0; a < cv.size(); ++a)
    {
      for (std::size_t b = a + 1; b < cv.size(); ++b)
      {
        if (labelAxis(cs.chartLabel[cv[a]]) == labelAxis(cs.chartLabel[cv[b]]))
        {
          groups.unite(cv[a], cv[b]);
        }
      }
    }
  }
  // Per axis: plane unknowns [0, G_d), then one unknown per free vertex coordinate.
  std::vector<int> groupIndex(nc, -1);
  std::array<int, 3> nGroups = { 0, 0, 0 };
  std::vector<int> groupOfIndex[3];
  for (int c = 0; c < nc; ++c)
  {
    const int r = groups.find(c);
    if (groupIndex[r] < 0)
    {
      const int d = labelAxis(cs.chartLabel[r]);
      groupIndex[r] = nGroups[d]++;
      groupOfIndex[d].push_back(r);
    }
  }
  std::array<std::vector<int>, 3> vertexGroup; // per axis: plane index of the vertex or -1
  for (int d = 0; d < 3; ++d)
  {
    vertexGroup[d].assign(nv, -1);
  }
  for (std::int64_t v = 0; v < nv; ++v)
  {
    for (int c : cs.chartsOfVertex[v])
    {
      const int d = labelAxis(cs.chartLabel[c]);
      vertexGroup[d][v] = groupIndex[groups.find(c)];
    }
  }
  std::vector<std::array<double, 3>> w(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      w[t][i] = polycubeEdgeWeight(target, mesh.tris[t], i);
    }
  }

  // Phase 4a: continuous solve, planes free.
  if (progress)
  {
    progress(0.65, "positions");
  }
  res.coordinates = target;
  std::array<std::vector<double>, 3> plane;
  for (int d = 0; d < 3; ++d)
  {
    std::vector<int> unknownOf(nv, -1);
    int n = nGroups[d];
    for (std::int64_t v = 0; v < nv; ++v)
    {
      unknownOf[v] = vertexGroup[d][v] >= 0 ? vertexGroup[d][v] : n++;
    }
    std::vector<double> values;
    if (!solveAxis(mesh, target, w, d, unknownOf, n, 1.0, res.coordinates, &values))
    {
      res.fail(Status::Failed, "the position solve failed (singular system)");
      return res;
    }
    plane[d].assign(values.begin(), values.begin() + nGroups[d]);
  }

  // Phase 4b: quantize the planes. Each polycube edge (segment) along axis t runs between the
  // planes of its two end corners in axis t: their order is kept and they stay >= u apart.
  res.latticeSpacing = params.latticeSpacing > 0 ? params.latticeSpacing : mesh.diagonal / 40.0;
  const double u = res.latticeSpacing;
  const std::vector<Segment> segs = extractSegments(mesh, cs);
  std::array<std::vector<std::vector<int>>, 3> succ;
  for (int d = 0; d < 3; ++d)
  {
    succ[d].assign(nGroups[d], {});
  }
  for (const Segment& s : segs)
  {
    const int la = cs.chartLabel[s.chartA], lb = cs.chartLabel[s.chartB];
    const int a = labelAxis(la), b = labelAxis(lb);
    if (a == b)
    {
      continue; // opposite labels: reported by the labeling check
    }
    const int t = 3 - a - b;
    const int g0 = vertexGroup[t][s.from], g1 = vertexGroup[t][s.to];
    if (g0 < 0 || g1 < 0)
    {
      continue;
    }
    if (g0 == g1)
    {
      ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
      is.chart = s.chartA;
      is.label = la;
      is.vertex = s.from;
      std::ostringstream why;
      why << "its edge with chart " << s.chartB << " (" << labelName(lb)
          << ") has both ends on one plane (the edge would have zero length)";
      is.reason = why.str();
      res.issues.push_back(is);
      continue;
    }
    const double c0 = plane[t][g0], c1 = plane[t][g1];
    const bool up = c0 < c1 || (c0 == c1 && target[3 * s.from + t] < target[3 * s.to + t]);
    if (up)
    {
      succ[t][g0].push_back(g1);
    }
    else
    {
      succ[t][g1].push_back(g0);
    }
  }
  std::array<std::vector<long long>, 3> q;
  for (int d = 0; d < 3; ++d)
  {
    const int G = nGroups[d];
    q[d].resize(G);
    std::vector<int> order(G);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return plane[d][x] != plane[d][y] ? plane[d][x] < plane[d][y] : x < y;
    });
    for (int g = 0; g < G; ++g)
    {
      q[d][g] = std::llround(plane[d][g] / u);
    }
    // Edges run from a lower to a higher continuous plane; relaxing in that order is a
    // longest-path pass over a DAG (ties between equal planes are ordered by index, and an
    // edge between equal planes that points backwards in that order is relaxed the next pass).
    for (int pass = 0; pass < 3; ++pass)
    {
      for (int g : order)
      {
        for (int h : succ[d][g])
        {
          q[d][h] = std::max(q[d][h], q[d][g] + 1);
        }
      }
    }
  }

  // Phase 4c: planes fixed at the lattice, free coordinates solved again.
  if (progress)
  {
    progress(0.75, "positions on the lattice");
  }
  for (std::int64_t v = 0; v < nv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      if (vertexGroup[d][v] >= 0)
      {
        res.coordinates[3 * v + d] = static_cast<double>(q[d][vertexGroup[d][v]]) * u;
      }
    }
  }
  auto solveFree = [&](std::vector<double>& coords, const std::vector<char>* held, double tw) {
    for (int d = 0; d < 3; ++d)
    {
      std::vector<int> unknownOf(nv, -1);
      int n = 0;
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (vertexGroup[d][v] < 0 && !(held && (*held)[v]))
        {
          unknownOf[v] = n++;
        }
      }
      if (!solveAxis(mesh, target, w, d, unknownOf, n, tw, coords, nullptr))
      {
        return false;
      }
    }
    return true;
  };
  if (!solveFree(res.coordinates, nullptr, 1.0))
  {
    res.fail(Status::Failed, "the position solve on the lattice failed (singular system)");
    return res;
  }
  std::vector<std::int64_t> flippedList;
  checkPolycube(mesh, labels, res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);

  // Phase 4d: where triangles flipped, place each segment's vertices by arc length between its
  // corners (monotone along the edge), then each chart's interior by least squares toward the
  // target and, failing that, by a Tutte embedding (positive weights: no fold in a convex face).
  if (res.flippedTriangles > 0)
  {
    if (progress)
    {
      progress(0.85, "untangling");
    }
    std::vector<double> alt = res.coordinates;
    std::vector<char> held(nv, 0);
    for (std::int64_t v = 0; v < nv; ++v)
    {
      held[v] = cs.chartsOfVertex[v].size() >= 2;
    }
    for (const Segment& s : segs)
    {
      const int a = labelAxis(cs.chartLabel[s.chartA]), b = labelAxis(cs.chartLabel[s.chartB]);
      if (a == b)
      {
        continue;
      }
      const int t = 3 - a - b;
      std::vector<double> acc(s.chain.size(), 0.0);
      for (std::size_t k = 1; k < s.chain.size(); ++k)
      {
        acc[k] = acc[k - 1] + dist3(&target[3 * s.chain[k - 1]], &target[3 * s.chain[k]]);
      }
      const double L = acc.back() > 0 ? acc.back() : 1.0;
      const double x0 = alt[3 * s.from + t], x1 = alt[3 * s.to + t];
      for (std::size_t k = 1; k + 1 < s.chain.size(); ++k)
      {
        alt[3 * s.chain[k] + t] = x0 + (x1 - x0) * acc[k] / L;
      }
    }
    // Candidates: the first solve, then arc-length boundaries with least squares or Tutte
    // interiors; each is untangled (Phase 4e) and the first with the fewest flips is kept.
    std::vector<std::vector<double>> candidates;
    candidates.push_back(res.coordinates);
    for (double tw : { 1.0, 0.0 })
    {
      std::vector<double> trial = alt;
      if (solveFree(trial, &held, tw))
      {
        candidates.push_back(std::move(trial));
      }
    }
    if (candidates.size() == 3)
    {
      // Per chart, the interior (least squares or Tutte) with fewer flips: both candidates
      // share the boundary, so the charts combine freely.
      std::vector<std::int64_t> l1, l2;
      std::int64_t o = 0, f = 0;
      checkPolycube(mesh, labels, candidates[1], o, f, &l1);
      checkPolycube(mesh, labels, candidates[2], o, f, &l2);
      std::vector<std::int64_t> c1(nc, 0), c2(nc, 0);
      for (std::int64_t t : l1)
      {
        ++c1[cs.chartOfTriangle[t]];
      }
      for (std::int64_t t : l2)
      {
        ++c2[cs.chartOfTriangle[t]];
      }
      std::vector<double> mixed = candidates[1];
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (cs.chartsOfVertex[v].size() == 1 && c2[cs.chartsOfVertex[v][0]] < c1[cs.chartsOfVertex[v][0]])
        {
          for (int d = 0; d < 3; ++d)
          {
            mixed[3 * v + d] = candidates[2][3 * v + d];
          }
        }
      }
      candidates.insert(candidates.begin(), std::move(mixed));
    }
    std::int64_t bestFlips = -1;
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
      std::vector<double>& x = candidates[k];
      std::int64_t off2 = 0, flip2 = 0;
      checkPolycube(mesh, labels, x, off2, flip2, nullptr);
      if (flip2 > 0)
      {
        untangle(mesh, cs, labels, x, 300);
        checkPolycube(mesh, labels, x, off2, flip2, nullptr);
      }
      if (bestFlips < 0 || flip2 < bestFlips)
      {
        bestFlips = flip2;
        res.coordinates = x;
      }
      if (flip2 == 0)
      {
        break;
      }
    }
    flippedList.clear();
    checkPolycube(mesh, labels, res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);
  }
  if (res.flippedTriangles > 0)
  {
    // Report per chart.
    std::vector<int> perChart(nc, 0);
    for (std::int64_t t : flippedList)
    {
      ++perChart[cs.chartOfTriangle[t]];
    }
    for (int c = 0; c < nc; ++c)
    {
      if (perChart[c])
      {
        ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
        is.chart = c;
        is.label = cs.chartLabel[c];
        std::ostringstream why;
        why << perChart[c] << " triangles flip or degenerate on the polycube face";
        is.reason = why.str();
        res.issues.push_back(is);
      }
    }
  }
  if (res.offPlaneTriangles > 0)
  {
    ChartIssue is;
        is.kind = ChartIssue::Kind::Embedding;
    std::ostringstream why;
    why << res.offPlaneTriangles << " triangles are off their chart plane";
    is.reason = why.str();
    res.issues.push_back(is);
  }
  if (progress)
  {
    progress(0.95, "distortion");
  }
  distortion(mesh, res.coordinates, res.angleDistortionMean, res.angleDistortionMax,
    res.areaDistortionMean, res.areaDistortionMax);
  res.valid = res.issues.empty() && res.flippedTriangles == 0 && res.offPlaneTriangles == 0;
  return res;
}

PolycubeResult computePolycube(const std::vector<double>& xyz, const std::vector<Triangle>& tris,
  const PolycubeParams& params, const std::vector<int>* userLabels, const ProgressFunction& progress)
{
  PolycubeMesh mesh;
  Result b = mesh.build(xyz, tris);
  if (!b.ok())
  {
    PolycubeResult r;
    r.fail(b.status, b.message);
    return r;
  }
  std::vector<double> deformed;
  std::vector<int> labels;
  if (userLabels)
  {
    if (userLabels->size() != tris.size())
    {
      PolycubeResult r;
      r.fail(Status::InvalidInput, "the given labeling has not one label per triangle");
      return r;
    }
    for (int l : *userLabels)
    {
      if (l < 0 || l > 5)
      {
        PolycubeResult r;
        r.fail(Status::InvalidInput, "a given label is outside 0..5 (+X,-X,+Y,-Y,+Z,-Z)");
        return r;
      }
    }
    labels = *userLabels;
    deformed = xyz;
  }
  else
  {
    // Automatic labeling: the given settings first; where they give no valid polycube, a few
    // variations (stronger compactness, more deformation) are tried, and the first valid
    // result, else the one with the fewest problems, is kept.
    std::vector<PolycubeParams> attempts(1, params);
    for (int k = 1; k <= params.automaticRetries; ++k)
    {
      PolycubeParams q = params;
      q.compactness = params.compactness * (k % 2 ? 3.0 : 0.5) * (1 + k / 2);
      q.deformationIterations = params.deformationIterations + 4 * ((k + 1) / 2);
      attempts.push_back(q);
    }
    PolycubeResult best;
    bool have = false;
    for (const PolycubeParams& q : attempts)
    {
      std::vector<double> d;
      std::vector<int> l = computeLabeling(mesh, q, d, progress);
      // The retries get a smaller relabeling budget: they rarely need many embeddings.
      PolycubeResult r = embedWithRelabeling(mesh, l, d, q, &q == &attempts[0] ? 20 : 6, progress);
      if (!r.ok())
      {
        if (!have)
        {
          best = std::move(r);
        }
        continue;
      }
      const auto badness = [](const PolycubeResult& x) {
        return static_cast<double>(x.flippedTriangles + x.offPlaneTriangles) +
          1000.0 * static_cast<double>(x.charts.issues.size());
      };
      if (!have || !best.ok() || badness(r) < badness(best))
      {
        r.deformed = std::move(d);
        best = std::move(r);
        have = true;
      }
      if (best.valid)
      {
        break;
      }
    }
    // A genus-0 surface always has a valid polycube: one cube. Where the labelings that follow
    // the shape fail, the six faces of a cube are taken from the surface flowed to a sphere.
    const std::int64_t euler = mesh.numberOfPoints - static_cast<std::int64_t>(tris.size()) / 2;
    if (!best.valid && params.cubeFallback && euler == 2)
    {
      std::vector<double> d;
      std::vector<int> l = computeCubeLabeling(mesh, d, nullptr, progress);
      PolycubeResult r = computeEmbedding(mesh, l, d, params, progress);
      if (r.ok() && (r.valid || !have || !best.ok()))
      {
        r.deformed = std::move(d);
        best = std::move(r);
      }
    }
    return best;
  }
  PolycubeResult r = computeEmbedding(mesh, labels, deformed, params, progress);
  r.deformed = std::move(deformed);
  return r;
}
}
