// SPDX-FileCopyrightText: Copyright (c) 2026 HexShell developers
// SPDX-License-Identifier: BSD-3-Clause
// The labeling phase of Polycube.h: deformation toward the axes, labeling, repairs of the labeling.
#include "polycube/PolycubeLabeling.h"
#include "common/Abort.h"

#include "polycube/PolycubeLabelSearch.h"
#include "polycube/PolycubeMesh.h"
#include "polycube/PolycubeWork.h"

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

namespace
{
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

namespace
{
/// The deformation energy
///   sum_t sum_(i,j) w |p_i - p_j - R_t (x_i - x_j)|^2 + eps sum_i |p_i - x_i|^2
/// (R_t rotating the current normal of t onto its nearest axis): its matrix, which does not
/// change between iterations, and the clamped cotangent weight w of each triangle edge.
struct DeformationSystem
{
  std::vector<std::array<double, 3>> w;
  double eps = 0;
  Eigen::SparseMatrix<double> A;
};

DeformationSystem deformationSystem(const PolycubeMesh& mesh)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const std::int64_t nv = mesh.numberOfPoints;
  DeformationSystem sys;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(12 * nt + nv);
  sys.w.resize(nt);
  double wsum = 0;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const double wi = polycubeEdgeWeight(mesh.xyz, mesh.tris[t], i);
      sys.w[t][i] = wi;
      wsum += wi;
      const std::int64_t a = mesh.tris[t][i], b = mesh.tris[t][(i + 1) % 3];
      trip.emplace_back(a, a, wi);
      trip.emplace_back(b, b, wi);
      trip.emplace_back(a, b, -wi);
      trip.emplace_back(b, a, -wi);
    }
  }
  sys.eps = 1e-3 * wsum / static_cast<double>(3 * nt);
  for (std::int64_t v = 0; v < nv; ++v)
  {
    trip.emplace_back(v, v, sys.eps);
  }
  sys.A.resize(nv, nv);
  sys.A.setFromTriplets(trip.begin(), trip.end());
  return sys;
}

/// Adds to rhs the edges of triangle t in `deformed`, each rotated by R_t and weighted.
void addRotatedEdges(const PolycubeMesh& mesh, std::int64_t t, const std::array<double, 3>& w,
  const std::vector<double>& deformed, Eigen::MatrixXd& rhs)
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
      rhs(va, d) += w[i] * r[d];
      rhs(vb, d) -= w[i] * r[d];
    }
  }
}

/// Phase 1: params.deformationIterations Poisson steps toward the axes, on `deformed`; the
/// matrix is factored once.
void deformTowardAxes(const PolycubeMesh& mesh, const PolycubeParams& params,
  std::vector<double>& deformed, const ProgressFunction& progress)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const std::int64_t nv = mesh.numberOfPoints;
  const DeformationSystem sys = deformationSystem(mesh);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(sys.A);
  if (solver.info() != Eigen::Success)
  {
    return;
  }
  Eigen::MatrixXd rhs(nv, 3), sol;
  for (int it = 0; it < params.deformationIterations; ++it)
  {
    pollAbort();
    chargeWork(solveWork * static_cast<double>(nt));
    if (progress)
    {
      progress(0.3 * it / params.deformationIterations, "deformation toward the axes");
    }
    rhs.setZero();
    for (std::int64_t v = 0; v < nv; ++v)
    {
      for (int d = 0; d < 3; ++d)
      {
        rhs(v, d) = sys.eps * deformed[3 * v + d];
      }
    }
    for (std::int64_t t = 0; t < nt; ++t)
    {
      addRotatedEdges(mesh, t, sys.w[t], deformed, rhs);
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

/// The labeling energy
///   area_t (1 - n_t . a_l) + ell * (edge length where the labels differ),
/// with opposite labels across an edge forbidden, and the labels it is minimised over.
struct LabelingState
{
  const PolycubeMesh& mesh;
  std::vector<std::array<double, 3>> normals; ///< of the deformed surface
  std::vector<std::array<double, 3>> elen;    ///< edge lengths on the input
  double ell;
  std::vector<int> labels;

  double unary(std::int64_t t, int l) const
  {
    return mesh.area[t] * (1.0 - labelSign(l) * normals[t][labelAxis(l)]);
  }
  /// The energy of triangle t with label l, its neighbours' labels kept.
  double localCost(std::int64_t t, int l) const
  {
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
  }
  int bestLabel(std::int64_t t) const
  {
    return cheapestLabel(labels[t], [&](int l) { return localCost(t, l); });
  }
  /// Iterated conditional modes: up to `sweeps` sweeps, until no label changes.
  void icm(int sweeps)
  {
    const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
    for (int s = 0; s < sweeps; ++s)
    {
      chargeWork(static_cast<double>(nt));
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
  }
};

/// The nearest axis of each deformed normal, and the energy's terms.
LabelingState nearestAxisLabeling(
  const PolycubeMesh& mesh, const PolycubeParams& params, const std::vector<double>& deformed)
{
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  LabelingState st{ mesh, {}, {}, 0.0, {} };
  st.normals.resize(nt);
  st.labels.resize(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    triangleNormal(deformed, mesh.tris[t], st.normals[t].data());
    st.labels[t] = nearestLabel(st.normals[t].data());
  }
  st.elen.resize(nt);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      st.elen[t][i] = meshEdgeLength(mesh, t, i);
    }
  }
  st.ell = labelingBoundaryWeight(mesh, params);
  return st;
}

/// Merges the charts that are too small or that cannot be a polycube face into the neighbour
/// with the longest shared boundary (a bad but large chart only into a larger neighbour),
/// smallest first, so that a merged chart's neighbour is not merged away in the same round.
/// Returns whether a label changed.
bool mergeCharts(LabelingState& st, const ChartStructure& cs, const PolycubeParams& params)
{
  const PolycubeMesh& mesh = st.mesh;
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tris.size());
  const int nc = cs.numberOfCharts();
  std::vector<std::map<int, double>> shared(nc);
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int a = cs.chartOfTriangle[t], b = cs.chartOfTriangle[mesh.adjacent[t][i]];
      if (a != b)
      {
        shared[a][b] += st.elen[t][i];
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
        st.labels[t] = newLabel[c];
      }
    }
  }
  return changed;
}

