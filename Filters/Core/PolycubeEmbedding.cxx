// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Steps 4-5 of Polycube.h: positions on P0, quantization to the lattice, checks, distortion.
#include "Polycube.h"

#include "ChartUntangle.h"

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

/// Convexity of a polycube edge in geometry x: the sum over its chain's edges (a, b), chart A
/// on the left, of (n_A x n_B) . (b - a) with the unit normals of the two triangles at the
/// edge; > 0 convex, < 0 concave (about the length times the sine of the dihedral's turn).
double segmentConvexity(const PolycubeMesh& mesh, const std::vector<double>& x, const Segment& s)
{
  auto normal = [&](std::int64_t t, double n[3]) { triangleNormal(x, mesh.tris[t], n); };
  double sum = 0;
  for (std::size_t k = 0; k + 1 < s.chain.size(); ++k)
  {
    const std::int64_t a = s.chain[k], b = s.chain[k + 1];
    for (std::int64_t t : mesh.fans[a])
    {
      int i = 0;
      while (i < 3 && !(mesh.tris[t][i] == a && mesh.tris[t][(i + 1) % 3] == b))
      {
        ++i;
      }
      if (i == 3)
      {
        continue;
      }
      double nA[3], nB[3];
      normal(t, nA);
      normal(mesh.adjacent[t][i], nB);
      const double c[3] = { nA[1] * nB[2] - nA[2] * nB[1], nA[2] * nB[0] - nA[0] * nB[2],
        nA[0] * nB[1] - nA[1] * nB[0] };
      sum += c[0] * (x[3 * b] - x[3 * a]) + c[1] * (x[3 * b + 1] - x[3 * a + 1]) +
        c[2] * (x[3 * b + 2] - x[3 * a + 2]);
      break;
    }
  }
  return sum;
}

