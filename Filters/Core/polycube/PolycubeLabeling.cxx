// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// Steps 1-2 of Polycube.h: deformation toward the axes, labeling, repairs of the labeling.
#include "polycube/PolycubeLabeling.h"

#include "polycube/PolycubeLabelSearch.h"
#include "polycube/PolycubeMesh.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>

namespace hexshell
{
void triangleNormal(const std::vector<double>& x, const Triangle& t, double n[3])
{
  const double* p0 = &x[3 * t[0]];
  const double* p1 = &x[3 * t[1]];
  const double* p2 = &x[3 * t[2]];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  n[0] = e1[1] * e2[2] - e1[2] * e2[1];
  n[1] = e1[2] * e2[0] - e1[0] * e2[2];
  n[2] = e1[0] * e2[1] - e1[1] * e2[0];
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0)
  {
    n[0] /= l;
    n[1] /= l;
    n[2] /= l;
  }
}

double meshEdgeLength(const PolycubeMesh& m, std::int64_t t, int i)
{
  const double* a = &m.xyz[3 * m.tris[t][i]];
  const double* b = &m.xyz[3 * m.tris[t][(i + 1) % 3]];
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

double labelingBoundaryWeight(const PolycubeMesh& mesh, const PolycubeParams& params)
{
  return 0.05 * std::sqrt(mesh.totalArea / 6.0) * params.compactness;
}

namespace
{
int nearestLabel(const double n[3])
{
  int best = 0;
  double bv = -2;
  for (int l = 0; l < 6; ++l)
  {
    const double v = labelSign(l) * n[labelAxis(l)];
    if (v > bv)
    {
      bv = v;
      best = l;
    }
  }
  return best;
}


/// Rotate v about the unit axis k by angle th (Rodrigues).
void rotate(const double k[3], double th, const double v[3], double out[3])
{
  const double c = std::cos(th), s = std::sin(th);
  const double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const double kxv[3] = { k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2],
    k[0] * v[1] - k[1] * v[0] };
  for (int d = 0; d < 3; ++d)
  {
    out[d] = v[d] * c + kxv[d] * s + k[d] * kv * (1 - c);
  }
}
}