/// Relabels the smallest run of the fan (in area) with the label of the neighbouring run that
/// costs least. Returns false if the fan has one label only.
bool relabelSmallestRun(LabelingState& st, const std::vector<std::int64_t>& fan)
{
  std::vector<int>& labels = st.labels;
  const std::size_t n = fan.size();
  std::size_t start = 0;
  while (start < n && labels[fan[start]] == labels[fan[(start + n - 1) % n]])
  {
    ++start;
  }
  if (start == n)
  {
    return false;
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
      a += st.mesh.area[fan[(start + k) % n]];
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
    cp += st.localCost(t, prevLabel);
    cn += st.localCost(t, nextLabel);
  }
  const int nl = cp <= cn ? prevLabel : nextLabel;
  for (std::size_t k = runs[smallest].first; k < runs[smallest].second; ++k)
  {
    labels[fan[(start + k) % n]] = nl;
  }
  return true;
}

/// Phase 3: repairs. Each round merges charts that are too small or that cannot be a polycube
/// face (a boundary loop with fewer than 4 corners), removes corners of more than three charts
/// (the smallest wedge takes a neighbouring wedge's label) and pinches, then lets ICM settle
/// the boundaries again.
void repairLabeling(LabelingState& st, const PolycubeParams& params, const ProgressFunction& progress)
{
  for (int round = 0; round < params.maximumRepairIterations; ++round)
  {
    if (progress)
    {
      progress(0.4 + 0.2 * round / params.maximumRepairIterations, "labeling repairs");
    }
    const ChartStructure cs = analyzeCharts(st.mesh, st.labels);
    bool changed = mergeCharts(st, cs, params);
    if (!changed)
    {
      // Corners of more than three charts and pinched charts.
      for (const auto& is : cs.issues)
      {
        if (is.kind == ChartIssue::Kind::Corner && relabelSmallestRun(st, st.mesh.fans[is.vertex]))
        {
          changed = true;
        }
      }
    }
    bool chordsOnly = false;
    if (!changed)
    {
      changed = chordsOnly = repairChords(st.mesh, cs, st.labels, false);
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
      st.icm(3);
    }
  }
}
}

std::vector<int> computeLabeling(const PolycubeMesh& mesh, const PolycubeParams& params,
  std::vector<double>& deformed, const ProgressFunction& progress)
{
  deformed = mesh.xyz;
  // Phase 1: Poisson deformation toward the axes.
  if (params.deformationIterations > 0)
  {
    deformTowardAxes(mesh, params, deformed, progress);
  }
  // Phase 2: nearest axis, then iterated conditional modes on the labeling energy (Livesu et
  // al. 2013 use a graph cut on a similar energy; ICM started from the nearest axis converges
  // to the same kind of result).
  LabelingState st = nearestAxisLabeling(mesh, params, deformed);
  if (progress)
  {
    progress(0.35, "labeling");
  }
  st.icm(30);
  repairLabeling(st, params, progress);
  if (!analyzeCharts(mesh, st.labels).issues.empty())
  {
    searchLabeling(mesh, deformed, st.ell, st.labels, 200, progress);
  }
  return st.labels;
}
}