/// On a valid P0, the vertices of the most squeezed triangles (area ratio to M0's beyond 20
/// either way, relative to the totals) move to the centre of their kernel where that lowers
/// the worst ratio of their fan; every move keeps each triangle of the fan positive.
void relieveSqueezed(const PolycubeMesh& mesh, const ChartStructure& cs,
  const std::vector<int>& labels, std::vector<double>& x, int rounds)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  double totalP = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    totalP += std::abs(faceArea(mesh, labels, x, t));
  }
  if (!(totalP > 0))
  {
    return;
  }
  auto badness = [&](std::int64_t t) {
    const double a = faceArea(mesh, labels, x, t);
    if (a <= 0)
    {
      return 1e300;
    }
    const double r = (a / totalP) / (mesh.area[t] / mesh.totalArea);
    return 0.5 * (r + 1 / r);
  };
  auto fanWorst = [&](std::int64_t v) {
    double w = 0;
    for (std::int64_t f : mesh.fans[v])
    {
      w = std::max(w, badness(f));
    }
    return w;
  };
  for (int r = 0; r < rounds; ++r)
  {
    std::vector<std::int64_t> verts;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      if (badness(t) > 20)
      {
        for (int k = 0; k < 3; ++k)
        {
          if (cs.chartsOfVertex[mesh.tris[t][k]].size() <= 2)
          {
            verts.push_back(mesh.tris[t][k]);
          }
        }
      }
    }
    if (verts.empty())
    {
      return;
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    bool moved = false;
    for (std::int64_t v : verts)
    {
      const double old[3] = { x[3 * v], x[3 * v + 1], x[3 * v + 2] };
      const double before = fanWorst(v);
      bool keep = moveIntoKernel(mesh, cs, labels, x, v, 1e-3);
      if (keep)
      {
        for (std::int64_t f : mesh.fans[v])
        {
          keep &= faceArea(mesh, labels, x, f) > 0;
        }
        keep = keep && fanWorst(v) < before;
      }
      if (!keep)
      {
        x[3 * v] = old[0];
        x[3 * v + 1] = old[1];
        x[3 * v + 2] = old[2];
      }
      moved |= keep;
    }
    if (!moved)
    {
      return;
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
  // Each segment's direction along its axis t (which end corner's t-plane is the lower) is
  // taken from the geometry the positions follow: the sign of target[to] - target[from] along
  // t, which is the sum of the chain's edge vectors, so it follows the convexity of the whole
  // polycube edge rather than the continuous planes (a least-squares solve can swap two
  // nearby parallel planes, which mirrors the chart polygons between them). Where those
  // directions contradict each other (a cycle), the continuous order is used instead.
  struct Order
  {
    int lo, hi;
  };
  std::array<std::vector<Order>, 3> geometric, continuous;
  struct Side
  {
    int axis, group;
    double lo, hi, pos; ///< extent along the edge, mean position across it (target)
  };
  std::vector<std::vector<Side>> sides(nc);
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
    const double dt = target[3 * s.to + t] - target[3 * s.from + t];
    const double cv = segmentConvexity(mesh, target, s);
    // Walking from -> to with chart A on the left runs along +-(n_A x n_B) on a convex edge
    // and the other way on a concave one.
    const double cross = labelSign(la) * labelSign(lb) * (((a + 1) % 3 == b) ? 1.0 : -1.0);
    const bool upC = c0 < c1 || (c0 == c1 && dt > 0);
    const bool upG = cv != 0 ? (cross * cv > 0) : (dt > 0 || (dt == 0 && c0 < c1));
    continuous[t].push_back(upC ? Order{ g0, g1 } : Order{ g1, g0 });
    geometric[t].push_back(upG ? Order{ g0, g1 } : Order{ g1, g0 });
    double lo = 1e300, hi = -1e300, posA = 0, posB = 0;
    for (std::int64_t v : s.chain)
    {
      lo = std::min(lo, target[3 * v + t]);
      hi = std::max(hi, target[3 * v + t]);
      posA += target[3 * v + b] / static_cast<double>(s.chain.size());
      posB += target[3 * v + a] / static_cast<double>(s.chain.size());
    }
    const int gb = vertexGroup[b][s.from], ga = vertexGroup[a][s.from];
    if (gb >= 0)
    {
      sides[s.chartA].push_back({ b, gb, lo, hi, posA });
    }
    if (ga >= 0)
    {
      sides[s.chartB].push_back({ a, ga, lo, hi, posB });
    }
  }
  // Inside one chart, two parallel polygon edges on different planes whose extents overlap
  // face each other (or nest, a hole inside the outer loop): the polygon stays simple only if
  // their order is kept and they stay apart, so their planes are ordered as in the target.
  std::array<std::vector<Order>, 3> withSides = geometric;
  for (int c = 0; c < nc; ++c)
  {
    const auto& sc = sides[c];
    for (std::size_t i = 0; i < sc.size(); ++i)
    {
      for (std::size_t j = i + 1; j < sc.size(); ++j)
      {
        if (sc[i].axis != sc[j].axis || sc[i].group == sc[j].group ||
          std::min(sc[i].hi, sc[j].hi) <= std::max(sc[i].lo, sc[j].lo))
        {
          continue;
        }
        withSides[sc[i].axis].push_back(sc[i].pos < sc[j].pos ? Order{ sc[i].group, sc[j].group }
                                                              : Order{ sc[j].group, sc[i].group });
      }
    }
  }
  // Longest path over the DAG of plane orders, from the rounded continuous planes: every
  // edge gets a length >= u. Returns false on a cycle.
  auto quantize = [&](int d, const std::vector<Order>& orders, std::vector<long long>& qd) {
    const int G = nGroups[d];
    std::vector<std::vector<int>> succ(G);
    std::vector<int> indeg(G, 0);
    for (const Order& o : orders)
    {
      succ[o.lo].push_back(o.hi);
      ++indeg[o.hi];
    }
    qd.resize(G);
    for (int g = 0; g < G; ++g)
    {
      qd[g] = std::llround(plane[d][g] / u);
    }
    std::vector<int> ready;
    for (int g = 0; g < G; ++g)
    {
      if (indeg[g] == 0)
      {
        ready.push_back(g);
      }
    }
    int done = 0;
    while (!ready.empty())
    {
      const int g = ready.back();
      ready.pop_back();
      ++done;
      for (int h : succ[g])
      {
        qd[h] = std::max(qd[h], qd[g] + 1);
        if (--indeg[h] == 0)
        {
          ready.push_back(h);
        }
      }
    }
    return done == G;
  };
  std::array<std::vector<long long>, 3> q;
  for (int d = 0; d < 3; ++d)
  {
    if (!quantize(d, withSides[d], q[d]) && !quantize(d, geometric[d], q[d]) &&
      !quantize(d, continuous[d], q[d]))
    {
      ChartIssue is;
      is.kind = ChartIssue::Kind::Embedding;
      std::ostringstream why;
      why << "the order of the " << "XYZ"[d]
          << " planes has a cycle (polycube edges that must run both ways)";
      is.reason = why.str();
      res.issues.push_back(is);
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

  // Phase 4d: where triangles flipped, the boundaries are placed again: each segment keeps its
  // least-squares positions where they run monotonically between its corners, and is placed
  // by arc length otherwise (or everywhere, the second variant). Each chart's interior is then
  // solved by least squares toward the target and by a Tutte embedding (positive weights: no
  // fold in a convex face), and the one with fewer flips is kept per chart (both share the
  // boundary, so the charts combine freely); charts that still fold (non-convex faces) are
  // untangled by the barrier of ChartUntangle.h with their boundary fixed.
  if (res.flippedTriangles > 0)
  {
    res.untangled = true;
    if (progress)
    {
      progress(0.85, "untangling");
    }
    std::vector<char> held(nv, 0);
    for (std::int64_t v = 0; v < nv; ++v)
    {
      held[v] = cs.chartsOfVertex[v].size() >= 2;
    }
    std::vector<std::vector<std::int64_t>> trisOfChart(nc);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      trisOfChart[cs.chartOfTriangle[t]].push_back(t);
    }
    const double arcW = 0.5; // bunny/bob: 0.1 squeezes pooled runs (area max 7e3), 0.9 loses the fit
    auto placeBoundary = [&](std::vector<double>& x, bool keepMonotone) {
      for (const Segment& s : segs)
      {
        const int a = labelAxis(cs.chartLabel[s.chartA]), b = labelAxis(cs.chartLabel[s.chartB]);
        if (a == b)
        {
          continue;
        }
        const int t = 3 - a - b;
        const double x0 = x[3 * s.from + t], x1 = x[3 * s.to + t];
        std::vector<double> acc(s.chain.size(), 0.0);
        for (std::size_t k = 1; k < s.chain.size(); ++k)
        {
          acc[k] = acc[k - 1] + dist3(&target[3 * s.chain[k - 1]], &target[3 * s.chain[k]]);
        }
        const double L = acc.back() > 0 ? acc.back() : 1.0;
        const std::size_t n = s.chain.size();
        if (!keepMonotone || n < 3 || x1 == x0)
        {
          for (std::size_t k = 1; k + 1 < n; ++k)
          {
            x[3 * s.chain[k] + t] = x0 + (x1 - x0) * acc[k] / L;
          }
          continue;
        }
        // The least-squares positions made monotone (pool-adjacent-violators isotonic
        // regression of the fraction along the edge, clamped to [0, 1]), blended half and half
        // with the arc length so that the order is strict and pooled runs keep some spacing.
        std::vector<double> val, wgt;
        std::vector<std::size_t> len;
        for (std::size_t k = 1; k + 1 < n; ++k)
        {
          val.push_back(std::min(1.0, std::max(0.0, (x[3 * s.chain[k] + t] - x0) / (x1 - x0))));
          wgt.push_back(1.0);
          len.push_back(1);
          while (val.size() > 1 && val[val.size() - 2] > val.back())
          {
            const std::size_t m = val.size();
            val[m - 2] = (wgt[m - 2] * val[m - 2] + wgt[m - 1] * val[m - 1]) / (wgt[m - 2] + wgt[m - 1]);
            wgt[m - 2] += wgt[m - 1];
            len[m - 2] += len[m - 1];
            val.pop_back();
            wgt.pop_back();
            len.pop_back();
          }
        }
        std::size_t k = 1;
        for (std::size_t blk = 0; blk < val.size(); ++blk)
        {
          for (std::size_t i = 0; i < len[blk]; ++i, ++k)
          {
            const double f = (1 - arcW) * val[blk] + arcW * acc[k] / L;
            x[3 * s.chain[k] + t] = x0 + (x1 - x0) * f;
          }
        }
      }
    };
    auto flipsPerChart = [&](const std::vector<double>& x) {
      std::vector<std::int64_t> list, per(nc, 0);
      std::int64_t o = 0, f = 0;
      checkPolycube(mesh, labels, x, o, f, &list);
      for (std::int64_t t : list)
      {
        ++per[cs.chartOfTriangle[t]];
      }
      return per;
    };
    // The barrier untangling of one chart, in its plane's coordinates (the second one
    // mirrored for a negative label, so that positive area is counter-clockwise), reference
    // shapes from M0.
    double workLeft = 1.5e7;
    auto untangleCharts = [&](std::vector<double>& x) {
      const std::vector<std::int64_t> per = flipsPerChart(x);
      std::vector<std::int64_t> local(nv, -1);
      for (int c = 0; c < nc; ++c)
      {
        // A chart with a large share of folded triangles has a polygon that is not simple
        // (plane orders no embedding can satisfy): no untangling can help it.
        if (per[c] == 0 || 3 * per[c] > static_cast<std::int64_t>(trisOfChart[c].size()))
        {
          continue;
        }
        const int l = cs.chartLabel[c], ax = labelAxis(l), pu = (ax + 1) % 3, pv = (ax + 2) % 3;
        const double sg = labelSign(l);
        std::vector<std::int64_t> verts;
        std::vector<std::array<std::int64_t, 3>> ltris;
        std::vector<std::array<double, 6>> ref;
        for (std::int64_t t : trisOfChart[c])
        {
          std::array<std::int64_t, 3> lt;
          for (int k = 0; k < 3; ++k)
          {
            const std::int64_t v = mesh.tris[t][k];
            if (local[v] < 0)
            {
              local[v] = static_cast<std::int64_t>(verts.size());
              verts.push_back(v);
            }
            lt[k] = local[v];
          }
          ltris.push_back(lt);
          const double* p0 = &mesh.xyz[3 * mesh.tris[t][0]];
          const double* p1 = &mesh.xyz[3 * mesh.tris[t][1]];
          const double* p2 = &mesh.xyz[3 * mesh.tris[t][2]];
          const double l1 = dist3(p0, p1), l2 = dist3(p0, p2);
          const double dp = (p1[0] - p0[0]) * (p2[0] - p0[0]) + (p1[1] - p0[1]) * (p2[1] - p0[1]) +
            (p1[2] - p0[2]) * (p2[2] - p0[2]);
          const double x2 = l1 > 0 ? dp / l1 : 0.0;
          ref.push_back({ 0.0, 0.0, l1, 0.0, x2, std::sqrt(std::max(0.0, l2 * l2 - x2 * x2)) });
        }
        std::vector<double> uv(2 * verts.size());
        std::vector<char> freeVertex(verts.size());
        for (std::size_t i = 0; i < verts.size(); ++i)
        {
          uv[2 * i] = x[3 * verts[i] + pu];
          uv[2 * i + 1] = sg * x[3 * verts[i] + pv];
          freeVertex[i] = !held[verts[i]];
        }
        // Work budget per embedding: about 1.5e7 triangle evaluations over all charts (a
        // labeling that cannot be embedded must not cost minutes).
        const double perStep = 2.0 * static_cast<double>(ltris.size());
        const int steps = static_cast<int>(std::min(12000.0, workLeft / perStep));
        if (steps < 50)
        {
          for (std::int64_t v : verts)
          {
            local[v] = -1;
          }
          continue;
        }
        const ChartUntangleResult ur = untangleChart(uv, ltris, ref, freeVertex, 30, steps);
        workLeft -= perStep * ur.innerIterations;
        for (std::size_t i = 0; i < verts.size(); ++i)
        {
          x[3 * verts[i] + pu] = uv[2 * i];
          x[3 * verts[i] + pv] = sg * uv[2 * i + 1];
          local[verts[i]] = -1;
        }
      }
    };
    std::vector<std::vector<double>> candidates;
    for (bool keepMonotone : { true, false })
    {
      std::vector<double> bnd = res.coordinates;
      placeBoundary(bnd, keepMonotone);
      std::vector<double> ls = bnd, tutte = bnd;
      if (!solveFree(ls, &held, 1.0) || !solveFree(tutte, &held, 0.0))
      {
        continue;
      }
      const std::vector<std::int64_t> c1 = flipsPerChart(ls), c2 = flipsPerChart(tutte);
      for (std::int64_t v = 0; v < nv; ++v)
      {
        if (cs.chartsOfVertex[v].size() == 1 && c2[cs.chartsOfVertex[v][0]] < c1[cs.chartsOfVertex[v][0]])
        {
          for (int d = 0; d < 3; ++d)
          {
            ls[3 * v + d] = tutte[3 * v + d];
          }
        }
      }
      if (keepMonotone)
      {
        untangleCharts(ls);
      }
      candidates.push_back(std::move(ls));
    }
    candidates.push_back(res.coordinates);
    std::int64_t bestFlips = -1;
    double bestScore = 0;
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
      if (flip2 == 0)
      {
        relieveSqueezed(mesh, cs, labels, x, 5);
        checkPolycube(mesh, labels, x, off2, flip2, nullptr);
      }
      // Fewest flips; between valid candidates, the lower mean angle + area distortion.
      double score = 0;
      if (flip2 == 0)
      {
        double am = 0, ax = 0, rm = 0, rx = 0;
        distortion(mesh, x, am, ax, rm, rx);
        score = am + rm;
      }
      if (bestFlips < 0 || flip2 < bestFlips || (flip2 == 0 && score < bestScore))
      {
        bestFlips = flip2;
        bestScore = score;
        res.coordinates = x;
      }
    }
    flippedList.clear();
    checkPolycube(mesh, labels, res.coordinates, res.offPlaneTriangles, res.flippedTriangles, &flippedList);
  }
  else if (res.offPlaneTriangles == 0)
  {
    // A first solve without flips can still squeeze triangles (the cube maps' limbs); the
    // relief is kept only if it lowers the mean area distortion without raising the angles'.
    std::vector<double> relieved = res.coordinates;
    relieveSqueezed(mesh, cs, labels, relieved, 5);
    std::int64_t o = 0, f = 0;
    checkPolycube(mesh, labels, relieved, o, f, nullptr);
    double a0 = 0, a0x = 0, r0 = 0, r0x = 0, a1 = 0, a1x = 0, r1 = 0, r1x = 0;
    distortion(mesh, res.coordinates, a0, a0x, r0, r0x);
    distortion(mesh, relieved, a1, a1x, r1, r1x);
    if (o == 0 && f == 0 && a1 <= a0 && r1 < r0)
    {
      res.coordinates.swap(relieved);
    }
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
    // A shape-following map that is valid only after the untangling of step 4 can be much
    // more distorted than the cube; then the cube is computed too and kept if both its mean
    // angle and mean area distortion are lower, or if the shape-following map has nearly
    // degenerate triangles (angle distortion above 100, where the quad mesh can fold:
    // fandisk) and the cube's worst is lower.
    const std::int64_t euler = mesh.numberOfPoints - static_cast<std::int64_t>(tris.size()) / 2;
    if ((!best.valid || best.untangled) && params.cubeFallback && euler == 2)
    {
      std::vector<double> d;
      std::vector<int> l = computeCubeLabeling(mesh, d, nullptr, progress);
      PolycubeResult r = computeEmbedding(mesh, l, d, params, progress);
      const bool better = best.valid
        ? (r.valid &&
            ((r.angleDistortionMean < best.angleDistortionMean &&
               r.areaDistortionMean < best.areaDistortionMean) ||
              (best.angleDistortionMax > 100 && r.angleDistortionMax < best.angleDistortionMax)))
        : (r.ok() && (r.valid || !have || !best.ok()));
      if (better)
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