double oppositeCotangent(const std::vector<double>& x, const Triangle& tri, int i)
{
  const double* a = &x[3 * tri[i]];
  const double* b = &x[3 * tri[(i + 1) % 3]];
  const double* o = &x[3 * tri[(i + 2) % 3]];
  const double u[3] = { a[0] - o[0], a[1] - o[1], a[2] - o[2] };
  const double v[3] = { b[0] - o[0], b[1] - o[1], b[2] - o[2] };
  const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const double cr[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  const double cl = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  return cl > 0 ? dot / cl : 0.0;
}

double polycubeEdgeWeight(const std::vector<double>& x, const Triangle& tri, int i)
{
  return 0.5 * std::min(std::max(oppositeCotangent(x, tri, i), 0.1), 10.0);
}

std::vector<int> computeLabeling(const PolycubeMesh& mesh, const PolycubeParams& params,
  std::vector<double>& deformed, const ProgressFunction& progress)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const std::int64_t nv = mesh.numberOfPoints;
  deformed = mesh.xyz;

  // Phase 1: Poisson deformation toward the axes. Energy
  //   sum_t sum_(i,j) w |p_i - p_j - R_t (x_i - x_j)|^2 + eps sum_i |p_i - x_i|^2,
  // R_t rotating the current normal of t onto its nearest axis; the matrix does not change
  // between iterations, so it is factored once.
  if (params.deformationIterations > 0)
  {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(12 * nt + nv);
    std::vector<std::array<double, 3>> w(nt);
    double wsum = 0;
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const double wi = polycubeEdgeWeight(mesh.xyz, mesh.tris[t], i);
        w[t][i] = wi;
        wsum += wi;
        const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
        trip.emplace_back(a, a, wi);
        trip.emplace_back(b, b, wi);
        trip.emplace_back(a, b, -wi);
        trip.emplace_back(b, a, -wi);
      }
    }
    const double eps = 1e-3 * wsum / static_cast<double>(3 * nt);
    for (std::int64_t v = 0; v < nv; ++v)
    {
      trip.emplace_back(v, v, eps);
    }
    Eigen::SparseMatrix<double> A(nv, nv);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() == Eigen::Success)
    {
      Eigen::MatrixXd rhs(nv, 3), sol;
      for (int it = 0; it < params.deformationIterations; ++it)
      {
        if (progress)
        {
          progress(0.3 * it / params.deformationIterations, "deformation toward the axes");
        }
        rhs.setZero();
        for (std::int64_t v = 0; v < nv; ++v)
        {
          for (int d = 0; d < 3; ++d)
          {
            rhs(v, d) = eps * deformed[3 * v + d];
          }
        }
        for (std::int64_t t = 0; t < nt; ++t)
        {
          double n[3];
          triangleNormal(deformed, mesh.tris[t], n);
          const int l = nearestLabel(n);
          double a[3] = { 0, 0, 0 };
          a[labelAxis(l)] = labelSign(l);
          double k[3] = { n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2],
            n[0] * a[1] - n[1] * a[0] };
          const double s = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
          const double c = n[0] * a[0] + n[1] * a[1] + n[2] * a[2];
          const double th = std::atan2(s, c);
          if (s > 1e-12)
          {
            k[0] /= s;
            k[1] /= s;
            k[2] /= s;
          }
          for (int i = 0; i < 3; ++i)
          {
            const std::int64_t va = mesh.tris[t][i], vb = mesh.tris[t][(i + 1) % 3];
            double e[3] = { deformed[3 * va] - deformed[3 * vb],
              deformed[3 * va + 1] - deformed[3 * vb + 1],
              deformed[3 * va + 2] - deformed[3 * vb + 2] };
            double r[3] = { e[0], e[1], e[2] };
            if (s > 1e-12)
            {
              rotate(k, th, e, r);
            }
            for (int d = 0; d < 3; ++d)
            {
              rhs(va, d) += w[t][i] * r[d];
              rhs(vb, d) -= w[t][i] * r[d];
            }
          }
        }
        sol = solver.solve(rhs);
        for (std::int64_t v = 0; v < nv; ++v)
        {
          for (int d = 0; d < 3; ++d)
          {
            deformed[3 * v + d] = sol(v, d);
          }
        }
      }
    }
  }

  // Phase 2: nearest axis, then iterated conditional modes on
  //   area_t (1 - n_t . a_l) + lambda * ell * (edge length where the labels differ),
  // with opposite labels across an edge forbidden (Livesu et al. 2013 use a graph cut on a
  // similar energy; ICM started from the nearest axis converges to the same kind of result).
  std::vector<std::array<double, 3>> normals(nt);
  std::vector<int> labels(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    triangleNormal(deformed, mesh.tris[t], normals[t].data());
    labels[t] = nearestLabel(normals[t].data());
  }
  std::vector<std::array<double, 3>> elen(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      elen[t][i] = meshEdgeLength(mesh, t, i);
    }
  }
  const double ell = labelingBoundaryWeight(mesh, params);
  auto unary = [&](std::int64_t t, int l) {
    return mesh.area[t] * (1.0 - labelSign(l) * normals[t][labelAxis(l)]);
  };
  auto localCost = [&](std::int64_t t, int l) {
    double c = unary(t, l);
    for (int i = 0; i < 3; ++i)
    {
      const int ln = labels[mesh.adjacent[t][i]];
      if (ln != l)
      {
        c += ell * elen[t][i];
        if (labelsOpposite(ln, l))
        {
          c += 1e30;
        }
      }
    }
    return c;
  };
  auto bestLabel = [&](std::int64_t t) {
    int best = labels[t];
    double bc = localCost(t, best);
    for (int l = 0; l < 6; ++l)
    {
      const double c = localCost(t, l);
      if (c < bc)
      {
        bc = c;
        best = l;
      }
    }
    return best;
  };
  auto icm = [&](int sweeps) {
    for (int s = 0; s < sweeps; ++s)
    {
      std::int64_t changed = 0;
      for (std::int64_t t = 0; t < nt; ++t)
      {
        const int b = bestLabel(t);
        if (b != labels[t])
        {
          labels[t] = b;
          ++changed;
        }
      }
      if (!changed)
      {
        break;
      }
    }
  };
  if (progress)
  {
    progress(0.35, "labeling");
  }
  icm(30);

  // Phase 3: repairs. Each round merges charts that are too small or that cannot be a
  // polycube face (a boundary loop with fewer than 4 corners), removes corners of more than
  // three charts (the smallest wedge takes a neighbouring wedge's label) and pinches, then
  // lets ICM settle the boundaries again.
  for (int round = 0; round < params.maximumRepairIterations; ++round)
  {
    if (progress)
    {
      progress(0.4 + 0.2 * round / params.maximumRepairIterations, "labeling repairs");
    }
    ChartStructure cs = analyzeCharts(mesh, labels);
    const int nc = cs.numberOfCharts();
    // Shared boundary length between charts.
    std::vector<std::map<int, double>> shared(nc);
    for (std::int64_t t = 0; t < nt; ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const int a = cs.chartOfTriangle[t], b = cs.chartOfTriangle[mesh.adjacent[t][i]];
        if (a != b)
        {
          shared[a][b] += elen[t][i];
        }
      }
    }
    std::vector<char> badChart(nc, 0);
    for (const auto& is : cs.issues)
    {
      if (is.kind == ChartIssue::Kind::Chart)
      {
        badChart[is.chart] = 1;
      }
    }
    std::vector<int> newLabel(nc, -1);
    bool changed = false;
    // Smallest first, so that a merged chart's neighbour is not merged away in the same round.
    std::vector<int> order(nc);
    for (int c = 0; c < nc; ++c)
    {
      order[c] = c;
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cs.chartArea[a] < cs.chartArea[b]; });
    std::vector<char> touched(nc, 0);
    for (int c : order)
    {
      const bool small = cs.chartArea[c] < params.minimumChartArea * mesh.totalArea;
      if ((!small && !badChart[c]) || touched[c] || shared[c].empty())
      {
        continue;
      }
      // Merge into the neighbour with the longest shared boundary; a bad but large chart is
      // merged only into a larger neighbour.
      int best = -1;
      double bl = -1;
      for (const auto& kv : shared[c])
      {
        if (kv.second > bl && (small || cs.chartArea[kv.first] > cs.chartArea[c]))
        {
          bl = kv.second;
          best = kv.first;
        }
      }
      if (best < 0 || touched[best])
      {
        continue;
      }
      newLabel[c] = cs.chartLabel[best];
      touched[c] = touched[best] = 1;
      changed = true;
    }
    if (changed)
    {
      for (std::int64_t t = 0; t < nt; ++t)
      {
        const int c = cs.chartOfTriangle[t];
        if (newLabel[c] >= 0)
        {
          labels[t] = newLabel[c];
        }
      }
    }
    else
    {
      // Corners of more than three charts and pinched charts: relabel the smallest run of
      // the fan (in area) with the label of the neighbouring run that costs least.
      for (const auto& is : cs.issues)
      {
        if (is.kind != ChartIssue::Kind::Corner)
        {
          continue;
        }
        const auto& fan = mesh.fans[is.vertex];
        const std::size_t n = fan.size();
        std::size_t start = 0;
        while (start < n && labels[fan[start]] == labels[fan[(start + n - 1) % n]])
        {
          ++start;
        }
        if (start == n)
        {
          continue;
        }
        // Runs as [begin, end) in the rotated order.
        std::vector<std::pair<std::size_t, std::size_t>> runs;
        std::size_t b = 0;
        for (std::size_t k = 1; k <= n; ++k)
        {
          if (k == n || labels[fan[(start + k) % n]] != labels[fan[(start + k - 1) % n]])
          {
            runs.emplace_back(b, k);
            b = k;
          }
        }
        std::size_t smallest = 0;
        double sa = 1e300;
        for (std::size_t r = 0; r < runs.size(); ++r)
        {
          double a = 0;
          for (std::size_t k = runs[r].first; k < runs[r].second; ++k)
          {
            a += mesh.area[fan[(start + k) % n]];
          }
          if (a < sa)
          {
            sa = a;
            smallest = r;
          }
        }
        const int prevLabel = labels[fan[(start + runs[(smallest + runs.size() - 1) % runs.size()].first) % n]];
        const int nextLabel = labels[fan[(start + runs[(smallest + 1) % runs.size()].first) % n]];
        double cp = 0, cn = 0;
        for (std::size_t k = runs[smallest].first; k < runs[smallest].second; ++k)
        {
          const std::int64_t t = fan[(start + k) % n];
          cp += localCost(t, prevLabel);
          cn += localCost(t, nextLabel);
        }
        const int nl = cp <= cn ? prevLabel : nextLabel;
        for (std::size_t k = runs[smallest].first; k < runs[smallest].second; ++k)
        {
          labels[fan[(start + k) % n]] = nl;
        }
        changed = true;
      }
    }
    bool chordsOnly = false;
    if (!changed)
    {
      changed = chordsOnly = repairChords(mesh, cs, labels, false);
    }
    if (!changed)
    {
      break;
    }
    // Settle the boundaries: ICM removes any opposite pair the merges created, but it must not
    // undo the repairs wholesale, so only a few sweeps (none after chord repairs, which ICM
    // would partly undo).
    if (!chordsOnly)
    {
      icm(3);
    }
  }
  if (!analyzeCharts(mesh, labels).issues.empty())
  {
    searchLabeling(mesh, deformed, ell, labels, 200, progress);
  }
  return labels;
}
}
